#include "renders/internal/class_colours.h"

#include <cmath>
#include <utility>

namespace faultbench::renders::internal {

Colour class_colour(const std::string& fault_class) {
  // Hues far apart from each other and from the plots' line colours' meaning (red stays the
  // onset's): the tyre a rose, the obstacle a purple.
  static const std::pair<const char*, Colour> kColours[] = {
      {"Normal", {200, 200, 200}},
      {"AbNormalLidarIntercept", {31, 119, 180}},
      {"AbNormalImuIntercept", {255, 127, 14}},
      {"AbNormalOdomDrift", {44, 160, 44}},
      {"AbNormalFlatyre", {227, 119, 194}},
      {"AbNormalUnseenObstacle", {148, 103, 189}},
  };
  for (const auto& [name, colour] : kColours) {
    if (fault_class == name) return colour;
  }
  return {140, 86, 75};
}

Colour tint(Colour c, double share) {
  const auto mix = [share](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::lround(255.0 + (v - 255.0) * share));
  };
  return {mix(c.r), mix(c.g), mix(c.b)};
}

}  // namespace faultbench::renders::internal
