// What --force may replace, and the directory lock.
#include "run_directory.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "atomic_file.hpp"
#include "run_lock.hpp"

namespace unjam {
namespace {
namespace fs = std::filesystem;

class RunDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("unjam_run_directory_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(RunDirectory, ForceReplacesOnlyMarkedOrEmptyDirectories) {
  const fs::path mine = root_ / "mine", users = root_ / "users", file = root_ / "file.txt";
  fs::create_directories(mine);
  write_directory_marker(mine, "run", 0x1234);
  EXPECT_NO_THROW(check_replaceable(mine));
  EXPECT_EQ(marker_config_hash(mine), 0x1234u);
  fs::create_directories(users);
  EXPECT_NO_THROW(check_replaceable(users));  // empty: nothing to lose
  // A directory unjam was creating, killed before the marker's temporary was renamed (the
  // ensemble's run directories under kill -9): only temporaries, nothing of the user's.
  std::ofstream(users / ".unjam-dir.tmp.4242.0") << "unjam = run\n";
  EXPECT_NO_THROW(check_replaceable(users));
  std::ofstream(users / "thesis.tex") << "work\n";
  EXPECT_THROW(check_replaceable(users), IoError);
  fs::remove(users / "thesis.tex");
  fs::create_directory(users / ".data.tmp.1.2");  // a directory, not a temporary file
  EXPECT_THROW(check_replaceable(users), IoError);
  std::ofstream(file) << "work\n";
  EXPECT_THROW(check_replaceable(file), IoError);
  fs::create_symlink(mine, root_ / "link");
  EXPECT_THROW(check_replaceable(root_ / "link"), IoError);
  const fs::path cwd = fs::current_path();
  fs::current_path(mine);
  EXPECT_THROW(check_replaceable("."), IoError);   // marked, but the current directory
  EXPECT_THROW(check_replaceable(".."), IoError);  // contains it
  EXPECT_THROW(check_replaceable(mine), IoError);
  fs::current_path(cwd);
}

TEST_F(RunDirectory, SecondLockIsRefusedNamingThePid) {
  const DirectoryLock first(root_, "run");
  try {
    const DirectoryLock second(root_, "run");
    FAIL() << "the second lock was granted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("in use by process " + std::to_string(getpid())),
              std::string::npos)
        << e.what();
  }
}

TEST_F(RunDirectory, LockIsReleasedWithItsObject) {
  { const DirectoryLock first(root_, "run"); }
  EXPECT_NO_THROW(DirectoryLock(root_, "run"));
}

}  // namespace
}  // namespace unjam
