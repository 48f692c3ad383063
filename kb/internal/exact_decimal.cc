#include "kb/internal/exact_decimal.h"

#include <algorithm>

namespace faultbench::kb::internal {

namespace {

constexpr int kMaxDigits = 38;      // 10^38 < 2^127
constexpr int kDivisionScale = 18;  // fraction digits of a decimal quotient

// 10^n for 0 <= n <= 38.
Int128 power_of_ten(int n) {
  Int128 p = 1;
  for (int i = 0; i < n; ++i) p *= 10;
  return p;
}

std::optional<Int128> times_ten_to(Int128 v, int n) {
  if (n > kMaxDigits) return v == 0 ? std::optional<Int128>(0) : std::nullopt;
  Int128 out = 0;
  if (__builtin_mul_overflow(v, power_of_ten(n), &out)) return std::nullopt;
  return out;
}

// Both at the larger scale.
std::optional<std::pair<Int128, Int128>> aligned(const ExactDecimal& a, const ExactDecimal& b,
                                                 int* scale) {
  *scale = std::max(a.scale, b.scale);
  const auto x = times_ten_to(a.mantissa, *scale - a.scale);
  const auto y = times_ten_to(b.mantissa, *scale - b.scale);
  if (!x || !y) return std::nullopt;
  return std::pair{*x, *y};
}

// `d` when its mantissa has at most 38 digits: a sum of two such can have 39.
std::optional<ExactDecimal> bounded(const ExactDecimal& d) {
  const Int128 limit = power_of_ten(kMaxDigits);
  if (d.mantissa >= limit || d.mantissa <= -limit) return std::nullopt;
  return d;
}

// Drops the fraction's trailing zeros.
ExactDecimal normalised(ExactDecimal d) {
  while (d.scale > 0 && d.mantissa % 10 == 0) {
    d.mantissa /= 10;
    --d.scale;
  }
  return d;
}

}  // namespace

std::optional<ExactDecimal> exact_decimal(const XsdNumber& n) {
  if (n.type != NumericType::kInteger && n.type != NumericType::kDecimal) return std::nullopt;
  const std::string& text = n.exact;
  std::size_t i = text.starts_with('-') ? 1 : 0;
  ExactDecimal d;
  int digits = 0;
  bool fraction = false;
  for (; i < text.size(); ++i) {
    if (text[i] == '.') {
      fraction = true;
      continue;
    }
    // Leading zeros ("0.05") are no significant digits.
    if (d.mantissa != 0 || text[i] != '0') ++digits;
    if (digits > kMaxDigits) return std::nullopt;
    d.mantissa = d.mantissa * 10 + (text[i] - '0');
    if (fraction) ++d.scale;
  }
  if (text.starts_with('-')) d.mantissa = -d.mantissa;
  return d;
}

std::string exact_lexical(const ExactDecimal& value, NumericType type) {
  const ExactDecimal d = normalised(value);
  const bool negative = d.mantissa < 0;
  std::string digits;
  for (Int128 m = negative ? -d.mantissa : d.mantissa; m != 0 || digits.empty(); m /= 10) {
    digits.push_back(static_cast<char>('0' + static_cast<int>(m % 10)));
  }
  while (static_cast<int>(digits.size()) <= d.scale) digits.push_back('0');
  std::reverse(digits.begin(), digits.end());
  std::string out = negative ? "-" : "";
  if (d.scale == 0) {
    out.append(digits);
    if (type == NumericType::kDecimal) out.append(".0");
    return out;
  }
  const std::size_t point = digits.size() - static_cast<std::size_t>(d.scale);
  return out.append(digits, 0, point).append(".").append(digits, point);
}

std::optional<ExactDecimal> exact_add(const ExactDecimal& a, const ExactDecimal& b) {
  int scale = 0;
  const auto xy = aligned(a, b, &scale);
  ExactDecimal out{0, scale};
  if (!xy || __builtin_add_overflow(xy->first, xy->second, &out.mantissa)) return std::nullopt;
  return bounded(out);
}

std::optional<ExactDecimal> exact_subtract(const ExactDecimal& a, const ExactDecimal& b) {
  const auto minus_b = exact_negate(b);
  return minus_b ? exact_add(a, *minus_b) : std::nullopt;
}

std::optional<ExactDecimal> exact_multiply(const ExactDecimal& a, const ExactDecimal& b) {
  ExactDecimal out{0, a.scale + b.scale};
  if (__builtin_mul_overflow(a.mantissa, b.mantissa, &out.mantissa)) return std::nullopt;
  out = normalised(out);
  if (out.scale > kMaxDigits) return std::nullopt;
  return bounded(out);
}

std::optional<ExactDecimal> exact_divide(const ExactDecimal& a, const ExactDecimal& b) {
  int scale = 0;
  const auto xy = aligned(a, b, &scale);
  if (!xy || xy->second == 0) return std::nullopt;
  // x / y = (x * 10^k / y) / 10^k: as many of the 18 fraction digits as fit.
  for (int k = kDivisionScale; k >= 0; --k) {
    const auto scaled = times_ten_to(xy->first, k);
    if (scaled) return bounded(normalised(ExactDecimal{*scaled / xy->second, k}));
  }
  return std::nullopt;
}

std::optional<ExactDecimal> exact_integer_divide(const ExactDecimal& a, const ExactDecimal& b) {
  int scale = 0;
  const auto xy = aligned(a, b, &scale);
  if (!xy || xy->second == 0) return std::nullopt;
  return bounded(ExactDecimal{xy->first / xy->second, 0});
}

std::optional<ExactDecimal> exact_mod(const ExactDecimal& a, const ExactDecimal& b) {
  int scale = 0;
  const auto xy = aligned(a, b, &scale);
  if (!xy || xy->second == 0) return std::nullopt;
  return normalised(ExactDecimal{xy->first % xy->second, scale});  // C++ %: the dividend's sign
}

std::optional<ExactDecimal> exact_negate(const ExactDecimal& a) {
  ExactDecimal out{0, a.scale};
  if (__builtin_sub_overflow(Int128{0}, a.mantissa, &out.mantissa)) return std::nullopt;
  return out;
}

std::optional<ExactDecimal> exact_abs(const ExactDecimal& a) {
  return a.mantissa < 0 ? exact_negate(a) : std::optional<ExactDecimal>(a);
}

ExactDecimal exact_floor(const ExactDecimal& a) {
  const Int128 unit = power_of_ten(a.scale);
  Int128 q = a.mantissa / unit;
  if (a.mantissa % unit < 0) --q;
  return ExactDecimal{q, 0};
}

ExactDecimal exact_ceiling(const ExactDecimal& a) {
  const Int128 unit = power_of_ten(a.scale);
  Int128 q = a.mantissa / unit;
  if (a.mantissa % unit > 0) ++q;
  return ExactDecimal{q, 0};
}

std::optional<ExactDecimal> exact_round(const ExactDecimal& a) {
  const auto plus_half = exact_add(a, ExactDecimal{5, 1});
  if (!plus_half) return std::nullopt;
  return exact_floor(*plus_half);
}

std::optional<ExactDecimal> exact_round_half_to_even(const ExactDecimal& a, long long precision) {
  if (precision >= a.scale) return a;
  const long long dropped = a.scale - precision;        // digits to drop, >= 1
  if (dropped > kMaxDigits) return ExactDecimal{0, 0};  // |a| < 10^38 / 10^scale: rounds to 0
  const Int128 unit = power_of_ten(static_cast<int>(dropped));
  Int128 q = a.mantissa / unit;
  const Int128 r = a.mantissa % unit;
  // |r| against the half of unit, as |r| against unit - |r| (2 |r| could pass 2^127).
  const Int128 magnitude = r < 0 ? -r : r, rest = unit - magnitude;
  if (magnitude > rest || (magnitude == rest && q % 2 != 0)) q += a.mantissa < 0 ? -1 : 1;
  if (precision >= 0) return ExactDecimal{q, static_cast<int>(precision)};
  // Rounded to tens, hundreds, ...: the dropped places become zeros again.
  const auto back = times_ten_to(q, static_cast<int>(-precision));
  if (!back) return std::nullopt;
  return bounded(ExactDecimal{*back, 0});
}

std::optional<ExactDecimal> exact_pow(const ExactDecimal& base, long long exponent) {
  const ExactDecimal a = normalised(base);
  const bool unit = a.scale == 0 && (a.mantissa == 1 || a.mantissa == -1);
  const unsigned long long n =
      exponent < 0 ? 0 - static_cast<unsigned long long>(exponent) : exponent;
  if (a.scale == 0 && a.mantissa == 0) {
    if (exponent < 0) return std::nullopt;  // a division by zero
    return ExactDecimal{n == 0 ? 1 : 0, 0};
  }
  if (unit) return ExactDecimal{a.mantissa < 0 && n % 2 == 1 ? -1 : 1, 0};
  // Any other base passes 38 digits (or 10^-38) within 128 factors: overflow, as the loop would.
  if (n > 128) return std::nullopt;
  ExactDecimal out{1, 0};
  for (unsigned long long i = 0; i < n; ++i) {
    const auto next = exact_multiply(out, a);
    if (!next) return std::nullopt;
    out = *next;
  }
  if (exponent >= 0) return out;
  return exact_divide(ExactDecimal{1, 0}, out);
}

}  // namespace faultbench::kb::internal
