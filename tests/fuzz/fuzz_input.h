#pragma once
// What every fuzz target shares: the input as text, and the rule that a base::InputError (a
// clear refusal naming the input) is the expected answer to bad input. Any other exception, a
// crash, a hang or a leak is a finding: libFuzzer stops and writes the input that caused it.

#include <cstddef>
#include <cstdint>
#include <string>

#include "base/error.h"

namespace faultbench::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs `f`, accepting a refusal.
template <class F>
void refused_or_done(F&& f) {
  try {
    f();
  } catch (const base::InputError&) {
  }
}

}  // namespace faultbench::fuzz
