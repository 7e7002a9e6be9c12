// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/common/scratch.h"

namespace telltale::io {
namespace {

TEST(AtomicFile, WritesAndReplacesWithoutLeavingTemporaries) {
  const auto dir = tests::scratch_dir("w");
  const auto f = dir / "a.txt";
  write_file_atomic(f, "first");
  write_file_atomic(f, "second, longer");
  EXPECT_EQ(read_file(f), "second, longer");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1) << "a temporary file was left behind";
}

TEST(AtomicFile, MissingDirectoryFailsWithThePath) {
  const auto dir = tests::scratch_dir("m");
  try {
    write_file_atomic(dir / "no" / "such" / "x.txt", "x");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such"), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, UnwritableDirectoryIsDetectedUpFront) {
  if (::geteuid() == 0) GTEST_SKIP() << "root can write into a read-only directory";
  const auto dir = tests::scratch_dir("ro");
  std::filesystem::permissions(dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  EXPECT_THROW(ensure_writable_directory(dir), IoError);
  EXPECT_THROW(ensure_writable_directory(dir / "sub"), IoError);
  std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
  EXPECT_NO_THROW(ensure_writable_directory(dir / "sub"));
}

TEST(AtomicFile, RegularFileAsOutputDirectoryIsRefused) {
  const auto dir = tests::scratch_dir("f");
  write_file_atomic(dir / "file", "x");
  EXPECT_THROW(ensure_writable_directory(dir / "file"), IoError);
}

}  // namespace
}  // namespace telltale::io

namespace telltale::io {
namespace {
// Works as root too: a directory cannot be created below a regular file.
TEST(AtomicFile, DirectoryBelowARegularFileIsRefused) {
  const auto dir = tests::scratch_dir("p");
  write_file_atomic(dir / "file", "x");
  try {
    ensure_writable_directory(dir / "file" / "out");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("file/out"), std::string::npos) << e.what();
  }
}
}  // namespace
}  // namespace telltale::io
