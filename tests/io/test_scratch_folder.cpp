// io::ScratchFolder (io/scratch_folder.hpp): a fresh folder named PREFIX + six characters under
// the system's temporary folder, one per object, removed with its contents on destruction
// unless released, and an Error naming the parent when it cannot be made.
#include "../common/expect_error.hpp"
#include "../common/scoped_env.hpp"
#include "wbtune/io/scratch_folder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace wbtune::io {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

// A parent folder of this test's own, removed at the end.
struct TestParent {
  fs::path path = fs::temp_directory_path() / ("wbtune-io-tests-" + std::to_string(getpid()));
  TestParent() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TestParent() { fs::remove_all(path); }
};

TEST(ScratchFolder, IsAFreshEmptyFolderNamedByItsPrefixUnderTheTemporaryFolder) {
  const ScratchFolder scratch("wbtune-io-test-");
  const fs::path& path = scratch.path();
  EXPECT_EQ(path.parent_path(), fs::temp_directory_path());
  const std::string name = path.filename().string();
  ASSERT_EQ(name.size(), std::string("wbtune-io-test-").size() + 6) << name;
  EXPECT_EQ(name.rfind("wbtune-io-test-", 0), 0u) << name;
  ASSERT_TRUE(fs::is_directory(path));
  EXPECT_TRUE(fs::is_empty(path));
  // mkdtemp's mode: the owner alone.
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all, fs::perms::owner_all);
}

TEST(ScratchFolder, EveryObjectHasAFolderOfItsOwn) {
  std::vector<ScratchFolder> folders;
  std::set<fs::path> paths;
  for (int i = 0; i < 40; ++i) {
    folders.emplace_back("wbtune-io-same-prefix-");
    paths.insert(folders.back().path());
  }
  EXPECT_EQ(paths.size(), 40u);
  for (const fs::path& p : paths) EXPECT_TRUE(fs::is_directory(p)) << p;
}

TEST(ScratchFolder, IsRemovedWithItsContentsOnDestruction) {
  fs::path path;
  {
    const ScratchFolder scratch("wbtune-io-test-");
    path = scratch.path();
    fs::create_directories(path / "sub" / "deeper");
    std::ofstream(path / "sub" / "deeper" / "file.txt") << "x";
    std::ofstream(path / "top.csv") << "y";
  }
  EXPECT_FALSE(fs::exists(path)) << path;
}

TEST(ScratchFolder, IsKeptWhenReleased) {
  fs::path path;
  {
    ScratchFolder scratch("wbtune-io-test-");
    std::ofstream(scratch.path() / "kept.txt") << "z";
    path = scratch.release();
    EXPECT_EQ(path, scratch.path());
  }
  EXPECT_TRUE(fs::exists(path / "kept.txt")) << path;
  fs::remove_all(path);
}

TEST(ScratchFolder, AMovedFolderIsRemovedByItsNewOwner) {
  ScratchFolder first("wbtune-io-test-");
  const fs::path path = first.path();
  {
    const ScratchFolder second(std::move(first));
    EXPECT_EQ(second.path(), path);
    EXPECT_TRUE(first.path().empty());  // the moved-from object owns nothing and removes nothing
    EXPECT_TRUE(fs::is_directory(path));
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(ScratchFolder, IsMadeUnderTheGivenParent) {
  const TestParent parent;
  fs::path path;
  {
    const ScratchFolder scratch("rank0-", parent.path);
    path = scratch.path();
    EXPECT_EQ(path.parent_path(), parent.path);
    EXPECT_TRUE(fs::is_directory(path));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_directory(parent.path));  // the parent stays
}

TEST(ScratchFolder, AParentThatCannotHoldItIsAnErrorNamingTheParent) {
  const TestParent parent;
  const fs::path missing = parent.path / "no-such-folder";
  EXPECT_THAT(error_of([&] { ScratchFolder("x-", missing); }),
              AllOf(HasSubstr("cannot make a scratch folder under '" + missing.string() + "'"), HasSubstr("No such file")));
  const fs::path file = parent.path / "a-file";
  std::ofstream(file) << "not a folder";
  EXPECT_THAT(error_of([&] { ScratchFolder("x-", file); }),
              AllOf(HasSubstr("'" + file.string() + "'"), HasSubstr("Not a directory")));
  if (geteuid() != 0) {  // root writes into any folder
    const fs::path locked = parent.path / "locked";
    fs::create_directories(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THAT(error_of([&] { ScratchFolder("x-", locked); }),
                AllOf(HasSubstr("'" + locked.string() + "'"), HasSubstr("Permission denied")));
    fs::permissions(locked, fs::perms::owner_all);
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(parent.path), fs::directory_iterator()), 1) << "only the file is left";
}

TEST(ScratchFolder, ATemporaryFolderThatIsNoFolderIsAnErrorNamingIt) {
  const TestParent parent;
  const fs::path file = parent.path / "tmpdir-is-a-file";
  std::ofstream(file) << "x";
  const test_support::ScopedEnv tmpdir("TMPDIR", file.string());
  EXPECT_THAT(error_of([] { ScratchFolder("x-"); }), AllOf(HasSubstr(file.string()), HasSubstr("$TMPDIR")));
}

TEST(ScratchFolder, APrefixWithASlashIsRefused) {
  expect_error_mentioning([] { ScratchFolder("../escape-"); }, {"'../escape-'", "'/'"});
}

}  // namespace
}  // namespace wbtune::io
