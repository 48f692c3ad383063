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

// `command` is given to the shell as it is; stderr is merged into the output.
inline CliResult run_command(const std::string& command) {
  const std::string cmd = command + " 2>&1";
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

// The built faultbench with `args`, as a user's shell runs it.
inline CliResult run_faultbench(const std::string& args) {
  return run_command(std::string(FAULTBENCH_BINARY) + " " + args);
}

}  // namespace cli_tests
