#include "base/file_bytes.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "base/error.h"

namespace faultbench::base {

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string read_input_file(const std::string& path, const std::string& what,
                            std::uintmax_t max_bytes) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) throw InputError(path + ": cannot open " + what);
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError(path + ": cannot read " + what +
                     ": not a regular file (a directory, device or FIFO)");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw InputError(path + ": cannot open " + what);
  if (size > max_bytes) {
    throw InputError(path + ": cannot read " + what + ": " + std::to_string(size) +
                     " bytes, more than the " + std::to_string(max_bytes) + " it may hold");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what);
  // Read no more than the limit, should the file grow while it is read.
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(path + ": cannot read the " + what);
  return bytes;
}

void write_file_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  out.close();
  if (!out) throw InputError(path + ": cannot write the file");
}

}  // namespace faultbench::base
