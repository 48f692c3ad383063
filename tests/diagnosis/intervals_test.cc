#include "diagnosis/intervals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace faultbench::diagnosis {
namespace {

// Reference values: Wilson's from the closed form (Newcombe 1998, table I); Garwood's from the
// chi-square quantiles (Ulm 1990), to four decimals.
TEST(WilsonInterval, MatchesPublishedValues) {
  const auto zero = wilson_interval(0, 10);
  ASSERT_TRUE(zero);
  EXPECT_DOUBLE_EQ(zero->lower, 0.0);
  EXPECT_NEAR(zero->upper, 0.2775, 1e-4);
  const auto half = wilson_interval(5, 10);
  EXPECT_NEAR(half->lower, 0.2366, 1e-4);
  EXPECT_NEAR(half->upper, 0.7634, 1e-4);
  const auto all = wilson_interval(70, 70);
  EXPECT_NEAR(all->lower, 0.9480, 1e-4);
  EXPECT_DOUBLE_EQ(all->upper, 1.0);
  EXPECT_FALSE(wilson_interval(0, 0));
}

TEST(PoissonRateInterval, MatchesGarwoodsExactBounds) {
  const auto none = poisson_rate_interval(0, 1.0);
  EXPECT_DOUBLE_EQ(none->lower, 0.0);
  EXPECT_NEAR(none->upper, 3.6889, 1e-4);
  const auto one = poisson_rate_interval(1, 1.0);
  EXPECT_NEAR(one->lower, 0.0253, 1e-4);
  EXPECT_NEAR(one->upper, 5.5716, 1e-4);
  const auto ten = poisson_rate_interval(10, 2.0);  // per unit of exposure
  EXPECT_NEAR(ten->lower, 4.7954 / 2.0, 1e-4);
  EXPECT_NEAR(ten->upper, 18.3904 / 2.0, 1e-4);
  EXPECT_FALSE(poisson_rate_interval(3, 0.0));
}

double median_of(const std::vector<double>& v) {
  std::vector<double> s = v;
  std::sort(s.begin(), s.end());
  return s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]);
}

TEST(BootstrapInterval, IsSeededAndBracketsTheStatistic) {
  const std::vector<double> values = {0.2, 0.3, 0.3, 0.4, 0.5, 0.6, 0.8, 1.1, 1.9, 2.7};
  const auto a = bootstrap_interval(values, median_of);
  const auto b = bootstrap_interval(values, median_of);
  ASSERT_TRUE(a);
  EXPECT_EQ(*a, *b);  // same seed, same bytes
  EXPECT_LE(a->lower, median_of(values));
  EXPECT_GE(a->upper, median_of(values));
  EXPECT_LT(a->lower, a->upper);
  EXPECT_GE(a->lower, 0.2);
  EXPECT_LE(a->upper, 2.7);
  const auto other = bootstrap_interval(values, median_of, {2000, 7});
  EXPECT_NE(*a, *other);  // another seed draws other resamples
  const auto one = bootstrap_interval({4.0}, median_of);
  EXPECT_EQ(*one, (Interval{4.0, 4.0}));
  EXPECT_FALSE(bootstrap_interval({}, median_of));
}

TEST(WithInterval, WritesTheValueAndItsBounds) {
  EXPECT_EQ(with_interval(0.8, Interval{0.55, 1.2}, 2), "0.80 [0.55, 1.20]");
  EXPECT_EQ(with_interval(0.95, Interval{0.9, 1.0}, 1, 100.0, " %"), "95.0 % [90.0 %, 100.0 %]");
  EXPECT_EQ(with_interval(0.5, std::nullopt, 2), "0.50");
  EXPECT_EQ(with_interval(std::nullopt, Interval{0, 1}, 2), "–");
}

}  // namespace
}  // namespace faultbench::diagnosis
