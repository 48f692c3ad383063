#pragma once
// The rule every output directory of the bench keeps: a directory is replaced only when it is
// absent, empty, or an earlier output of the same kind (it holds that kind's marker file), so a
// mistyped --out never deletes a user's files.

#include <filesystem>
#include <string>

namespace faultbench::base {

// Throws base::InputError naming dir when it exists and is not a directory, or holds files but
// no `marker` ("<dir>: exists and is not <what> (no <marker>); refusing to replace it").
void check_replaceable_directory(const std::filesystem::path& dir, const std::string& marker,
                                 const std::string& what);

}  // namespace faultbench::base
