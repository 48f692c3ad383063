#pragma once
// The SWRL built-ins with Pellet's semantics, and the reasoner's own literal tests: evaluated
// on a rule's variable bindings once the body has bound their inputs.

#include <cstdint>
#include <vector>

#include "kb/rule.h"
#include "kb/store.h"

namespace faultbench::kb::internal {

// Evaluates `builtin` under `bindings` (variable -> term id, kAnyTerm when unbound). A binding
// built-in (add, subtract, multiply, divide, abs) whose first argument is unbound binds it to a
// new literal interned into `store`, and appends that variable to `trail`. False when the
// built-in does not hold; never throws for well-formed rules (validate_rule).
bool evaluate_builtin(Store& store, const BuiltinAtom& builtin, std::vector<TermId>& bindings,
                      std::vector<std::uint32_t>& trail);

}  // namespace faultbench::kb::internal
