#pragma once
// Scratch files for a test process: every path lies under one folder, TempDir()/faultbench_<pid>,
// removed when the process ends normally, so that test runs do not pile files up in /tmp. Two
// test processes never share a path (ctest runs them side by side).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace test_scratch {

// The process's scratch folder, created on first use and removed at exit.
inline const std::filesystem::path& scratch_root() {
  struct Root {
    std::filesystem::path path =
        std::filesystem::path(::testing::TempDir()) / ("faultbench_" + std::to_string(::getpid()));
    Root() { std::filesystem::create_directories(path); }
    ~Root() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Root root;
  return root.path;
}

// scratch_root()/name as a string: a file or folder for the test to make.
inline std::string scratch_path(const std::string& name) {
  return (scratch_root() / name).string();
}

}  // namespace test_scratch
