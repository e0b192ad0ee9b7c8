#include "laserslam/io/metrics.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "laserslam/common/error.h"
#include "laserslam/io/atomic_file.h"

namespace laserslam {

void Metrics::merge(const Metrics& other, const std::string& prefix) {
  for (const auto& [key, value] : other.values_) values_[prefix + key] = value;
}

double Metrics::number(const std::string& key) const {
  const auto& value = values_.at(key);
  if (const auto* d = std::get_if<double>(&value)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  if (const auto* b = std::get_if<bool>(&value)) return *b ? 1.0 : 0.0;
  throw std::out_of_range("metric " + key + " is not a number");
}

std::string Metrics::to_json() const {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  for (const auto& entry : values_) {
    // A named reference, not a structured binding: clang 14 cannot capture bindings in lambdas.
    const std::string& key = entry.first;
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, double>) {
            // JSON has no NaN/inf; an undefined figure is written as null.
            if (std::isfinite(v)) {
              json[key] = v;
            } else {
              json[key] = nullptr;
            }
          } else {
            json[key] = v;
          }
        },
        entry.second);
  }
  return json.dump(2) + "\n";
}

void Metrics::write(const std::filesystem::path& directory) const {
  write_file_atomically(directory / "metrics.json", to_json());
}

Metrics Metrics::read(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), 0, "", "no such file");
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(file.string(), 0, "JSON", error.what());
  }
  Metrics metrics;
  for (const auto& [key, value] : json.items()) {
    if (value.is_boolean()) {
      metrics.set(key, value.get<bool>());
    } else if (value.is_number_integer()) {
      metrics.set(key, value.get<std::int64_t>());
    } else if (value.is_number()) {
      metrics.set(key, value.get<double>());
    } else if (value.is_string()) {
      metrics.set(key, value.get<std::string>());
    } else if (value.is_null()) {
      metrics.set(key, std::nan(""));
    }
  }
  return metrics;
}

}  // namespace laserslam
