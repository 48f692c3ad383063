#include "ml/internal/text.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "base/error.h"

namespace faultbench::ml::internal {

void throw_line_error(const std::string& source, int line, const std::string& what) {
  throw base::InputError(source + ":" + std::to_string(line) + ": " + what);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::optional<std::vector<Token>> split_cells(std::string_view line, char separator,
                                              std::string* error, Quoting quoting) {
  std::vector<Token> cells;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (true) {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    Token token;
    if (i < n && (line[i] == '\'' || line[i] == '"')) {
      const char quote = line[i++];
      token.quoted = true;
      bool closed = false;
      while (i < n) {
        const char c = line[i++];
        if (quoting == Quoting::kCsv && c == quote && i < n && line[i] == quote) {
          token.text += quote;
          ++i;
        } else if (quoting == Quoting::kArff && c == '\\' && i < n) {
          const char e = line[i++];
          token.text += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e;
        } else if (c == quote) {
          closed = true;
          break;
        } else {
          token.text += c;
        }
      }
      if (!closed) {
        *error = "unterminated quote";
        return std::nullopt;
      }
      while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i < n && line[i] != separator) {
        *error = "text after a closing quote";
        return std::nullopt;
      }
    } else {
      const std::size_t start = i;
      while (i < n && line[i] != separator) ++i;
      token.text = std::string(trim(line.substr(start, i - start)));
    }
    cells.push_back(std::move(token));
    if (i >= n) break;
    ++i;  // the separator
  }
  return cells;
}

std::optional<double> parse_number(std::string_view text) {
  text = trim(text);
  if (text.empty()) return std::nullopt;
  if (text.front() == '+') text.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::string format_number(double v) {
  // Java's spelling, which Weka parses (it does not read C's "inf").
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

std::string arff_quote(const std::string& s) {
  bool needs = s.empty() || s == "?";
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == '\'' || c == '"' ||
        c == '%' || c == '{' || c == '}' || c == '\\') {
      needs = true;
    }
  }
  if (!needs) return s;
  std::string out = "'";
  for (char c : s) {
    if (c == '\'' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "'";
}

}  // namespace faultbench::ml::internal
