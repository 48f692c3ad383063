#include "ml/csv.h"

#include <fstream>

#include "base/error.h"
#include "ml/arff.h"
#include "ml/internal/text.h"

namespace faultbench::ml {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && internal::lower(s.substr(s.size() - suffix.size())) == suffix;
}

}  // namespace

Dataset parse_csv(std::istream& in, const std::string& source) {
  Dataset data;
  data.relation = source;
  std::vector<std::vector<internal::Token>> cells;
  std::vector<int> lines;
  std::string raw;
  int line = 0;
  bool have_header = false;
  while (std::getline(in, raw)) {
    ++line;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (internal::trim(raw).empty()) continue;
    std::string error;
    auto row = internal::split_cells(raw, ',', &error, internal::Quoting::kCsv);
    if (!row) internal::throw_line_error(source, line, error);
    if (!have_header) {
      for (const auto& t : *row) {
        if (t.text.empty())
          internal::throw_line_error(source, line, "an empty column name in the header");
        for (const Attribute& a : data.attributes) {
          if (a.name == t.text)
            internal::throw_line_error(source, line, "column '" + t.text + "' repeated");
        }
        data.attributes.push_back(Attribute{t.text, AttributeType::kNumeric, {}, {}});
      }
      have_header = true;
      continue;
    }
    if (row->size() != data.attributes.size()) {
      internal::throw_line_error(source, line,
                                 std::to_string(row->size()) + " values, expected " +
                                     std::to_string(data.attributes.size()));
    }
    cells.push_back(std::move(*row));
    lines.push_back(line);
  }
  if (!have_header) internal::throw_line_error(source, line, "no header line");
  const auto missing = [](const internal::Token& t) {
    return !t.quoted && (t.text.empty() || t.text == "?");
  };
  // A column is numeric when every present cell is a number.
  for (std::size_t a = 0; a < data.attributes.size(); ++a) {
    bool numeric = true;
    for (const auto& row : cells) {
      if (!missing(row[a]) && !internal::parse_number(row[a].text)) numeric = false;
    }
    data.attributes[a].type = numeric ? AttributeType::kNumeric : AttributeType::kNominal;
  }
  for (std::size_t r = 0; r < cells.size(); ++r) {
    std::vector<double> row(data.attributes.size());
    for (std::size_t a = 0; a < data.attributes.size(); ++a) {
      const internal::Token& t = cells[r][a];
      Attribute& att = data.attributes[a];
      if (missing(t)) {
        row[a] = kMissing;
      } else if (att.type == AttributeType::kNumeric) {
        row[a] = *internal::parse_number(t.text);
      } else {
        auto index = att.index_of(t.text);
        if (!index) {
          att.values.push_back(t.text);
          index = att.values.size() - 1;
        }
        row[a] = static_cast<double>(*index);
      }
    }
    data.add_row(std::move(row));
  }
  if (data.attributes.empty()) internal::throw_line_error(source, line, "no columns");
  data.class_index = data.attributes.size() - 1;
  return data;
}

Dataset read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw base::InputError(path + ": cannot open the CSV file");
  return parse_csv(in, path);
}

Dataset read_dataset(const std::string& path) {
  if (ends_with(path, ".arff")) return read_arff(path);
  if (ends_with(path, ".csv")) return read_csv(path);
  throw base::InputError(path + ": unknown data set format (expected .arff or .csv)");
}

}  // namespace faultbench::ml
