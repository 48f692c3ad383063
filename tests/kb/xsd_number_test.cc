// XSD's numeric literals: every type derived from integer read within its range, integers and
// decimals compared exactly where doubles cannot tell them apart, NaN unordered.
#include "kb/xsd_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace faultbench::kb {
namespace {

const std::string kXsd = "http://www.w3.org/2001/XMLSchema#";

std::optional<XsdNumber> number(const std::string& lexical, const std::string& type) {
  return parse_xsd_number(lexical, kXsd + type);
}

int order(const std::string& a, const std::string& type_a, const std::string& b,
          const std::string& type_b) {
  const auto x = number(a, type_a), y = number(b, type_b);
  EXPECT_TRUE(x && y) << a << " " << b;
  return compare_numbers(*x, *y).value_or(99);
}

TEST(XsdNumber, EveryTypeDerivedFromIntegerIsAnIntegerWithinItsRange) {
  struct Bound {
    const char* type;
    const char* lowest;   // the least value in range, or nullptr
    const char* below;    // one less, out of range
    const char* highest;  // the greatest value in range, or nullptr
    const char* above;    // one more, out of range
  };
  const Bound bounds[] = {
      {"long", "-9223372036854775808", "-9223372036854775809", "9223372036854775807",
       "9223372036854775808"},
      {"int", "-2147483648", "-2147483649", "2147483647", "2147483648"},
      {"short", "-32768", "-32769", "32767", "32768"},
      {"byte", "-128", "-129", "127", "128"},
      {"unsignedLong", "0", "-1", "18446744073709551615", "18446744073709551616"},
      {"unsignedInt", "0", "-1", "4294967295", "4294967296"},
      {"unsignedShort", "0", "-1", "65535", "65536"},
      {"unsignedByte", "0", "-1", "255", "256"},
      {"nonNegativeInteger", "0", "-1", nullptr, nullptr},
      {"positiveInteger", "1", "0", nullptr, nullptr},
      {"nonPositiveInteger", nullptr, nullptr, "0", "1"},
      {"negativeInteger", nullptr, nullptr, "-1", "0"},
  };
  for (const Bound& b : bounds) {
    SCOPED_TRACE(b.type);
    const auto inside = number(b.lowest == nullptr ? "-50" : "50", b.type);
    ASSERT_TRUE(inside);
    EXPECT_EQ(inside->type, NumericType::kInteger);
    if (b.lowest != nullptr) {
      EXPECT_TRUE(number(b.lowest, b.type));
      EXPECT_FALSE(number(b.below, b.type));
    }
    if (b.highest != nullptr) {
      EXPECT_TRUE(number(b.highest, b.type));
      EXPECT_FALSE(number(b.above, b.type));
    }
    EXPECT_TRUE(is_numeric_datatype(kXsd + b.type));
    EXPECT_FALSE(number("1.5", b.type));
  }
  EXPECT_EQ(number("+007", "int")->exact, "7");
  EXPECT_EQ(number("-0", "negativeInteger"), std::nullopt);  // -0 is 0
  EXPECT_FALSE(is_numeric_datatype(kXsd + "string"));
  EXPECT_FALSE(is_numeric_datatype("http://example.org/int"));
}

TEST(XsdNumber, LexicalFormsOutsideTheirSpaceAreIllTyped) {
  for (const char* bad : {"", "+", "-", ".", "1.2.3", "1e3", " 1", "1 ", "0x10", "1_000"}) {
    EXPECT_FALSE(number(bad, "decimal")) << '"' << bad << '"';
  }
  for (const char* bad : {"", "e3", "1e", "1e+", "inf", "nan", "Infinity", "0x1p3", "--1"}) {
    EXPECT_FALSE(number(bad, "double")) << '"' << bad << '"';
  }
  EXPECT_EQ(number(".5", "decimal")->exact, "0.5");
  EXPECT_EQ(number("5.", "decimal")->exact, "5");
  EXPECT_EQ(number("-000.2500", "decimal")->exact, "-0.25");
  EXPECT_EQ(number("-0.0", "decimal")->exact, "0");
  EXPECT_EQ(number("1E400", "double")->value, INFINITY);
  EXPECT_EQ(number("-1e-400", "double")->value, 0.0);
  EXPECT_EQ(number("4e-320", "double")->value, 4e-320);  // subnormal, not rounded to zero
  EXPECT_TRUE(std::isnan(number("NaN", "float")->value));
  EXPECT_EQ(number("-INF", "float")->value, -INFINITY);
  EXPECT_EQ(number("2.5", "float")->type, NumericType::kFloat);
}

TEST(XsdNumber, IntegersAndDecimalsCompareExactlyBeyondADoublesPrecision) {
  // 2^53 and 2^53 + 1 are one double.
  EXPECT_EQ(order("9007199254740992", "integer", "9007199254740993", "integer"), -1);
  EXPECT_EQ(order("9007199254740993", "long", "9007199254740992", "integer"), 1);
  EXPECT_EQ(order("9007199254740993", "unsignedLong", "9007199254740993.0", "decimal"), 0);
  // 0.3 and 0.30000000000000001 are one double, and two decimals.
  EXPECT_EQ(order("0.3", "decimal", "0.30000000000000001", "decimal"), -1);
  EXPECT_EQ(order("-0.3", "decimal", "-0.30000000000000001", "decimal"), 1);
  EXPECT_EQ(order("0.30", "decimal", "0.3", "decimal"), 0);
  EXPECT_EQ(order("12", "byte", "12.000", "decimal"), 0);
  EXPECT_EQ(order("99", "integer", "100", "integer"), -1);
  EXPECT_EQ(order("-100", "integer", "-99", "integer"), -1);
  // A double among them: compared as doubles (XPath promotes the decimal).
  EXPECT_EQ(order("0.30000000000000001", "decimal", "0.3", "double"), 0);
  EXPECT_EQ(order("40", "int", "40.5", "float"), -1);
}

TEST(XsdNumber, NaNHasNoOrder) {
  const auto nan = number("NaN", "double"), one = number("1", "integer");
  EXPECT_FALSE(compare_numbers(*nan, *one));
  EXPECT_FALSE(compare_numbers(*one, *nan));
  EXPECT_FALSE(compare_numbers(*nan, *nan));
  EXPECT_EQ(compare_numbers(*number("-INF", "double"), *one), -1);
}

}  // namespace
}  // namespace faultbench::kb
