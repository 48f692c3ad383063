#pragma once
// XSD's date, time and duration values (XML Schema 1.1 Part 2: dateTime 3.3.7, time 3.3.8,
// date 3.3.9, duration 3.3.6, yearMonthDuration 3.4.26, dayTimeDuration 3.4.27) and XPath's
// operations on them (XPath and XQuery Functions and Operators 3.1, sections 8-10), for the
// SWRL date, time and duration built-ins and their comparisons.
//
// Seconds are kept to the microsecond (XPath asks at least milliseconds); a literal with finer
// fractional seconds is not read, so a built-in on it fails rather than round. Years are kept
// within -9999..9999 (XPath asks at least four digits). A value without a timezone is compared
// and subtracted as if in UTC, XPath's implicit timezone here.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace faultbench::kb::internal {

// A dateTime, date or time. A date's time fields and a time's date fields are unused (zero).
struct XsdMoment {
  enum class Kind : unsigned char { kDateTime, kDate, kTime };
  Kind kind = Kind::kDateTime;
  std::int64_t year = 1;
  int month = 1, day = 1, hour = 0, minute = 0;
  std::int64_t microsecond = 0;         // within the minute, 0 .. 59,999,999
  std::optional<int> timezone_minutes;  // -840 .. 840, none when the literal has none
};

// A duration: months and microseconds, both of one sign. A yearMonthDuration has no
// microseconds, a dayTimeDuration no months.
struct XsdDuration {
  enum class Kind : unsigned char { kYearMonth, kDayTime, kGeneral };
  Kind kind = Kind::kGeneral;
  std::int64_t months = 0;
  std::int64_t microseconds = 0;
};

// The moment a literal of `datatype` (xsd:dateTime, xsd:dateTimeStamp, xsd:date, xsd:time)
// denotes; nullopt for another datatype or a lexical form outside its space. "24:00:00" is the
// next day's midnight (a time's 00:00:00).
std::optional<XsdMoment> parse_moment(std::string_view lexical, std::string_view datatype);
// Whether `lexical` is in the lexical space of `datatype` (one of parse_moment's): the same
// grammar and calendar, but years of any length and fractions of any precision, which
// parse_moment does not keep.
bool in_moment_lexical_space(std::string_view lexical, std::string_view datatype);
// The duration a literal of xsd:duration, xsd:yearMonthDuration or xsd:dayTimeDuration denotes.
std::optional<XsdDuration> parse_duration(std::string_view lexical, std::string_view datatype);

// Canonical lexical forms (XSD 1.1 Part 2: "Z" for UTC, no trailing zeros in the fraction) and
// the datatype IRI of each kind.
std::string moment_lexical(const XsdMoment& m);
std::string duration_lexical(const XsdDuration& d);
const char* moment_datatype(XsdMoment::Kind kind);
const char* duration_datatype(XsdDuration::Kind kind);

// The order of two moments of one kind, each at its timezone (UTC when it has none): -1, 0 or 1;
// nullopt for two kinds. Times are compared on one reference day, as XPath does.
std::optional<int> compare_moments(const XsdMoment& a, const XsdMoment& b);
// The order of two durations: yearMonthDurations by months, dayTimeDurations by microseconds;
// two others are equal (0) or not ordered (nullopt), as XPath only defines eq on xs:duration.
std::optional<int> compare_durations(const XsdDuration& a, const XsdDuration& b);

// A moment and a duration (XML Schema 1.1 Part 2, appendix E: the months first, the day pinned to
// the last of its month, then the rest): a dateTime or date moved by both parts, a time by the
// microseconds only, wrapping at midnight. `sign` -1 subtracts. nullopt when the year leaves the
// kept range.
std::optional<XsdMoment> add_duration(const XsdMoment& m, const XsdDuration& d, int sign);
// a - b as a dayTimeDuration (two moments of one kind); nullopt for two kinds.
std::optional<XsdDuration> moments_between(const XsdMoment& a, const XsdMoment& b);
// a - b in whole months as a yearMonthDuration: the largest number n of months (toward zero)
// that b moved by n months does not pass a (two dateTimes or two dates).
std::optional<XsdDuration> months_between(const XsdMoment& a, const XsdMoment& b);
// Sums and differences of two durations of one kind (yearMonth or dayTime); nullopt on
// overflow or for two kinds.
std::optional<XsdDuration> add_durations(const XsdDuration& a, const XsdDuration& b, int sign);
// A duration times a number (`divide`: divided by it), rounded to a month or a microsecond
// (half up, as fn:round); nullopt for NaN, an infinite result or a division by zero.
std::optional<XsdDuration> scale_duration(const XsdDuration& d, double factor, bool divide);

}  // namespace faultbench::kb::internal
