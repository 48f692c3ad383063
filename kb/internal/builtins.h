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
//
// `memo`, when given, keeps the answers of the tests of one literal (ill-typed-literal), which
// never change: a literal is met by every fact holding it.
class LiteralMemo;
bool evaluate_builtin(Store& store, const BuiltinAtom& builtin, std::vector<TermId>& bindings,
                      std::vector<std::uint32_t>& trail, LiteralMemo* memo = nullptr);

// Whether literals are ill-typed (a lexical form outside its datatype's value space), by id,
// each found once.
class LiteralMemo {
 public:
  bool ill_typed(const Dictionary& dictionary, TermId literal);

 private:
  std::vector<std::uint8_t> ill_typed_;  // [id without kLiteralIdBit]: 0 unknown, 1 no, 2 yes
};

}  // namespace faultbench::kb::internal
