#include "common/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.h"

namespace fs = std::filesystem;

TEST(AtomicFile, WritesThenReadsBackAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / "ldt_atomic_test";
  fs::remove_all(dir);
  ldt::WriteFileAtomic(dir / "a" / "b.txt", std::string("hello"));
  EXPECT_EQ(ldt::ReadFile(dir / "a" / "b.txt"), "hello");
  EXPECT_FALSE(fs::exists(ldt::TemporaryPathFor(dir / "a" / "b.txt")));
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingFileNamesThePath) {
  try {
    ldt::ReadFile("/nonexistent/ldt/file.txt");
    FAIL();
  } catch (const ldt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/ldt/file.txt"), std::string::npos);
  }
}

TEST(AtomicFile, RemovesLeftoverTemporaries) {
  const fs::path dir = fs::temp_directory_path() / "ldt_atomic_tmp_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "x");
  ldt::WriteFileAtomic(dir / "x" / "keep.txt", std::string("k"));
  ldt::WriteFileAtomic(dir / "x" / "gone.txt.tmp-123", std::string("g"));
  EXPECT_EQ(ldt::RemoveTemporaryFiles(dir), 1);
  EXPECT_TRUE(fs::exists(dir / "x" / "keep.txt"));
  fs::remove_all(dir);
}
