#include "base/file_bytes.h"

#include <fstream>
#include <sstream>

#include "base/error.h"

namespace faultbench::base {

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  out.close();
  if (!out) throw InputError(path + ": cannot write the file");
}

}  // namespace faultbench::base
