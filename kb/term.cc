#include "kb/term.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <utility>

#include "kb/xsd_number.h"

namespace faultbench::kb {

Term Term::iri(std::string iri) { return Term{TermKind::kIri, std::move(iri), {}, {}}; }

Term Term::blank(std::string label) { return Term{TermKind::kBlank, std::move(label), {}, {}}; }

Term Term::literal(std::string lexical, std::string datatype) {
  return Term{TermKind::kLiteral, std::move(lexical), std::move(datatype), {}};
}

Term Term::lang_literal(std::string lexical, std::string language) {
  std::transform(language.begin(), language.end(), language.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return Term{TermKind::kLiteral, std::move(lexical), kRdfLangString, std::move(language)};
}

std::optional<double> numeric_value(const Term& term) {
  if (!term.is_literal()) return std::nullopt;
  const std::optional<XsdNumber> n = parse_xsd_number(term.value, term.datatype);
  if (!n) return std::nullopt;
  return n->value;
}

std::optional<bool> boolean_value(const Term& term) {
  if (!term.is_literal() || term.datatype != kXsdBoolean) return std::nullopt;
  if (term.value == "true" || term.value == "1") return true;
  if (term.value == "false" || term.value == "0") return false;
  return std::nullopt;
}

std::string to_ntriples(const Term& term) {
  switch (term.kind) {
    case TermKind::kIri:
      return "<" + term.value + ">";
    case TermKind::kBlank:
      return "_:" + term.value;
    case TermKind::kLiteral:
      break;
  }
  std::string out = "\"";
  for (char c : term.value) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += c;
    }
  }
  out += '"';
  if (!term.language.empty()) return out + "@" + term.language;
  if (term.datatype == kXsdString) return out;
  return out + "^^<" + term.datatype + ">";
}

}  // namespace faultbench::kb
