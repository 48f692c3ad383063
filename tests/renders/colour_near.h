#pragma once
// Colours compared as the renders are checked: each channel within a tolerance, since lighting
// shades a face by a few levels.

#include <cstdlib>

#include "renders/internal/plot.h"

namespace faultbench::renders::test_colours {

// Tops face the light almost squarely: they keep their colour within this many levels.
inline constexpr int kLitTolerance = 16;

inline bool near(const internal::Colour& a, const internal::Colour& b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
         std::abs(a.b - b.b) <= tolerance;
}

}  // namespace faultbench::renders::test_colours
