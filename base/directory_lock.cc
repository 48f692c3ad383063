#include "base/directory_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "base/error.h"

namespace faultbench::base {

namespace {

// Opens and exclusively locks `path`, or returns -1 when another process holds it. The lock is
// taken on the file the path names once it is held: a holder that finishes unlinks its file,
// and a lock taken on that unlinked file would lock nothing.
int lock_file(const std::string& path) {
  for (;;) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw InputError(path + ": cannot create the lock file: " + std::strerror(errno));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      if (errno == EWOULDBLOCK) return -1;
      throw InputError(path + ": cannot lock: " + std::strerror(errno));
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

DirectoryLock::DirectoryLock(const std::string& dir, const std::string& what)
    : path_(dir + ".lock"), fd_(lock_file(path_)) {
  if (fd_ < 0) {
    throw InputError(dir + ": another faultbench " + what + " is writing it now (it holds " +
                     path_ + "); refusing to mix this " + what + "'s files with its");
  }
}

DirectoryLock::~DirectoryLock() {
  // Unlinked before it is released, so that no one locks a file about to go.
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace faultbench::base
