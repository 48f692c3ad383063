#include "diagnosis/internal/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "base/error.h"

namespace faultbench::diagnosis::internal {

namespace {

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(std::max<std::chrono::milliseconds::rep>(left.count(), 0));
}

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

ChildProcess::ChildProcess(const std::string& command) {
  int to_child[2], from_child[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, to_child) != 0 ||
      ::pipe2(from_child, O_CLOEXEC) != 0) {
    throw base::InputError("diagnoser command '" + command +
                           "': cannot connect to it: " + std::strerror(errno));
  }
  pid_ = ::fork();
  if (pid_ < 0) {
    throw base::InputError("diagnoser command '" + command +
                           "': cannot start it: " + std::strerror(errno));
  }
  if (pid_ == 0) {
    // The child: a process group of its own (so that a kill reaches what the shell starts),
    // its stdin the socket's far end, its stdout the pipe, then the shell.
    ::setpgid(0, 0);
    ::dup2(to_child[1], STDIN_FILENO);
    ::dup2(from_child[1], STDOUT_FILENO);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(to_child[1]);
  ::close(from_child[1]);
  stdin_fd_ = to_child[0];
  stdout_fd_ = from_child[0];
  ::fcntl(stdin_fd_, F_SETFL, ::fcntl(stdin_fd_, F_GETFL) | O_NONBLOCK);
  ::fcntl(stdout_fd_, F_SETFL, ::fcntl(stdout_fd_, F_GETFL) | O_NONBLOCK);
}

ChildProcess::~ChildProcess() {
  close_fd(stdin_fd_);
  reap(std::chrono::milliseconds(1000));
  if (!wait_status_) kill();
  close_fd(stdout_fd_);
}

ChildProcess::Io ChildProcess::write(const std::string& data, std::chrono::milliseconds timeout) {
  if (stdin_fd_ < 0) return Io::kClosed;
  const Clock::time_point deadline = Clock::now() + timeout;
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(stdin_fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{stdin_fd_, POLLOUT, 0};
      const int left = remaining_ms(deadline);
      if (left == 0 || ::poll(&p, 1, left) == 0) return Io::kTimeout;
      continue;
    }
    return Io::kClosed;  // EPIPE, ECONNRESET: it closed its stdin or ended
  }
  return Io::kOk;
}

ChildProcess::Io ChildProcess::read_line(std::string& line, std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    const std::size_t newline = pending_.find('\n');
    if (newline != std::string::npos) {
      line = pending_.substr(0, newline);
      pending_.erase(0, newline + 1);
      return Io::kOk;
    }
    if (stdout_fd_ < 0) return Io::kClosed;
    char buffer[65536];
    const ssize_t n = ::read(stdout_fd_, buffer, sizeof buffer);
    if (n > 0) {
      pending_.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) {
      close_fd(stdout_fd_);
      return Io::kClosed;
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) {
      close_fd(stdout_fd_);
      return Io::kClosed;
    }
    pollfd p{stdout_fd_, POLLIN, 0};
    const int left = remaining_ms(deadline);
    if (left == 0 || ::poll(&p, 1, left) == 0) return Io::kTimeout;
  }
}

void ChildProcess::kill() {
  if (pid_ > 0 && !wait_status_) {
    ::kill(-pid_, SIGKILL);  // the group: the shell and whatever it started
    int status = 0;
    if (::waitpid(pid_, &status, 0) == pid_) wait_status_ = status;
  }
  close_fd(stdin_fd_);
}

void ChildProcess::reap(std::chrono::milliseconds timeout) {
  if (pid_ <= 0 || wait_status_) return;
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    int status = 0;
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done == pid_) {
      wait_status_ = status;
      return;
    }
    if (done < 0 || Clock::now() >= deadline) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string ChildProcess::end_status() {
  reap(std::chrono::milliseconds(500));
  if (!wait_status_) return {};
  const int s = *wait_status_;
  if (WIFEXITED(s)) return "exit status " + std::to_string(WEXITSTATUS(s));
  if (WIFSIGNALED(s)) return "killed by signal " + std::to_string(WTERMSIG(s));
  return "ended";
}

}  // namespace faultbench::diagnosis::internal
