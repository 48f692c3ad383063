#include "kb/tree_rules.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "base/error.h"

namespace faultbench::kb {

namespace {

// The shortest decimal that reads back as `value` (std::to_chars without a precision).
std::string shortest(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (error != std::errc()) throw base::InputError("cannot print a number");
  return std::string(buffer, end);
}

// A count as Weka prints it: Java's Double.toString of Math.rint(x * 100) / 100 ("9.0", "1.33").
std::string weka_count(double x) {
  std::string s = shortest(std::nearbyint(x * 100.0) / 100.0);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

Builtin comparison(PathCondition::Op op) {
  switch (op) {
    case PathCondition::Op::kLessOrEqual:
      return Builtin::kLessThanOrEqual;
    case PathCondition::Op::kGreater:
      return Builtin::kGreaterThan;
    case PathCondition::Op::kEquals:
      break;
  }
  return Builtin::kEqual;
}

// The rule of one leaf.
SwrlRule rule_of(Store& store, const DecisionPath& path, std::size_t number,
                 const TreeRuleOptions& options) {
  SwrlRule out;
  out.label = options.rule_prefix + std::to_string(number);
  out.comment = std::string("(").append(weka_count(path.weight));
  if (path.errors > 1e-6) out.comment.append("/").append(weka_count(path.errors));
  out.comment += ")";
  DatalogRule& rule = out.rule;
  rule.name = out.label;
  rule.variable_names = {"x"};
  std::map<std::string, std::uint32_t> variable_of;  // attribute -> its value's variable
  for (const PathCondition& c : path.conditions) {
    auto known = variable_of.find(c.attribute);
    if (known == variable_of.end()) {
      std::string name = iri_safe_name(c.attribute);
      std::transform(name.begin(), name.end(), name.begin(),
                     [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
      const std::string base = name;
      for (int n = 2; std::find(rule.variable_names.begin(), rule.variable_names.end(), name) !=
                      rule.variable_names.end();
           ++n) {
        name = std::string(base).append("_").append(std::to_string(n));
      }
      const auto index = static_cast<std::uint32_t>(rule.variable_names.size());
      rule.variable_names.push_back(name);
      known = variable_of.emplace(c.attribute, index).first;
      const TermId property = store.intern(
          Term::iri(options.ns + options.property_prefix + iri_safe_name(c.attribute)));
      rule.body.push_back({RuleTerm::var(0), RuleTerm::term(property), RuleTerm::var(index)});
    }
    const Term limit = c.op == PathCondition::Op::kEquals
                           ? Term::literal(c.value, kXsdString)
                           : number_literal(c.threshold, options.datatype);
    rule.builtins.push_back(
        {comparison(c.op), {RuleTerm::var(known->second), RuleTerm::term(store.intern(limit))}});
  }
  const TermId type = store.intern(Term::iri(kRdfType));
  if (path.conditions.empty()) {
    if (options.subject_class.empty()) {
      throw base::InputError(std::string("tree leaf ")
                                 .append(std::to_string(number))
                                 .append(" (")
                                 .append(path.class_name)
                                 .append("): no condition binds ?x; give a subject class"));
    }
    rule.body.push_back({RuleTerm::var(0), RuleTerm::term(type),
                         RuleTerm::term(store.intern(Term::iri(options.subject_class)))});
  }
  const TermId cls = store.intern(Term::iri(options.ns + iri_safe_name(path.class_name)));
  rule.head.push_back({RuleTerm::var(0), RuleTerm::term(type), RuleTerm::term(cls)});
  validate_rule(rule);
  return out;
}

}  // namespace

std::string iri_safe_name(const std::string& name) {
  std::string out = name;
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) == 0 && c != '_' && c != '-') c = '_';
  }
  return out;
}

Term number_literal(double value, const std::string& datatype) {
  if (std::isnan(value)) return Term::literal("NaN", datatype);
  if (std::isinf(value)) return Term::literal(value > 0 ? "INF" : "-INF", datatype);
  // An integral value keeps a decimal point ("13.0", not "13"), as the OWL API writes floats.
  std::string lexical = shortest(value);
  if (lexical.find_first_of(".e") == std::string::npos) lexical += ".0";
  return Term::literal(lexical, datatype);
}

std::vector<SwrlRule> rules_from_tree(Store& store, const std::vector<DecisionPath>& paths,
                                      const TreeRuleOptions& options) {
  std::vector<SwrlRule> rules;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    rules.push_back(rule_of(store, paths[i], i + 1, options));
  }
  return rules;
}

std::optional<double> leaf_accuracy(const std::string& comment) {
  double weight = 0.0, errors = 0.0;
  if (std::sscanf(comment.c_str(), "(%lf/%lf)", &weight, &errors) < 1 || !(weight > 0.0))
    return std::nullopt;
  return std::clamp(1.0 - errors / weight, 0.0, 1.0);
}

}  // namespace faultbench::kb
