#pragma once
// java.util.Random's linear congruential generator, bit for bit: Weka's cross-validation folds
// come from it, so reproducing them needs it. Used only to order instances, never for noise.

#include <cstdint>

#include "base/check.h"

namespace faultbench::ml::internal {

// The 48-bit LCG of java.util.Random (Knuth, TAOCP 3.2.1), with Java's nextInt and nextDouble.
class JavaRandom {
 public:
  explicit JavaRandom(std::int64_t seed)
      : seed_((static_cast<std::uint64_t>(seed) ^ kMultiplier) & kMask) {}

  // Java's nextInt(bound): uniform in [0, bound), rejecting the biased top range.
  std::int32_t next_int(std::int32_t bound) {
    FB_CHECK(bound > 0);
    if ((bound & -bound) == bound) {
      return static_cast<std::int32_t>((static_cast<std::int64_t>(bound) * next(31)) >> 31);
    }
    std::int32_t bits = 0;
    std::int32_t value = 0;
    do {
      bits = next(31);
      value = bits % bound;
      // Java's int overflow test, bits - value + (bound - 1) < 0, in 64 bits.
    } while (static_cast<std::int64_t>(bits) - value + (bound - 1) > INT32_MAX);
    return value;
  }

  // Java's nextDouble: 53 random bits in [0, 1).
  double next_double() {
    const std::int64_t hi = static_cast<std::int64_t>(next(26)) << 27;
    return static_cast<double>(hi + next(27)) * 0x1.0p-53;
  }

 private:
  static constexpr std::uint64_t kMultiplier = 0x5DEECE66DULL;
  static constexpr std::uint64_t kMask = (1ULL << 48) - 1;

  std::int32_t next(int bits) {
    seed_ = (seed_ * kMultiplier + 0xBULL) & kMask;
    return static_cast<std::int32_t>(static_cast<std::int64_t>(seed_ >> (48 - bits)));
  }

  std::uint64_t seed_;
};

}  // namespace faultbench::ml::internal
