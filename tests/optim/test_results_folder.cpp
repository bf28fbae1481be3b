// The results folder of a run (issue 18 items 5, 6, 8, 11) and its checked files (item 7):
// dangerous folders refused (each test makes the folder, repository and $HOME it checks, so
// the tests hold wherever the checkout is; issue 34), with every reason that applies named in
// the one message, a folder holding another run refused unless resumed or
// overwritten, a second run on a locked folder refused naming the first one's process, result
// files never written through a link, and a full disk reported with the file and the reason.
#include "wbtune/common/error.hpp"
#include "wbtune/parallel/process_pool.hpp"
#include "wbtune/optim/results_folder.hpp"
#include "wbtune/io/checked_file.hpp"
#include "../common/scoped_env.hpp"

#include <gmock/gmock.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace wbtune::optim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using io::CheckedFile;

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wbtune-results-folder-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

ResultsFolderRequest req(const std::string& dir, bool resume = false, bool overwrite = false) {
  ResultsFolderRequest r;
  r.dir = dir;
  r.resume = resume;
  r.overwrite = overwrite;
  return r;
}

std::string error_of(const ResultsFolderRequest& r) {
  try {
    ResultsFolder folder(r);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A folder made for the test (a space and a non-ASCII letter in its name, as a user's may
// have) holding a git repository (a .git folder) with an input file in it: the situation each
// refusal checks, wherever this checkout happens to be.
struct RepositoryBelow {
  fs::path ancestor = fs::canonical(fresh("ancestor with space \u00e9"));
  fs::path repo = ancestor / "repo";
  fs::path input = repo / "scenario.yaml";
  RepositoryBelow() {
    fs::create_directories(repo / ".git");
    std::ofstream(input) << "name: x\n";
  }
  ResultsFolderRequest reading_input(const fs::path& out) const {
    ResultsFolderRequest r = req(out.string());
    r.inputs = {input.string()};
    return r;
  }
};

TEST(ResultsFolder, RefusesTheRootFolder) {
  const std::string refused = error_of(req("/"));
  EXPECT_THAT(refused, HasSubstr("--out /: refusing to write results into this folder: it is the root folder"));
}

TEST(ResultsFolder, RefusesTheHomeFolderButNotAFolderBelowIt) {
  const fs::path home = fresh("home \u00e9");
  const wbtune::test_support::ScopedEnv scoped("HOME", home.string());
  const std::string refused = error_of(req(home.string()));
  EXPECT_THAT(refused, HasSubstr("it is the home folder ($HOME); name a new folder below it"));
  EXPECT_THAT(refused, ::testing::Not(HasSubstr("ancestor"))) << "no other reason applies here";
  EXPECT_EQ(error_of(req((home / "results").string())), "");
}

TEST(ResultsFolder, RefusesARepositoryHoldingAnInputAndItsAncestorsButNotAFolderBelowIt) {
  const RepositoryBelow made;
  EXPECT_THAT(error_of(made.reading_input(made.repo)), HasSubstr("it is a git repository (it holds .git)"));
  const std::string ancestor = "it is an ancestor of the repository " + made.repo.string();
  EXPECT_THAT(error_of(made.reading_input(made.ancestor)), HasSubstr(ancestor));
  // Paths are compared resolved: a link to the ancestor is the ancestor.
  const fs::path link = fresh("links") / "to the ancestor";
  fs::create_directory_symlink(made.ancestor, link);
  EXPECT_THAT(error_of(made.reading_input(link)), HasSubstr(ancestor));
  // A worktree's .git is a file naming the real one: still a repository.
  fs::create_directories(made.ancestor / "worktree");
  std::ofstream(made.ancestor / "worktree" / ".git") << "gitdir: " << made.repo.string() << "/.git\n";
  EXPECT_THAT(error_of(req((made.ancestor / "worktree").string())), HasSubstr("it is a git repository"));
  // Below the repository is fine (build/out, say), and so is the ancestor of a repository the
  // run does not read from.
  EXPECT_EQ(error_of(made.reading_input(made.repo / "build" / "out")), "");
  EXPECT_EQ(error_of(req((made.ancestor / "elsewhere").string())), "");
}

// The rule of results_folder.hpp: one message names every reason that applies, in order.
TEST(ResultsFolder, AFolderRefusedForSeveralReasonsNamesEveryOne) {
  const RepositoryBelow made;
  {
    // The repository cloned into the home folder (issue 34), whose parent is given as --out.
    const wbtune::test_support::ScopedEnv scoped("HOME", made.ancestor.string());
    EXPECT_THAT(error_of(made.reading_input(made.ancestor)),
                HasSubstr(": refusing to write results into this folder: it is the home folder ($HOME); it is an "
                          "ancestor of the repository " + made.repo.string() + "; name a new folder below it"));
  }
  EXPECT_THAT(error_of(made.reading_input("/")),
              HasSubstr("it is the root folder; it is an ancestor of wbtune's source tree"));
  EXPECT_THAT(error_of(made.reading_input("/")), HasSubstr("; it is an ancestor of the repository " + made.repo.string()));
  const wbtune::test_support::ScopedEnv scoped("HOME", made.repo.string());
  EXPECT_THAT(error_of(made.reading_input(made.repo)),
              HasSubstr("it is the home folder ($HOME); it is a git repository (it holds .git); name a new folder below it"));
}

// wbtune's own checkout, wherever it is (issue 34: its parent was the home folder there).
TEST(ResultsFolder, RefusesTheSourceTreeAndItsAncestorsWhereverTheCheckoutIs) {
  const fs::path source = fs::canonical(WBTUNE_SOURCE_DIR);
  EXPECT_THAT(error_of(req(source.string())),
              HasSubstr(fs::exists(source / ".git") ? "it is a git repository" : "it is wbtune's source tree"));
  EXPECT_THAT(error_of(req(source.parent_path().string())),
              HasSubstr("it is an ancestor of wbtune's source tree " + source.string()));
}

TEST(ResultsFolder, RefusesAFolderHoldingAnotherRunUnlessResumedOrOverwritten) {
  const fs::path dir = fresh("nonempty");
  std::ofstream(dir / "trials.jsonl") << "{}\n";
  std::ofstream(dir / "surrogate.json") << "{}\n";
  const std::string refused = error_of(req(dir.string()));
  EXPECT_THAT(refused, HasSubstr("not empty"));
  EXPECT_THAT(refused, HasSubstr("--resume"));
  EXPECT_THAT(refused, HasSubstr("--overwrite"));
  EXPECT_TRUE(fs::exists(dir / "surrogate.json")) << "a refused folder is left as it was";
  EXPECT_EQ(error_of(req(dir.string(), /*resume=*/true)), "");
  EXPECT_EQ(error_of(req(dir.string(), false, /*overwrite=*/true)), "");
  EXPECT_FALSE(fs::exists(dir / "surrogate.json")) << "--overwrite clears the previous run";
  EXPECT_FALSE(fs::exists(dir / "trials.jsonl"));
}

TEST(ResultsFolder, OverwriteClearsOnlyAResultsFolderAndNeverFollowsLinks) {
  const fs::path dir = fresh("not_results");
  std::ofstream(dir / "thesis.tex") << "precious\n";
  EXPECT_THAT(error_of(req(dir.string(), false, true)), HasSubstr("does not look like a wbtune results folder"));
  EXPECT_TRUE(fs::exists(dir / "thesis.tex"));
  const fs::path victim_dir = fresh("victim");
  std::ofstream(victim_dir / "keep.txt") << "keep\n";
  const fs::path run = fresh("run_with_link");
  std::ofstream(run / "run.json") << "{}\n";
  fs::create_directory_symlink(victim_dir, run / "figures");
  EXPECT_EQ(error_of(req(run.string(), false, true)), "");
  EXPECT_FALSE(fs::exists(fs::symlink_status(run / "figures")));
  EXPECT_EQ(text_of(victim_dir / "keep.txt"), "keep\n") << "what a link points to is never removed";
}

TEST(ResultsFolder, ASecondRunOnALockedFolderFailsNamingTheFirstRunsProcess) {
  const fs::path dir = fresh("locked");
  const ResultsFolder first(req(dir.string()));
  // flock locks belong to the open file description: a second open, as a second process
  // would make, conflicts even within this process.
  EXPECT_THAT(error_of(req(dir.string(), true)),
              HasSubstr("another wbtune run (process " + std::to_string(getpid()) + ")"));
}

TEST(CheckedFile, RefusesALinkADirectoryAndAPipeInItsPlaceWithoutFollowingOrBlocking) {
  const fs::path dir = fresh("links");
  std::ofstream(dir / "victim") << "victim\n";
  fs::create_symlink(dir / "victim", dir / "trials.jsonl");
  try {
    CheckedFile f((dir / "trials.jsonl").string(), CheckedFile::Mode::Truncate);
    ADD_FAILURE() << "a link was opened";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("symbolic link"));
  }
  EXPECT_EQ(text_of(dir / "victim"), "victim\n");
  fs::create_directory(dir / "summary.json");
  try {
    CheckedFile f((dir / "summary.json").string(), CheckedFile::Mode::Truncate);
    ADD_FAILURE() << "a directory was opened";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("a directory"));
  }
  ASSERT_EQ(mkfifo((dir / "pipe.csv").c_str(), 0644), 0);
  try {
    CheckedFile f((dir / "pipe.csv").string(), CheckedFile::Mode::Truncate);
    ADD_FAILURE() << "a pipe was opened";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("named pipe"));
  }
}

// A small tmpfs fills up: the write error names the file and says "No space left on device".
TEST(CheckedFile, AFullDiskIsAnErrorNamingTheFileAndTheReason) {
  const fs::path mount_point = fresh("tmpfs");
  if (mount("wbtune-test", mount_point.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (" << std::strerror(errno) << "): the disk-full test needs root";
  const std::string path = (mount_point / "trial_0001.csv").string();
  std::string message;
  try {
    CheckedFile f(path, CheckedFile::Mode::Truncate);
    const std::string row(1000, 'x');
    for (int i = 0; i < 1000 && !f.failed(); ++i) f.stream() << row << "\n";
    EXPECT_TRUE(f.failed()) << "1 MB went into a 64 kB file system";
    f.close();
  } catch (const Error& e) {
    message = e.what();
  }
  umount(mount_point.c_str());
  EXPECT_THAT(message, HasSubstr(path));
  EXPECT_THAT(message, HasSubstr("No space left on device"));
}

TEST(ProcessPool, JobsAreCappedAtTheCoreCountUnlessAskedAndTheCapIsSaid) {
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  std::ostringstream note;
  unsetenv("WBTUNE_JOBS_OVERSUBSCRIBE");
  EXPECT_EQ(parallel::worker_count(10000, &note), cores);
  EXPECT_THAT(note.str(), HasSubstr("--jobs 10000: capped at " + std::to_string(cores)));
  std::ostringstream quiet;
  EXPECT_EQ(parallel::worker_count(1, &quiet), 1);
  EXPECT_EQ(quiet.str(), "");
  setenv("WBTUNE_JOBS_OVERSUBSCRIBE", "1", 1);
  EXPECT_EQ(parallel::worker_count(10000, &quiet), 10000);
  unsetenv("WBTUNE_JOBS_OVERSUBSCRIBE");
}

}  // namespace
}  // namespace wbtune::optim
