#include "kb/xsd_number.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace faultbench::kb {

namespace {

constexpr std::string_view kXsdNamespace = "http://www.w3.org/2001/XMLSchema#";

// xsd:integer and the types derived from it, with their bounds as canonical integers (nullptr
// where the type has none): XML Schema 1.1 Part 2, sections 3.4.13-3.4.25.
struct IntegerType {
  std::string_view name;
  const char* min;
  const char* max;
};
constexpr IntegerType kIntegerTypes[] = {
    {"integer", nullptr, nullptr},
    {"nonPositiveInteger", nullptr, "0"},
    {"negativeInteger", nullptr, "-1"},
    {"long", "-9223372036854775808", "9223372036854775807"},
    {"int", "-2147483648", "2147483647"},
    {"short", "-32768", "32767"},
    {"byte", "-128", "127"},
    {"nonNegativeInteger", "0", nullptr},
    {"unsignedLong", "0", "18446744073709551615"},
    {"unsignedInt", "0", "4294967295"},
    {"unsignedShort", "0", "65535"},
    {"unsignedByte", "0", "255"},
    {"positiveInteger", "1", nullptr},
};

std::optional<std::string_view> xsd_local_name(std::string_view datatype) {
  if (datatype.substr(0, kXsdNamespace.size()) != kXsdNamespace) return std::nullopt;
  return datatype.substr(kXsdNamespace.size());
}

const IntegerType* integer_type(std::string_view local) {
  for (const IntegerType& t : kIntegerTypes) {
    if (t.name == local) return &t;
  }
  return nullptr;
}

bool all_digits(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The canonical exact text (XsdNumber::exact) of an integer or decimal lexical form; nullopt when
// `text` is not one: decimal's lexical space is (\+|-)?([0-9]+(\.[0-9]*)?|\.[0-9]+), integer's
// (\+|-)?[0-9]+.
std::optional<std::string> canonical_decimal(std::string_view text, bool integer) {
  bool negative = false;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    negative = text.front() == '-';
    text.remove_prefix(1);
  }
  const std::size_t dot = text.find('.');
  if (integer && dot != std::string_view::npos) return std::nullopt;
  std::string_view whole = text.substr(0, dot);
  std::string_view fraction =
      dot == std::string_view::npos ? std::string_view() : text.substr(dot + 1);
  if ((whole.empty() && fraction.empty()) || !all_digits(whole) || !all_digits(fraction)) {
    return std::nullopt;
  }
  while (!whole.empty() && whole.front() == '0') whole.remove_prefix(1);
  while (!fraction.empty() && fraction.back() == '0') fraction.remove_suffix(1);
  std::string out;
  if (negative && !(whole.empty() && fraction.empty())) out.push_back('-');  // no "-0"
  out.append(whole.empty() ? std::string_view("0") : whole);
  if (!fraction.empty()) out.append(".").append(fraction);
  return out;
}

// Compares the magnitudes of two canonical texts without sign.
int compare_magnitude(std::string_view a, std::string_view b) {
  const std::size_t dot_a = std::min(a.find('.'), a.size());
  const std::size_t dot_b = std::min(b.find('.'), b.size());
  if (dot_a != dot_b) return dot_a < dot_b ? -1 : 1;  // no leading zeros: longer is larger
  // Same number of integer digits: digit by digit, the fractions have no trailing zeros, so a
  // shorter one that is a prefix of the other is the smaller.
  const int c = a.compare(b);
  return c < 0 ? -1 : c > 0 ? 1 : 0;
}

int compare_exact(std::string_view a, std::string_view b) {
  const bool negative_a = a.front() == '-', negative_b = b.front() == '-';
  if (negative_a != negative_b) return negative_a ? -1 : 1;
  const int c = compare_magnitude(a.substr(negative_a ? 1 : 0), b.substr(negative_b ? 1 : 0));
  return negative_a ? -c : c;
}

std::optional<double> parse_double(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  // Out of range (libstdc++ says so of infinities, zeros and subnormals it rounds to): XSD maps
  // the lexical value to the nearest double all the same, as strtod does (the "C" locale's
  // decimal point: the bench never sets another).
  if (error == std::errc::result_out_of_range && end == text.data() + text.size()) {
    return std::strtod(std::string(text).c_str(), nullptr);
  }
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// float's and double's lexical space: a decimal with an optional exponent, or INF, +INF, -INF
// and NaN (from_chars would also take "inf", "nan" and hexadecimal, which XSD does not).
std::optional<double> floating_value(std::string_view text) {
  if (text == "INF" || text == "+INF") return std::numeric_limits<double>::infinity();
  if (text == "-INF") return -std::numeric_limits<double>::infinity();
  if (text == "NaN") return std::numeric_limits<double>::quiet_NaN();
  std::string_view mantissa = text;
  const std::size_t e = text.find_first_of("eE");
  if (e != std::string_view::npos) {
    std::string_view exponent = text.substr(e + 1);
    if (!exponent.empty() && (exponent.front() == '+' || exponent.front() == '-')) {
      exponent.remove_prefix(1);
    }
    if (exponent.empty() || !all_digits(exponent)) return std::nullopt;
    mantissa = text.substr(0, e);
  }
  if (!canonical_decimal(mantissa, false)) return std::nullopt;
  return parse_double(text);
}

}  // namespace

bool is_numeric_datatype(std::string_view datatype) {
  const std::optional<std::string_view> local = xsd_local_name(datatype);
  return local && (*local == "decimal" || *local == "float" || *local == "double" ||
                   integer_type(*local) != nullptr);
}

std::optional<XsdNumber> parse_xsd_number(std::string_view lexical, std::string_view datatype) {
  const std::optional<std::string_view> local = xsd_local_name(datatype);
  if (!local) return std::nullopt;
  XsdNumber n;
  if (*local == "float" || *local == "double") {
    const std::optional<double> v = floating_value(lexical);
    if (!v) return std::nullopt;
    n.value = *v;
    n.type = *local == "float" ? NumericType::kFloat : NumericType::kDouble;
    return n;
  }
  const IntegerType* integer = integer_type(*local);
  if (integer == nullptr && *local != "decimal") return std::nullopt;
  std::optional<std::string> exact = canonical_decimal(lexical, integer != nullptr);
  if (!exact) return std::nullopt;
  if (integer != nullptr &&
      ((integer->min != nullptr && compare_exact(*exact, integer->min) < 0) ||
       (integer->max != nullptr && compare_exact(*exact, integer->max) > 0))) {
    return std::nullopt;
  }
  n.value = *parse_double(*exact);
  n.type = integer != nullptr ? NumericType::kInteger : NumericType::kDecimal;
  n.exact = std::move(*exact);
  return n;
}

std::optional<int> compare_numbers(const XsdNumber& a, const XsdNumber& b) {
  if (std::isnan(a.value) || std::isnan(b.value)) return std::nullopt;
  // Rounding to the nearest double keeps order (a < b gives double(a) <= double(b)), so unequal
  // doubles order the exact values too; equal ones may still be different decimals.
  if (a.value != b.value) return a.value < b.value ? -1 : 1;
  if (a.exact.empty() || b.exact.empty()) return 0;
  return compare_exact(a.exact, b.exact);
}

}  // namespace faultbench::kb
