// Worker processes: every job runs in its own child, its text comes back to the parent
// unchanged as it finishes, and a job that throws, crashes or is killed yields a JobResult
// whose error says so (the exact texts of process_pool.hpp) instead of stopping the rest.
#include "../common/expect_error.hpp"
#include "wbtune/parallel/process_pool.hpp"
#include "wbtune/parallel/result_text.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace wbtune::parallel {
namespace {

namespace fs = std::filesystem;
using ::testing::AnyOf;
using ::testing::HasSubstr;

fs::path scratch() {
  // Per process, so test runs of several checkouts at once do not share folders.
  const auto dir = fs::temp_directory_path() / ("wbtune-parallel-tests-" + std::to_string(getpid())) / "pool";
  fs::remove_all(dir);
  return dir;
}

TEST(ProcessPool, RunsEveryJobInAChildAndReturnsItsText) {
  const pid_t parent = getpid();
  std::map<int, JobResult> results;
  run_in_processes(
      7, 3, scratch(), "square", [](int i) { return std::to_string(i * i) + " " + std::to_string(getpid()); },
      [&](int i, const JobResult& r) { results[i] = r; });
  ASSERT_EQ(results.size(), 7u);
  std::set<std::string> pids;
  for (const auto& [i, r] : results) {
    ASSERT_TRUE(r.ok()) << r.error;
    const std::size_t space = r.value.find(' ');
    ASSERT_NE(space, std::string::npos) << r.value;
    EXPECT_EQ(r.value.substr(0, space), std::to_string(i * i));
    EXPECT_NE(r.value.substr(space + 1), std::to_string(parent));
    pids.insert(r.value.substr(space + 1));
  }
  EXPECT_EQ(pids.size(), 7u);  // one process per job
}

TEST(ProcessPool, AResultIsAnyBytesUnchanged) {
  // NULs, newlines, a value that itself starts like an error, and a megabyte of text.
  const std::vector<std::string> values = {std::string("a\0b\nc\r\n", 7), "error\nnot an error", "", std::string(1 << 20, 'x'),
                                           "value\n"};
  std::map<int, JobResult> results;
  run_in_processes(
      static_cast<int>(values.size()), 2, scratch(), "bytes", [&](int i) { return values[static_cast<std::size_t>(i)]; },
      [&](int i, const JobResult& r) { results[i] = r; });
  ASSERT_EQ(results.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_TRUE(results[static_cast<int>(i)].ok()) << results[static_cast<int>(i)].error;
    EXPECT_EQ(results[static_cast<int>(i)].value, values[i]) << "job " << i;
  }
}

TEST(ProcessPool, ThrowingCrashingAndKilledJobsBecomeErrors) {
  std::map<int, JobResult> results;
  run_in_processes(
      6, 2, scratch(), "mixed",
      [](int i) -> std::string {
        if (i == 1) throw std::runtime_error("job one failed");
        if (i == 2) std::raise(SIGKILL);
        if (i == 3) _exit(7);  // ends without a result
        if (i == 4) throw 42;
        if (i == 5) throw std::runtime_error("");
        return "fine";
      },
      [&](int i, const JobResult& r) { results[i] = r; });
  ASSERT_EQ(results.size(), 6u);
  EXPECT_TRUE(results.at(0).ok());
  EXPECT_EQ(results.at(0).value, "fine");
  EXPECT_EQ(results.at(1).error, "job one failed");
  EXPECT_EQ(results.at(2).error, "the worker process of mixed job 2 killed by signal 9 (Killed)");
  EXPECT_EQ(results.at(3).error, "the worker process of mixed job 3 exited with code 7");
  EXPECT_EQ(results.at(4).error, "unknown exception");
  EXPECT_EQ(results.at(5).error, "unknown exception");  // an error is never empty
  for (int i = 1; i < 6; ++i) {
    EXPECT_FALSE(results.at(i).ok()) << i;
    EXPECT_EQ(results.at(i).value, "") << i;
  }
}

TEST(ProcessPool, RejectsNoWorkers) {
  expect_error_mentioning([] { run_in_processes(1, 0, scratch(), "x", [](int) { return std::string(); }, [](int, const JobResult&) {}); },
                          {"--jobs", "0"});
}

TEST(ChildJob, PollsWithoutBlockingAndReportsACrashNamingTheJob) {
  const fs::path dir = scratch();
  fs::create_directories(dir);
  const ChildJob slow = start_child([](int i) { usleep(200'000); return "slow " + std::to_string(i); }, 4, dir, "slow");
  EXPECT_FALSE(poll_child(slow).has_value());
  const JobResult done = wait_child(slow);
  EXPECT_TRUE(done.ok()) << done.error;
  EXPECT_EQ(done.value, "slow 4");
  const ChildJob crash = start_child([](int) -> std::string { raise(SIGSEGV); return ""; }, 1, dir, "crash");
  const JobResult r = wait_child(crash);
  EXPECT_FALSE(r.ok());
  // SIGSEGV (11), or SIGABRT (6) under AddressSanitizer, whose handler reports the fault and
  // aborts: either way the crash is reported as the job's error, naming the job.
  EXPECT_THAT(r.error, AnyOf("the worker process of crash job 1 killed by signal 11 (Segmentation fault)",
                             "the worker process of crash job 1 killed by signal 6 (Aborted)"));
  EXPECT_TRUE(fs::is_empty(dir)) << "result files are removed once read";
}

TEST(ChildJob, StopChildEndsAndReapsARunningChild) {
  const fs::path dir = scratch();
  fs::create_directories(dir);
  const ChildJob child = start_child([](int) { sleep(60); return std::string("late"); }, 0, dir, "sleeper");
  const auto started = std::chrono::steady_clock::now();
  stop_child(child);
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(10));
  errno = 0;
  EXPECT_EQ(kill(child.pid, 0), -1) << "the child is gone and reaped";
  EXPECT_EQ(errno, ESRCH);
}

TEST(InItemOrder, HandsResultsOnInIndexOrder) {
  std::vector<int> seen;
  const JobDone ordered = in_item_order([&](int index, const JobResult& r) {
    EXPECT_EQ(r.value, std::to_string(index));
    seen.push_back(index);
  });
  for (int i : {2, 0, 3, 1, 5, 4}) {
    ordered(i, {std::to_string(i), ""});
    if (i == 2) {
      EXPECT_TRUE(seen.empty()) << "2 is held until 0 and 1 are in";
    }
  }
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

TEST(InItemOrder, KeepsErrorsInTheirPlace) {
  std::vector<JobResult> seen;
  const JobDone ordered = in_item_order([&](int, const JobResult& r) { seen.push_back(r); });
  ordered(1, {"", "job 1 failed"});
  ordered(0, {"zero", ""});
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].value, "zero");
  EXPECT_EQ(seen[1].error, "job 1 failed");
}

TEST(ResultText, RoundTripsValuesAndErrorsAndRejectsOtherText) {
  for (const JobResult& r : {JobResult{"", ""}, JobResult{std::string("v\0\n", 3), ""}, JobResult{"error\nx", ""},
                             JobResult{"", "it failed\nbadly"}}) {
    const std::optional<JobResult> back = result_from_text(result_text(r));
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->value, r.value);
    EXPECT_EQ(back->error, r.error);
  }
  for (const char* text : {"", "{\"error\": \"x\"}", "value", "error\n", "Value\nx"})
    EXPECT_FALSE(result_from_text(text).has_value()) << text;
}

}  // namespace
}  // namespace wbtune::parallel
