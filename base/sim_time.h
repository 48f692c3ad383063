#pragma once
// Simulated time is integer nanoseconds; these convert to and from seconds and rates.

#include <cmath>
#include <cstdint>

namespace faultbench::base {

inline constexpr std::int64_t kNsPerSecond = 1'000'000'000;
inline constexpr double kNsPerS = static_cast<double>(kNsPerSecond);

// ns -> s.
inline double seconds(std::int64_t ns) { return static_cast<double>(ns) / kNsPerS; }
// s -> ns, rounded to the nearest nanosecond.
inline std::int64_t nanoseconds(double s) { return std::llround(s * kNsPerS); }
// The period (ns) of a rate (Hz).
inline std::int64_t period_ns(double rate_hz) { return std::llround(kNsPerS / rate_hz); }

}  // namespace faultbench::base
