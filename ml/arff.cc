#include "ml/arff.h"

#include <cctype>
#include <fstream>
#include <ostream>
#include <sstream>

#include "base/error.h"
#include "ml/internal/date_format.h"
#include "ml/internal/text.h"

namespace faultbench::ml {

using internal::lower;
using internal::Token;
using internal::trim;

namespace {

// Cuts a `%` comment that starts outside quotes.
std::string_view strip_comment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == '\\') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '%') {
      return line.substr(0, i);
    }
  }
  return line;
}

// Reads a name (quoted or up to a blank) from the front of `rest`, which it advances.
std::string read_name(std::string_view* rest, const std::string& source, int line) {
  std::string_view s = trim(*rest);
  if (s.empty()) internal::throw_line_error(source, line, "a name is missing");
  std::string name;
  if (s.front() == '\'' || s.front() == '"') {
    const char quote = s.front();
    std::size_t i = 1;
    bool closed = false;
    while (i < s.size()) {
      const char c = s[i++];
      if (c == '\\' && i < s.size()) {
        name += s[i++];
      } else if (c == quote) {
        closed = true;
        break;
      } else {
        name += c;
      }
    }
    if (!closed) internal::throw_line_error(source, line, "unterminated quote in a name");
    *rest = s.substr(i);
  } else {
    std::size_t i = 0;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i])) && s[i] != '{') ++i;
    name = std::string(s.substr(0, i));
    *rest = s.substr(i);
  }
  return name;
}

Attribute parse_attribute(std::string_view rest, const std::string& source, int line) {
  Attribute att;
  att.name = read_name(&rest, source, line);
  std::string_view type = trim(rest);
  if (type.empty())
    internal::throw_line_error(source, line, "attribute '" + att.name + "' has no type");
  if (type.front() == '{') {
    if (type.back() != '}')
      internal::throw_line_error(source, line, "nominal values of '" + att.name + "' lack a '}'");
    std::string error;
    const auto cells = internal::split_cells(type.substr(1, type.size() - 2), ',', &error);
    if (!cells)
      internal::throw_line_error(source, line, error + " in the values of '" + att.name + "'");
    att.type = AttributeType::kNominal;
    for (const Token& t : *cells) {
      if (t.text.empty() && !t.quoted) continue;  // `{}` or a trailing comma
      if (att.index_of(t.text)) {
        internal::throw_line_error(
            source, line, "nominal value '" + t.text + "' of '" + att.name + "' is repeated");
      }
      att.values.push_back(t.text);
    }
    return att;
  }
  std::size_t word_end = 0;
  while (word_end < type.size() && !std::isspace(static_cast<unsigned char>(type[word_end]))) {
    ++word_end;
  }
  const std::string word = lower(type.substr(0, word_end));
  const std::string_view tail = trim(type.substr(word_end));
  if (word == "numeric" || word == "real" || word == "integer") {
    att.type = AttributeType::kNumeric;
  } else if (word == "string") {
    att.type = AttributeType::kString;
  } else if (word == "date") {
    att.type = AttributeType::kDate;
    std::string format(tail);
    if (!format.empty() && (format.front() == '\'' || format.front() == '"')) {
      std::string_view t = tail;
      format = read_name(&t, source, line);
    }
    att.date_format = format.empty() ? std::string(internal::kDefaultDateFormat) : format;
    if (!internal::is_supported_date_format(att.date_format)) {
      internal::throw_line_error(source, line,
                                 "date format '" + att.date_format + "' of '" + att.name +
                                     "' uses letters other than y M d H m s S");
    }
    return att;
  } else if (word == "relational") {
    internal::throw_line_error(source, line,
                               "relational attributes ('" + att.name + "') are not supported");
  } else {
    internal::throw_line_error(
        source, line, "unknown type '" + std::string(type) + "' of attribute '" + att.name + "'");
  }
  if (!tail.empty())
    internal::throw_line_error(source, line, "text after the type of '" + att.name + "'");
  return att;
}

double parse_value(Attribute& att, const Token& token, const std::string& source, int line,
                   std::size_t column) {
  if (!token.quoted && token.text == "?") return kMissing;
  const std::string where = "column " + std::to_string(column + 1) + " ('" + att.name + "')";
  switch (att.type) {
    case AttributeType::kNumeric: {
      const auto v = internal::parse_number(token.text);
      if (!v)
        internal::throw_line_error(source, line, where + ": '" + token.text + "' is not a number");
      return *v;
    }
    case AttributeType::kNominal: {
      const auto i = att.index_of(token.text);
      if (!i)
        internal::throw_line_error(
            source, line, where + ": '" + token.text + "' is not one of its nominal values");
      return static_cast<double>(*i);
    }
    case AttributeType::kString: {
      if (const auto i = att.index_of(token.text)) return static_cast<double>(*i);
      att.values.push_back(token.text);
      return static_cast<double>(att.values.size() - 1);
    }
    case AttributeType::kDate: {
      const auto v = internal::parse_date(token.text, att.date_format);
      if (!v) {
        internal::throw_line_error(
            source, line,
            where + ": '" + token.text + "' is not a date of format '" + att.date_format + "'");
      }
      return *v;
    }
  }
  return kMissing;
}

// The instance weight of a row's last cell, `{w}`.
double parse_weight(std::string_view cell, const std::string& source, int line) {
  const std::string w(cell.substr(1, cell.size() - 2));
  const auto v = internal::parse_number(w);
  if (!v || *v < 0)
    internal::throw_line_error(source, line, "instance weight '" + w + "' is not a number >= 0");
  return *v;
}

// Weka's sparse row: `{index value, index value, ...}`, indexes from 0 in increasing order, every
// attribute left out 0 (a nominal attribute's first value), then optionally `,{weight}`.
std::vector<double> parse_sparse_row(Dataset& data, std::string_view text,
                                     const std::string& source, int line, double* weight) {
  const std::size_t n = data.attributes.size();
  std::vector<double> row(n, 0.0);
  std::vector<bool> given(n, false);
  std::size_t i = 1;
  const auto skip_spaces = [&] {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
  };
  long long previous = -1;
  skip_spaces();
  bool closed = i < text.size() && text[i] == '}';
  if (closed) ++i;  // `{}`: every value 0
  while (!closed) {
    skip_spaces();
    const std::size_t start = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == start || i - start > 9) {
      internal::throw_line_error(source, line,
                                 "sparse row: expected an attribute index (from 0) at character " +
                                     std::to_string(start + 1));
    }
    const long long index = std::stoll(std::string(text.substr(start, i - start)));
    if (index >= static_cast<long long>(n)) {
      internal::throw_line_error(source, line,
                                 "sparse row: attribute index " + std::to_string(index) +
                                     " is out of range (0 to " + std::to_string(n - 1) + ")");
    }
    if (index <= previous) {
      internal::throw_line_error(source, line,
                                 "sparse row: attribute index " + std::to_string(index) +
                                     " after " + std::to_string(previous) +
                                     "; indexes must increase");
    }
    previous = index;
    skip_spaces();
    // The value: quoted (ARFF escapes) or up to the next comma or closing brace.
    const std::size_t value_start = i;
    if (i < text.size() && (text[i] == '\'' || text[i] == '"')) {
      const char quote = text[i++];
      while (i < text.size() && text[i] != quote) i += text[i] == '\\' ? 2 : 1;
      if (i >= text.size())
        internal::throw_line_error(source, line, "sparse row: unterminated quote");
      ++i;
    } else {
      while (i < text.size() && text[i] != ',' && text[i] != '}') ++i;
    }
    std::string error;
    const auto cell = internal::split_cells(text.substr(value_start, i - value_start), ',', &error);
    if (!cell || cell->size() != 1 || (cell->front().text.empty() && !cell->front().quoted)) {
      internal::throw_line_error(source, line,
                                 "sparse row: attribute index " + std::to_string(index) +
                                     (error.empty() ? " has no value" : ": " + error));
    }
    const auto a = static_cast<std::size_t>(index);
    row[a] = parse_value(data.attributes[a], cell->front(), source, line, a);
    given[a] = true;
    skip_spaces();
    if (i >= text.size()) internal::throw_line_error(source, line, "sparse row: no closing '}'");
    closed = text[i] == '}';
    ++i;
  }
  for (std::size_t a = 0; a < n; ++a) {
    const Attribute& att = data.attributes[a];
    if (!given[a] && att.type == AttributeType::kString && att.values.empty()) {
      internal::throw_line_error(source, line,
                                 "sparse row: string attribute '" + att.name +
                                     "' is left out (value 0) before any of its values was given");
    }
  }
  const std::string_view rest = trim(text.substr(std::min(i, text.size())));
  *weight = 1.0;
  if (!rest.empty()) {
    const std::string_view cell = trim(rest.substr(1));
    if (rest.front() != ',' || cell.size() < 2 || cell.front() != '{' || cell.back() != '}') {
      internal::throw_line_error(
          source, line, "sparse row: after its closing '}' only an instance weight ({w}) may come");
    }
    *weight = parse_weight(cell, source, line);
  }
  return row;
}

}  // namespace

Dataset parse_arff(std::istream& in, const std::string& source) {
  Dataset data;
  bool have_relation = false;
  bool in_data = false;
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string_view text = trim(strip_comment(raw));
    if (text.empty()) continue;
    if (!in_data) {
      if (text.front() != '@')
        internal::throw_line_error(source, line, "expected @relation, @attribute or @data");
      std::size_t k = 1;
      while (k < text.size() && std::isalpha(static_cast<unsigned char>(text[k]))) ++k;
      const std::string keyword = lower(text.substr(0, k));
      std::string_view rest = text.substr(k);
      if (keyword == "@relation") {
        if (have_relation) internal::throw_line_error(source, line, "a second @relation");
        data.relation = read_name(&rest, source, line);
        have_relation = true;
      } else if (keyword == "@attribute") {
        if (!have_relation) internal::throw_line_error(source, line, "@attribute before @relation");
        Attribute att = parse_attribute(rest, source, line);
        for (const Attribute& other : data.attributes) {
          if (other.name == att.name)
            internal::throw_line_error(source, line, "attribute '" + att.name + "' repeated");
        }
        data.attributes.push_back(std::move(att));
      } else if (keyword == "@data") {
        if (data.attributes.empty())
          internal::throw_line_error(source, line, "@data before any @attribute");
        in_data = true;
      } else {
        internal::throw_line_error(source, line, "unknown keyword '" + keyword + "'");
      }
      continue;
    }
    if (text.front() == '{') {
      double weight = 1.0;
      std::vector<double> row = parse_sparse_row(data, text, source, line, &weight);
      data.add_row(std::move(row), weight);
      continue;
    }
    std::string error;
    auto cells = internal::split_cells(text, ',', &error);
    if (!cells) internal::throw_line_error(source, line, error);
    double weight = 1.0;
    const std::size_t n = data.attributes.size();
    if (cells->size() == n + 1 && !cells->back().quoted && cells->back().text.size() >= 2 &&
        cells->back().text.front() == '{' && cells->back().text.back() == '}') {
      weight = parse_weight(cells->back().text, source, line);
      cells->pop_back();
    }
    if (cells->size() != n) {
      internal::throw_line_error(
          source, line, std::to_string(cells->size()) + " values, expected " + std::to_string(n));
    }
    std::vector<double> row(n);
    for (std::size_t a = 0; a < n; ++a) {
      row[a] = parse_value(data.attributes[a], (*cells)[a], source, line, a);
    }
    data.add_row(std::move(row), weight);
  }
  if (!in_data) internal::throw_line_error(source, line, "no @data section");
  data.class_index = data.attributes.size() - 1;
  return data;
}

Dataset read_arff(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw base::InputError(path + ": cannot open the ARFF file");
  return parse_arff(in, path);
}

void write_arff(const Dataset& data, std::ostream& out) {
  using internal::arff_quote;
  out << "@relation " << arff_quote(data.relation.empty() ? "data" : data.relation) << "\n\n";
  for (const Attribute& att : data.attributes) {
    out << "@attribute " << arff_quote(att.name) << ' ';
    switch (att.type) {
      case AttributeType::kNumeric:
        out << "numeric";
        break;
      case AttributeType::kString:
        out << "string";
        break;
      case AttributeType::kDate:
        out << "date " << arff_quote(att.date_format);
        break;
      case AttributeType::kNominal: {
        out << '{';
        for (std::size_t i = 0; i < att.values.size(); ++i) {
          out << (i ? "," : "") << arff_quote(att.values[i]);
        }
        out << '}';
        break;
      }
    }
    out << '\n';
  }
  out << "\n@data\n";
  for (std::size_t r = 0; r < data.rows.size(); ++r) {
    for (std::size_t a = 0; a < data.attributes.size(); ++a) {
      const Attribute& att = data.attributes[a];
      const double v = data.rows[r][a];
      if (a) out << ',';
      if (is_missing(v)) {
        out << '?';
      } else if (att.type == AttributeType::kNumeric) {
        out << internal::format_number(v);
      } else if (att.type == AttributeType::kDate) {
        out << arff_quote(internal::format_date(v, att.date_format));
      } else {
        const std::string& s = att.values[static_cast<std::size_t>(v)];
        out << (att.type == AttributeType::kString && s.empty() ? "''" : arff_quote(s));
      }
    }
    if (data.weights[r] != 1.0) out << ",{" << internal::format_number(data.weights[r]) << '}';
    out << '\n';
  }
}

void write_arff(const Dataset& data, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw base::InputError(path + ": cannot write the ARFF file");
  write_arff(data, out);
  if (!out) throw base::InputError(path + ": writing the ARFF file failed");
}

}  // namespace faultbench::ml
