#include "kb/internal/xsd_datetime.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace faultbench::kb::internal {

namespace {

constexpr const char* kXsdNamespaceIri = "http://www.w3.org/2001/XMLSchema#";
constexpr std::int64_t kMicrosPerSecond = 1'000'000;
constexpr std::int64_t kMicrosPerMinute = 60 * kMicrosPerSecond;
constexpr std::int64_t kMicrosPerDay = 1440 * kMicrosPerMinute;
constexpr std::int64_t kMaxYear = 9999;

bool is_xsd_type(std::string_view datatype, std::string_view local) {
  const std::string_view ns(kXsdNamespaceIri);
  return datatype.size() == ns.size() + local.size() && datatype.substr(0, ns.size()) == ns &&
         datatype.substr(ns.size()) == local;
}

std::int64_t floor_divide(std::int64_t a, std::int64_t b) {
  return a / b - ((a % b != 0) && ((a < 0) != (b < 0)));
}

bool is_leap_year(std::int64_t y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int days_in_month(std::int64_t year, int month) {
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && is_leap_year(year) ? 29 : kDays[month - 1];
}

// Days from 1970-01-01 to y-m-d in the proleptic Gregorian calendar, year 0 being 1 BCE (a leap
// year), as XSD 1.1 counts: the 400-year-era method of H. Hinnant, "chrono-Compatible
// Low-Level Date Algorithms" (days_from_civil), with March as the year's first month so that
// the leap day is the year's last.
std::int64_t days_from_civil(std::int64_t y, int m, int d) {
  y -= m <= 2 ? 1 : 0;
  const std::int64_t era = floor_divide(y, 400);
  const std::int64_t year_of_era = y - era * 400;
  const std::int64_t day_of_year = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + d - 1;
  const std::int64_t day_of_era =
      year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + day_of_era - 719468;
}

// The inverse (civil_from_days).
void civil_from_days(std::int64_t z, std::int64_t& y, int& m, int& d) {
  z += 719468;
  const std::int64_t era = floor_divide(z, 146097);
  const std::int64_t day_of_era = z - era * 146097;
  const std::int64_t year_of_era =
      (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
  const std::int64_t day_of_year =
      day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
  const std::int64_t mp = (5 * day_of_year + 2) / 153;
  d = static_cast<int>(day_of_year - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = year_of_era + era * 400 + (m <= 2 ? 1 : 0);
}

// The reference day a time is placed on to compare and subtract (XPath F&O 3.1, 10.4.12).
constexpr std::int64_t kTimeYear = 1972;
constexpr int kTimeMonth = 12, kTimeDay = 31;

// Microseconds since 1970-01-01T00:00 of the moment's wall clock (its timezone not applied).
std::int64_t local_micros(const XsdMoment& m) {
  const std::int64_t days = m.kind == XsdMoment::Kind::kTime
                                ? days_from_civil(kTimeYear, kTimeMonth, kTimeDay)
                                : days_from_civil(m.year, m.month, m.day);
  return days * kMicrosPerDay + (m.hour * 60 + m.minute) * kMicrosPerMinute + m.microsecond;
}

// The instant: the wall clock less the timezone's offset (none: UTC).
std::int64_t instant(const XsdMoment& m) {
  return local_micros(m) - m.timezone_minutes.value_or(0) * kMicrosPerMinute;
}

// The moment of `kind` whose wall clock reads `micros` (a date keeps the day it falls in).
std::optional<XsdMoment> from_local(XsdMoment::Kind kind, std::int64_t micros,
                                    std::optional<int> timezone) {
  XsdMoment m;
  m.kind = kind;
  m.timezone_minutes = timezone;
  const std::int64_t days = floor_divide(micros, kMicrosPerDay);
  const std::int64_t rest = micros - days * kMicrosPerDay;
  if (kind != XsdMoment::Kind::kTime) {
    civil_from_days(days, m.year, m.month, m.day);
    if (m.year < -kMaxYear || m.year > kMaxYear) return std::nullopt;
  } else {
    m.year = 0;
    m.month = m.day = 0;
  }
  if (kind == XsdMoment::Kind::kDate) return m;
  m.hour = static_cast<int>(rest / (60 * kMicrosPerMinute));
  m.minute = static_cast<int>(rest / kMicrosPerMinute % 60);
  m.microsecond = rest % kMicrosPerMinute;
  return m;
}

// What a reader accepts: the values kept here (years -9999..9999, microseconds), or the whole
// lexical space (XSD 1.1 Part 2), as an ill-typed-literal test needs.
enum class Span { kKept, kLexical };

// A cursor over a lexical form.
class LexicalReader {
 public:
  explicit LexicalReader(std::string_view s) : s_(s) {}
  bool done() const { return i_ == s_.size(); }
  bool take(char c) {
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  // Exactly `n` digits.
  bool fixed(std::size_t n, std::int64_t& out) {
    if (s_.size() - i_ < n) return false;
    out = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const char c = s_[i_ + k];
      if (c < '0' || c > '9') return false;
      out = out * 10 + (c - '0');
    }
    i_ += n;
    return true;
  }
  // One or more digits, at most 18 (beyond them a duration overflows anyway).
  bool number(std::int64_t& out) {
    std::size_t n = 0;
    out = 0;
    while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') {
      if (++n > 18) return false;
      out = out * 10 + (s_[i_++] - '0');
    }
    return n > 0;
  }
  // After a '.', the fraction of a second in microseconds: one or more digits, any past the
  // sixth zero (finer values are not kept, so not read). Over the whole lexical space a finer
  // digit is read too, as one microsecond more (so 24:00:00 still refuses it).
  bool fraction(std::int64_t& micros, Span span) {
    micros = 0;
    std::size_t n = 0;
    bool finer = false;
    while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') {
      const int digit = s_[i_++] - '0';
      if (n < 6) {
        micros = micros * 10 + digit;
      } else if (digit != 0) {
        if (span == Span::kKept) return false;
        finer = true;
      }
      ++n;
    }
    for (std::size_t k = n; k < 6; ++k) micros *= 10;
    if (finer) ++micros;
    return n > 0;
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

// yearFrag (XSD 1.1 Part 2, D.3.1): '-'? and four digits, or more without a leading zero. Within
// the kept range, four; over the whole lexical space a longer year is read as its last four
// digits, which decide its leap years (10,000 is a multiple of 400).
bool read_year(LexicalReader& r, std::int64_t& year, Span span) {
  const bool negative = r.take('-');
  const bool leading_zero = r.peek() == '0';
  if (!r.fixed(4, year)) return false;
  if (r.peek() >= '0' && r.peek() <= '9') {
    if (span == Span::kKept || leading_zero) return false;  // five digits: past the kept range
    std::int64_t digit = 0;
    while (r.fixed(1, digit)) year = (year * 10 + digit) % 10000;
  }
  if (negative) year = -year;
  return true;
}

// timezoneFrag: 'Z' or (+|-)hh:mm up to 14:00; none at the end.
bool read_timezone(LexicalReader& r, std::optional<int>& tz) {
  if (r.done()) return true;
  if (r.take('Z')) {
    tz = 0;
    return r.done();
  }
  const char sign = r.peek();
  if (!r.take('+') && !r.take('-')) return false;
  std::int64_t hh = 0, mm = 0;
  if (!r.fixed(2, hh) || !r.take(':') || !r.fixed(2, mm) || !r.done()) return false;
  if (mm > 59 || hh > 14 || (hh == 14 && mm != 0)) return false;
  tz = static_cast<int>((hh * 60 + mm) * (sign == '-' ? -1 : 1));
  return true;
}

// hh:mm:ss(.s+)? into `m`; 24:00:00 is allowed (the caller moves it to the next day).
bool read_time(LexicalReader& r, XsdMoment& m, bool& end_of_day, Span span) {
  std::int64_t hh = 0, mm = 0, ss = 0, micros = 0;
  if (!r.fixed(2, hh) || !r.take(':') || !r.fixed(2, mm) || !r.take(':') || !r.fixed(2, ss)) {
    return false;
  }
  if (r.take('.') && !r.fraction(micros, span)) return false;
  if (mm > 59 || ss > 59) return false;
  end_of_day = hh == 24;
  if (hh > 24 || (end_of_day && (mm != 0 || ss != 0 || micros != 0))) return false;
  m.hour = end_of_day ? 0 : static_cast<int>(hh);
  m.minute = static_cast<int>(mm);
  m.microsecond = ss * kMicrosPerSecond + micros;
  return true;
}

bool read_date(LexicalReader& r, XsdMoment& m, Span span) {
  std::int64_t month = 0, day = 0;
  if (!read_year(r, m.year, span) || !r.take('-') || !r.fixed(2, month) || !r.take('-') ||
      !r.fixed(2, day)) {
    return false;
  }
  if (month < 1 || month > 12) return false;
  m.month = static_cast<int>(month);
  if (day < 1 || day > days_in_month(m.year, m.month)) return false;
  m.day = static_cast<int>(day);
  return true;
}

std::string two_digit_text(std::int64_t n) {
  std::string out = std::to_string(n);
  if (out.size() < 2) out.insert(0, 1, '0');
  return out;
}

// ss(.fraction without trailing zeros)
std::string seconds_text(std::int64_t micros) {
  std::string out = two_digit_text(micros / kMicrosPerSecond);
  std::int64_t fraction = micros % kMicrosPerSecond;
  if (fraction == 0) return out;
  std::string digits = std::to_string(fraction);
  digits.insert(0, 6 - digits.size(), '0');
  while (digits.back() == '0') digits.pop_back();
  return out.append(".").append(digits);
}

std::string timezone_text(const std::optional<int>& tz) {
  if (!tz) return "";
  if (*tz == 0) return "Z";
  const int minutes = *tz < 0 ? -*tz : *tz;
  return std::string(*tz < 0 ? "-" : "+") + two_digit_text(minutes / 60) + ":" +
         two_digit_text(minutes % 60);
}

bool counts_months(const XsdDuration& d) {
  return d.kind == XsdDuration::Kind::kYearMonth ||
         (d.kind == XsdDuration::Kind::kGeneral && d.microseconds == 0);
}

bool counts_microseconds(const XsdDuration& d) {
  return d.kind == XsdDuration::Kind::kDayTime ||
         (d.kind == XsdDuration::Kind::kGeneral && d.months == 0);
}

int order_of(std::int64_t a, std::int64_t b) { return a < b ? -1 : a > b ? 1 : 0; }

// `m` moved by `months` months, its day pinned to the last of the new month.
std::optional<XsdMoment> add_months(XsdMoment m, std::int64_t months) {
  std::int64_t total = 0;
  if (__builtin_add_overflow(m.year * 12 + (m.month - 1), months, &total)) return std::nullopt;
  m.year = floor_divide(total, 12);
  m.month = static_cast<int>(total - m.year * 12) + 1;
  if (m.year < -kMaxYear || m.year > kMaxYear) return std::nullopt;
  if (m.day > days_in_month(m.year, m.month)) m.day = days_in_month(m.year, m.month);
  return m;
}

// Reads a whole dateTime, dateTimeStamp, date or time literal into `m`.
bool read_moment(std::string_view lexical, std::string_view datatype, Span span, XsdMoment& m,
                 bool& end_of_day) {
  LexicalReader r(lexical);
  if (is_xsd_type(datatype, "dateTime") || is_xsd_type(datatype, "dateTimeStamp")) {
    m.kind = XsdMoment::Kind::kDateTime;
    if (!read_date(r, m, span) || !r.take('T') || !read_time(r, m, end_of_day, span)) {
      return false;
    }
  } else if (is_xsd_type(datatype, "date")) {
    m.kind = XsdMoment::Kind::kDate;
    if (!read_date(r, m, span)) return false;
  } else if (is_xsd_type(datatype, "time")) {
    m.kind = XsdMoment::Kind::kTime;
    m.year = 0;
    m.month = m.day = 0;
    if (!read_time(r, m, end_of_day, span)) return false;
  } else {
    return false;
  }
  if (!read_timezone(r, m.timezone_minutes)) return false;
  return !is_xsd_type(datatype, "dateTimeStamp") || m.timezone_minutes.has_value();
}

}  // namespace

bool in_moment_lexical_space(std::string_view lexical, std::string_view datatype) {
  XsdMoment m;
  bool end_of_day = false;
  return read_moment(lexical, datatype, Span::kLexical, m, end_of_day);
}

std::optional<XsdMoment> parse_moment(std::string_view lexical, std::string_view datatype) {
  XsdMoment m;
  bool end_of_day = false;
  if (!read_moment(lexical, datatype, Span::kKept, m, end_of_day)) return std::nullopt;
  if (end_of_day && m.kind == XsdMoment::Kind::kDateTime) {
    return from_local(m.kind, local_micros(m) + kMicrosPerDay, m.timezone_minutes);
  }
  return m;
}

std::optional<XsdDuration> parse_duration(std::string_view lexical, std::string_view datatype) {
  XsdDuration d;
  if (is_xsd_type(datatype, "yearMonthDuration")) {
    d.kind = XsdDuration::Kind::kYearMonth;
  } else if (is_xsd_type(datatype, "dayTimeDuration")) {
    d.kind = XsdDuration::Kind::kDayTime;
  } else if (!is_xsd_type(datatype, "duration")) {
    return std::nullopt;
  }
  LexicalReader r(lexical);
  const bool negative = r.take('-');
  if (!r.take('P')) return std::nullopt;
  // The parts in their order, each a number and its letter; 'T' between date and time parts.
  static constexpr char kDateParts[] = {'Y', 'M', 'D'};
  static constexpr char kTimeParts[] = {'H', 'M', 'S'};
  static constexpr std::int64_t kDateScale[] = {12, 1, kMicrosPerDay};
  static constexpr std::int64_t kTimeScale[] = {60 * kMicrosPerMinute, kMicrosPerMinute,
                                                kMicrosPerSecond};
  bool any = false;
  bool in_time = false;
  std::size_t next = 0;  // the first part still allowed in the current section
  while (!r.done()) {
    if (!in_time && r.take('T')) {
      in_time = true;
      next = 0;
      if (r.done()) return std::nullopt;  // 'T' needs a time part after it
      continue;
    }
    std::int64_t n = 0, micros = 0;
    if (!r.number(n)) return std::nullopt;
    const bool fraction = in_time && r.take('.');
    if (fraction && !r.fraction(micros, Span::kKept)) return std::nullopt;
    const char* letters = in_time ? kTimeParts : kDateParts;
    std::size_t part = next;
    while (part < 3 && !r.take(letters[part])) ++part;
    if (part == 3 || (fraction && letters[part] != 'S')) return std::nullopt;
    next = part + 1;
    any = true;
    const bool months = !in_time && part < 2;
    if (months && d.kind == XsdDuration::Kind::kDayTime) return std::nullopt;
    if (!months && d.kind == XsdDuration::Kind::kYearMonth) return std::nullopt;
    const std::int64_t scale = in_time ? kTimeScale[part] : kDateScale[part];
    std::int64_t value = 0;
    std::int64_t& field = months ? d.months : d.microseconds;
    if (__builtin_mul_overflow(n, scale, &value) || __builtin_add_overflow(field, value, &field) ||
        __builtin_add_overflow(field, micros, &field)) {
      return std::nullopt;
    }
  }
  if (!any) return std::nullopt;
  if (negative) {
    d.months = -d.months;
    d.microseconds = -d.microseconds;
  }
  return d;
}

std::string moment_lexical(const XsdMoment& m) {
  std::string out;
  if (m.kind != XsdMoment::Kind::kTime) {
    std::string year = std::to_string(m.year < 0 ? -m.year : m.year);
    year.insert(0, year.size() < 4 ? 4 - year.size() : 0, '0');
    out.append(m.year < 0 ? "-" : "").append(year).append("-").append(two_digit_text(m.month));
    out.append("-").append(two_digit_text(m.day));
  }
  if (m.kind == XsdMoment::Kind::kDateTime) out.append("T");
  if (m.kind != XsdMoment::Kind::kDate) {
    out.append(two_digit_text(m.hour)).append(":").append(two_digit_text(m.minute)).append(":");
    out.append(seconds_text(m.microsecond));
  }
  return out.append(timezone_text(m.timezone_minutes));
}

std::string duration_lexical(const XsdDuration& d) {
  const bool negative = d.months < 0 || d.microseconds < 0;
  const std::int64_t months = d.months < 0 ? -d.months : d.months;
  std::int64_t micros = d.microseconds < 0 ? -d.microseconds : d.microseconds;
  std::string out = negative ? "-P" : "P";
  if (months / 12 != 0) out.append(std::to_string(months / 12)).append("Y");
  if (months % 12 != 0) out.append(std::to_string(months % 12)).append("M");
  if (micros / kMicrosPerDay != 0) out.append(std::to_string(micros / kMicrosPerDay)).append("D");
  micros %= kMicrosPerDay;
  if (micros != 0) {
    out.append("T");
    const std::int64_t hours = micros / (60 * kMicrosPerMinute);
    const std::int64_t minutes = micros / kMicrosPerMinute % 60;
    const std::int64_t seconds = micros % kMicrosPerMinute;
    if (hours != 0) out.append(std::to_string(hours)).append("H");
    if (minutes != 0) out.append(std::to_string(minutes)).append("M");
    if (seconds != 0) {
      std::string s = seconds_text(seconds);
      if (s[0] == '0') s.erase(0, 1);  // seconds_text pads to two digits
      out.append(s).append("S");
    }
  }
  if (out == "P" || out == "-P") return d.kind == XsdDuration::Kind::kYearMonth ? "P0M" : "PT0S";
  return out;
}

const char* moment_datatype(XsdMoment::Kind kind) {
  switch (kind) {
    case XsdMoment::Kind::kDate:
      return "http://www.w3.org/2001/XMLSchema#date";
    case XsdMoment::Kind::kTime:
      return "http://www.w3.org/2001/XMLSchema#time";
    case XsdMoment::Kind::kDateTime:
      break;
  }
  return "http://www.w3.org/2001/XMLSchema#dateTime";
}

const char* duration_datatype(XsdDuration::Kind kind) {
  switch (kind) {
    case XsdDuration::Kind::kYearMonth:
      return "http://www.w3.org/2001/XMLSchema#yearMonthDuration";
    case XsdDuration::Kind::kDayTime:
      return "http://www.w3.org/2001/XMLSchema#dayTimeDuration";
    case XsdDuration::Kind::kGeneral:
      break;
  }
  return "http://www.w3.org/2001/XMLSchema#duration";
}

std::optional<int> compare_moments(const XsdMoment& a, const XsdMoment& b) {
  if (a.kind != b.kind) return std::nullopt;
  return order_of(instant(a), instant(b));
}

std::optional<int> compare_durations(const XsdDuration& a, const XsdDuration& b) {
  if (counts_months(a) && counts_months(b)) return order_of(a.months, b.months);
  if (counts_microseconds(a) && counts_microseconds(b))
    return order_of(a.microseconds, b.microseconds);
  if (a.months == b.months && a.microseconds == b.microseconds) return 0;
  return std::nullopt;
}

std::optional<XsdMoment> add_duration(const XsdMoment& m, const XsdDuration& d, int sign) {
  XsdMoment moved = m;
  if (m.kind != XsdMoment::Kind::kTime) {
    const std::optional<XsdMoment> by_months = add_months(m, sign * d.months);
    if (!by_months) return std::nullopt;
    moved = *by_months;
  }
  std::int64_t micros = 0;
  if (__builtin_add_overflow(local_micros(moved), sign * d.microseconds, &micros)) {
    return std::nullopt;
  }
  if (m.kind == XsdMoment::Kind::kTime) {
    const std::int64_t day_start = days_from_civil(kTimeYear, kTimeMonth, kTimeDay) * kMicrosPerDay;
    micros = day_start + (((micros - day_start) % kMicrosPerDay) + kMicrosPerDay) % kMicrosPerDay;
  }
  return from_local(m.kind, micros, m.timezone_minutes);
}

std::optional<XsdDuration> moments_between(const XsdMoment& a, const XsdMoment& b) {
  if (a.kind != b.kind) return std::nullopt;
  XsdDuration d;
  d.kind = XsdDuration::Kind::kDayTime;
  d.microseconds = instant(a) - instant(b);
  return d;
}

std::optional<XsdDuration> months_between(const XsdMoment& a, const XsdMoment& b) {
  if (a.kind != b.kind || a.kind == XsdMoment::Kind::kTime) return std::nullopt;
  // Both as dateTimes in UTC, where "a month later" is read.
  const std::optional<XsdMoment> ua = from_local(XsdMoment::Kind::kDateTime, instant(a), 0);
  const std::optional<XsdMoment> ub = from_local(XsdMoment::Kind::kDateTime, instant(b), 0);
  if (!ua || !ub) return std::nullopt;
  std::int64_t n = (ua->year * 12 + ua->month) - (ub->year * 12 + ub->month);
  const auto passes = [&](std::int64_t months) {
    const std::optional<XsdMoment> moved = add_months(*ub, months);
    if (!moved) return true;
    const std::int64_t t = instant(*moved), target = instant(*ua);
    return months > 0 ? t > target : t < target;
  };
  while (n != 0 && passes(n)) n += n > 0 ? -1 : 1;
  XsdDuration d;
  d.kind = XsdDuration::Kind::kYearMonth;
  d.months = n;
  return d;
}

std::optional<XsdDuration> add_durations(const XsdDuration& a, const XsdDuration& b, int sign) {
  XsdDuration out;
  if (counts_months(a) && counts_months(b)) {
    out.kind = XsdDuration::Kind::kYearMonth;
    if (__builtin_add_overflow(a.months, sign * b.months, &out.months)) return std::nullopt;
    return out;
  }
  if (counts_microseconds(a) && counts_microseconds(b)) {
    out.kind = XsdDuration::Kind::kDayTime;
    if (__builtin_add_overflow(a.microseconds, sign * b.microseconds, &out.microseconds)) {
      return std::nullopt;
    }
    return out;
  }
  return std::nullopt;
}

std::optional<XsdDuration> scale_duration(const XsdDuration& d, double factor, bool divide) {
  if (std::isnan(factor) || (divide && factor == 0)) return std::nullopt;
  const bool months = counts_months(d);
  const double value = static_cast<double>(months ? d.months : d.microseconds);
  const double scaled = std::floor((divide ? value / factor : value * factor) + 0.5);
  if (!std::isfinite(scaled) || std::fabs(scaled) >= 9.2e18) return std::nullopt;
  XsdDuration out;
  out.kind = months ? XsdDuration::Kind::kYearMonth : XsdDuration::Kind::kDayTime;
  (months ? out.months : out.microseconds) = static_cast<std::int64_t>(scaled);
  return out;
}

}  // namespace faultbench::kb::internal
