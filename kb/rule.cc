#include "kb/rule.h"

#include <cstddef>
#include <string>
#include <vector>

#include "base/error.h"

namespace faultbench::kb {

namespace {

// Whether the built-in computes its first argument from the others (then that one may be unbound).
bool binds_first_argument(Builtin op) {
  switch (op) {
    case Builtin::kAdd:
    case Builtin::kSubtract:
    case Builtin::kMultiply:
    case Builtin::kDivide:
    case Builtin::kAbs:
      return true;
    default:
      return false;
  }
}

// The argument counts the built-in accepts: [min, max].
std::pair<std::size_t, std::size_t> arity(Builtin op) {
  switch (op) {
    case Builtin::kAdd:
    case Builtin::kMultiply:
      return {3, 64};
    case Builtin::kSubtract:
    case Builtin::kDivide:
      return {3, 3};
    case Builtin::kAbs:
      return {2, 2};
    case Builtin::kIllTypedLiteral:
      return {1, 1};
    default:
      return {2, 2};
  }
}

[[noreturn]] void fail(const DatalogRule& rule, const std::string& why) {
  throw base::InputError("rule '" + rule.name + "': " + why);
}

std::string variable_label(const DatalogRule& rule, std::uint32_t v) {
  return "?" + rule.variable_names[v];
}

}  // namespace

std::string_view builtin_name(Builtin op) {
  switch (op) {
    case Builtin::kEqual:
      return "swrlb:equal";
    case Builtin::kNotEqual:
      return "swrlb:notEqual";
    case Builtin::kLessThan:
      return "swrlb:lessThan";
    case Builtin::kLessThanOrEqual:
      return "swrlb:lessThanOrEqual";
    case Builtin::kGreaterThan:
      return "swrlb:greaterThan";
    case Builtin::kGreaterThanOrEqual:
      return "swrlb:greaterThanOrEqual";
    case Builtin::kAdd:
      return "swrlb:add";
    case Builtin::kSubtract:
      return "swrlb:subtract";
    case Builtin::kMultiply:
      return "swrlb:multiply";
    case Builtin::kDivide:
      return "swrlb:divide";
    case Builtin::kAbs:
      return "swrlb:abs";
    case Builtin::kDifferentLiteralValues:
      return "different-literal-values";
    case Builtin::kIllTypedLiteral:
      return "ill-typed-literal";
  }
  return "?";
}

void validate_rule(const DatalogRule& rule) {
  std::vector<bool> bound(rule.variable_names.size(), false);
  const auto check_index = [&rule](const RuleTerm& t) {
    if (t.is_variable && t.variable >= rule.variable_names.size()) {
      fail(rule, "variable index " + std::to_string(t.variable) + " has no name");
    }
  };
  for (const TripleAtom& atom : rule.body) {
    for (const RuleTerm* t : {&atom.s, &atom.p, &atom.o}) {
      check_index(*t);
      if (t->is_variable) bound[t->variable] = true;
    }
  }
  // Built-ins run in order once the body is matched: each needs its inputs bound by then.
  for (const BuiltinAtom& builtin : rule.builtins) {
    const auto [low, high] = arity(builtin.op);
    if (builtin.args.size() < low || builtin.args.size() > high) {
      fail(rule, std::string(builtin_name(builtin.op)) + " takes " + std::to_string(low) +
                     (low == high ? "" : " or more") + " arguments, not " +
                     std::to_string(builtin.args.size()));
    }
    for (std::size_t i = 0; i < builtin.args.size(); ++i) {
      const RuleTerm& arg = builtin.args[i];
      check_index(arg);
      if (!arg.is_variable || bound[arg.variable]) continue;
      if (i == 0 && binds_first_argument(builtin.op)) continue;
      fail(rule, std::string(builtin_name(builtin.op)) + " argument " +
                     variable_label(rule, arg.variable) +
                     " is not bound by the body (unsafe rule)");
    }
    const RuleTerm& first = builtin.args.front();
    if (first.is_variable) bound[first.variable] = true;
  }
  for (const TripleAtom& atom : rule.head) {
    for (const RuleTerm* t : {&atom.s, &atom.p, &atom.o}) {
      check_index(*t);
      if (t->is_variable && !bound[t->variable]) {
        fail(rule, "head variable " + variable_label(rule, t->variable) +
                       " is not bound by the body (unsafe rule)");
      }
    }
  }
}

}  // namespace faultbench::kb
