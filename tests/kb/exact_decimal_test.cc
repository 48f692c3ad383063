// Exact integer and decimal arithmetic at its limits: 38 significant digits kept, one more
// refused, overflow refused (the built-ins then compute in doubles), the canonical forms.

#include "kb/internal/exact_decimal.h"

#include <gtest/gtest.h>

#include <string>

namespace faultbench::kb::internal {
namespace {

ExactDecimal value(const std::string& exact, NumericType type = NumericType::kDecimal) {
  const auto d = exact_decimal(XsdNumber{0.0, type, exact});
  EXPECT_TRUE(d.has_value()) << exact;
  return d.value_or(ExactDecimal{});
}

std::string text(const std::optional<ExactDecimal>& d, NumericType type = NumericType::kDecimal) {
  return d ? exact_lexical(*d, type) : "none";
}

TEST(ExactDecimal, KeepsThirtyEightDigitsAndNoMore) {
  const std::string digits38(38, '9'), digits39(39, '9');
  EXPECT_EQ(text(value(digits38), NumericType::kInteger), digits38);
  EXPECT_FALSE(exact_decimal(XsdNumber{0.0, NumericType::kInteger, digits39}).has_value());
  // Leading zeros of a fraction are not significant.
  EXPECT_EQ(text(value("0." + std::string(30, '0') + "12345678")),
            "0." + std::string(30, '0') + "12345678");
  EXPECT_FALSE(exact_decimal(XsdNumber{1.0, NumericType::kDouble, ""}).has_value());
}

TEST(ExactDecimal, OverflowIsRefusedNotWrapped) {
  const ExactDecimal big = value(std::string(38, '9'));
  EXPECT_EQ(text(exact_add(big, value("1"))), "none");
  EXPECT_EQ(text(exact_multiply(big, value("10"))), "none");
  EXPECT_EQ(text(exact_add(big, value("-1")), NumericType::kInteger), std::string(37, '9') + "8");
  EXPECT_EQ(text(exact_pow(value("2"), 127)), "none");
  EXPECT_EQ(text(exact_pow(value("2"), 126), NumericType::kInteger),
            "85070591730234615865843651857942052864");
}

TEST(ExactDecimal, CanonicalFormsAndSigns) {
  EXPECT_EQ(text(value("-0.25")), "-0.25");
  EXPECT_EQ(text(exact_multiply(value("2.50"), value("4"))), "10.0");
  EXPECT_EQ(text(exact_subtract(value("1.5"), value("1.5"))), "0.0");
  EXPECT_EQ(text(exact_mod(value("-7"), value("2")), NumericType::kInteger), "-1");
  EXPECT_EQ(text(exact_ceiling(value("-1.5"))), "-1.0");
  EXPECT_EQ(text(exact_round(value("-2.5"))), "-2.0");  // fn:round: halves go up
  EXPECT_EQ(text(exact_round_half_to_even(value("-2.5"), 0)), "-2.0");
  EXPECT_EQ(text(exact_round_half_to_even(value("3.5"), 0)), "4.0");
  EXPECT_EQ(text(exact_divide(value("-1"), value("8"))), "-0.125");
  EXPECT_EQ(text(exact_divide(value("1"), value("0"))), "none");
}

TEST(ExactDecimal, PowersOfZeroAndOneNeedNoLoop) {
  EXPECT_EQ(text(exact_pow(value("1"), 1'000'000'000'000), NumericType::kInteger), "1");
  EXPECT_EQ(text(exact_pow(value("-1"), 999'999'999'999), NumericType::kInteger), "-1");
  EXPECT_EQ(text(exact_pow(value("0"), 0), NumericType::kInteger), "1");
  EXPECT_EQ(text(exact_pow(value("0"), -1)), "none");
  EXPECT_EQ(text(exact_pow(value("0.5"), -3)), "8.0");
}

}  // namespace
}  // namespace faultbench::kb::internal
