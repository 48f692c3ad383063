#include "scenarios/fault_params.h"

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <utility>

#include "base/check.h"
#include "scenarios/internal/fault_param_fields.h"

namespace faultbench::scenarios {

namespace {

// Lists a fault's parameters, as internal/fault_param_fields.h declares them.
class FaultParamWriter {
 public:
  void number(const char* key, const double& field, double /*min*/, double /*max*/) {
    out.push_back({key, field});
  }
  void optional_number(const char* key, const std::optional<double>& field, double /*min*/,
                       double /*max*/) {
    if (field) out.push_back({key, *field});
  }
  void text(const char* key, const std::string& field) { out.push_back({key, field}); }
  template <class E>
  void choice(const char* key, const char* /*what*/, const E& field,
              std::initializer_list<std::pair<const char*, E>> names) {
    const char* name = nullptr;
    for (const auto& [text, value] : names) {
      if (value == field) name = text;
    }
    FB_CHECK(name != nullptr);  // every value of a choice has a name
    out.push_back({key, std::string(name)});
  }

  std::vector<FaultParam> out;
};

}  // namespace

std::vector<FaultParam> fault_params(const sim::FaultSpec& fault) {
  sim::FaultSpec visited = fault;  // the declarations visit fields the loader sets
  FaultParamWriter writer;
  internal::visit_fault_params(visited, writer);
  return std::move(writer.out);
}

std::optional<double> numeric_fault_param(const sim::FaultSpec& fault, const std::string& name) {
  for (const FaultParam& p : fault_params(fault)) {
    if (p.name == name && std::holds_alternative<double>(p.value)) return std::get<double>(p.value);
  }
  return std::nullopt;
}

std::string fault_params_json(const sim::FaultSpec& fault) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const FaultParam& p : fault_params(fault)) {
    if (std::holds_alternative<double>(p.value)) {
      j[p.name] = std::get<double>(p.value);
    } else {
      j[p.name] = std::get<std::string>(p.value);
    }
  }
  return j.dump();
}

}  // namespace faultbench::scenarios
