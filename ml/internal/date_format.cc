#include "ml/internal/date_format.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace faultbench::ml::internal {

namespace {

// One piece of a pattern: a field letter repeated `width` times, or literal text.
struct Piece {
  char field = 0;  // 'y', 'M', 'd', 'H', 'm', 's', 'S'; 0 for a literal
  int width = 0;
  std::string literal;
};

std::optional<std::vector<Piece>> compile(std::string_view pattern) {
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i < pattern.size();) {
    const char c = pattern[i];
    if (c == '\'') {
      Piece lit;
      ++i;
      while (i < pattern.size() && pattern[i] != '\'') lit.literal += pattern[i++];
      if (i >= pattern.size()) return std::nullopt;
      ++i;
      if (lit.literal.empty()) lit.literal.push_back('\'');  // '' is a quote
      pieces.push_back(lit);
    } else if (std::isalpha(static_cast<unsigned char>(c))) {
      if (std::string_view("yMdHmsS").find(c) == std::string_view::npos) return std::nullopt;
      Piece f;
      f.field = c;
      while (i < pattern.size() && pattern[i] == c) {
        ++f.width;
        ++i;
      }
      pieces.push_back(f);
    } else {
      Piece lit;
      lit.literal = std::string(1, c);
      pieces.push_back(lit);
      ++i;
    }
  }
  return pieces;
}

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's algorithm).
std::int64_t days_from_civil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

void civil_from_days(std::int64_t z, std::int64_t* y, unsigned* m, unsigned* d) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  *d = doy - (153 * mp + 2) / 5 + 1;
  *m = mp < 10 ? mp + 3 : mp - 9;
  *y = static_cast<std::int64_t>(yoe) + era * 400 + (*m <= 2);
}

}  // namespace

bool is_supported_date_format(std::string_view pattern) { return compile(pattern).has_value(); }

std::optional<double> parse_date(std::string_view text, std::string_view pattern) {
  const auto pieces = compile(pattern);
  if (!pieces) return std::nullopt;
  std::int64_t year = 1970, month = 1, day = 1, hour = 0, minute = 0, second = 0, milli = 0;
  std::size_t pos = 0;
  for (const Piece& p : *pieces) {
    if (p.field == 0) {
      if (text.substr(pos, p.literal.size()) != p.literal) return std::nullopt;
      pos += p.literal.size();
      continue;
    }
    // Fields of width >= 2 (and years) read that many digits or, for the last field, more.
    std::size_t start = pos;
    while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) {
      ++pos;
      if (p.width > 1 && p.field != 'y' && pos - start == static_cast<std::size_t>(p.width)) break;
    }
    if (pos == start) return std::nullopt;
    const std::int64_t v = std::stoll(std::string(text.substr(start, pos - start)));
    switch (p.field) {
      case 'y':
        year = v;
        break;
      case 'M':
        month = v;
        break;
      case 'd':
        day = v;
        break;
      case 'H':
        hour = v;
        break;
      case 'm':
        minute = v;
        break;
      case 's':
        second = v;
        break;
      default:
        milli = v;
        break;
    }
  }
  if (pos != text.size() || month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 ||
      minute > 59 || second > 60) {
    return std::nullopt;
  }
  const std::int64_t days =
      days_from_civil(year, static_cast<unsigned>(month), static_cast<unsigned>(day));
  return static_cast<double>(((days * 24 + hour) * 60 + minute) * 60 + second) * 1000.0 +
         static_cast<double>(milli);
}

std::string format_date(double millis, std::string_view pattern) {
  const auto pieces = compile(pattern);
  if (!pieces) return {};
  const std::int64_t total_ms = static_cast<std::int64_t>(std::floor(millis));
  std::int64_t days = total_ms >= 0 ? total_ms / 86400000 : -((-total_ms + 86399999) / 86400000);
  std::int64_t ms_of_day = total_ms - days * 86400000;
  std::int64_t year = 0;
  unsigned month = 0, day = 0;
  civil_from_days(days, &year, &month, &day);
  std::string out;
  for (const Piece& p : *pieces) {
    if (p.field == 0) {
      out += p.literal;
      continue;
    }
    std::int64_t v = 0;
    switch (p.field) {
      case 'y':
        v = year;
        break;
      case 'M':
        v = month;
        break;
      case 'd':
        v = day;
        break;
      case 'H':
        v = ms_of_day / 3600000;
        break;
      case 'm':
        v = ms_of_day / 60000 % 60;
        break;
      case 's':
        v = ms_of_day / 1000 % 60;
        break;
      default:
        v = ms_of_day % 1000;
        break;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%0*lld", p.width, static_cast<long long>(v));
    out += buf;
  }
  return out;
}

}  // namespace faultbench::ml::internal
