#pragma once

#include <nlohmann/json.hpp>

#include "laserslam/report/report_data.h"

namespace laserslam {

// A run as the page reads it (docs/report.md, "Data"): the map as tiles, trajectories as
// columns of numbers, the metrics with their units.
nlohmann::json report_json(const RunReport& run);

// A marker on the map and the time line (a loop closure, a resampling), as the page reads it.
nlohmann::json report_event_json(const ReportEvent& event);

// A number as the page needs it: `decimals` places (0.1 mm for metres), NaN/inf as null.
nlohmann::json rounded(double value, int decimals = 4);

}  // namespace laserslam
