// An ARFF or CSV data set (ml/data/glass.arff, a model's datasets/*.csv): the first byte picks
// the format, the rest is the file.

#include <sstream>

#include "ml/arff.h"
#include "ml/csv.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  faultbench::fuzz::refused_or_done([&] {
    std::istringstream in(faultbench::fuzz::as_text(data + 1, size - 1));
    if (data[0] % 2 == 0) {
      faultbench::ml::parse_arff(in, "fuzz.arff");
    } else {
      faultbench::ml::parse_csv(in, "fuzz.csv");
    }
  });
  return 0;
}
