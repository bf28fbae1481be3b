// Bad command lines against the real executable: each one exits with a non-zero status and a
// message that names the flag (or file) and the value, never with a crash, an abort, an
// "internal error" (an exception that is not wbtune::Error) or an exception trace.
#include "wbtune_process.hpp"

#include <gmock/gmock.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

namespace wbtune::cli::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kObstacle = std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml";

// Paths that the cases refer to, made in the case's own directory.
struct Places {
  fs::path dir;
  std::string out() const { return (dir / "out").string(); }
  // A regular file, so nothing can be created below it.
  std::string file() const {
    std::ofstream(dir / "a_file") << "not a directory\n";
    return (dir / "a_file").string();
  }
  // A directory with run.json (as `optimize` writes it for the obstacle scenario) but no trials.jsonl.
  std::string run_without_log() const {
    const fs::path run = dir / "run_without_log";
    fs::create_directories(run);
    std::ofstream(run / "run.json") << R"({"scenario_file": ")" << fs::canonical(kObstacle).string()
                                    << R"(", "optimizer": "bo", "preset": "paper", "seed": 1, "omega_names": ["z'", "t'"]})";
    return run.string();
  }
  std::string empty_dir() const {
    fs::create_directories(dir / "empty");
    return (dir / "empty").string();
  }
  // The shipped scenario with kp given as a word.
  std::string bad_scenario() const {
    std::ifstream in(kObstacle);
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    yaml.replace(yaml.find("    kp: 20\n"), 11, "    kp: fast\n");
    const std::string relative = "../models/", absolute = std::string(WBTUNE_SOURCE_DIR) + "/models/";
    for (std::size_t at = yaml.find(relative); at != std::string::npos; at = yaml.find(relative, at + absolute.size()))
      yaml.replace(at, relative.size(), absolute);
    std::ofstream(dir / "bad.yaml") << yaml;
    return (dir / "bad.yaml").string();
  }
};

struct BadCommand {
  const char* name;
  std::function<std::vector<std::string>(const Places&)> args;
  // Substrings of stderr.
  std::function<std::vector<std::string>(const Places&)> expected;
};

// gtest names the case by this (ctest lists it) instead of the struct's bytes.
void PrintTo(const BadCommand& c, std::ostream* out) { *out << c.name; }

class BadCommandLine : public ::testing::TestWithParam<BadCommand> {};

TEST_P(BadCommandLine, FailsWithAMessageNamingFlagAndValue) {
  const BadCommand& c = GetParam();
  const Places places{fresh_dir(std::string("errors_") + c.name)};
  const std::vector<std::string> args = c.args(places);
  const Finished run = run_wbtune(args, places.dir);
  SCOPED_TRACE("stderr: " + run.err);
  EXPECT_TRUE(run.exited) << "killed by signal " << run.signal;
  EXPECT_FALSE(run.core_dumped);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.exit_code, 3) << "an exception other than wbtune::Error reached main";
  for (const std::string& part : c.expected(places)) EXPECT_THAT(run.err, HasSubstr(part));
  EXPECT_THAT(run.err, ::testing::Not(HasSubstr("terminate called")));
  EXPECT_THAT(run.err, ::testing::Not(HasSubstr("internal error")));
  EXPECT_FALSE(fs::exists(places.dir / "core"));
  // Nothing was started: no trial ran for a command line that is wrong.
  EXPECT_FALSE(fs::exists(places.dir / "out" / "trials.jsonl"));
}

using Args = std::vector<std::string>;

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadCommandLine,
    ::testing::Values(
        BadCommand{"unknown_flag", [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--bogus"}; },
                   [](const Places&) { return Args{"--bogus"}; }},
        BadCommand{"unknown_command", [](const Places&) { return Args{"frobnicate"}; },
                   [](const Places&) { return Args{"unknown command 'frobnicate'", "optimize"}; }},
        BadCommand{"missing_out", [](const Places&) { return Args{"optimize", kObstacle}; },
                   [](const Places&) { return Args{"--out", "required"}; }},
        BadCommand{"max_trials_negative",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--max-trials", "-3"}; },
                   [](const Places&) { return Args{"--max-trials", "'-3'", "whole number"}; }},
        BadCommand{"max_trials_zero",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--max-trials", "0"}; },
                   [](const Places&) { return Args{"--max-trials", "'0'"}; }},
        BadCommand{"max_trials_word",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--max-trials", "abc"}; },
                   [](const Places&) { return Args{"--max-trials", "'abc'", "whole number"}; }},
        BadCommand{"max_trials_fraction",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--max-trials", "2.5"}; },
                   [](const Places&) { return Args{"--max-trials", "'2.5'"}; }},
        BadCommand{"seed_negative",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--seed", "-1"}; },
                   [](const Places&) { return Args{"--seed", "'-1'"}; }},
        BadCommand{"seed_too_large",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--seed", "1e30"}; },
                   [](const Places&) { return Args{"--seed", "'1e30'"}; }},
        BadCommand{"preset_bogus",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--preset", "bogus"}; },
                   [](const Places&) { return Args{"--preset", "bogus", "paper"}; }},
        BadCommand{"optimizer_bogus",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--optimizer", "bogus"}; },
                   [](const Places&) { return Args{"--optimizer", "bogus"}; }},
        BadCommand{"omega_wrong_size",
                   [](const Places& p) { return Args{"rollout", kObstacle, "--out", p.out(), "--omega", "0.1,1.0,2.0"}; },
                   [](const Places&) { return Args{"--omega 0.1,1.0,2.0", "3 values", "2 optimisation variables", "z'"}; }},
        BadCommand{"omega_nan", [](const Places& p) { return Args{"rollout", kObstacle, "--out", p.out(), "--omega", "nan,1.0"}; },
                   [](const Places&) { return Args{"--omega nan,1.0", "'nan'", "finite"}; }},
        BadCommand{"omega_infinite",
                   [](const Places& p) { return Args{"rollout", kObstacle, "--out", p.out(), "--omega", "0.1,inf"}; },
                   [](const Places&) { return Args{"--omega 0.1,inf", "'inf'"}; }},
        BadCommand{"omega_word", [](const Places& p) { return Args{"rollout", kObstacle, "--out", p.out(), "--omega", "0.1,abc"}; },
                   [](const Places&) { return Args{"--omega 0.1,abc", "value 2", "'abc'"}; }},
        BadCommand{"omega_outside_bounds",
                   [](const Places& p) { return Args{"rollout", kObstacle, "--out", p.out(), "--omega", "0.3,1.0"}; },
                   [](const Places&) { return Args{"--omega 0.3,1.0", "z' = 0.3", "outside its bounds"}; }},
        BadCommand{"missing_scenario_file",
                   [](const Places& p) { return Args{"optimize", "/nonexistent/scenario.yaml", "--out", p.out()}; },
                   [](const Places&) { return Args{"/nonexistent/scenario.yaml", "cannot open"}; }},
        BadCommand{"scenario_is_a_directory",
                   [](const Places& p) { return Args{"optimize", std::string(WBTUNE_SOURCE_DIR) + "/scenarios", "--out", p.out()}; },
                   [](const Places&) { return Args{"/scenarios", "is a directory"}; }},
        BadCommand{"scenario_with_bad_value", [](const Places& p) { return Args{"optimize", p.bad_scenario(), "--out", p.out()}; },
                   [](const Places& p) { return Args{(p.dir / "bad.yaml").string(), "tasks[0].kp", "'fast'"}; }},
        BadCommand{"out_below_a_file",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.file() + "/results"}; },
                   [](const Places& p) { return Args{"--out " + (p.dir / "a_file").string() + "/results", "cannot create"}; }},
        BadCommand{"out_not_writable", [](const Places&) { return Args{"rollout", kObstacle, "--out", "/proc/self"}; },
                   [](const Places&) { return Args{"--out /proc/self", "not writable"}; }},
        BadCommand{"out_cannot_be_created",
                   [](const Places&) { return Args{"optimize", kObstacle, "--out", "/proc/wbtune-results"}; },
                   [](const Places&) { return Args{"--out /proc/wbtune-results", "cannot create"}; }},
        BadCommand{"resume_without_trials_log",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.run_without_log(), "--resume"}; },
                   [](const Places& p) { return Args{(p.dir / "run_without_log" / "trials.jsonl").string(), "cannot read"}; }},
        BadCommand{"resume_without_run",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.empty_dir(), "--resume"}; },
                   [](const Places& p) { return Args{(p.dir / "empty" / "run.json").string(), "no run to resume"}; }},
        BadCommand{"resume_missing_dir",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", (p.dir / "nowhere").string(), "--resume"}; },
                   [](const Places& p) { return Args{"--resume", (p.dir / "nowhere").string(), "not a directory"}; }},
        BadCommand{"report_missing_dir", [](const Places& p) { return Args{"report", (p.dir / "nowhere").string()}; },
                   [](const Places& p) { return Args{(p.dir / "nowhere").string(), "does not exist"}; }}),
    [](const ::testing::TestParamInfo<BadCommand>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace wbtune::cli::testing
