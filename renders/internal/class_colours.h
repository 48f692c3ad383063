#pragma once
// One colour per diagnosis class, the same in every plot of a run: the timeline strip's spans
// and the time plots' diagnosis bands.

#include <string>

#include "renders/internal/plot.h"

namespace faultbench::renders::internal {

// The class's colour at full strength: Normal a light grey, each of the five paper faults its
// own hue, any other class (a combination, an unknown label) a brown.
Colour class_colour(const std::string& fault_class);

// c mixed with white, `share` of c (0 white, 1 c): a band under lines wants a light tint.
Colour tint(Colour c, double share);

}  // namespace faultbench::renders::internal
