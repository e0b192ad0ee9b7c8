#pragma once

#include <optional>
#include <string>

#include "laserslam/sensors/measurement.h"

namespace laserslam {

// Ends a source at the first measurement stamped after `end_s` (shorter walks for tests and
// quick runs of the experiments and the demo).
class TimeLimitedSource : public MeasurementSource {
 public:
  TimeLimitedSource(MeasurementSource& source, double end_s) : source_(&source), end_s_(end_s) {}
  std::optional<Measurement> next() override {
    if (ended_) return std::nullopt;
    auto measurement = source_->next();
    if (measurement && timestamp_of(*measurement) > end_s_) {
      ended_ = true;
      return std::nullopt;
    }
    return measurement;
  }
  std::string name() const override { return source_->name(); }

 private:
  MeasurementSource* source_;
  double end_s_;
  bool ended_ = false;
};

}  // namespace laserslam
