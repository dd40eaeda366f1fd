#pragma once
// A gtest fixture with a fresh temporary folder per test (removed afterwards), for tests that
// write files: root_ is <tmp>/ldtrack_<prefix>_<pid>_<test name>.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace ldt::testing {

class TempDirTest : public ::testing::Test {
 protected:
  /// `prefix` names the suite in the folder name.
  explicit TempDirTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("ldtrack_" + prefix_ + "_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }
  /// root_/name as a string, for command lines.
  std::string Path(const std::string& name) const { return (root_ / name).string(); }
  std::filesystem::path root_;

 private:
  std::string prefix_;
};

}  // namespace ldt::testing
