#pragma once
// XSD's numeric literals (XML Schema 1.1 Part 2, sections 3.3.3-3.3.6 and 3.4.13-3.4.25): the four
// types of XPath's numeric promotion (integer, decimal, float, double) and the twelve built-in
// types derived from integer (xsd:int, long, short, byte, the unsigned and the signed ones), each
// within its range. Integers and decimals keep their exact value beside the nearest double, so
// that 2^53 + 1 is not 2^53 and "0.30000000000000001"^^xsd:decimal is not 0.3 (XPath compares
// them as decimals, exactly; a float or a double among them makes it a comparison of doubles).

#include <optional>
#include <string>
#include <string_view>

namespace faultbench::kb {

// XPath's numeric type promotion order: integer < decimal < float < double. A type derived from
// integer is an integer here.
enum class NumericType : unsigned char { kInteger, kDecimal, kFloat, kDouble };

struct XsdNumber {
  double value = 0;  // the nearest double (a float's value for xsd:float)
  NumericType type = NumericType::kInteger;
  // Integers and decimals: the exact value, canonical: "-" for a negative value, the integer
  // digits without leading zeros ("0" for none), then "." and the fraction's digits without
  // trailing zeros if it has any ("-12.5", "0", "9007199254740993"). Empty for float and double.
  std::string exact;
};

// Whether `datatype` (an IRI) is one of XSD's numeric types.
bool is_numeric_datatype(std::string_view datatype);

// The number `lexical` denotes as a literal of `datatype`; nullopt when the datatype is not
// numeric or the form is not in its lexical space or its value outside the type's range (an
// ill-typed literal). XSD's INF, +INF, -INF and NaN are float and double forms.
std::optional<XsdNumber> parse_xsd_number(std::string_view lexical, std::string_view datatype);

// The order of two numbers after XPath's promotion: integers and decimals exactly, anything else
// as doubles. -1, 0 or 1; nullopt when either is NaN (no order: every comparison is false).
std::optional<int> compare_numbers(const XsdNumber& a, const XsdNumber& b);

}  // namespace faultbench::kb
