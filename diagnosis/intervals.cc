#include "diagnosis/intervals.h"

#include <algorithm>
#include <cmath>

#include "base/check.h"
#include "base/number_text.h"
#include "base/random.h"

namespace faultbench::diagnosis {

namespace {

// P(X <= k) for X ~ Poisson(lambda), summed in log space.
double poisson_cdf(int k, double lambda) {
  if (k < 0) return 0.0;
  if (lambda <= 0.0) return 1.0;
  double sum = 0.0;
  for (int i = 0; i <= k; ++i) {
    sum += std::exp(-lambda + i * std::log(lambda) - std::lgamma(i + 1.0));
  }
  return std::min(sum, 1.0);
}

// The lambda in [0, hi] at which the decreasing function f(lambda) crosses target.
double solve_decreasing(const std::function<double(double)>& f, double target, double hi) {
  double lo = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

std::optional<Interval> wilson_interval(int k, int n) {
  FB_CHECK(k >= 0 && k <= n);
  if (n == 0) return std::nullopt;
  const double p = static_cast<double>(k) / n;
  const double z2 = kZ95 * kZ95;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half =
      kZ95 / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * static_cast<double>(n)));
  // At k = 0 or k = n the bound is exactly 0 or 1; rounding must not put it a hair inside.
  return Interval{k == 0 ? 0.0 : std::max(0.0, centre - half),
                  k == n ? 1.0 : std::min(1.0, centre + half)};
}

std::optional<Interval> poisson_rate_interval(int k, double exposure) {
  FB_CHECK(k >= 0);
  if (!(exposure > 0.0)) return std::nullopt;
  const double hi = k + 20.0 * std::sqrt(k + 1.0) + 20.0;
  // Lower: P(X >= k; lambda) = 2.5 %; upper: P(X <= k; lambda) = 2.5 %.
  const double lower =
      k == 0 ? 0.0 : solve_decreasing([k](double l) { return poisson_cdf(k - 1, l); }, 0.975, hi);
  const double upper = solve_decreasing([k](double l) { return poisson_cdf(k, l); }, 0.025, hi);
  return Interval{lower / exposure, upper / exposure};
}

std::optional<Interval> bootstrap_interval(
    const std::vector<double>& values,
    const std::function<double(const std::vector<double>&)>& statistic,
    const BootstrapOptions& options) {
  FB_CHECK(options.resamples >= 40);
  if (values.empty()) return std::nullopt;
  base::Rng rng(options.seed);
  std::vector<double> sample(values.size());
  std::vector<double> statistics;
  statistics.reserve(static_cast<std::size_t>(options.resamples));
  for (int r = 0; r < options.resamples; ++r) {
    for (double& v : sample) v = values[rng.next_u64() % values.size()];
    statistics.push_back(statistic(sample));
  }
  std::sort(statistics.begin(), statistics.end());
  const auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(std::floor(q * (statistics.size() - 1) + 0.5));
    return statistics[i];
  };
  return Interval{at(0.025), at(0.975)};
}

std::string with_interval(const std::optional<double>& value,
                          const std::optional<Interval>& interval, int places, double scale,
                          const std::string& suffix) {
  if (!value) return "–";
  std::string out = base::fixed(*value * scale, places) + suffix;
  if (interval) {
    out.append(" [")
        .append(base::fixed(interval->lower * scale, places))
        .append(suffix)
        .append(", ")
        .append(base::fixed(interval->upper * scale, places))
        .append(suffix)
        .append("]");
  }
  return out;
}

}  // namespace faultbench::diagnosis
