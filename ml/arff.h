#pragma once
// Weka's ARFF format: reading (numeric, nominal, string and date attributes, `?` missing values,
// quoted names, `%` comments, `{w}` instance weights, Weka's sparse rows `{index value, ...}`)
// and writing, so that every data set the bench makes opens in Weka unchanged.

#include <iosfwd>
#include <string>

#include "ml/dataset.h"

namespace faultbench::ml {

// Reads an ARFF file; the class is the last attribute. Throws base::InputError naming the file
// and line of the first fault (short row, unknown nominal value, non-number, a sparse row's
// index out of order, ...).
Dataset read_arff(const std::string& path);

// Parses ARFF text; `source` names it in error messages (a file name, or "<string>").
Dataset parse_arff(std::istream& in, const std::string& source);

// Writes the data set as ARFF (weights other than 1 as `{w}`). Throws base::InputError when the
// file cannot be written.
void write_arff(const Dataset& data, const std::string& path);

// Writes the data set as ARFF text to a stream.
void write_arff(const Dataset& data, std::ostream& out);

}  // namespace faultbench::ml
