#pragma once
// The one seeded random generator of the project. Distributions are written here on top of
// std::mt19937_64 because std:: distributions differ between standard libraries.

#include <cstdint>
#include <random>
#include <string_view>

namespace faultbench::base {

// A seeded stream of random numbers; identical sequences for identical seeds on every platform.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : seed_(seed), engine_(seed) {}

  // An independent stream derived from this one's seed and a stream name ("imu_noise", ...),
  // so that adding draws to one stream never shifts another.
  Rng child(std::string_view stream_name) const;

  std::uint64_t seed() const { return seed_; }
  std::uint64_t next_u64() { return engine_(); }
  // Uniform in [0, 1), 53 random bits.
  double uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Normal with the given mean and standard deviation (Box-Muller, one value per call).
  double normal(double mean, double stddev);

 private:
  std::uint64_t seed_;
  std::mt19937_64 engine_;
};

// SplitMix64 finaliser: a well-mixed 64-bit hash of x.
std::uint64_t mix64(std::uint64_t x);

}  // namespace faultbench::base
