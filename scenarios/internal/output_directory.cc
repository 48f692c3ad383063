#include "scenarios/internal/output_directory.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "base/error.h"
#include "base/replaceable_directory.h"

namespace faultbench::scenarios::internal {

namespace fs = std::filesystem;

namespace {

// Opens and exclusively locks `path`, or returns -1 when another process holds it. The lock is
// taken on the file the path names once it is held: a holder that finishes unlinks its file,
// and a lock taken on that unlinked file would lock nothing.
int lock_file(const std::string& path) {
  for (;;) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw base::InputError(path + ": cannot create the lock file: " + std::strerror(errno));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      if (errno == EWOULDBLOCK) return -1;
      throw base::InputError(path + ": cannot lock: " + std::strerror(errno));
    }
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::stat(path.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      return fd;
    }
    ::close(fd);  // unlinked under us: lock the file that is there now
  }
}

}  // namespace

OutputDirectory::OutputDirectory(std::string final_path)
    : final_(std::move(final_path)), staging_(final_ + ".partial"), lock_path_(final_ + ".lock") {
  std::error_code ec;
  const fs::path parent = fs::path(final_).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  lock_fd_ = lock_file(lock_path_);
  if (lock_fd_ < 0) {
    throw base::InputError(final_ + ": another faultbench run is writing it now (it holds " +
                           lock_path_ + "); refusing to mix this run's files with its");
  }
  try {
    base::check_replaceable_directory(final_, "run.json", "an earlier faultbench run");
    // With the lock held, a DIR.partial is no live run's: one killed before its end left it.
    removed_stale_partial_ = fs::exists(staging_, ec);
    fs::remove_all(staging_, ec);
    fs::create_directories(staging_, ec);
    if (ec) throw base::InputError(staging_ + ": cannot create directory: " + ec.message());
  } catch (...) {
    ::unlink(lock_path_.c_str());
    ::close(lock_fd_);
    throw;
  }
}

OutputDirectory::~OutputDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  // Unlinked before it is released, so that no one locks a file about to go.
  ::unlink(lock_path_.c_str());
  ::close(lock_fd_);
}

void OutputDirectory::commit() {
  base::check_replaceable_directory(final_, "run.json", "an earlier faultbench run");
  std::error_code ec;
  fs::remove_all(final_, ec);
  fs::rename(staging_, final_, ec);
  if (ec)
    throw base::InputError(final_ + ": cannot move the finished run into place: " + ec.message());
  committed_ = true;
}

void write_whole_directory(const std::string& parent, const std::string& name,
                           const std::function<void(const std::string& staging)>& write) {
  const fs::path partial = fs::path(parent) / (name + ".partial"), done = fs::path(parent) / name;
  fs::remove_all(partial);
  fs::create_directories(partial);
  write(partial.string());
  fs::remove_all(done);
  fs::rename(partial, done);
}

}  // namespace faultbench::scenarios::internal
