#pragma once
// Bad external input (files, command line): an exception whose message names the file, the
// line and the key or link at fault. The command line turns it into one line and exit code 2.

#include <stdexcept>
#include <string>

namespace faultbench::base {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace faultbench::base
