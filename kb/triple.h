#pragma once
// A triple of term ids, and a pattern that may leave any position open.

#include <compare>

#include "kb/dictionary.h"

namespace faultbench::kb {

// Subject, predicate and object ids of one stored fact.
struct Triple {
  TermId s = kAnyTerm;
  TermId p = kAnyTerm;
  TermId o = kAnyTerm;
  auto operator<=>(const Triple&) const = default;
};

// A triple whose positions holding kAnyTerm match every term.
using TriplePattern = Triple;

}  // namespace faultbench::kb
