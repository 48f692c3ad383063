#pragma once
// UTF-8 validity (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF), for text
// that a library would otherwise read past its end or store as invalid: TinyXML, under
// urdfdom, skips a multi-byte character's length past the end of a buffer cut inside one.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace faultbench::base {

// The offset of the first byte that does not start or continue a valid UTF-8 character (or is
// NUL, which no text file holds), or nullopt when the whole text is valid.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

// The code points of `text`, or nullopt when first_invalid_utf8 finds an invalid byte (or NUL).
std::optional<std::u32string> utf8_code_points(std::string_view text);

// "line:column" (both from 1, the column in bytes) of `offset` in `text`.
std::string line_and_column(std::string_view text, std::size_t offset);

}  // namespace faultbench::base
