#pragma once
// Numbers as people read them in tables, reports and summaries: fixed decimals, the C locale.

#include <cstdio>
#include <string>

namespace faultbench::base {

// v with `places` decimals: fixed(0.5, 2) is "0.50".
inline std::string fixed(double v, int places) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", places, v);
  return buf;
}

}  // namespace faultbench::base
