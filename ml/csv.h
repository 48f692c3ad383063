#pragma once
// CSV with a header line, as Weka's CSVLoader reads it: a column whose every present value is a
// number is numeric, any other column nominal with its values in order of first appearance;
// `?` or an empty cell is missing. The class is the last column.

#include <iosfwd>
#include <string>

#include "ml/dataset.h"

namespace faultbench::ml {

// Reads a CSV file. Throws base::InputError naming the file and line (short or long row, ...).
Dataset read_csv(const std::string& path);

// Parses CSV text; `source` names it in error messages.
Dataset parse_csv(std::istream& in, const std::string& source);

// Reads ARFF or CSV by the file's extension (.arff, .csv).
Dataset read_dataset(const std::string& path);

}  // namespace faultbench::ml
