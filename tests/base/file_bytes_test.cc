// Input files that a person writes are read only when they are what they claim: a regular file
// of bounded size. A device would be read without end and a FIFO would block for ever.

#include "base/file_bytes.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "base/error.h"

namespace faultbench::base {
namespace {

namespace fs = std::filesystem;

class ReadInputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("faultbench_input_file_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The message of the InputError, or "" when the file is read.
  static std::string refusal(const std::string& path, std::uintmax_t max_bytes = 1024) {
    try {
      read_input_file(path, "scenario file", max_bytes);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(ReadInputFile, ReadsARegularFileWhole) {
  const std::string path = (dir_ / "s.yaml").string();
  write_file_bytes(path, std::string("name: x\n\0binary tail", 20));
  EXPECT_EQ(read_input_file(path, "scenario file"), std::string("name: x\n\0binary tail", 20));
  // A symbolic link to a regular file is that file.
  fs::create_symlink(path, dir_ / "link.yaml");
  EXPECT_EQ(refusal((dir_ / "link.yaml").string()), "");
}

TEST_F(ReadInputFile, RefusesADeviceAFifoAndADirectoryWithoutReadingThem) {
  const std::string not_regular =
      ": cannot read scenario file: not a regular file (a directory, device or FIFO)";
  EXPECT_EQ(refusal("/dev/zero"), "/dev/zero" + not_regular);
  const std::string fifo = (dir_ / "pipe.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(refusal(fifo), fifo + not_regular);
  EXPECT_EQ(refusal(dir_.string()), dir_.string() + not_regular);
}

TEST_F(ReadInputFile, RefusesAFileOverTheLimitAndOneThatIsNotThere) {
  const std::string path = (dir_ / "big.yaml").string();
  write_file_bytes(path, std::string(1025, 'x'));
  EXPECT_EQ(refusal(path),
            path + ": cannot read scenario file: 1025 bytes, more than the 1024 it may hold");
  write_file_bytes(path, std::string(1024, 'x'));
  EXPECT_EQ(refusal(path), "");
  EXPECT_EQ(refusal((dir_ / "absent.yaml").string()),
            (dir_ / "absent.yaml").string() + ": cannot open scenario file");
}

}  // namespace
}  // namespace faultbench::base
