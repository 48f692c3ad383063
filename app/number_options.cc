#include "app/number_options.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace faultbench::app {

CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || stop != end) {
          return "not a number of seconds: '" + text + "'";
        }
        if (!std::isfinite(value)) return "not a finite number of seconds: '" + text + "'";
        if (value <= 0.0) return "must be more than 0 s, not " + text;
        return "";
      },
      "SECONDS > 0");
}

namespace {

// The whole text as an unsigned 64-bit decimal integer, or the from_chars error.
std::errc whole_u64(const std::string& text, std::uint64_t& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc()) return error;
  return text.empty() || stop != end ? std::errc::invalid_argument : std::errc();
}

}  // namespace

CLI::Validator seed_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const std::errc error = whole_u64(text, value);
        if (error == std::errc::result_out_of_range) {
          return "a seed is at most 18446744073709551615 (2^64 - 1), not " + text;
        }
        if (error != std::errc()) {
          return "a seed is a whole number from 0 to 2^64 - 1 in decimal digits, not '" + text +
                 "'";
        }
        return "";
      },
      "0 <= SEED < 2^64");
}

CLI::Validator positive_count() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        if (whole_u64(text, value) != std::errc() || value == 0) {
          return "a count is a whole number from 1 to 2^64 - 1 in decimal digits, not '" + text +
                 "'";
        }
        return "";
      },
      "COUNT >= 1");
}

}  // namespace faultbench::app
