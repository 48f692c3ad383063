#include "ml/internal/model_io.h"

#include <sstream>

#include "base/error.h"
#include "ml/internal/text.h"

namespace faultbench::ml::internal {

void ModelReader::fail(const std::string& what) const {
  throw base::InputError(source_ + ":" + std::to_string(line_) + ": " + what);
}

std::vector<std::string> ModelReader::next(const std::string& key) {
  std::string raw;
  if (!std::getline(in_, raw)) {
    ++line_;
    fail("the model ends early (expected '" + key + "')");
  }
  ++line_;
  std::istringstream words(raw);
  std::string first;
  words >> first;
  if (first != key) fail("expected '" + key + "', found '" + first + "'");
  std::vector<std::string> values;
  for (std::string w; words >> w;) values.push_back(w);
  return values;
}

std::vector<double> ModelReader::next_any(std::string* key) {
  std::string raw;
  ++line_;
  if (!std::getline(in_, raw)) fail("the model ends early");
  std::istringstream words(raw);
  words >> *key;
  std::vector<double> values;
  for (std::string w; words >> w;) {
    const auto v = w == "nan" ? std::optional<double>(kNan) : parse_number(w);
    if (!v) fail("'" + w + "' is not a number");
    values.push_back(*v);
  }
  return values;
}

std::vector<double> ModelReader::numbers(const std::string& key, long count) {
  const auto words = next(key);
  if (count >= 0 && words.size() != static_cast<std::size_t>(count)) {
    fail("'" + key + "' has " + std::to_string(words.size()) + " values, expected " +
         std::to_string(count));
  }
  std::vector<double> values;
  for (const auto& w : words) {
    const auto v = w == "nan" ? std::optional<double>(kNan) : parse_number(w);
    if (!v) fail("'" + w + "' is not a number");
    values.push_back(*v);
  }
  return values;
}

double ModelReader::number(const std::string& key) { return numbers(key, 1)[0]; }

std::size_t ModelReader::count(const std::string& key) {
  const double v = number(key);
  if (v < 0 || v != static_cast<double>(static_cast<std::size_t>(v)) || v > 1e9) {
    fail("'" + key + "' must be a count");
  }
  return static_cast<std::size_t>(v);
}

std::string model_line(const std::string& key, const std::vector<double>& values) {
  std::string line = key;
  for (double v : values) line += ' ' + (v != v ? std::string("nan") : format_number(v));
  return line;
}

}  // namespace faultbench::ml::internal
