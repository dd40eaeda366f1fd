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

std::string ReadTextError(const fs::path& path, size_t max_line = ldt::kMaxTextLineBytes) {
  try {
    ldt::ReadTextFile(path, max_line);
  } catch (const ldt::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Issue 13: a folder is named as a folder; junk stops at its first block (a 1 GB all-NUL file was
// rejected only after 46 s and 7.5 GB)
TEST(AtomicFile, FolderAndJunkAreRefusedNamingTheFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / "ldt_text_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "adir.txt");
  EXPECT_EQ(ReadTextError(dir / "adir.txt"),
            (dir / "adir.txt").string() + ": is a folder, not a file");
  try {
    ldt::ReadFile(dir / "adir.txt");
    FAIL();
  } catch (const ldt::InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "adir.txt").string() + ": is a folder, not a file");
  }
  ldt::WriteFileAtomic(dir / "nul.txt", std::string("1,2\n3,4\n5") + std::string(3, '\0'));
  EXPECT_EQ(ReadTextError(dir / "nul.txt"),
            (dir / "nul.txt").string() + ":3: a NUL byte (offset 9): not a text file");
  ldt::WriteFileAtomic(dir / "long.txt", std::string("ok\n") + std::string(100, 'x'));
  EXPECT_EQ(ReadTextError(dir / "long.txt", 50),
            (dir / "long.txt").string() + ":2: line longer than 50 bytes: not a text file of rows");
  EXPECT_EQ(ldt::ReadTextFile(dir / "long.txt"), std::string("ok\n") + std::string(100, 'x'));
  fs::remove_all(dir);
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
