#include "kb/internal/rule_text.h"

#include <sstream>
#include <vector>

#include "base/error.h"

namespace faultbench::kb::internal {

namespace {

struct RulePrefix {
  const char* name;
  const char* iri;
};
constexpr RulePrefix kPrefixes[] = {
    {"rdf", "http://www.w3.org/1999/02/22-rdf-syntax-ns#"},
    {"rdfs", "http://www.w3.org/2000/01/rdf-schema#"},
    {"owl", "http://www.w3.org/2002/07/owl#"},
    {"xsd", "http://www.w3.org/2001/XMLSchema#"},
    {"ex", "http://example.org/robot#"},
};

class Parser {
 public:
  Parser(Store& store, std::string name) : store_(store) { rule_.name = std::move(name); }

  DatalogRule parse(std::string_view text) {
    const std::size_t arrow = text.find("->");
    if (arrow == std::string_view::npos) fail("no '->'");
    atoms(text.substr(0, arrow), true);
    atoms(text.substr(arrow + 2), false);
    validate_rule(rule_);
    return std::move(rule_);
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw base::InputError("rule '" + rule_.name + "': " + why);
  }

  void atoms(std::string_view text, bool body) {
    std::istringstream in{std::string(text)};
    std::vector<std::string> tokens;
    std::string token;
    const auto flush = [&]() {
      if (tokens.empty()) return;
      atom(tokens, body);
      tokens.clear();
    };
    while (in >> token) {
      if (token == ".") {
        flush();
      } else {
        tokens.push_back(token);
      }
    }
    flush();
  }

  void atom(const std::vector<std::string>& tokens, bool body) {
    if (const std::optional<Builtin> op = builtin_named(tokens[0])) {
      if (!body) fail("a built-in in the head");
      BuiltinAtom b;
      b.op = *op;
      for (std::size_t i = 1; i < tokens.size(); ++i) b.args.push_back(term(tokens[i]));
      rule_.builtins.push_back(std::move(b));
      return;
    }
    if (tokens.size() != 3) fail("an atom of " + std::to_string(tokens.size()) + " terms");
    const TripleAtom a{term(tokens[0]), term(tokens[1]), term(tokens[2])};
    (body ? rule_.body : rule_.head).push_back(a);
  }

  std::string expand(const std::string& curie) const {
    const std::size_t colon = curie.find(':');
    if (colon != std::string::npos) {
      const std::string prefix = curie.substr(0, colon);
      for (const RulePrefix& p : kPrefixes) {
        if (prefix == p.name) return std::string(p.iri).append(curie.substr(colon + 1));
      }
    }
    fail("unknown term '" + curie + "'");
  }

  RuleTerm term(const std::string& token) {
    if (token.size() > 1 && token[0] == '?') {
      const std::string name = token.substr(1);
      for (std::size_t i = 0; i < rule_.variable_names.size(); ++i) {
        if (rule_.variable_names[i] == name) return RuleTerm::var(static_cast<std::uint32_t>(i));
      }
      rule_.variable_names.push_back(name);
      return RuleTerm::var(static_cast<std::uint32_t>(rule_.variable_names.size() - 1));
    }
    if (token.size() > 2 && token.front() == '<' && token.back() == '>') {
      return RuleTerm::term(store_.intern(Term::iri(token.substr(1, token.size() - 2))));
    }
    if (token.front() == '"') {
      const std::size_t close = token.find("\"^^", 1);
      if (close == std::string::npos) fail("malformed literal " + token);
      return RuleTerm::term(store_.intern(
          Term::literal(token.substr(1, close - 1), expand(token.substr(close + 3)))));
    }
    return RuleTerm::term(store_.intern(Term::iri(expand(token))));
  }

  Store& store_;
  DatalogRule rule_;
};

}  // namespace

DatalogRule parse_rule(Store& store, std::string name, std::string_view text) {
  return Parser(store, std::move(name)).parse(text);
}

}  // namespace faultbench::kb::internal
