#pragma once
// One writer per output directory: DIR.lock, beside DIR, holds an exclusive lock (flock) for as
// long as a DirectoryLock lives, so a second faultbench process writing into the same DIR is
// refused rather than mixed in. The lock dies with a killed process; the file it leaves is
// locked again by the next writer.

#include <string>

namespace faultbench::base {

class DirectoryLock {
 public:
  // Locks `dir` + ".lock" (creating it); throws base::InputError naming `dir` and `what` ("run",
  // "campaign") when another process holds it.
  DirectoryLock(const std::string& dir, const std::string& what);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace faultbench::base
