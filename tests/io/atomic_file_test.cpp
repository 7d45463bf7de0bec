#include "atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "io_test_support.hpp"

namespace unjam {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  const std::vector<std::uint8_t> b = read_file_bytes(p);
  return std::string(b.begin(), b.end());
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// Whether this process can create a file in `dir` (root can despite the permission bits).
bool can_create_in(const fs::path& dir) {
  const fs::path probe = dir / "probe";
  std::ofstream out(probe);
  const bool ok = out.good();
  out.close();
  std::error_code ignored;
  fs::remove(probe, ignored);
  return ok;
}

TEST(AtomicFile, WritesThenReplacesLeavingNoTemporary) {
  const test::ScratchDir dir("atomic_replace");
  write_file_atomically(dir / "a.txt", std::string_view("first"));
  EXPECT_EQ(read_text(dir / "a.txt"), "first");
  write_file_atomically(dir / "a.txt", std::string_view("second, longer"));
  EXPECT_EQ(read_text(dir / "a.txt"), "second, longer");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, UnwritableDirectoryThrowsAndLeavesNoFile) {
  const test::ScratchDir scratch("atomic_readonly");
  fs::path dir = scratch / "ro";
  fs::create_directory(dir);
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  if (can_create_in(dir)) dir = "/sys";  // running as root: sysfs refuses new files even to root
  if (can_create_in(dir)) GTEST_SKIP() << "no directory this process cannot write to";
  const fs::path target = dir / "unjam_atomic_test.bin";
  try {
    write_file_atomically(target, std::string_view("data"));
    FAIL() << "no exception";
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(target.string()), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(target));
  if (dir != "/sys") {
    EXPECT_TRUE(entries(dir).empty());
  }
}

TEST(AtomicFile, MissingDirectoryThrows) {
  const test::ScratchDir dir("atomic_missing");
  EXPECT_THROW(write_file_atomically(dir / "no/such/dir/f", std::string_view("x")), IoError);
  EXPECT_FALSE(fs::exists(dir / "no"));
}

// A writer that fails half-way (the temporary already holds part of the bytes) must leave the
// old file as it was and no temporary behind.
TEST(AtomicFile, FailedWriteKeepsOldFileAndRemovesTemporary) {
  const test::ScratchDir dir("atomic_fail");
  write_file_atomically(dir / "f.bin", std::string_view("old content"));
  EXPECT_THROW(write_file_atomically_with(dir / "f.bin",
                                          [](const fs::path& temp) {
                                            std::ofstream(temp) << "half of the new";
                                            throw std::runtime_error("disk full");
                                          }),
               IoError);
  EXPECT_EQ(read_text(dir / "f.bin"), "old content");
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"f.bin"});
}

TEST(AtomicFile, WriterCreatesFileAtTheGivenTemporaryInTheSameDirectory) {
  const test::ScratchDir dir("atomic_with");
  fs::path seen;
  write_file_atomically_with(dir / "g.txt", [&](const fs::path& temp) {
    seen = temp;
    std::ofstream(temp) << "made by a library";
  });
  EXPECT_EQ(seen.parent_path(), dir.path());  // same file system, so rename is atomic
  EXPECT_EQ(read_text(dir / "g.txt"), "made by a library");
  EXPECT_FALSE(fs::exists(seen));
}

TEST(AtomicFile, ReadingAMissingFileThrows) {
  const test::ScratchDir dir("atomic_read");
  EXPECT_THROW(read_file_bytes(dir / "absent"), IoError);
}

}  // namespace
}  // namespace unjam
