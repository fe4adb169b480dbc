// The rule of every cache folder (core/cache/private_dir.hpp): what is private to this user, what
// is not and why (the exact reasons the caches' messages quote), folders made 0700 and existing ones
// left as they are, and a process's own folder removed at its exit but not at a forked child's.
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "cache/private_dir.hpp"  // core/

namespace {

namespace fs = std::filesystem;
using namespace superblock::cache;

class PrivateDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(SUPERBLOCK_BINARY_DIR) / "test-scratch" /
           ("private-dir-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path dir_;
};

mode_t modeOf(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::lstat(p.c_str(), &st), 0) << p;
  return st.st_mode & 07777;
}

TEST_F(PrivateDir, FoldersOfThisUserThatOthersCannotWrite) {
  const fs::path mine = dir_ / "mine", open = dir_ / "open", group = dir_ / "group", link = dir_ / "link";
  for (const fs::path& d : {mine, open, group}) fs::create_directory(d);
  fs::permissions(mine, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_exec);  // 0741
  fs::permissions(open, fs::perms::all | fs::perms::sticky_bit);                                // /tmp's 1777
  fs::permissions(group, fs::perms::owner_all | fs::perms::group_write);                       // 0720
  fs::create_directory_symlink(mine, link);
  std::ofstream(dir_ / "file") << "x";
  EXPECT_EQ(whyNotPrivateDir(mine), "");
  EXPECT_EQ(whyNotPrivateDir(open), "can be written by its group or others (mode 1777)");
  EXPECT_EQ(whyNotPrivateDir(group), "can be written by its group or others (mode 0720)");
  EXPECT_EQ(whyNotPrivateDir(link), "is a symbolic link");
  EXPECT_EQ(whyNotPrivateDir(dir_ / "file"), "is not a folder");
  EXPECT_EQ(whyNotPrivateDir(dir_ / "missing"), "does not exist");
  if (::geteuid() == 0) {  // a folder of another user needs root (as in CI)
    ASSERT_EQ(::chown(mine.c_str(), 65534, 65534), 0);
    EXPECT_EQ(whyNotPrivateDir(mine), "is owned by uid 65534, not by this user (uid 0)");
  }
}

TEST_F(PrivateDir, FilesOfThisUserThatOthersCannotWrite) {
  const fs::path mine = dir_ / "mine.so", open = dir_ / "open.so", link = dir_ / "link.so", second = dir_ / "second.so";
  for (const fs::path& f : {mine, open}) std::ofstream(f) << "x";
  fs::permissions(mine, fs::perms::owner_all);
  fs::permissions(open, fs::perms::owner_all | fs::perms::others_write);
  fs::create_symlink(mine, link);
  EXPECT_EQ(whyNotPrivateFile(mine), "");
  EXPECT_EQ(whyNotPrivateFile(open), "can be written by its group or others (mode 0702)");
  EXPECT_EQ(whyNotPrivateFile(link), "is a symbolic link");
  EXPECT_EQ(whyNotPrivateFile(dir_), "is not a regular file");
  fs::create_hard_link(mine, second);
  EXPECT_EQ(whyNotPrivateFile(mine), "has 2 names (hard links)");
  EXPECT_EQ(whyNotPrivateFile(second), "has 2 names (hard links)");
  if (::geteuid() == 0) {
    ASSERT_EQ(::chown(open.c_str(), 65534, 65534), 0);
    EXPECT_EQ(whyNotPrivateFile(open), "is owned by uid 65534, not by this user (uid 0)");
  }
}

// Missing folders are made 0700 whatever the umask; an existing one keeps its mode, refused or not.
TEST_F(PrivateDir, MadeWithMode0700AndExistingOnesLeftAsTheyAre) {
  const mode_t umask = ::umask(0);
  EXPECT_EQ(makePrivateDir(dir_ / "a" / "b" / "c"), "");
  ::umask(umask);
  for (const fs::path& p : {dir_ / "a", dir_ / "a" / "b", dir_ / "a" / "b" / "c"}) EXPECT_EQ(modeOf(p), 0700u) << p;
  fs::create_directory(dir_ / "shared");
  fs::permissions(dir_ / "shared", fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
  EXPECT_EQ(makePrivateDir(dir_ / "shared"), "");
  EXPECT_EQ(modeOf(dir_ / "shared"), 0750u);
  fs::permissions(dir_ / "shared", fs::perms::all);
  EXPECT_EQ(makePrivateDir(dir_ / "shared"), "can be written by its group or others (mode 0777)");
  EXPECT_EQ(modeOf(dir_ / "shared"), 0777u);
  std::ofstream(dir_ / "file") << "x";
  EXPECT_EQ(makePrivateDir(dir_ / "file" / "cache"),
            "cannot be created (" + (dir_ / "file" / "cache").string() + ": Not a directory)");
}

// The folder of a process: in $TMPDIR, named by the prefix, 0700, removed when the process exits;
// a forked child's exit leaves its parent's.
TEST_F(PrivateDir, ProcessFolderRemovedAtTheProcessExit) {
  GTEST_FLAG_SET(death_test_style, "fast");  // a plain fork: "threadsafe" would run SetUp again in the child
  ::setenv("TMPDIR", dir_.c_str(), 1);
  std::string why;
  const fs::path mine = makeProcessDir("sb-test-", why);
  ASSERT_FALSE(mine.empty()) << why;
  EXPECT_EQ(mine.parent_path(), dir_);
  EXPECT_EQ(mine.filename().string().size(), std::string("sb-test-XXXXXX").size());
  EXPECT_EQ(mine.filename().string().rfind("sb-test-", 0), 0u);
  EXPECT_EQ(modeOf(mine), 0700u);
  std::ofstream(mine / "plan.so") << "x";
  // The child makes its own folder, notes its name and exits: its folder goes, the parent's stays.
  const fs::path note = dir_ / "child.txt";
  EXPECT_EXIT(
      {
        std::string child_why;
        std::ofstream(note) << makeProcessDir("sb-child-", child_why).string();
        std::exit(0);
      },
      ::testing::ExitedWithCode(0), "");
  std::string child;
  std::getline(std::ifstream(note), child);
  ASSERT_EQ(fs::path(child).parent_path(), dir_);
  EXPECT_FALSE(fs::exists(child)) << child;
  EXPECT_TRUE(fs::exists(mine / "plan.so"));
  ::setenv("TMPDIR", (dir_ / "missing").c_str(), 1);
  EXPECT_TRUE(makeProcessDir("sb-test-", why).empty());
  EXPECT_EQ(why, "no temporary folder ($TMPDIR, else /tmp): No such file or directory");
  ::unsetenv("TMPDIR");
}

}  // namespace
