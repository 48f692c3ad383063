#pragma once
// The subset of Java's SimpleDateFormat that ARFF date attributes use (yyyy MM dd HH mm ss SSS,
// quoted literals, other characters literal), in UTC. Weka's default is yyyy-MM-dd'T'HH:mm:ss.

#include <optional>
#include <string>
#include <string_view>

namespace faultbench::ml::internal {

// Weka's default date pattern.
inline constexpr std::string_view kDefaultDateFormat = "yyyy-MM-dd'T'HH:mm:ss";

// Milliseconds since 1970-01-01 UTC of `text` read with `pattern`; nullopt if it does not match.
std::optional<double> parse_date(std::string_view text, std::string_view pattern);

// `millis` (since 1970-01-01 UTC) written with `pattern`.
std::string format_date(double millis, std::string_view pattern);

// True when every letter of the pattern is one this subset supports.
bool is_supported_date_format(std::string_view pattern);

}  // namespace faultbench::ml::internal
