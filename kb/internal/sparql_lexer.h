#pragma once
// The terminals of SPARQL 1.1 (W3C SPARQL 1.1 Query Language, section 19.8, productions
// 139-173, and the rules of 19.1-19.4: keywords are case-insensitive but 'a', '#' starts a
// comment, \u and \U escapes are replaced before the query is read). Written by hand rather than
// with flex: PN_CHARS_BASE and its kin are ranges of code points, which a byte-driven scanner
// would have to spell as UTF-8 byte sequences.
//
// A token with a value (an IRI, a name, a literal, a keyword the grammar reads as text) makes a
// leaf in the syntax tree and hands the grammar its id.

#include <cstddef>
#include <string>
#include <string_view>

#include "kb/internal/sparql_syntax.h"

namespace faultbench::kb::internal {

// The deepest nesting of brackets ('(', '[' and '{') a query may have: the checks after the
// grammar walk the tree by recursion, as Turtle's reader does (kMaxTurtleNesting).
inline constexpr int kMaxSparqlNesting = 1000;

struct SparqlToken {
  int kind = 0;    // the grammar's token kind; 0 at the end of the query
  int value = -1;  // a leaf's id in the tree, or -1
  SyntaxPosition begin;
};

class SparqlLexer {
 public:
  // `text` must be valid UTF-8 with its code point escapes replaced
  // (replace_codepoint_escapes); `tree` receives the leaves and must outlive the lexer.
  SparqlLexer(std::string_view text, SyntaxTree& tree) : text_(text), tree_(tree) {}

  // The next token. Throws base::InputError, naming the line and column, for text that is no
  // token.
  SparqlToken next();

 private:
  void skip_space_and_comments();
  SyntaxPosition position();
  char32_t peek_code_point(std::size_t at, std::size_t* length) const;
  std::size_t scan_name(std::size_t at, bool (*first)(char32_t), bool local) const;
  SparqlToken word(SyntaxPosition begin);
  SparqlToken open_bracket(char c, SyntaxPosition begin);  // after at_ has passed it
  SparqlToken iri_or_less(SyntaxPosition begin);
  SparqlToken number(SyntaxPosition begin);
  SparqlToken string_literal(SyntaxPosition begin);
  SparqlToken leaf(int kind, Syntax syntax, SyntaxPosition begin, std::string text);
  [[noreturn]] void fail(SyntaxPosition where, const std::string& message) const;

  std::string_view text_;
  SyntaxTree& tree_;
  std::size_t at_ = 0;          // the next byte to read
  int line_ = 1;                // the line of at_
  std::size_t line_start_ = 0;  // the byte its line starts at
  std::size_t counted_to_ = 0;  // position(): the byte whose column is counted_column_
  int counted_column_ = 1;
  int depth_ = 0;  // brackets open
};

// The query with its \uXXXX and \UXXXXXXXX escapes replaced by the code points they name
// (section 19.2: before the grammar reads it). Throws base::InputError for an escape naming no
// character (a surrogate, past U+10FFFF).
std::string replace_codepoint_escapes(std::string_view text);

}  // namespace faultbench::kb::internal
