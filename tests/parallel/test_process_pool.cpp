// Worker processes: every job runs in its own child, results come back to the parent as they
// finish, and a job that throws or crashes yields an error record instead of stopping the rest.
#include "../common/expect_error.hpp"
#include "wbtune/parallel/process_pool.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

namespace wbtune::parallel {
namespace {

std::filesystem::path scratch() {
  // Per process, so test runs of several checkouts at once do not share folders.
  const auto dir = std::filesystem::temp_directory_path() / ("wbtune-evaluation-tests-" + std::to_string(getpid())) / "pool";
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(ProcessPool, RunsEveryJobInAChildAndReturnsItsResult) {
  const pid_t parent = getpid();
  std::map<int, nlohmann::json> results;
  run_in_processes(
      7, 3, scratch(), "square", [](int i) { return nlohmann::json{{"square", i * i}, {"pid", getpid()}}; },
      [&](int i, const nlohmann::json& r) { results[i] = r; });
  ASSERT_EQ(results.size(), 7u);
  std::set<int> pids;
  for (const auto& [i, r] : results) {
    EXPECT_EQ(r.at("square").get<int>(), i * i);
    EXPECT_NE(r.at("pid").get<int>(), parent);
    pids.insert(r.at("pid").get<int>());
  }
  EXPECT_EQ(pids.size(), 7u);  // one process per job
}

TEST(ProcessPool, ThrowingAndCrashingJobsBecomeErrors) {
  std::map<int, nlohmann::json> results;
  run_in_processes(
      3, 2, scratch(), "mixed",
      [](int i) -> nlohmann::json {
        if (i == 1) throw std::runtime_error("job one failed");
        if (i == 2) std::raise(SIGKILL);
        return {{"ok", true}};
      },
      [&](int i, const nlohmann::json& r) { results[i] = r; });
  EXPECT_TRUE(results.at(0).at("ok").get<bool>());
  EXPECT_EQ(results.at(1).at("error").get<std::string>(), "job one failed");
  EXPECT_NE(results.at(2).at("error").get<std::string>().find("signal 9"), std::string::npos) << results.at(2);
}

TEST(ProcessPool, RejectsNoWorkers) {
  expect_error_mentioning([] { run_in_processes(1, 0, scratch(), "x", [](int) { return nlohmann::json(); }, [](int, const nlohmann::json&) {}); },
                          {"--jobs", "0"});
}

}  // namespace
}  // namespace wbtune::parallel
