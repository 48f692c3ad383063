#pragma once
// Model files: text lines `key value value ...`, read back with the file and line named in any
// error. Doubles are written in their shortest round-trip form, so a loaded model predicts
// bit-identically.

#include <istream>
#include <string>
#include <vector>

namespace faultbench::ml::internal {

// Reads `key values...` lines of a model file.
class ModelReader {
 public:
  ModelReader(std::istream& in, std::string source, int line)
      : in_(in), source_(std::move(source)), line_(line) {}

  // The values of the next line, which must start with `key`.
  std::vector<std::string> next(const std::string& key);
  // The next line's key and values as doubles, whatever the key.
  std::vector<double> next_any(std::string* key);
  // The next line's values as doubles (its key must be `key`), `count` of them unless -1.
  std::vector<double> numbers(const std::string& key, long count = -1);
  // The next line's single value as a double / non-negative integer.
  double number(const std::string& key);
  std::size_t count(const std::string& key);
  // Throws base::InputError naming the file and the current line.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::istream& in_;
  std::string source_;
  int line_;
};

// Writes `key v1 v2 ...` with doubles in shortest round-trip form.
std::string model_line(const std::string& key, const std::vector<double>& values);

}  // namespace faultbench::ml::internal
