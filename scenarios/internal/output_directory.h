#pragma once
// A run's output directory, written whole or not at all: files go to DIR.partial, which
// replaces DIR on commit() and is removed if the run fails before that. One writer at a time:
// DIR.lock holds an exclusive lock (flock) for the directory's life, so a second run into the
// same DIR is refused rather than mixed in, and the lock dies with a killed process.

#include <functional>
#include <optional>
#include <string>

#include "base/directory_lock.h"

namespace faultbench::scenarios::internal {

class OutputDirectory {
 public:
  // Takes DIR.lock, checks that DIR can be replaced (absent, empty, or an earlier run's
  // directory with a run.json) and creates DIR.partial, removing one that a run killed before
  // its end left; throws base::InputError when another process holds the lock, or otherwise.
  explicit OutputDirectory(std::string final_path);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  const std::string& staging_path() const { return staging_; }
  // Whether a DIR.partial that a run killed before its end left was found (and removed).
  bool removed_stale_partial() const { return removed_stale_partial_; }
  // Replaces DIR with the staged directory.
  void commit();

 private:
  std::string final_;
  std::string staging_;
  std::optional<base::DirectoryLock> lock_;  // taken first; the constructor throws without it
  bool committed_ = false;
  bool removed_stale_partial_ = false;
};

// Fills PARENT/NAME whole or not at all: `write` fills PARENT/NAME.partial (made empty first),
// which then replaces PARENT/NAME. An exception from `write` leaves NAME as it was.
void write_whole_directory(const std::string& parent, const std::string& name,
                           const std::function<void(const std::string& staging)>& write);

}  // namespace faultbench::scenarios::internal
