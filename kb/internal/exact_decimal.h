#pragma once
// Exact integer and decimal arithmetic for the SWRL math built-ins (XPath and XQuery Functions
// and Operators 3.1, section 4: op:numeric-add and the rest on xs:integer and xs:decimal), so
// that a rule subtracting two ROS time stamps in nanoseconds (19 digits, past a double's 2^53)
// or adding 0.1 and 0.2 gets the exact answer. A value is a 128-bit integer and a decimal
// scale: up to 38 significant digits, more than the 18 XPath asks of an implementation. A
// value or result with more, or an overflow, is not exact here (nullopt), and the caller
// computes in doubles instead. Division of decimals keeps 18 fraction digits, truncated.

#include <optional>
#include <string>

#include "kb/xsd_number.h"

namespace faultbench::kb::internal {

__extension__ using Int128 = __int128;

// mantissa / 10^scale, scale >= 0.
struct ExactDecimal {
  Int128 mantissa = 0;
  int scale = 0;
};

// The exact value of an integer or decimal (its XsdNumber::exact); nullopt for float, double or
// a value of more than 38 significant digits.
std::optional<ExactDecimal> exact_decimal(const XsdNumber& n);

// The lexical form of `d` as `type` (integer or decimal): an integer's digits, a decimal's with
// its fraction's trailing zeros dropped and at least ".0" ("2.0", "-0.25").
std::string exact_lexical(const ExactDecimal& d, NumericType type);

std::optional<ExactDecimal> exact_add(const ExactDecimal& a, const ExactDecimal& b);
std::optional<ExactDecimal> exact_subtract(const ExactDecimal& a, const ExactDecimal& b);
std::optional<ExactDecimal> exact_multiply(const ExactDecimal& a, const ExactDecimal& b);
// a / b with 18 fraction digits (fewer when more would overflow), truncated; nullopt for b = 0.
std::optional<ExactDecimal> exact_divide(const ExactDecimal& a, const ExactDecimal& b);
// trunc(a / b) (op:numeric-integer-divide); nullopt for b = 0.
std::optional<ExactDecimal> exact_integer_divide(const ExactDecimal& a, const ExactDecimal& b);
// a - b * trunc(a / b), the dividend's sign (op:numeric-mod); nullopt for b = 0.
std::optional<ExactDecimal> exact_mod(const ExactDecimal& a, const ExactDecimal& b);
std::optional<ExactDecimal> exact_negate(const ExactDecimal& a);
std::optional<ExactDecimal> exact_abs(const ExactDecimal& a);
ExactDecimal exact_floor(const ExactDecimal& a);
ExactDecimal exact_ceiling(const ExactDecimal& a);
// fn:round: the nearest integer, halves towards positive infinity.
std::optional<ExactDecimal> exact_round(const ExactDecimal& a);
// fn:round-half-to-even at `precision` fraction digits (negative: tens, hundreds, ...).
std::optional<ExactDecimal> exact_round_half_to_even(const ExactDecimal& a, long long precision);
// a to the power `exponent` (an integer, negative: 1 / a^-exponent as exact_divide does).
std::optional<ExactDecimal> exact_pow(const ExactDecimal& a, long long exponent);

}  // namespace faultbench::kb::internal
