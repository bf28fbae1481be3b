// Sweeps beyond one process (in_item_order and start_child / poll_child are tests/parallel's):
// the MPI launcher's environment, and, when MPI is built in, MpiWorld under `mpirun -np 2`
// (a crashing item fails alone with the pool's error text, results in item order)
// and a small sample-efficiency sweep (--repeats 2 --reflect) under `mpirun -np 2` compared
// field by field with the same sweep on the process pool (--jobs 2): the same instances.jsonl,
// runs.jsonl and summary.json apart from wall-clock fields.
#include "../common/json_lines.hpp"
#include "wbtune/parallel/mpi_pool.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace wbtune::parallel {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wbtune-mpi-tests-" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `command` through the shell with stdout and stderr in files below `dir`; the exit code.
int run_shell(const std::string& command, const fs::path& dir) {
  const std::string line = command + " > '" + (dir / "stdout.txt").string() + "' 2> '" + (dir / "stderr.txt").string() + "'";
  const int status = std::system(line.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Wall-clock figures differ from run to run; every other field must be equal.
bool is_wall_clock(const std::string& key) { return key.find("wall_s") != std::string::npos; }

// The first difference between a and b (ignoring wall-clock fields) as "path: a vs b"; "" if none.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (is_wall_clock(key)) continue;
      if (!b.contains(key)) return path + "/" + key + ": missing in the second";
      if (std::string d = first_difference(value, b[key], path + "/" + key); !d.empty()) return d;
    }
    for (const auto& [key, value] : b.items())
      if (!is_wall_clock(key) && !a.contains(key)) return path + "/" + key + ": missing in the first";
    return "";
  }
  if (a.is_array() && b.is_array()) {
    if (a.size() != b.size()) return path + ": " + std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " elements";
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::string d = first_difference(a[i], b[i], path + "/" + std::to_string(i)); !d.empty()) return d;
    return "";
  }
  return a == b ? "" : path + ": " + a.dump() + " vs " + b.dump();
}

TEST(MpiLauncher, ReadsTheLaunchersEnvironment) {
  unsetenv("WBTUNE_MPI");
  unsetenv("PMI_SIZE");
  unsetenv("PMIX_RANK");
  setenv("OMPI_COMM_WORLD_SIZE", "4", 1);
  EXPECT_EQ(mpi_launcher_size(), 4);
  setenv("WBTUNE_MPI", "0", 1);
  EXPECT_EQ(mpi_launcher_size(), 0);
  unsetenv("WBTUNE_MPI");
  setenv("OMPI_COMM_WORLD_SIZE", "x", 1);
  EXPECT_EQ(mpi_launcher_size(), 0);
  unsetenv("OMPI_COMM_WORLD_SIZE");
  EXPECT_EQ(mpi_launcher_size(), 0);
}

#ifdef WBTUNE_TEST_MPIEXEC
// mpirun as root needs these; harmless otherwise. --oversubscribe: more ranks than cores is fine.
std::string mpirun(int ranks) {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return std::string("'") + WBTUNE_TEST_MPIEXEC + "' -np " + std::to_string(ranks) + " --oversubscribe ";
}

TEST(MpiWorld, SpreadsItemsOverRanksInItemOrderAndACrashFailsOneItem) {
  const fs::path dir = temp_dir("probe");
  ASSERT_EQ(run_shell(mpirun(2) + "'" WBTUNE_TEST_MPI_PROBE "' 9 4", dir), 0) << read_text(dir / "stderr.txt");
  const std::vector<nlohmann::json> lines = read_json_lines(dir / "stdout.txt");
  ASSERT_EQ(lines.size(), 9u) << read_text(dir / "stdout.txt");
  std::set<int> ranks;
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(lines[static_cast<std::size_t>(i)].at("index").get<int>(), i);
    const nlohmann::json& r = lines[static_cast<std::size_t>(i)].at("result");
    if (i == 4) {
      ASSERT_TRUE(r.contains("error")) << r.dump();
      // On rank 1 the error names the rank; rank 0 runs its items in children of its own.
      const std::string crashed = "the worker process of probe job 4 killed by signal 9 (Killed)";
      EXPECT_THAT(r["error"].get<std::string>(), ::testing::AnyOf(crashed, ::testing::AllOf(::testing::StartsWith("MPI rank 1 on "),
                                                                                        ::testing::EndsWith(": " + crashed))));
      continue;
    }
    EXPECT_EQ(r.at("square").get<int>(), i * i) << r.dump();
    ranks.insert(r.at("rank").get<int>());
  }
  EXPECT_EQ(ranks, (std::set<int>{0, 1})) << "both ranks should have computed items";
}

// Two repeats with reflections: the items carry the repeat, each rank draws the same reflections.
const std::string kSweep =
    " bench sample-efficiency --family obstacle --instances 2 --budget 3 --optimizers random,bo-paper --check-levels 2 "
    "--seed 3 --jobs 2 --repeats 2 --reflect --out ";

TEST(MpiSweep, WritesTheSameFilesAsTheProcessPool) {
  const fs::path pool = temp_dir("pool");
  const fs::path mpi = temp_dir("mpi");
  ASSERT_EQ(run_shell(std::string("'") + WBTUNE_BINARY + "'" + kSweep + "'" + (pool / "out").string() + "'", pool), 0)
      << read_text(pool / "stderr.txt");
  ASSERT_EQ(run_shell(mpirun(2) + "'" + WBTUNE_BINARY + "'" + kSweep + "'" + (mpi / "out").string() + "'", mpi), 0)
      << read_text(mpi / "stderr.txt");
  EXPECT_NE(read_text(mpi / "stdout.txt").find("MPI: 2 ranks"), std::string::npos) << read_text(mpi / "stdout.txt");
  for (const char* file : {"instances.jsonl", "runs.jsonl"}) {
    const std::vector<nlohmann::json> a = read_json_lines(pool / "out" / file);
    const std::vector<nlohmann::json> b = read_json_lines(mpi / "out" / file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_EQ(first_difference(nlohmann::json(a), nlohmann::json(b), file), "");
  }
  const nlohmann::json a = nlohmann::json::parse(read_text(pool / "out" / "summary.json"));
  const nlohmann::json b = nlohmann::json::parse(read_text(mpi / "out" / "summary.json"));
  EXPECT_EQ(first_difference(a, b, "summary.json"), "");
  const std::vector<nlohmann::json> runs = read_json_lines(mpi / "out" / "runs.jsonl");
  ASSERT_EQ(runs.size(), 8u);  // 2 instances x 2 repeats x 2 optimisers
  for (const nlohmann::json& run : runs) {
    EXPECT_TRUE(run.contains("repeat")) << run.dump();
    EXPECT_TRUE(run.contains("reflected_axes")) << run.dump();
  }
  EXPECT_EQ(b.at("results").at("random").at("runs").get<int>(), 4);
}

TEST(MpiSweep, OneRankRunsOnTheProcessPool) {
  const fs::path dir = temp_dir("one-rank");
  const std::string sweep = " bench sample-efficiency --family obstacle --instances 1 --budget 1 --optimizers random "
                            "--check-levels 2 --out '" + (dir / "out").string() + "'";
  ASSERT_EQ(run_shell(mpirun(1) + "'" + WBTUNE_BINARY + "'" + sweep, dir), 0) << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "stdout.txt").find("MPI: started with 1 rank; running on this machine's process pool"),
            std::string::npos)
      << read_text(dir / "stdout.txt");
  EXPECT_TRUE(fs::exists(dir / "out" / "summary.json"));
}
// optimize --parallel 2 under mpirun -np 2: the batches run on the ranks (rank 1 sends its
// trials' CSV logs back; rank 0 alone writes files), and the run is the one local worker
// processes give: the same trials.jsonl apart from wall-clock fields, the same CSV logs.
const std::string kOptimize = " optimize '" WBTUNE_SOURCE_DIR "/scenarios/obstacle_avoidance.yaml' --parallel 2 "
                              "--max-trials 5 --no-report --no-movie --out ";

std::vector<nlohmann::json> trials_without_clock(const fs::path& file) {
  std::vector<nlohmann::json> lines = read_json_lines(file);
  for (nlohmann::json& line : lines) {
    line.erase("rollout_wall_s");
    line.erase("bo_update_s");
  }
  return lines;
}

TEST(MpiOptimize, BatchesOnRanksGiveTheRunOfLocalWorkers) {
  const fs::path local = temp_dir("optimize-local");
  const fs::path mpi = temp_dir("optimize-mpi");
  ASSERT_EQ(run_shell(std::string("'") + WBTUNE_BINARY + "'" + kOptimize + "'" + (local / "out").string() + "'", local), 0)
      << read_text(local / "stderr.txt");
  ASSERT_EQ(run_shell(mpirun(2) + "'" + WBTUNE_BINARY + "'" + kOptimize + "'" + (mpi / "out").string() + "'", mpi), 0)
      << read_text(mpi / "stderr.txt");
  const std::vector<nlohmann::json> a = trials_without_clock(local / "out" / "trials.jsonl");
  const std::vector<nlohmann::json> b = trials_without_clock(mpi / "out" / "trials.jsonl");
  ASSERT_GE(a.size(), 5u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i], b[i]) << "trial " << i;
    char csv[48];
    std::snprintf(csv, sizeof csv, "trial_%04zu_qpos.csv", i);
    EXPECT_EQ(read_text(local / "out" / csv), read_text(mpi / "out" / csv)) << csv;
  }
  const nlohmann::json summary = nlohmann::json::parse(read_text(mpi / "out" / "summary.json"));
  EXPECT_EQ(summary["parallel"]["workers"], "mpi_ranks");
  EXPECT_GT(summary["parallel"]["trials_in_workers"].get<int>(), 0);
  const nlohmann::json expected = nlohmann::json::parse(read_text(local / "out" / "summary.json"));
  for (const char* key : {"nominal", "optimized", "trials", "trials_to_success", "stop_reason"})
    EXPECT_EQ(summary[key], expected[key]) << key;
}

TEST(MpiOptimize, RanksWithoutABatchToShareAreRefused) {
  const fs::path dir = temp_dir("optimize-mpi-serial");
  const std::string command = std::string(" optimize '") + WBTUNE_SOURCE_DIR +
                              "/scenarios/obstacle_avoidance.yaml' --max-trials 2 --no-report --no-movie --out '" +
                              (dir / "out").string() + "'";
  EXPECT_NE(run_shell(mpirun(2) + "'" + WBTUNE_BINARY + "'" + command, dir), 0);
  EXPECT_NE(read_text(dir / "stderr.txt").find("--parallel is 1"), std::string::npos) << read_text(dir / "stderr.txt");
  EXPECT_FALSE(fs::exists(dir / "out" / "trials.jsonl"));
}
#else
TEST(MpiOptimize, UnderALauncherWithoutMpiBuiltInIsAClearError) {
  const fs::path dir = temp_dir("optimize-no-mpi");
  const std::string command = std::string("OMPI_COMM_WORLD_SIZE=2 '") + WBTUNE_BINARY + "' optimize '" + WBTUNE_SOURCE_DIR +
                              "/scenarios/obstacle_avoidance.yaml' --parallel 2 --max-trials 2 --no-report --out '" +
                              (dir / "out").string() + "'";
  EXPECT_NE(run_shell(command, dir), 0);
  EXPECT_NE(read_text(dir / "stderr.txt").find("built without MPI"), std::string::npos) << read_text(dir / "stderr.txt");
  EXPECT_FALSE(fs::exists(dir / "out" / "trials.jsonl"));
}

TEST(MpiSweep, UnderALauncherWithoutMpiBuiltInIsAClearError) {
  const fs::path dir = temp_dir("no-mpi");
  const std::string sweep = std::string("OMPI_COMM_WORLD_SIZE=2 '") + WBTUNE_BINARY +
                            "' bench sample-efficiency --family obstacle --instances 1 --budget 1 --optimizers random --out '" +
                            (dir / "out").string() + "'";
  EXPECT_NE(run_shell(sweep, dir), 0);
  EXPECT_NE(read_text(dir / "stderr.txt").find("built without MPI"), std::string::npos) << read_text(dir / "stderr.txt");
  EXPECT_FALSE(fs::exists(dir / "out" / "runs.jsonl"));
}
#endif

}  // namespace
}  // namespace wbtune::parallel
