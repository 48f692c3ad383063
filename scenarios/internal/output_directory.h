#pragma once
// A run's output directory, written whole or not at all: files go to DIR.partial, which
// replaces DIR on commit() and is removed if the run fails before that.

#include <functional>
#include <string>

namespace faultbench::scenarios::internal {

class OutputDirectory {
 public:
  // Checks that DIR can be replaced (absent, empty, or an earlier run's directory with a
  // run.json) and creates DIR.partial; throws base::InputError otherwise.
  explicit OutputDirectory(std::string final_path);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  const std::string& staging_path() const { return staging_; }
  // Replaces DIR with the staged directory.
  void commit();

 private:
  std::string final_;
  std::string staging_;
  bool committed_ = false;
};

// Fills PARENT/NAME whole or not at all: `write` fills PARENT/NAME.partial (made empty first),
// which then replaces PARENT/NAME. An exception from `write` leaves NAME as it was.
void write_whole_directory(const std::string& parent, const std::string& name,
                           const std::function<void(const std::string& staging)>& write);

}  // namespace faultbench::scenarios::internal
