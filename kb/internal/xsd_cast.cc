#include "kb/internal/xsd_cast.h"

#include <charconv>
#include <cmath>
#include <string>

#include "kb/xsd_number.h"

namespace faultbench::kb::internal {

namespace {

bool is(std::string_view a, const char* b) { return a == b; }

// The shortest digits that read back as `x` (a float's own shortest, for a float), in fixed
// notation without the fraction's trailing zeros or a bare point ("1.25", "-7", "0.001").
template <typename Number>
std::string fixed_notation(Number x) {
  char buf[1100];  // the longest: a subnormal double's 1,074 fraction digits
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed);
  std::string s(buf, r.ptr);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

// The same for a double, with no negative zero.
std::string plain_decimal(double x) {
  std::string s = fixed_notation(x);
  return s == "-0" ? "0" : s;
}

// XPath 3.1's xs:double to xs:string: NaN, INF, -INF; a magnitude in [1e-6, 1e6) in plain
// decimal notation; others in exponent notation with at least one fraction digit ("1.0E7").
std::string double_string(double x, bool single) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "INF" : "-INF";
  if (x == 0) return std::signbit(x) ? "-0" : "0";
  const double magnitude = std::fabs(x);
  if (magnitude >= 1e-6 && magnitude < 1e6) {
    return single ? fixed_notation(static_cast<float>(x)) : plain_decimal(x);
  }
  char buf[64];
  const auto r = single ? std::to_chars(buf, buf + sizeof buf, static_cast<float>(x),
                                        std::chars_format::scientific)
                        : std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
  std::string s(buf, r.ptr);  // "1.5e+07", "1e-07"
  const std::size_t e = s.find('e');
  std::string mantissa = s.substr(0, e);
  if (mantissa.find('.') == std::string::npos) mantissa += ".0";
  const int exponent = std::stoi(s.substr(e + 1));
  return mantissa + "E" + std::to_string(exponent);
}

std::optional<Term> to_string(const Term& v, const std::optional<XsdNumber>& n) {
  if (v.is_iri()) return Term::literal(v.value);
  if (!v.is_literal()) return std::nullopt;
  if (n) {
    switch (n->type) {
      case NumericType::kInteger:
      case NumericType::kDecimal:
        return Term::literal(n->exact);
      case NumericType::kFloat:
        return Term::literal(double_string(n->value, true));
      case NumericType::kDouble:
        return Term::literal(double_string(n->value, false));
    }
  }
  if (v.datatype == kXsdBoolean) {
    if (v.value == "true" || v.value == "1") return Term::literal("true");
    if (v.value == "false" || v.value == "0") return Term::literal("false");
    return std::nullopt;
  }
  return Term::literal(v.value);
}

std::optional<bool> boolean_of(const Term& v) {
  if (v.value == "true" || v.value == "1") return true;
  if (v.value == "false" || v.value == "0") return false;
  return std::nullopt;
}

}  // namespace

bool is_xsd_cast(std::string_view datatype) {
  return is(datatype, kXsdString) || is(datatype, kXsdBoolean) || is(datatype, kXsdInteger) ||
         is(datatype, kXsdDecimal) || is(datatype, kXsdFloat) || is(datatype, kXsdDouble);
}

std::optional<Term> xsd_cast(const Term& v, std::string_view datatype) {
  const std::optional<XsdNumber> n =
      v.is_literal() ? parse_xsd_number(v.value, v.datatype) : std::nullopt;
  if (is(datatype, kXsdString)) return to_string(v, n);
  if (!v.is_literal()) return std::nullopt;
  const bool from_string = v.datatype == kXsdString;
  const bool from_boolean = v.datatype == kXsdBoolean;
  if (!from_string && !from_boolean && !n) return std::nullopt;  // a date, say
  if (is(datatype, kXsdBoolean)) {
    if (n)
      return Term::literal(n->value != 0 && !std::isnan(n->value) ? "true" : "false", kXsdBoolean);
    const std::optional<bool> b = boolean_of(v);
    if (!b) return std::nullopt;
    return Term::literal(*b ? "true" : "false", kXsdBoolean);
  }
  if (from_boolean || from_string) {
    if (from_boolean) {
      const std::optional<bool> b = boolean_of(v);
      if (!b) return std::nullopt;
      const bool decimal = is(datatype, kXsdDecimal);
      return Term::literal(*b ? (decimal ? "1.0" : "1") : (decimal ? "0.0" : "0"),
                           std::string(datatype));
    }
    // A string: its text must be in the target's lexical space; the value's canonical form.
    const std::optional<XsdNumber> parsed = parse_xsd_number(v.value, datatype);
    if (!parsed) return std::nullopt;
    const bool exact =
        parsed->type == NumericType::kInteger || parsed->type == NumericType::kDecimal;
    return Term::literal(
        exact ? parsed->exact : double_string(parsed->value, is(datatype, kXsdFloat)),
        std::string(datatype));
  }
  // From a number.
  if (is(datatype, kXsdInteger)) {
    if (n->type == NumericType::kInteger) return Term::literal(n->exact, kXsdInteger);
    if (n->type == NumericType::kDecimal) {  // truncated towards zero
      std::string digits = n->exact.substr(0, n->exact.find('.'));
      return Term::literal(digits == "-0" ? "0" : digits, kXsdInteger);
    }
    if (!std::isfinite(n->value)) return std::nullopt;
    return Term::literal(plain_decimal(std::trunc(n->value)), kXsdInteger);
  }
  if (is(datatype, kXsdDecimal)) {
    if (n->type == NumericType::kInteger || n->type == NumericType::kDecimal) {
      return Term::literal(n->exact, kXsdDecimal);
    }
    if (!std::isfinite(n->value)) return std::nullopt;
    return Term::literal(plain_decimal(n->value), kXsdDecimal);
  }
  const bool single = is(datatype, kXsdFloat);
  const double x = single ? static_cast<double>(static_cast<float>(n->value)) : n->value;
  std::string text = double_string(x, single);
  return Term::literal(std::move(text), std::string(datatype));
}

}  // namespace faultbench::kb::internal
