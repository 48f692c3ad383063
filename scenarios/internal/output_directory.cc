#include "scenarios/internal/output_directory.h"

#include <filesystem>
#include <system_error>

#include "base/error.h"
#include "base/replaceable_directory.h"

namespace faultbench::scenarios::internal {

namespace fs = std::filesystem;

OutputDirectory::OutputDirectory(std::string final_path)
    : final_(std::move(final_path)), staging_(final_ + ".partial") {
  std::error_code ec;
  const fs::path parent = fs::path(final_).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  lock_.emplace(final_, "run");
  base::check_replaceable_directory(final_, "run.json", "an earlier faultbench run");
  // With the lock held, a DIR.partial is no live run's: one killed before its end left it.
  removed_stale_partial_ = fs::exists(staging_, ec);
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throw base::InputError(staging_ + ": cannot create directory: " + ec.message());
}

OutputDirectory::~OutputDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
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
