#include "kb/term.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <utility>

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

namespace {

// Parses the whole of `text` as a number; XSD allows a leading '+', from_chars does not.
std::optional<double> parse_number(std::string_view text, bool integer_only) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  if (integer_only) {
    const bool all_digits = std::all_of(text.begin() + (text.front() == '-' ? 1 : 0), text.end(),
                                        [](unsigned char c) { return std::isdigit(c) != 0; });
    if (!all_digits || text == "-") return std::nullopt;
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

std::optional<double> numeric_value(const Term& term) {
  if (!term.is_literal()) return std::nullopt;
  const std::string_view text = term.value;
  if (term.datatype == kXsdDouble || term.datatype == kXsdFloat) {
    // XSD spells the special values in upper case, which from_chars does not accept.
    if (text == "INF" || text == "+INF") return std::numeric_limits<double>::infinity();
    if (text == "-INF") return -std::numeric_limits<double>::infinity();
    if (text == "NaN") return std::numeric_limits<double>::quiet_NaN();
    if (text.find_first_of("iInN") != std::string_view::npos) return std::nullopt;
    return parse_number(text, false);
  }
  if (term.datatype == kXsdDecimal) {
    if (text.find_first_of("eEiInN") != std::string_view::npos) return std::nullopt;
    return parse_number(text, false);
  }
  if (term.datatype == kXsdInteger) return parse_number(text, true);
  return std::nullopt;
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
