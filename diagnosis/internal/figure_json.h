#pragma once
// A figure in the results files: a number or null when it is undefined, a 95 % interval as
// [lower, upper] or null.

#include <nlohmann/json.hpp>

#include <optional>

#include "diagnosis/intervals.h"

namespace faultbench::diagnosis::internal {

inline nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

inline nlohmann::json interval_json(const std::optional<Interval>& i) {
  return i ? nlohmann::json::array({i->lower, i->upper}) : nlohmann::json(nullptr);
}

}  // namespace faultbench::diagnosis::internal
