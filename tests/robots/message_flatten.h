#pragma once
// Every scalar field of a message, in visitor order, as text-free values the tests compare one
// by one (NaN equal to NaN): numbers as doubles, text as text.

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "robots/internal/message_fields.h"

namespace faultbench::robots {

using internal::visit_fields;

struct FlatField {
  std::string name;
  std::variant<double, std::string> value;

  bool operator==(const FlatField& o) const {
    if (name != o.name || value.index() != o.value.index()) return false;
    if (const double* a = std::get_if<double>(&value)) {
      const double b = std::get<double>(o.value);
      return (std::isnan(*a) && std::isnan(b)) || (*a == b && std::signbit(*a) == std::signbit(b));
    }
    return value == o.value;
  }
};

struct FlattenVisitor {
  std::vector<FlatField> out;
  std::vector<std::string> prefix{""};

  void add(const std::string& name, const std::string& v) { out.push_back({name, v}); }
  template <class T>
  void add(const std::string& name, const T& v) {
    out.push_back({name, static_cast<double>(v)});
  }
  template <class T>
  void operator()(const char* name, const T& v) {
    add(prefix.back() + name, v);
  }
  template <class T, std::size_t N>
  void operator()(const char* name, const std::array<T, N>& values) {
    for (std::size_t i = 0; i < N; ++i) add(prefix.back() + name + std::to_string(i), values[i]);
  }
  template <class T>
  void operator()(const char* name, const std::vector<T>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      add(prefix.back() + name + std::to_string(i), static_cast<T>(values[i]));
    }
  }
  void enter(const char* name) { prefix.push_back(prefix.back() + name + "."); }
  void enter(const char* name, std::size_t i) {
    prefix.push_back(prefix.back() + name + std::to_string(i) + ".");
  }
  void leave() { prefix.pop_back(); }
};

inline std::vector<FlatField> flatten(const AnyMessage& msg) {
  FlattenVisitor v;
  std::visit([&](const auto& m) { visit_fields(v, m); }, msg);
  return v.out;
}

}  // namespace faultbench::robots
