#include "robots/telemetry_json.h"

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "base/sim_time.h"
#include "robots/telemetry_csv.h"
#include "robots/telemetry_csv_reader.h"

namespace faultbench::robots {

namespace {

// A CSV cell as JSON: a number when the whole cell is one, its non-finite values named.
nlohmann::json cell_json(const std::string& cell, bool quoted) {
  if (quoted) return cell;
  if (cell.empty()) return nullptr;
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  if (end != cell.c_str() + cell.size()) return cell;
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return value;
}

}  // namespace

std::string message_json_line(const TopicMessage& msg) {
  const std::string where = "message on " + msg.topic;
  const std::vector<std::string> names = split_csv_line(csv_header(msg.message), where);
  std::vector<bool> quoted;
  const std::vector<std::string> cells =
      split_csv_line(csv_row(msg.time_ns, msg.message), where, &quoted);
  nlohmann::json fields = nlohmann::json::object();
  constexpr std::string_view kPrefix = "field.";
  for (std::size_t i = 1; i < names.size() && i < cells.size(); ++i) {  // 0 is %time
    const std::string& name = names[i];
    const std::string key = name.rfind(kPrefix, 0) == 0 ? name.substr(kPrefix.size()) : name;
    fields[key] = cell_json(cells[i], quoted[i]);
  }
  const nlohmann::json line = {{"topic", msg.topic},
                               {"time_ns", msg.time_ns},
                               {"stamp", base::seconds(msg.time_ns)},
                               {"fields", std::move(fields)}};
  // Text from a recording may hold bytes that are not UTF-8: replaced, never an exception.
  return line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace faultbench::robots
