#include "base/utf8.h"

#include <gtest/gtest.h>

#include <string>

namespace faultbench::base {

TEST(Utf8, ValidTextOfEveryLengthPasses) {
  EXPECT_EQ(first_invalid_utf8("plain ASCII\n"), std::nullopt);
  EXPECT_EQ(first_invalid_utf8("\xc3\xbc"
                               "ber \xe2\x82\xac \xf0\x9f\xa4\x96 \xf4\x8f\xbf\xbf"),
            std::nullopt);  // ü, €, a robot face, U+10FFFF
}

TEST(Utf8, TheFirstBadByteIsFound) {
  EXPECT_EQ(first_invalid_utf8("ab\xf0"), 2u);                // cut inside a character
  EXPECT_EQ(first_invalid_utf8("ab\xf0\x9f\xa4"), 2u);        // one continuation short
  EXPECT_EQ(first_invalid_utf8("a\xc0\xaf"), 1u);             // an overlong '/'
  EXPECT_EQ(first_invalid_utf8("a\xed\xa0\x80"), 1u);         // the surrogate U+D800
  EXPECT_EQ(first_invalid_utf8("a\xf4\x90\x80\x80"), 1u);     // past U+10FFFF
  EXPECT_EQ(first_invalid_utf8("ok\xff"), 2u);                // no lead byte at all
  EXPECT_EQ(first_invalid_utf8(std::string("a\0b", 3)), 1u);  // NUL
}

TEST(Utf8, CodePointsOfEveryLength) {
  EXPECT_EQ(utf8_code_points("a\xc3\xbc\xe2\x82\xac\xf0\x9f\xa4\x96\xf4\x8f\xbf\xbf"),
            (std::u32string{U'a', 0xFC, 0x20AC, 0x1F916, 0x10FFFF}));
  EXPECT_EQ(utf8_code_points(""), std::u32string());
  EXPECT_EQ(utf8_code_points("ab\xf0\x9f\xa4"), std::nullopt);
}

TEST(Utf8, LineAndColumnCountFromOne) {
  EXPECT_EQ(line_and_column("abc", 0), "1:1");
  EXPECT_EQ(line_and_column("ab\ncd\nef", 7), "3:2");
  EXPECT_EQ(line_and_column("ab\n", 3), "2:1");
}

}  // namespace faultbench::base
