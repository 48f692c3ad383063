#pragma once
// The 95 % intervals the campaign figures carry (docs/diagnosis.md#scoring):
// - a proportion k of n: Wilson's score interval (Wilson 1927; Agresti & Coull 1998), which
//   stays inside [0, 1] and is honest at k = 0 or k = n, where the normal interval collapses;
// - a rate, k events over an exposure: Garwood's exact Poisson interval (Garwood 1936), the
//   chi-square bounds found by bisection on the Poisson distribution function;
// - a median or a mean of per-run values: the percentile bootstrap (Efron & Tibshirani 1993,
//   ch. 13), resampled with a seeded base::Rng so the same runs give the same bytes.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace faultbench::diagnosis {

struct Interval {
  double lower = 0.0;
  double upper = 0.0;
  bool operator==(const Interval&) const = default;
};

// z for a two-sided 95 % interval.
inline constexpr double kZ95 = 1.959963984540054;

// Wilson's 95 % interval for k successes in n trials; none when n = 0.
std::optional<Interval> wilson_interval(int k, int n);

// Garwood's 95 % interval for the rate of k Poisson events over `exposure` (any unit: the rate
// is per that unit); none when exposure <= 0.
std::optional<Interval> poisson_rate_interval(int k, double exposure);

struct BootstrapOptions {
  int resamples = 2000;
  std::uint64_t seed = 1;
};

// The percentile bootstrap's 95 % interval of statistic(values); none when values is empty.
std::optional<Interval> bootstrap_interval(
    const std::vector<double>& values,
    const std::function<double(const std::vector<double>&)>& statistic,
    const BootstrapOptions& options = {});

// "0.80 [0.55, 1.20]": value and interval times `scale` with `places` decimals and `suffix`
// after each number ("%" for shares); "–" when value is absent, the value alone without interval.
std::string with_interval(const std::optional<double>& value,
                          const std::optional<Interval>& interval, int places, double scale = 1.0,
                          const std::string& suffix = "");

}  // namespace faultbench::diagnosis
