#pragma once
// Small text helpers shared by the ARFF and CSV readers and the model files.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <limits>

namespace faultbench::ml::internal {

// A quiet NaN, the model files' missing value.
inline constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A cell of a data line: its text (quotes removed, escapes resolved) and whether it was quoted.
struct Token {
  std::string text;
  bool quoted = false;
};

// How quoted cells escape their quote: ARFF with a backslash (`'it\'s'`), CSV as RFC 4180
// by doubling it (`"say ""hi"""`, backslashes literal).
enum class Quoting { kArff, kCsv };

// Throws base::InputError "source:line: what": a data file's error at one of its lines.
[[noreturn]] void throw_line_error(const std::string& source, int line, const std::string& what);

// Splits a line at `separator` outside quotes (' or "), trimming blanks around unquoted cells.
// Returns nullopt with `error` set when a quote is not closed.
std::optional<std::vector<Token>> split_cells(std::string_view line, char separator,
                                              std::string* error, Quoting quoting = Quoting::kArff);

// Parses a whole string as a double (leading/trailing blanks allowed); nullopt if it is not one.
std::optional<double> parse_number(std::string_view text);

// The shortest decimal text that reads back as the same double; infinities as Java spells them.
std::string format_number(double v);

// Strips blanks at both ends.
std::string_view trim(std::string_view s);

// Lower-cases ASCII letters.
std::string lower(std::string_view s);

// Quotes a name or value for ARFF when it needs quotes (blanks, separators, quotes, `?`, `%`).
std::string arff_quote(const std::string& s);

}  // namespace faultbench::ml::internal
