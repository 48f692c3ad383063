#pragma once
// Data sets written inline in a test, read as the ARFF and CSV readers read files.

#include <sstream>
#include <string>

#include "ml/arff.h"
#include "ml/csv.h"

namespace faultbench::ml::test_data {

inline Dataset arff_text(const std::string& text) {
  std::istringstream in(text);
  return parse_arff(in, "t.arff");
}

inline Dataset csv_text(const std::string& text) {
  std::istringstream in(text);
  return parse_csv(in, "t.csv");
}

}  // namespace faultbench::ml::test_data
