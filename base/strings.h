#pragma once
// Text helpers for messages and reports.

#include <cstdint>
#include <ctime>
#include <string>
#include <vector>

namespace faultbench::base {

// The items with `separator` between them.
inline std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out.append(i ? separator : "").append(items[i]);
  return out;
}

// The text with &, <, > and " as character references: for HTML or XML, in text or in a
// double-quoted attribute value.
inline std::string markup_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A UNIX time in ns as ISO 8601 UTC to the millisecond: "2025-12-22T10:40:00.020Z".
inline std::string utc_text(std::int64_t unix_ns) {
  const std::int64_t ms = unix_ns / 1'000'000;
  const std::time_t seconds = static_cast<std::time_t>(ms / 1000);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", &tm);
  const std::string millis = std::to_string(1000 + ms % 1000).substr(1);
  return std::string(date).append(".").append(millis).append("Z");
}

}  // namespace faultbench::base
