// The lexical spaces dt-not-type checks beyond numbers and booleans, on the examples and
// boundaries of XSD 1.1 Part 2, XML 1.0 (names, characters), RDF 1.1 (rdf:XMLLiteral) and
// rdf:PlainLiteral's specification.

#include "kb/internal/xsd_lexical.h"

#include <gtest/gtest.h>

#include <string>

namespace faultbench::kb::internal {
namespace {

const std::string kXsd = "http://www.w3.org/2001/XMLSchema#";
const std::string kRdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";

bool xsd(std::string_view lexical, const std::string& type) {
  return in_lexical_space(lexical, kXsd + type);
}

TEST(XsdLexical, DateTimesFollowTheGrammarAndTheCalendar) {
  for (const char* ok :
       {"2002-10-10T12:00:00-05:00", "2002-10-10T17:00:00Z", "2002-10-10T12:00:00",
        "2002-10-10T12:00:00.5+14:00", "2004-02-29T00:00:00", "2000-02-29T00:00:00",
        "-0044-03-15T12:00:00", "0000-01-01T00:00:00", "12345-01-01T00:00:00",
        "12000-02-29T00:00:00", "2002-10-10T12:00:00.1234567", "2002-10-10T24:00:00",
        "2002-10-10T24:00:00.000Z"}) {
    EXPECT_TRUE(xsd(ok, "dateTime")) << ok;
  }
  for (const char* bad : {"1900-02-29T00:00:00",       "2002-04-31T00:00:00",
                          "2002-13-10T12:00:00",       "2002-10-10T24:00:01",
                          "2002-10-10T24:00:00.1",     "2002-10-10T24:00:00.0000001",
                          "12100-02-29T00:00:00",      "2002-10-10T12:60:00",
                          "2002-10-10T12:00:60",       "2002-10-10",
                          "02002-10-10T12:00:00",      "202-10-10T12:00:00",
                          "2002-10-10T12:00",          "2002-10-10T12:00:00.",
                          "2002-10-10T12:00:00+14:01", "2002-10-10T12:00:00+15:00",
                          "2002-10-10T12:00:00+5:00",  "2002-10-10T12:00:00z",
                          " 2002-10-10T12:00:00",      "2002-10-10 12:00:00"}) {
    EXPECT_FALSE(xsd(bad, "dateTime")) << bad;
  }
  EXPECT_TRUE(xsd("2002-10-10T12:00:00Z", "dateTimeStamp"));
  EXPECT_FALSE(xsd("2002-10-10T12:00:00", "dateTimeStamp"));
}

TEST(XsdLexical, BinariesAreHexPairsOrPaddedBase64) {
  EXPECT_TRUE(xsd("0FB7", "hexBinary"));
  EXPECT_TRUE(xsd("", "hexBinary"));
  EXPECT_FALSE(xsd("0FB", "hexBinary"));
  EXPECT_FALSE(xsd("0G", "hexBinary"));
  for (const char* ok : {"", "AQ==", "AQI=", "QUJD", "A Q = =", "QUJD QUJD"}) {
    EXPECT_TRUE(xsd(ok, "base64Binary")) << ok;
  }
  // B before "==" and J before "=" leave bits that no encoder sets.
  for (const char* bad : {"AB==", "AQJ=", "AQ", " AQ==", "AQ== ", "A  Q==", "A=Q=", "QU*D"}) {
    EXPECT_FALSE(xsd(bad, "base64Binary")) << bad;
  }
}

TEST(XsdLexical, StringTypesNarrowStepByStep) {
  EXPECT_TRUE(xsd("line\nbreak\ttab", "string"));
  EXPECT_FALSE(xsd("bell\a", "string"));
  EXPECT_FALSE(xsd("\xff", "string"));  // not UTF-8
  EXPECT_TRUE(xsd("a b", "normalizedString"));
  EXPECT_FALSE(xsd("a\tb", "normalizedString"));
  EXPECT_TRUE(xsd("a b", "token"));
  EXPECT_FALSE(xsd(" a", "token"));
  EXPECT_FALSE(xsd("a  b", "token"));
  for (const char* ok : {"en", "en-GB", "zh-Hant-TW", "x-klingon", "de-1996"}) {
    EXPECT_TRUE(xsd(ok, "language")) << ok;
  }
  for (const char* bad : {"", "en_GB", "toolongtag", "en-", "1en", "en--gb"}) {
    EXPECT_FALSE(xsd(bad, "language")) << bad;
  }
  EXPECT_TRUE(xsd("_x", "Name"));
  EXPECT_TRUE(xsd("a:b", "Name"));
  EXPECT_TRUE(xsd("\xc3\xa9t\xc3\xa9", "Name"));  // été
  EXPECT_FALSE(xsd("1a", "Name"));
  EXPECT_FALSE(xsd("", "Name"));
  EXPECT_FALSE(xsd("a b", "Name"));
  EXPECT_TRUE(xsd("ab", "NCName"));
  EXPECT_FALSE(xsd("a:b", "NCName"));
  EXPECT_TRUE(xsd("1a", "NMTOKEN"));
  EXPECT_TRUE(xsd("-", "NMTOKEN"));
  EXPECT_FALSE(xsd("", "NMTOKEN"));
}

TEST(XsdLexical, PlainAndXmlLiterals) {
  const std::string plain = kRdf + "PlainLiteral", xml = kRdf + "XMLLiteral";
  EXPECT_TRUE(in_lexical_space("hello@en", plain));
  EXPECT_TRUE(in_lexical_space("hello@", plain));
  EXPECT_TRUE(in_lexical_space("a@b@en-GB", plain));
  EXPECT_FALSE(in_lexical_space("hello", plain));
  EXPECT_FALSE(in_lexical_space("x@1x", plain));
  for (const char* ok :
       {"", "plain", "<b>bold</b> text", "<p:x xmlns:p=\"urn:p\"/>", "a &amp; b"}) {
    EXPECT_TRUE(in_lexical_space(ok, xml)) << ok;
  }
  for (const char* bad : {"<b>unclosed", "<p:x/>", "a & b", "</b>", "<!DOCTYPE x><x/>"}) {
    EXPECT_FALSE(in_lexical_space(bad, xml)) << bad;
  }
}

TEST(XsdLexical, OtherDatatypesAreNotChecked) {
  EXPECT_TRUE(xsd("any string at all", "anyURI"));
  EXPECT_TRUE(in_lexical_space("\a", "http://example.org/units#metre"));
  EXPECT_TRUE(xsd("not a date", "date"));  // xsd:date is no OWL 2 RL datatype
}

}  // namespace
}  // namespace faultbench::kb::internal
