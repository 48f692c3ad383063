#include "kb/internal/builtins.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "kb/internal/exact_decimal.h"
#include "kb/internal/string_builtins.h"
#include "kb/internal/temporal_builtins.h"
#include "kb/internal/uri_builtins.h"
#include "kb/internal/xsd_lexical.h"

namespace faultbench::kb::internal {

std::optional<XsdNumber> number_of(const Term& term) {
  if (!term.is_literal()) return std::nullopt;
  return parse_xsd_number(term.value, term.datatype);
}

namespace {

bool is_string(const Term& term) {
  return term.is_literal() && (term.datatype == kXsdString || term.datatype == kRdfLangString);
}

TermId value_of(const RuleTerm& arg, const std::vector<TermId>& bindings) {
  return arg.is_variable ? bindings[arg.variable] : arg.constant;
}

// The number of the literal `id`, from `memo` when given (then `scratch` is unused).
const XsdNumber* literal_number(const Dictionary& dictionary, TermId id, LiteralMemo* memo,
                                std::optional<XsdNumber>& scratch) {
  if (!is_literal_id(id)) return nullptr;
  if (memo != nullptr) return memo->number(dictionary, id);
  scratch = number_of(dictionary.term(id));
  return scratch ? &*scratch : nullptr;
}

// -1, 0, 1 for a < b, a == b, a > b; nullopt when the two cannot be ordered (Pellet: the
// comparison then fails). `na` and `nb` are the numbers of `a` and `b`, null when not numbers.
std::optional<int> order(const Term& a, const Term& b, const XsdNumber* na, const XsdNumber* nb) {
  if (na != nullptr && nb != nullptr) return compare_numbers(*na, *nb);
  if (is_string(a) && is_string(b)) {
    const int c = a.value.compare(b.value);
    return c < 0 ? -1 : c > 0 ? 1 : 0;
  }
  return temporal_order(a, b);  // dateTimes, dates, times and durations by value
}

// The shortest lexical form that reads back to the same value, in the datatype's own syntax.
std::optional<std::string> lexical_form(double value, NumericType type) {
  if (type == NumericType::kInteger || type == NumericType::kDecimal) {
    if (!std::isfinite(value)) return std::nullopt;
  }
  if (type == NumericType::kInteger) {
    if (value != std::trunc(value) || std::fabs(value) > 9.007199254740992e15) return std::nullopt;
    return std::to_string(static_cast<long long>(value));
  }
  if (std::isnan(value)) return std::string("NaN");
  if (std::isinf(value)) return std::string(value > 0 ? "INF" : "-INF");
  char buffer[64];
  std::to_chars_result r{};
  if (type == NumericType::kDecimal) {
    r = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  } else if (type == NumericType::kFloat) {
    r = std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(value));
  } else {
    r = std::to_chars(buffer, buffer + sizeof buffer, value);
  }
  if (r.ec != std::errc()) return std::nullopt;
  std::string text(buffer, r.ptr);
  if (type == NumericType::kDecimal && text.find('.') == std::string::npos) text.append(".0");
  if (text == "-0" || text == "-0.0") text.erase(0, 1);
  return text;
}

const char* datatype_iri(NumericType type) {
  switch (type) {
    case NumericType::kInteger:
      return kXsdInteger;
    case NumericType::kDecimal:
      return kXsdDecimal;
    case NumericType::kFloat:
      return kXsdFloat;
    case NumericType::kDouble:
      return kXsdDouble;
  }
  return kXsdDouble;
}

// Binds argument 0 of `builtin` to `result` (interned), or, when it is bound, tests that it
// holds the same value: numbers by value, strings by code point, anything else as a term.
bool bind_or_test(Store& store, const BuiltinAtom& builtin, const Term& result,
                  std::vector<TermId>& bindings, std::vector<std::uint32_t>& trail) {
  const RuleTerm& target = builtin.args[0];
  const TermId bound = value_of(target, bindings);
  if (bound == kAnyTerm) {
    bindings[target.variable] = store.intern(result);
    trail.push_back(target.variable);
    return true;
  }
  const Term& held = store.dictionary().term(bound);
  const auto a = number_of(held), b = number_of(result);
  if (a || b) return a && b && compare_numbers(*a, *b) == 0;
  if (is_string(held) && is_string(result)) return held.value == result.value;
  if (const std::optional<int> c = temporal_order(held, result)) return *c == 0;
  return held == result;
}

// XPath's fn:round-half-to-even at `precision` decimal places (in binary floating point).
double round_half_to_even(double value, double precision) {
  const double scale = std::pow(10.0, precision);
  return std::nearbyint(value * scale) / scale;  // the default rounding mode: half to even
}

// The math built-ins on integers and decimals, exactly (kb/internal/exact_decimal.h); `type`
// is the promoted type and becomes the result's. nullopt when a value has more digits than
// exact_decimal keeps, an operation overflows, or the built-in computes in doubles (sin, a
// power of a fractional exponent): arithmetic() then computes in doubles.
std::optional<ExactDecimal> exact_result(Builtin op, const std::vector<XsdNumber>& inputs,
                                         NumericType* type) {
  std::vector<ExactDecimal> x;
  for (const XsdNumber& n : inputs) {
    const std::optional<ExactDecimal> d = exact_decimal(n);
    if (!d) return std::nullopt;
    x.push_back(*d);
  }
  const auto integer_argument = [&](std::size_t i) -> std::optional<long long> {
    if (inputs.size() <= i || inputs[i].type != NumericType::kInteger) return std::nullopt;
    constexpr Int128 kMax = 1'000'000'000'000'000'000;  // 10^18: any sensible exponent
    if (x[i].mantissa > kMax || x[i].mantissa < -kMax) return std::nullopt;
    return static_cast<long long>(x[i].mantissa);
  };
  std::optional<ExactDecimal> r;
  switch (op) {
    case Builtin::kAdd:
    case Builtin::kMultiply:
      r = x[0];
      for (std::size_t i = 1; i < x.size() && r; ++i) {
        r = op == Builtin::kAdd ? exact_add(*r, x[i]) : exact_multiply(*r, x[i]);
      }
      return r;
    case Builtin::kSubtract:
      return exact_subtract(x[0], x[1]);
    case Builtin::kDivide:
      if (*type == NumericType::kInteger) *type = NumericType::kDecimal;
      return exact_divide(x[0], x[1]);
    case Builtin::kIntegerDivide:
      *type = NumericType::kInteger;
      return exact_integer_divide(x[0], x[1]);
    case Builtin::kMod:
      return exact_mod(x[0], x[1]);
    case Builtin::kPow: {
      const std::optional<long long> e = integer_argument(1);
      if (!e) return std::nullopt;
      if (*type == NumericType::kInteger && *e < 0) *type = NumericType::kDecimal;
      return exact_pow(x[0], *e);
    }
    case Builtin::kUnaryPlus:
      return x[0];
    case Builtin::kUnaryMinus:
      return exact_negate(x[0]);
    case Builtin::kAbs:
      return exact_abs(x[0]);
    case Builtin::kCeiling:
      return exact_ceiling(x[0]);
    case Builtin::kFloor:
      return exact_floor(x[0]);
    case Builtin::kRound:
      return exact_round(x[0]);
    case Builtin::kRoundHalfToEven: {
      const std::optional<long long> precision =
          inputs.size() > 1 ? integer_argument(1) : std::optional<long long>(0);
      if (!precision) return std::nullopt;
      *type = inputs[0].type;
      return exact_round_half_to_even(x[0], *precision);
    }
    default:
      return std::nullopt;
  }
}

// The math built-ins: the value of arguments 1.. combined, in their promoted type (trigonometry
// in double, integerDivide an integer, an integer divided a decimal), tested against or bound
// to argument 0. A division by zero or a value the type cannot hold fails.
bool arithmetic(Store& store, const BuiltinAtom& builtin, std::vector<TermId>& bindings,
                std::vector<std::uint32_t>& trail) {
  const Dictionary& dictionary = store.dictionary();
  std::vector<XsdNumber> inputs;
  NumericType type = NumericType::kInteger;
  for (std::size_t i = 1; i < builtin.args.size(); ++i) {
    const TermId id = value_of(builtin.args[i], bindings);
    if (id == kAnyTerm || !is_literal_id(id)) return false;
    const auto number = number_of(dictionary.term(id));
    if (!number) return false;
    inputs.push_back(*number);
    if (number->type > type) type = number->type;
  }
  const double a = inputs[0].value, b = inputs.size() > 1 ? inputs[1].value : 0.0;
  const bool exact = type == NumericType::kInteger || type == NumericType::kDecimal;
  if (exact) {
    NumericType exact_type = type;
    if (const std::optional<ExactDecimal> r = exact_result(builtin.op, inputs, &exact_type)) {
      return bind_or_test(store, builtin,
                          Term::literal(exact_lexical(*r, exact_type), datatype_iri(exact_type)),
                          bindings, trail);
    }
  }
  double result = 0;
  switch (builtin.op) {
    case Builtin::kAdd:
      for (const XsdNumber& n : inputs) result += n.value;
      break;
    case Builtin::kMultiply:
      result = 1;
      for (const XsdNumber& n : inputs) result *= n.value;
      break;
    case Builtin::kSubtract:
      result = a - b;
      break;
    case Builtin::kDivide:
      if (exact && b == 0) return false;
      result = a / b;
      // XPath op:numeric-divide: integer by integer is a decimal.
      if (type == NumericType::kInteger) type = NumericType::kDecimal;
      break;
    case Builtin::kIntegerDivide:
      if (b == 0 || !std::isfinite(a) || std::isnan(b)) return false;
      result = std::trunc(a / b);
      type = NumericType::kInteger;
      break;
    case Builtin::kMod:
      if (exact && b == 0) return false;
      result = std::fmod(a, b);  // the dividend's sign, as op:numeric-mod
      break;
    case Builtin::kPow:
      result = std::pow(a, b);
      if (type == NumericType::kInteger && b < 0) type = NumericType::kDecimal;
      break;
    case Builtin::kUnaryPlus:
      result = a;
      break;
    case Builtin::kUnaryMinus:
      result = -a;
      break;
    case Builtin::kAbs:
      result = std::fabs(a);
      break;
    case Builtin::kCeiling:
      result = std::ceil(a);
      break;
    case Builtin::kFloor:
      result = std::floor(a);
      break;
    case Builtin::kRound:
      result = std::floor(a + 0.5);
      break;
    case Builtin::kRoundHalfToEven:
      if (inputs.size() > 1 && inputs[1].type != NumericType::kInteger) return false;
      result = round_half_to_even(a, b);
      type = inputs[0].type;
      break;
    case Builtin::kSin:
    case Builtin::kCos:
    case Builtin::kTan:
      result = builtin.op == Builtin::kSin   ? std::sin(a)
               : builtin.op == Builtin::kCos ? std::cos(a)
                                             : std::tan(a);
      type = NumericType::kDouble;
      break;
    default:
      return false;
  }
  if (type == NumericType::kFloat) result = static_cast<float>(result);
  const std::optional<std::string> lexical = lexical_form(result, type);
  if (!lexical) return false;
  return bind_or_test(store, builtin, Term::literal(*lexical, datatype_iri(type)), bindings, trail);
}

// swrlb:booleanNot(r, a).
bool boolean_not(Store& store, const BuiltinAtom& builtin, std::vector<TermId>& bindings,
                 std::vector<std::uint32_t>& trail) {
  const TermId id = value_of(builtin.args[1], bindings);
  if (id == kAnyTerm || !is_literal_id(id)) return false;
  const std::optional<bool> a = boolean_value(store.dictionary().term(id));
  if (!a) return false;
  return bind_or_test(store, builtin, Term::literal(*a ? "false" : "true", kXsdBoolean), bindings,
                      trail);
}

// The string built-ins (kb/internal/string_builtins.h), their arguments all bound.
// A string, temporal or URI built-in: its arguments as terms, a test or a function of them.
bool term_builtin(Store& store, const BuiltinAtom& builtin, std::vector<TermId>& bindings,
                  std::vector<std::uint32_t>& trail) {
  const bool function = builtin_binds_first_argument(builtin.op);
  std::vector<const Term*> args;
  for (std::size_t i = function ? 1 : 0; i < builtin.args.size(); ++i) {
    const TermId id = value_of(builtin.args[i], bindings);
    if (id == kAnyTerm) return false;
    args.push_back(&store.dictionary().term(id));
  }
  if (!function) return string_test(builtin.op, args);
  if (builtin.op == Builtin::kTokenize) {
    // A first argument bound already holds when it is one of the tokens; an unbound one the
    // joins bind to each in turn (builtin_values), here to the first.
    const std::vector<Term> tokens = string_tokens(args);
    const TermId bound = value_of(builtin.args[0], bindings);
    if (bound == kAnyTerm) {
      return !tokens.empty() && bind_or_test(store, builtin, tokens.front(), bindings, trail);
    }
    const Term& held = store.dictionary().term(bound);
    return is_string(held) && std::any_of(tokens.begin(), tokens.end(),
                                          [&held](const Term& t) { return t.value == held.value; });
  }
  std::optional<Term> result;
  if (is_temporal_builtin(builtin.op)) {
    result = temporal_function(builtin.op, args);
  } else if (is_uri_builtin(builtin.op)) {
    result = uri_function(builtin.op, args);
  } else {
    result = string_function(builtin.op, args);
  }
  return result && bind_or_test(store, builtin, *result, bindings, trail);
}

// OWL 2's value spaces: integer and decimal share owl:real; float and double are disjoint from it
// and from each other.
int value_space(NumericType type) {
  return type == NumericType::kFloat ? 1 : type == NumericType::kDouble ? 2 : 0;
}

bool different_values(const Term& a, const Term& b) {
  const auto na = number_of(a), nb = number_of(b);
  if (na && nb) {
    if (value_space(na->type) != value_space(nb->type)) return true;
    if (std::isnan(na->value) && std::isnan(nb->value)) return false;
    return compare_numbers(*na, *nb) != 0;
  }
  const auto ba = boolean_value(a), bb = boolean_value(b);
  if (ba && bb) return *ba != *bb;
  // Other datatypes: distinct literals (this dictionary holds each lexical form once) differ.
  return !(a == b);
}

bool ill_typed(const Term& term) {
  if (!term.is_literal()) return false;
  const std::string& dt = term.datatype;
  if (is_numeric_datatype(dt)) return !parse_xsd_number(term.value, dt).has_value();
  if (dt == kXsdBoolean) return !boolean_value(term).has_value();
  return !in_lexical_space(term.value, dt);
}

}  // namespace

const XsdNumber* LiteralMemo::number(const Dictionary& dictionary, TermId literal) {
  const std::size_t index = literal & ~kLiteralIdBit;
  if (index >= is_number_.size()) {
    is_number_.resize(index + index / 2 + 64, 0);
    numbers_.resize(is_number_.size());
  }
  if (is_number_[index] == 0) {
    std::optional<XsdNumber> n = number_of(dictionary.term(literal));
    is_number_[index] = n ? 2 : 1;
    if (n) numbers_[index] = std::move(*n);
  }
  if (is_number_[index] == 1) return nullptr;
  return &numbers_[index];
}

bool has_several_values(const BuiltinAtom& builtin, const std::vector<TermId>& bindings) {
  return builtin.op == Builtin::kTokenize && value_of(builtin.args[0], bindings) == kAnyTerm;
}

std::vector<TermId> builtin_values(Store& store, const BuiltinAtom& builtin,
                                   const std::vector<TermId>& bindings) {
  std::vector<const Term*> args;
  for (std::size_t i = 1; i < builtin.args.size(); ++i) {
    const TermId id = value_of(builtin.args[i], bindings);
    if (id == kAnyTerm) return {};
    args.push_back(&store.dictionary().term(id));
  }
  std::vector<TermId> out;
  for (const Term& token : string_tokens(args)) out.push_back(store.intern(token));
  return out;
}

bool LiteralMemo::ill_typed(const Dictionary& dictionary, TermId literal) {
  const std::size_t index = literal & ~kLiteralIdBit;
  if (index >= ill_typed_.size()) ill_typed_.resize(index + index / 2 + 64, 0);
  if (ill_typed_[index] == 0) {
    ill_typed_[index] = internal::ill_typed(dictionary.term(literal)) ? 2 : 1;
  }
  return ill_typed_[index] == 2;
}

bool evaluate_builtin(Store& store, const BuiltinAtom& builtin, std::vector<TermId>& bindings,
                      std::vector<std::uint32_t>& trail, LiteralMemo* memo) {
  const Dictionary& dictionary = store.dictionary();
  if (is_string_builtin(builtin.op) || is_temporal_builtin(builtin.op) ||
      is_uri_builtin(builtin.op)) {
    return term_builtin(store, builtin, bindings, trail);
  }
  switch (builtin.op) {
    case Builtin::kAdd:
    case Builtin::kSubtract:
    case Builtin::kMultiply:
    case Builtin::kDivide:
    case Builtin::kIntegerDivide:
    case Builtin::kMod:
    case Builtin::kPow:
    case Builtin::kUnaryPlus:
    case Builtin::kUnaryMinus:
    case Builtin::kAbs:
    case Builtin::kCeiling:
    case Builtin::kFloor:
    case Builtin::kRound:
    case Builtin::kRoundHalfToEven:
    case Builtin::kSin:
    case Builtin::kCos:
    case Builtin::kTan:
      return arithmetic(store, builtin, bindings, trail);
    case Builtin::kBooleanNot:
      return boolean_not(store, builtin, bindings, trail);
    case Builtin::kIllTypedLiteral: {
      const TermId id = value_of(builtin.args[0], bindings);
      if (id == kAnyTerm || !is_literal_id(id)) return false;
      return memo != nullptr ? memo->ill_typed(dictionary, id) : ill_typed(dictionary.term(id));
    }
    default:
      break;
  }
  const TermId a = value_of(builtin.args[0], bindings);
  const TermId b = value_of(builtin.args[1], bindings);
  if (a == kAnyTerm || b == kAnyTerm) return false;
  const Term& ta = dictionary.term(a);
  const Term& tb = dictionary.term(b);
  switch (builtin.op) {
    case Builtin::kEqual:
    case Builtin::kNotEqual: {
      std::optional<XsdNumber> scratch_a, scratch_b;
      const XsdNumber* na = literal_number(dictionary, a, memo, scratch_a);
      const XsdNumber* nb = literal_number(dictionary, b, memo, scratch_b);
      bool equal = a == b;
      if (na != nullptr && nb != nullptr) {
        equal = compare_numbers(*na, *nb) == 0;
      } else if (const std::optional<int> c = temporal_order(ta, tb)) {
        equal = *c == 0;  // one instant in two timezones, P1Y and P12M
      }
      return builtin.op == Builtin::kEqual ? equal : !equal;
    }
    case Builtin::kLessThan:
    case Builtin::kLessThanOrEqual:
    case Builtin::kGreaterThan:
    case Builtin::kGreaterThanOrEqual: {
      std::optional<XsdNumber> scratch_a, scratch_b;
      const std::optional<int> c = order(ta, tb, literal_number(dictionary, a, memo, scratch_a),
                                         literal_number(dictionary, b, memo, scratch_b));
      if (!c) return false;
      if (builtin.op == Builtin::kLessThan) return *c < 0;
      if (builtin.op == Builtin::kLessThanOrEqual) return *c <= 0;
      if (builtin.op == Builtin::kGreaterThan) return *c > 0;
      return *c >= 0;
    }
    case Builtin::kDifferentLiteralValues:
      return a != b && is_literal_id(a) && is_literal_id(b) && different_values(ta, tb);
    default:
      return false;
  }
}

}  // namespace faultbench::kb::internal
