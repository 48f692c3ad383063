#include "kb/internal/sparql_lexer.h"

#include <cctype>
#include <string>
#include <unordered_map>

#include "base/error.h"
#include "kb/internal/sparql_grammar.h"

namespace faultbench::kb::internal {

namespace {

using Token = sparql_grammar::Parser::token;

// [164]-[167]
bool pn_chars_base(char32_t c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= 0xC0 && c <= 0xD6) ||
         (c >= 0xD8 && c <= 0xF6) || (c >= 0xF8 && c <= 0x2FF) || (c >= 0x370 && c <= 0x37D) ||
         (c >= 0x37F && c <= 0x1FFF) || (c >= 0x200C && c <= 0x200D) ||
         (c >= 0x2070 && c <= 0x218F) || (c >= 0x2C00 && c <= 0x2FEF) ||
         (c >= 0x3001 && c <= 0xD7FF) || (c >= 0xF900 && c <= 0xFDCF) ||
         (c >= 0xFDF0 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0xEFFFF);
}
bool digit(char32_t c) { return c >= '0' && c <= '9'; }
bool pn_chars_u(char32_t c) { return pn_chars_base(c) || c == '_'; }
bool combining(char32_t c) {
  return c == 0xB7 || (c >= 0x300 && c <= 0x36F) || (c >= 0x203F && c <= 0x2040);
}
bool pn_chars(char32_t c) { return pn_chars_u(c) || c == '-' || digit(c) || combining(c); }
bool varname_first(char32_t c) { return pn_chars_u(c) || digit(c); }
bool varname_rest(char32_t c) { return pn_chars_u(c) || digit(c) || combining(c); }
bool local_first(char32_t c) { return pn_chars_u(c) || c == ':' || digit(c); }
bool local_rest(char32_t c) { return pn_chars(c) || c == ':'; }
bool hex(char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }
char32_t hex_value(char c) {
  return static_cast<char32_t>(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
}
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// [173]
bool local_escape(char c) {
  return std::string_view("_~.-!$&'()*+,;=/?#@%").find(c) != std::string_view::npos;
}

struct Keyword {
  int kind;
  const char* name;  // a built-in's name, for the leaf the grammar reads; nullptr otherwise
};

// Every keyword of the grammar, in upper case ([121] and [127]'s built-ins by the shape of
// their arguments).
const std::unordered_map<std::string, Keyword>& keywords() {
  static const auto* table = [] {
    auto* t = new std::unordered_map<std::string, Keyword>{
        {"BASE", {Token::TOK_BASE, nullptr}},
        {"PREFIX", {Token::TOK_PREFIX, nullptr}},
        {"SELECT", {Token::TOK_SELECT, nullptr}},
        {"DISTINCT", {Token::TOK_DISTINCT, nullptr}},
        {"REDUCED", {Token::TOK_REDUCED, nullptr}},
        {"AS", {Token::TOK_AS, nullptr}},
        {"CONSTRUCT", {Token::TOK_CONSTRUCT, nullptr}},
        {"WHERE", {Token::TOK_WHERE, nullptr}},
        {"DESCRIBE", {Token::TOK_DESCRIBE, nullptr}},
        {"ASK", {Token::TOK_ASK, nullptr}},
        {"FROM", {Token::TOK_FROM, nullptr}},
        {"NAMED", {Token::TOK_NAMED, nullptr}},
        {"GROUP", {Token::TOK_GROUP, nullptr}},
        {"BY", {Token::TOK_BY, nullptr}},
        {"HAVING", {Token::TOK_HAVING, nullptr}},
        {"ORDER", {Token::TOK_ORDER, nullptr}},
        {"ASC", {Token::TOK_ASC, nullptr}},
        {"DESC", {Token::TOK_DESC, nullptr}},
        {"LIMIT", {Token::TOK_LIMIT, nullptr}},
        {"OFFSET", {Token::TOK_OFFSET, nullptr}},
        {"VALUES", {Token::TOK_VALUES, nullptr}},
        {"OPTIONAL", {Token::TOK_OPTIONAL, nullptr}},
        {"GRAPH", {Token::TOK_GRAPH, nullptr}},
        {"SERVICE", {Token::TOK_SERVICE, nullptr}},
        {"SILENT", {Token::TOK_SILENT, nullptr}},
        {"BIND", {Token::TOK_BIND, nullptr}},
        {"UNDEF", {Token::TOK_UNDEF, nullptr}},
        {"MINUS", {Token::TOK_MINUS, nullptr}},
        {"UNION", {Token::TOK_UNION, nullptr}},
        {"FILTER", {Token::TOK_FILTER, nullptr}},
        {"IN", {Token::TOK_IN, nullptr}},
        {"NOT", {Token::TOK_NOT, nullptr}},
        {"EXISTS", {Token::TOK_EXISTS, nullptr}},
        {"SEPARATOR", {Token::TOK_SEPARATOR, nullptr}},
        {"TRUE", {Token::TOK_TRUE, "true"}},
        {"FALSE", {Token::TOK_FALSE, "false"}},
        {"COUNT", {Token::TOK_COUNT, nullptr}},
        {"GROUP_CONCAT", {Token::TOK_GROUP_CONCAT, nullptr}},
        {"BOUND", {Token::TOK_BOUND, "BOUND"}},
        {"BNODE", {Token::TOK_BNODE, "BNODE"}},
        {"IF", {Token::TOK_IF, "IF"}},
        {"REPLACE", {Token::TOK_REPLACE, "REPLACE"}},
    };
    for (const char* name : {"SUM", "MIN", "MAX", "AVG", "SAMPLE"})
      t->emplace(name, Keyword{Token::TOK_AGGREGATE, name});
    for (const char* name : {"RAND", "NOW", "UUID", "STRUUID"})
      t->emplace(name, Keyword{Token::TOK_BUILTIN_NIL, name});
    for (const char* name : {"STR",       "LANG",     "DATATYPE",       "IRI",     "URI",
                             "ABS",       "CEIL",     "FLOOR",          "ROUND",   "STRLEN",
                             "UCASE",     "LCASE",    "ENCODE_FOR_URI", "YEAR",    "MONTH",
                             "DAY",       "HOURS",    "MINUTES",        "SECONDS", "TIMEZONE",
                             "TZ",        "MD5",      "SHA1",           "SHA224",  "SHA256",
                             "SHA384",    "SHA512",   "ISIRI",          "ISURI",   "ISBLANK",
                             "ISLITERAL", "ISNUMERIC"})
      t->emplace(name, Keyword{Token::TOK_BUILTIN_1, name});
    for (const char* name : {"LANGMATCHES", "CONTAINS", "STRSTARTS", "STRENDS", "STRBEFORE",
                             "STRAFTER", "STRLANG", "STRDT", "SAMETERM"})
      t->emplace(name, Keyword{Token::TOK_BUILTIN_2, name});
    for (const char* name : {"REGEX", "SUBSTR"})
      t->emplace(name, Keyword{Token::TOK_BUILTIN_2_3, name});
    for (const char* name : {"CONCAT", "COALESCE"})
      t->emplace(name, Keyword{Token::TOK_BUILTIN_LIST, name});
    return t;
  }();
  return *table;
}

void append_utf8(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

}  // namespace

std::string replace_codepoint_escapes(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    // A backslash escapes the next one, as in Java: "\\u0041" is a backslash, then u0041.
    if (c == '\\' && i + 1 < text.size() && text[i + 1] == '\\') {
      out += "\\\\";
      ++i;
      continue;
    }
    const std::size_t digits = c == '\\' && i + 1 < text.size() ? (text[i + 1] == 'u'   ? 4
                                                                   : text[i + 1] == 'U' ? 8
                                                                                        : 0)
                                                                : 0;
    if (digits == 0) {
      out += c;
      continue;
    }
    char32_t code = 0;
    std::size_t k = 0;
    for (; k < digits && i + 2 + k < text.size() && hex(text[i + 2 + k]); ++k) {
      code = code * 16 + hex_value(text[i + 2 + k]);
    }
    if (k < digits || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF || code == 0) {
      throw base::InputError("SPARQL query, line " + std::to_string(line) + ": " +
                             std::string(text.substr(i, 2 + k)) +
                             " is no code point escape of a character");
    }
    append_utf8(out, code);
    i += 1 + digits;
  }
  return out;
}

char32_t SparqlLexer::peek_code_point(std::size_t at, std::size_t* length) const {
  if (at >= text_.size()) {
    *length = 0;
    return 0;
  }
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text_[i]); };
  const unsigned char b = byte(at);
  // The text is valid UTF-8 (parse_sparql checks it first).
  if (b < 0x80) {
    *length = 1;
    return b;
  }
  if (b < 0xE0) {
    *length = 2;
    return (char32_t{b} & 0x1F) << 6 | (byte(at + 1) & 0x3F);
  }
  if (b < 0xF0) {
    *length = 3;
    return (char32_t{b} & 0x0F) << 12 | (char32_t{byte(at + 1)} & 0x3F) << 6 |
           (byte(at + 2) & 0x3F);
  }
  *length = 4;
  return (char32_t{b} & 0x07) << 18 | (char32_t{byte(at + 1)} & 0x3F) << 12 |
         (char32_t{byte(at + 2)} & 0x3F) << 6 | (byte(at + 3) & 0x3F);
}

SyntaxPosition SparqlLexer::position() {
  // Counted on from the last token's column when it is on this line, so that a long line is
  // read once.
  if (counted_to_ < line_start_ || counted_to_ > at_) {
    counted_to_ = line_start_;
    counted_column_ = 1;
  }
  for (; counted_to_ < at_; ++counted_to_) {
    counted_column_ += (static_cast<unsigned char>(text_[counted_to_]) & 0xC0) != 0x80;
  }
  return {line_, counted_column_};
}

void SparqlLexer::fail(SyntaxPosition where, const std::string& message) const {
  throw base::InputError("SPARQL query, line " + std::to_string(where.line) + ", column " +
                         std::to_string(where.column) + ": " + message);
}

void SparqlLexer::skip_space_and_comments() {
  while (at_ < text_.size()) {
    const char c = text_[at_];
    if (c == '\n') {
      ++line_;
      line_start_ = ++at_;
    } else if (is_space(c)) {
      ++at_;
    } else if (c == '#') {
      while (at_ < text_.size() && text_[at_] != '\n') ++at_;
    } else {
      return;
    }
  }
}

SparqlToken SparqlLexer::leaf(int kind, Syntax syntax, SyntaxPosition begin, std::string text) {
  return {kind, tree_.leaf(syntax, begin, std::move(text)), begin};
}

// The end of a name from `at` whose first code point passes `first` and whose others are
// PN_CHARS or '.' (VARNAME's when `variable`), never ending in '.'; `at` itself when `first`
// fails. A local name (`local`) takes ':' and PLX escapes as well ([169]-[173]).
std::size_t SparqlLexer::scan_name(std::size_t at, bool (*first)(char32_t), bool local) const {
  std::size_t end = at;  // just past the last code point a name may end with
  std::size_t i = at;
  bool at_first = true;
  while (i < text_.size()) {
    std::size_t length = 0;
    const char32_t c = peek_code_point(i, &length);
    if (local && c == '%' && i + 2 < text_.size() && hex(text_[i + 1]) && hex(text_[i + 2])) {
      i += 3;
    } else if (local && c == '\\' && i + 1 < text_.size() && local_escape(text_[i + 1])) {
      i += 2;
    } else if (at_first ? first(c) : (local ? local_rest(c) : pn_chars(c))) {
      i += length;
    } else if (!at_first && c == '.') {
      ++i;
      continue;  // a name does not end in '.'
    } else {
      break;
    }
    end = i;
    at_first = false;
  }
  return end;
}

SparqlToken SparqlLexer::next() {
  skip_space_and_comments();
  const SyntaxPosition begin = position();
  if (at_ >= text_.size()) return {0, -1, begin};
  const char c = text_[at_];
  const char after = at_ + 1 < text_.size() ? text_[at_ + 1] : '\0';
  const auto single = [&](int kind) {
    at_ += 1;
    return SparqlToken{kind, -1, begin};
  };
  const auto twin = [&](int kind) {
    at_ += 2;
    return SparqlToken{kind, -1, begin};
  };
  switch (c) {
    case '<':
      return iri_or_less(begin);
    case '?':
    case '$': {
      std::size_t length = 0;
      if (varname_first(peek_code_point(at_ + 1, &length))) {
        std::size_t end = at_ + 1 + length;
        while (end < text_.size() && varname_rest(peek_code_point(end, &length))) end += length;
        const std::size_t start = at_ + 1;
        at_ = end;
        return leaf(Token::TOK_VAR, Syntax::kVar, begin,
                    std::string(text_.substr(start, end - start)));
      }
      if (c == '?') return single('?');
      fail(begin, "'$' with no variable name");
    }
    case '"':
    case '\'':
      return string_literal(begin);
    case '@': {
      std::size_t end = at_ + 1;
      const auto letters = [&](bool digits) {
        const std::size_t from = end;
        while (end < text_.size() &&
               (std::isalpha(static_cast<unsigned char>(text_[end])) != 0 ||
                (digits && std::isdigit(static_cast<unsigned char>(text_[end])) != 0)))
          ++end;
        return end > from;
      };
      if (!letters(false)) fail(begin, "'@' with no language tag");
      while (end + 1 < text_.size() && text_[end] == '-') {
        ++end;
        if (!letters(true)) fail(begin, "a language tag ending in '-'");
      }
      const std::size_t start = at_ + 1;
      at_ = end;
      return leaf(Token::TOK_LANGTAG, Syntax::kLangTag, begin,
                  std::string(text_.substr(start, end - start)));
    }
    case '_': {
      std::size_t length = 0;
      if (after != ':' || !varname_first(peek_code_point(at_ + 2, &length)))
        fail(begin, "'_' that starts no blank node label");
      const std::size_t end = scan_name(at_ + 2, varname_first, false);
      const std::size_t start = at_ + 2;
      at_ = end;
      return leaf(Token::TOK_BLANK_NODE_LABEL, Syntax::kBlankLabel, begin,
                  std::string(text_.substr(start, end - start)));
    }
    case '(':
    case '[': {
      // NIL and ANON ([161], [163]): the brackets with only space (or comments) between.
      const std::size_t open = at_;
      const int open_line = line_;
      const std::size_t open_line_start = line_start_;
      ++at_;
      skip_space_and_comments();
      const char close = c == '(' ? ')' : ']';
      if (at_ < text_.size() && text_[at_] == close) {
        ++at_;
        return c == '(' ? leaf(Token::TOK_NIL, Syntax::kNil, begin, "")
                        : leaf(Token::TOK_ANON, Syntax::kAnon, begin, "");
      }
      at_ = open + 1;
      line_ = open_line;
      line_start_ = open_line_start;
      return open_bracket(c, begin);
    }
    case '|':
      return after == '|' ? twin(Token::TOK_OR) : single('|');
    case '&':
      if (after == '&') return twin(Token::TOK_AND);
      fail(begin, "'&' alone (did you mean '&&'?)");
    case '!':
      return after == '=' ? twin(Token::TOK_NE) : single('!');
    case '>':
      return after == '=' ? twin(Token::TOK_GE) : single('>');
    case '^':
      return after == '^' ? twin(Token::TOK_DTYPE) : single('^');
    case '+':
    case '-':
      if (std::isdigit(static_cast<unsigned char>(after)) != 0 ||
          (after == '.' && at_ + 2 < text_.size() &&
           std::isdigit(static_cast<unsigned char>(text_[at_ + 2])) != 0))
        return number(begin);
      return single(c);
    case '.':
      if (std::isdigit(static_cast<unsigned char>(after)) != 0) return number(begin);
      return single('.');
    case '{':
      ++at_;
      return open_bracket(c, begin);
    case '}':
    case ')':
    case ']':
      if (depth_ > 0) --depth_;
      return single(c);
    case ';':
    case ',':
    case '*':
    case '/':
    case '=':
      return single(c);
    default:
      break;
  }
  if (std::isdigit(static_cast<unsigned char>(c)) != 0) return number(begin);
  return word(begin);
}

SparqlToken SparqlLexer::open_bracket(char c, SyntaxPosition begin) {
  if (++depth_ > kMaxSparqlNesting) {
    fail(begin, "brackets nested deeper than " + std::to_string(kMaxSparqlNesting) + " levels");
  }
  return {c, -1, begin};
}

SparqlToken SparqlLexer::iri_or_less(SyntaxPosition begin) {
  // [139]: '<' ([^#x00-#x20<>"{}|^`\])* '>'; anything else makes '<' or '<=' a comparison.
  std::size_t end = at_ + 1;
  while (end < text_.size()) {
    const unsigned char b = static_cast<unsigned char>(text_[end]);
    if (b <= 0x20 ||
        std::string_view("<>\"{}|^`\\").find(static_cast<char>(b)) != std::string_view::npos)
      break;
    ++end;
  }
  if (end < text_.size() && text_[end] == '>') {
    const std::size_t start = at_ + 1;
    at_ = end + 1;
    return leaf(Token::TOK_IRIREF, Syntax::kIri, begin,
                std::string(text_.substr(start, end - start)));
  }
  if (at_ + 1 < text_.size() && text_[at_ + 1] == '=') {
    at_ += 2;
    return {Token::TOK_LE, -1, begin};
  }
  ++at_;
  return {'<', -1, begin};
}

SparqlToken SparqlLexer::number(SyntaxPosition begin) {
  // [146]-[155]
  const auto is_digit = [&](std::size_t i) {
    return i < text_.size() && std::isdigit(static_cast<unsigned char>(text_[i])) != 0;
  };
  const std::size_t start = at_;
  std::size_t i = at_;
  const bool sign = text_[i] == '+' || text_[i] == '-';
  if (sign) ++i;
  const std::size_t whole = i;
  while (is_digit(i)) ++i;
  const bool has_whole = i > whole;
  Syntax kind = Syntax::kInteger;
  const auto exponent_at = [&](std::size_t e) {
    if (e >= text_.size() || (text_[e] != 'e' && text_[e] != 'E')) return std::size_t{0};
    ++e;
    if (e < text_.size() && (text_[e] == '+' || text_[e] == '-')) ++e;
    if (!is_digit(e)) return std::size_t{0};
    while (is_digit(e)) ++e;
    return e;
  };
  if (i < text_.size() && text_[i] == '.' && is_digit(i + 1)) {
    ++i;
    while (is_digit(i)) ++i;
    kind = Syntax::kDecimal;
  } else if (i < text_.size() && text_[i] == '.' && has_whole && exponent_at(i + 1) != 0) {
    ++i;  // "1.e5": a double with an empty fraction
  }
  if (const std::size_t e = exponent_at(i); e != 0) {
    i = e;
    kind = Syntax::kDouble;
  }
  at_ = i;
  const int token =
      sign ? (text_[start] == '+' ? Token::TOK_POSITIVE_NUMBER : Token::TOK_NEGATIVE_NUMBER)
           : (kind == Syntax::kInteger ? Token::TOK_INTEGER : Token::TOK_UNSIGNED_NUMBER);
  return leaf(token, kind, begin, std::string(text_.substr(start, i - start)));
}

SparqlToken SparqlLexer::string_literal(SyntaxPosition begin) {
  // [156]-[160]
  const char quote = text_[at_];
  const bool long_form = text_.substr(at_, 3) == std::string(3, quote);
  std::size_t i = at_ + (long_form ? 3 : 1);
  std::string value;
  while (true) {
    if (i >= text_.size()) fail(begin, "a string with no closing quote");
    const char c = text_[i];
    if (long_form ? text_.substr(i, 3) == std::string(3, quote) : c == quote) break;
    if (!long_form && (c == '\n' || c == '\r'))
      fail(begin, "a line break in a short string (use \"\"\" for a long one)");
    if (c == '\\') {
      const char e = i + 1 < text_.size() ? text_[i + 1] : '\0';
      const std::string_view from = "tbnrf\\\"'";
      const std::string_view to = "\t\b\n\r\f\\\"'";
      const std::size_t k = from.find(e);
      if (e == '\0' || k == std::string_view::npos) {
        at_ = i;
        fail(position(), "an unknown escape '\\" + std::string(1, e) + "' in a string");
      }
      value += to[k];
      i += 2;
      continue;
    }
    if (c == '\n') {
      ++line_;
      line_start_ = i + 1;
    }
    value += c;
    ++i;
  }
  at_ = i + (long_form ? 3 : 1);
  return leaf(Token::TOK_STRING, Syntax::kString, begin, std::move(value));
}

SparqlToken SparqlLexer::word(SyntaxPosition begin) {
  // A prefixed name ([140], [141], [168], [169]) when a ':' follows the prefix, else a keyword.
  std::size_t length = 0;
  const char32_t first = peek_code_point(at_, &length);
  if (first != ':' && !pn_chars_base(first)) {
    fail(begin, "unexpected character '" + std::string(text_.substr(at_, length)) + "'");
  }
  const std::size_t prefix_end = first == ':' ? at_ : scan_name(at_, pn_chars_base, false);
  if (prefix_end < text_.size() && text_[prefix_end] == ':') {
    const std::size_t end = scan_name(prefix_end + 1, local_first, true);
    const std::size_t start = at_;
    at_ = end;
    const bool local = end > prefix_end + 1;
    return leaf(local ? Token::TOK_PNAME_LN : Token::TOK_PNAME_NS, Syntax::kPrefixedName, begin,
                std::string(text_.substr(start, end - start)));
  }
  std::size_t end = at_;
  while (end < text_.size() &&
         (std::isalnum(static_cast<unsigned char>(text_[end])) != 0 || text_[end] == '_'))
    ++end;
  const std::string_view word = text_.substr(at_, end - at_);
  if (word == "a") {
    at_ = end;
    return leaf(Token::TOK_A, Syntax::kIri, begin,
                "http://www.w3.org/1999/02/22-rdf-syntax-ns#type");
  }
  std::string upper(word);
  for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  const auto found = keywords().find(upper);
  if (found == keywords().end()) {
    const std::size_t shown = prefix_end > at_ ? prefix_end : end;
    fail(begin, "unknown word '" + std::string(text_.substr(at_, shown - at_)) +
                    "' (a prefixed name needs its ':')");
  }
  at_ = end;
  const Keyword& k = found->second;
  if (k.name == nullptr) return {k.kind, -1, begin};
  return leaf(
      k.kind,
      k.kind == Token::TOK_TRUE || k.kind == Token::TOK_FALSE ? Syntax::kBoolean : Syntax::kName,
      begin, k.name);
}

}  // namespace faultbench::kb::internal
