#pragma once
// Runs the faultbench binary built with the tests, as a user's shell would, for the CLI tests.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace cli_tests {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// `args` is given to the shell as it is; stderr is merged into the output.
inline CliResult run_faultbench(const std::string& args) {
  const std::string cmd = std::string(FAULTBENCH_BINARY) + " " + args + " 2>&1";
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace cli_tests
