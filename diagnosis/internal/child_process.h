#pragma once
// A command run by /bin/sh as a child process, its stdin and stdout connected to this one: what
// an external diagnoser is run as. Writes and reads wait at most a deadline, so a child that
// stops reading or answering never stalls the caller; a child that dies is seen as the end of
// its stdout and its exit status, never as SIGPIPE.

#include <chrono>
#include <optional>
#include <string>

namespace faultbench::diagnosis::internal {

class ChildProcess {
 public:
  // Starts `command`; its stderr is this process's. Throws base::InputError when it cannot.
  explicit ChildProcess(const std::string& command);
  // Closes its stdin, gives it a second to end, then kills it.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  enum class Io { kOk, kTimeout, kClosed };

  // Writes all of `data` to its stdin unless `timeout` passes first or it closed its stdin.
  Io write(const std::string& data, std::chrono::milliseconds timeout);
  // The next line of its stdout, without the newline, unless `timeout` passes first or it
  // closed its stdout (ended).
  Io read_line(std::string& line, std::chrono::milliseconds timeout);
  // Kills it and every process it started (SIGKILL to its process group) and reaps it.
  void kill();
  // How it ended once its stdout closed: "exit status 1", "killed by signal 11" (waits for it a
  // moment); empty while it runs.
  std::string end_status();

 private:
  void reap(std::chrono::milliseconds timeout);

  int pid_ = -1;
  int stdin_fd_ = -1;    // a socket: sending to a closed peer fails, it raises no SIGPIPE
  int stdout_fd_ = -1;   // a pipe
  std::string pending_;  // read but not yet returned: the start of the next line
  std::optional<int> wait_status_;
};

}  // namespace faultbench::diagnosis::internal
