// Bad command lines against the real executable: each one exits with status 2 (scenarios/README.md,
// "exit status": an error in the input, a bad command line included) and a message on stderr,
// starting "wbtune: error: ", that names the flag (or file) and the value, never with a crash,
// an abort, an "internal error" (an exception that is not wbtune::Error) or an exception trace.
// `--help` and `--version` of a real command exit 0. Each case makes the folders it checks
// (a repository, $HOME), so the cases hold wherever the checkout is (issue 34).
#include "../common/scoped_env.hpp"
#include "wbtune_process.hpp"
#include "wbtune/record/run_summary.hpp"

#include <gmock/gmock.h>

#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <utility>

namespace wbtune::cli::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kObstacle = std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml";

// The run.json that `optimize` writes for the obstacle scenario (with the hashes of its input
// files, without which --resume refuses a run), made once per test process by a real
// one-trial run.
const std::string& obstacle_run_json() {
  static const std::string text = [] {
    // One folder per process: ctest runs the cases of this file in parallel processes.
    const fs::path dir = fresh_dir("errors_obstacle_run_json_" + std::to_string(::getpid()));
    const Finished run = run_wbtune({"optimize", kObstacle, "--out", (dir / "run").string(), "--max-trials", "1",
                                     "--no-movie", "--no-report"},
                                    dir);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    std::string json;
    {
      std::ifstream in(dir / "run" / "run.json");
      json.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    fs::remove_all(dir);
    return json;
  }();
  return text;
}

// The summary.json of a rollout of a one-variable scenario, as `wbtune rollout` writes it (the
// record's own writer), with `snapshots` snapshot times.
std::string rollout_summary_text(std::size_t snapshots = 0) {
  wbtune::record::RunSummary s;
  s.scenario = "s";
  s.scenario_file = "/nowhere/s.yaml";
  s.scene_model = "/nowhere/scene.xml";
  s.omega_names = {"a"};
  s.omega_units = {""};
  s.lower = {-1.0};
  s.upper = {1.0};
  s.snapshot_times.assign(snapshots, 0.5);
  s.optimizer = "rollout";
  s.nominal = {0, false, 0.1, {0.0}, 1.0, false};
  s.optimized = s.nominal;
  s.trials = 1;
  return wbtune::record::to_json(s).dump(2);
}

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
    std::ofstream(run / "run.json") << obstacle_run_json();
    return run.string();
  }
  // A folder that holds another run's files.
  std::string other_run() const {
    const fs::path run = dir / "other_run";
    fs::create_directories(run);
    std::ofstream(run / "trials.jsonl") << "{}\n";
    std::ofstream(run / "surrogate.json") << "{}\n";
    return run.string();
  }
  // A folder with a directory named summary.json in it (issue 18 item 17).
  std::string summary_is_a_dir() const {
    fs::create_directories(dir / "with_dir" / "summary.json");
    return (dir / "with_dir").string();
  }
  std::string not_results() const {
    fs::create_directories(dir / "papers");
    std::ofstream(dir / "papers" / "thesis.tex") << "precious\n";
    return (dir / "papers").string();
  }
  // A folder whose lock is held by this test process, as a running optimize would hold it.
  std::string locked() const {
    fs::create_directories(dir / "locked");
    const int fd = open((dir / "locked" / ".wbtune.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0 || flock(fd, LOCK_EX | LOCK_NB) != 0 || write(fd, "4242\n", 5) != 5) ADD_FAILURE() << "cannot lock";
    return (dir / "locked").string();  // fd stays open (and locked) until the test process ends
  }
  std::string fifo() const {
    mkfifo((dir / "scenario.yaml").c_str(), 0644);
    return (dir / "scenario.yaml").string();
  }
  // A run whose trials.jsonl is a named pipe (reading it would block).
  std::string run_with_fifo_log() const {
    const std::string run = run_without_log();
    mkfifo((fs::path(run) / "trials.jsonl").c_str(), 0644);
    return run;
  }
  // A run whose log gives a trial number that is not a whole number.
  std::string run_with_fractional_trial() const {
    const std::string run = run_without_log();
    std::ofstream(fs::path(run) / "trials.jsonl") << "{\"trial\": 1.5}\n{\"trial\": 1.5}\n";
    return run;
  }
  std::string a_fifo_named_out() const {
    mkfifo((dir / "out_fifo").c_str(), 0644);
    return (dir / "out_fifo").string();
  }
  std::string link_loop() const {
    fs::create_symlink(dir / "loop_b.yaml", dir / "loop_a.yaml");
    fs::create_symlink(dir / "loop_a.yaml", dir / "loop_b.yaml");
    return (dir / "loop_a.yaml").string();
  }
  std::string link_to_root() const {
    fs::create_directory_symlink("/", dir / "root_link");
    return (dir / "root_link").string();
  }
  std::string run_json_not_object() const {
    fs::create_directories(dir / "array_run");
    std::ofstream(dir / "array_run" / "run.json") << "[]\n";
    std::ofstream(dir / "array_run" / "trials.jsonl") << "";
    return (dir / "array_run").string();
  }
  // A results folder for `report` whose summary.json is `text`.
  std::string results_with_summary(const std::string& text) const {
    fs::create_directories(dir / "results");
    std::ofstream(dir / "results" / "summary.json") << text;
    return (dir / "results").string();
  }
  std::string empty_dir() const {
    fs::create_directories(dir / "empty");
    return (dir / "empty").string();
  }
  // The shipped scenario with kp given as a word.
  std::string bad_scenario() const {
    std::string yaml = obstacle_yaml_anywhere();
    yaml.replace(yaml.find("    kp: 20\n"), 11, "    kp: fast\n");
    std::ofstream(dir / "bad.yaml") << yaml;
    return (dir / "bad.yaml").string();
  }
  // A git repository (a .git folder) in a folder whose name has a space and a non-ASCII
  // letter, holding a copy of the shipped scenario that the run reads.
  fs::path repository_ancestor() const { return dir / "ancestor with space \u00e9"; }
  std::string scenario_in_a_repository() const {
    const fs::path repo = repository_ancestor() / "repo";
    fs::create_directories(repo / ".git");
    std::ofstream(repo / "scenario.yaml") << obstacle_yaml_anywhere();
    return (repo / "scenario.yaml").string();
  }
  // The shipped scenario's text with its model paths made absolute, so a copy works anywhere.
  static std::string obstacle_yaml_anywhere() {
    std::ifstream in(kObstacle);
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const std::string relative = "../models/", absolute = std::string(WBTUNE_SOURCE_DIR) + "/models/";
    for (std::size_t at = yaml.find(relative); at != std::string::npos; at = yaml.find(relative, at + absolute.size()))
      yaml.replace(at, relative.size(), absolute);
    return yaml;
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

// What every bad command line shares: status 2, a message, nothing started.
void expect_refused(const Finished& run, const Places& places, const std::vector<std::string>& expected) {
  SCOPED_TRACE("stderr: " + run.err);
  EXPECT_TRUE(run.exited) << "killed by signal " << run.signal;
  EXPECT_FALSE(run.core_dumped);
  EXPECT_EQ(run.exit_code, 2) << "3 means an exception other than wbtune::Error reached main";
  EXPECT_THAT(run.err, ::testing::StartsWith("wbtune: error: "));
  for (const std::string& part : expected) EXPECT_THAT(run.err, HasSubstr(part));
  EXPECT_THAT(run.err, ::testing::Not(HasSubstr("terminate called")));
  EXPECT_THAT(run.err, ::testing::Not(HasSubstr("internal error")));
  EXPECT_THAT(run.err, ::testing::Not(HasSubstr("179769313486")));  // DBL_MAX written out: a bound nobody set
  EXPECT_FALSE(fs::exists(places.dir / "core"));
  // Nothing was started: no trial ran for a command line that is wrong.
  EXPECT_FALSE(fs::exists(places.dir / "out" / "trials.jsonl"));
}

TEST_P(BadCommandLine, FailsWithAMessageNamingFlagAndValue) {
  const BadCommand& c = GetParam();
  const Places places{fresh_dir(std::string("errors_") + c.name)};
  const Finished run = run_wbtune(c.args(places), places.dir);
  expect_refused(run, places, c.expected(places));  // after args(): some expectations name what it made
}

// Issue 34: the repository cloned into the home folder, and its parent given as --out. Both
// reasons are named (results_folder.hpp).
TEST(BadCommandLineWithHome, OutThatIsTheHomeFolderAndAnAncestorOfTheRepositoryNamesBoth) {
  const Places places{fresh_dir("errors_out_is_home_and_an_ancestor_of_a_repository")};
  const std::string scenario = places.scenario_in_a_repository();
  const fs::path home = fs::canonical(places.repository_ancestor());
  const wbtune::test_support::ScopedEnv scoped("HOME", home.string());
  expect_refused(run_wbtune({"optimize", scenario, "--out", home.string()}, places.dir), places,
                 {"--out " + home.string() + ": refusing to write results into this folder: it is the home folder ($HOME); "
                  "it is an ancestor of the repository " + (home / "repo").string() + "; name a new folder below it"});
}

// `--help` and `--version` are not bad command lines: the text on stdout, nothing on stderr, status 0.
TEST(GoodCommandLine, HelpOfARealCommandAndVersionExitZero) {
  const fs::path dir = fresh_dir("help_of_real_commands");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--help"}, "optimize"},
      {{"optimize", "--help"}, "--max-trials"},
      {{"bench", "--help"}, "sample-efficiency"},
      {{"bench", "sample-efficiency", "--help"}, "--instances"},
      {{"bench", "tables", "--help"}, "--reference"},
      {{"--version"}, "wbtune 0.1.0"}};
  for (const auto& [args, shown] : cases) {
    const Finished run = run_wbtune(args, dir);
    SCOPED_TRACE(args.front() + (args.size() > 1 ? " " + args[1] : std::string()));
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_THAT(run.out, HasSubstr(shown));
    EXPECT_EQ(run.err, "");
  }
}

using Args = std::vector<std::string>;

INSTANTIATE_TEST_SUITE_P(
    Corpus, BadCommandLine,
    ::testing::Values(
        BadCommand{"unknown_flag", [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--bogus"}; },
                   [](const Places&) { return Args{"--bogus"}; }},
        BadCommand{"unknown_command", [](const Places&) { return Args{"frobnicate"}; },
                   [](const Places&) { return Args{"unknown command 'frobnicate'", "optimize"}; }},
        // Issue 27: CLI11 printed the top-level help and exited 0 for this.
        BadCommand{"unknown_command_with_help", [](const Places&) { return Args{"suggest", "--help"}; },
                   [](const Places&) { return Args{"unknown command 'suggest' (commands: ", "optimize"}; }},
        BadCommand{"unknown_benchmark", [](const Places&) { return Args{"bench", "frobnicate"}; },
                   [](const Places&) { return Args{"unknown command 'bench frobnicate' (bench commands: ", "sample-efficiency"}; }},
        BadCommand{"no_command", [](const Places&) { return Args{}; },
                   [](const Places&) { return Args{"no command given (commands: ", "optimize"}; }},
        BadCommand{"no_benchmark", [](const Places&) { return Args{"bench"}; },
                   [](const Places&) { return Args{"no command given after 'bench' (bench commands: ", "sample-efficiency"}; }},
        BadCommand{"unknown_flag_of_a_benchmark",
                   [](const Places& p) { return Args{"bench", "sample-efficiency", "--out", p.out(), "--bogus"}; },
                   [](const Places&) { return Args{"--bogus"}; }},
        BadCommand{"tables_of_a_summary_that_is_not_a_sweeps",
                   [](const Places& p) {
                     return Args{"bench", "tables", p.results_with_summary("{\"family\": \"obstacle\"}\n") + "/summary.json",
                                 "--out", p.out()};
                   },
                   [](const Places& p) { return Args{p.dir.string() + "/results/summary.json: missing field '"}; }},
        BadCommand{"tables_of_a_missing_summary",
                   [](const Places& p) { return Args{"bench", "tables", p.dir.string() + "/nowhere.json", "--out", p.out()}; },
                   [](const Places& p) { return Args{p.dir.string() + "/nowhere.json"}; }},
        BadCommand{"unknown_flag_before_the_command", [](const Places&) { return Args{"--bogus", "optimize"}; },
                   [](const Places&) { return Args{"unknown flag '--bogus'; name a command first (commands: "}; }},
        BadCommand{"unknown_flag_before_a_benchmark", [](const Places&) { return Args{"bench", "--bogus"}; },
                   [](const Places&) { return Args{"unknown flag '--bogus' for 'bench'; name a command first (bench commands: "}; }},
        BadCommand{"unknown_flag_alone", [](const Places&) { return Args{"--bogus=1"}; },
                   [](const Places&) { return Args{"unknown flag '--bogus=1'"}; }},
        BadCommand{"missing_out", [](const Places&) { return Args{"optimize", kObstacle}; },
                   [](const Places&) { return Args{"--out", "required"}; }},
        BadCommand{"missing_scenario", [](const Places& p) { return Args{"optimize", "--out", p.out()}; },
                   [](const Places&) { return Args{"scenario", "required"}; }},
        BadCommand{"flag_without_its_value",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--max-trials"}; },
                   [](const Places&) { return Args{"--max-trials"}; }},
        BadCommand{"max_trials_negative",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--max-trials", "-3"}; },
                   [](const Places&) { return Args{"--max-trials", "'-3'", "whole number"}; }},
        BadCommand{"max_trials_zero",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--max-trials", "0"}; },
                   [](const Places&) { return Args{"--max-trials", "'0'"}; }},
        BadCommand{"parallel_zero",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--parallel", "0"}; },
                   [](const Places&) { return Args{"--parallel", "'0'", "whole number"}; }},
        BadCommand{"parallel_negative",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--parallel", "-2"}; },
                   [](const Places&) { return Args{"--parallel", "'-2'"}; }},
        BadCommand{"parallel_beyond_budget",
                   [](const Places& p) {
                     return Args{"optimize", kObstacle, "--out", p.out(), "--parallel", "5", "--max-trials", "3"};
                   },
                   [](const Places&) { return Args{"--parallel 5", "larger than the budget of 3 trials"}; }},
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
        BadCommand{"paper_grid_beyond_eight_variables",
                   [](const Places& p) {
                     return Args{"optimize", std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_course.yaml", "--out",
                                 p.out(), "--preset", "paper"};
                   },
                   [](const Places&) { return Args{"obstacle_course.yaml: ", "1.6e+10 points", "--preset default"}; }},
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
        // Issue 18 items 5, 6, 11, 17, 20: the results folder and the input files.
        BadCommand{"out_is_the_root", [](const Places&) { return Args{"rollout", kObstacle, "--out", "/"}; },
                   [](const Places&) { return Args{"--out /", "root folder"}; }},
        BadCommand{"out_is_the_source_tree", [](const Places&) { return Args{"rollout", kObstacle, "--out", WBTUNE_SOURCE_DIR}; },
                   [](const Places&) {
                     return Args{"--out " + std::string(WBTUNE_SOURCE_DIR) + ": refusing to write results into this folder: it is "};
                   }},
        // Its parent may be $HOME too (issue 34): every reason is named, so this one is.
        BadCommand{"out_is_an_ancestor_of_the_source_tree",
                   [](const Places&) { return Args{"optimize", kObstacle, "--out", fs::path(WBTUNE_SOURCE_DIR).parent_path().string()}; },
                   [](const Places&) {
                     return Args{"refusing", "it is an ancestor of wbtune's source tree " + fs::canonical(WBTUNE_SOURCE_DIR).string()};
                   }},
        BadCommand{"out_is_an_ancestor_of_the_repository",
                   [](const Places& p) { return Args{"optimize", p.scenario_in_a_repository(), "--out", p.repository_ancestor().string()}; },
                   [](const Places& p) {
                     return Args{"refusing", "it is an ancestor of the repository " + fs::canonical(p.repository_ancestor() / "repo").string()};
                   }},
        BadCommand{"out_is_a_repository",
                   [](const Places& p) {
                     const std::string scenario = p.scenario_in_a_repository();
                     return Args{"rollout", scenario, "--out", fs::path(scenario).parent_path().string()};
                   },
                   [](const Places&) { return Args{"refusing", "it is a git repository (it holds .git)"}; }},
        BadCommand{"out_holds_another_run", [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.other_run()}; },
                   [](const Places&) { return Args{"not empty", "--resume", "--overwrite"}; }},
        BadCommand{"out_holds_a_summary_directory",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.summary_is_a_dir()}; },
                   [](const Places&) { return Args{"not empty", "summary.json"}; }},
        BadCommand{"overwrite_a_folder_that_is_not_results",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.not_results(), "--overwrite"}; },
                   [](const Places&) { return Args{"does not look like a wbtune results folder"}; }},
        BadCommand{"overwrite_and_resume",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.out(), "--overwrite", "--resume"}; },
                   [](const Places&) { return Args{"--overwrite", "excludes"}; }},
        BadCommand{"out_locked_by_another_run", [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.locked()}; },
                   [](const Places&) { return Args{"another wbtune run (process 4242)"}; }},
        BadCommand{"scenario_is_a_fifo", [](const Places& p) { return Args{"optimize", p.fifo(), "--out", p.out()}; },
                   [](const Places&) { return Args{"scenario.yaml", "is a named pipe"}; }},
        BadCommand{"scenario_is_a_device", [](const Places& p) { return Args{"optimize", "/dev/zero", "--out", p.out()}; },
                   [](const Places&) { return Args{"/dev/zero", "is a device"}; }},
        BadCommand{"resume_run_json_not_an_object",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.run_json_not_object(), "--resume"}; },
                   [](const Places&) { return Args{"run.json", "expected a JSON object"}; }},
        BadCommand{"report_summary_is_a_directory", [](const Places& p) { return Args{"report", p.summary_is_a_dir()}; },
                   [](const Places&) { return Args{"summary.json", "not a regular file"}; }},
        BadCommand{"report_summary_too_large",
                   [](const Places& p) { return Args{"report", p.results_with_summary(std::string(17u << 20, ' ') + "{}")}; },
                   [](const Places&) { return Args{"summary.json", "more than the 16 MB"}; }},
        BadCommand{"report_too_many_snapshots",
                   [](const Places& p) { return Args{"report", p.results_with_summary(rollout_summary_text(51))}; },
                   [](const Places&) { return Args{"snapshot_times", "51 entries", "at most 50"}; }},
        BadCommand{"resume_trials_log_is_a_fifo",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.run_with_fifo_log(), "--resume"}; },
                   [](const Places&) { return Args{"trials.jsonl", "is a named pipe"}; }},
        BadCommand{"resume_trial_number_not_whole",
                   [](const Places& p) { return Args{"optimize", kObstacle, "--out", p.run_with_fractional_trial(), "--resume"}; },
                   [](const Places&) { return Args{"trials.jsonl:1", "1.5", "whole number"}; }},
        BadCommand{"out_is_a_fifo", [](const Places& p) { return Args{"rollout", kObstacle, "--out", p.a_fifo_named_out()}; },
                   [](const Places&) { return Args{"out_fifo", "not a folder"}; }},
        BadCommand{"out_is_a_link_to_the_root", [](const Places& p) { return Args{"rollout", kObstacle, "--out", p.link_to_root()}; },
                   [](const Places&) { return Args{"root_link", "root folder"}; }},
        BadCommand{"out_name_too_long",
                   [](const Places& p) { return Args{"rollout", kObstacle, "--out", (p.dir / std::string(5000, 'a')).string()}; },
                   [](const Places&) { return Args{"cannot use the output directory", "File name too long"}; }},
        BadCommand{"scenario_is_a_loop_of_links", [](const Places& p) { return Args{"rollout", p.link_loop(), "--out", p.out()}; },
                   [](const Places&) { return Args{"loop_a.yaml", "cannot open", "Too many levels of symbolic links"}; }},
        BadCommand{"report_trials_log_is_a_fifo",
                   [](const Places& p) {
                     const std::string dir = p.results_with_summary(rollout_summary_text());
                     mkfifo((fs::path(dir) / "trials.jsonl").c_str(), 0644);
                     return Args{"report", dir};
                   },
                   [](const Places&) { return Args{"trials.jsonl", "not a regular file"}; }},
        // The benchmark's number flags say the range in words, never CLI11's 309-digit bound.
        BadCommand{"bench_instances_huge",
                   [](const Places& p) { return Args{"bench", "sample-efficiency", "--out", p.out(), "--instances", "1e400"}; },
                   [](const Places&) { return Args{"--instances", "'1e400'", "whole number"}; }},
        BadCommand{"bench_budget_zero",
                   [](const Places& p) { return Args{"bench", "sample-efficiency", "--out", p.out(), "--budget", "0"}; },
                   [](const Places&) { return Args{"--budget", "'0'", "in [1, 2147483647]"}; }},
        BadCommand{"bench_repeats_zero",
                   [](const Places& p) { return Args{"bench", "sample-efficiency", "--out", p.out(), "--repeats", "0"}; },
                   [](const Places&) { return Args{"--repeats", "'0'", "in [1, 1000]"}; }},
        BadCommand{"bench_repeats_too_many",
                   [](const Places& p) { return Args{"bench", "sample-efficiency", "--out", p.out(), "--repeats", "1001"}; },
                   [](const Places&) { return Args{"--repeats", "'1001'", "in [1, 1000]"}; }},
        BadCommand{"bench_seed_negative",
                   [](const Places& p) { return Args{"bench", "sample-efficiency", "--out", p.out(), "--seed", "-2"}; },
                   [](const Places&) { return Args{"--seed", "'-2'", ">= 0"}; }},
        BadCommand{"bench_failure_cost_nan",
                   [](const Places& p) { return Args{"bench", "sample-efficiency", "--out", p.out(), "--failure-cost", "nan"}; },
                   [](const Places&) { return Args{"--failure-cost", "'nan'", "finite number > 0"}; }},
        BadCommand{"report_missing_dir", [](const Places& p) { return Args{"report", (p.dir / "nowhere").string()}; },
                   [](const Places& p) { return Args{(p.dir / "nowhere").string(), "does not exist"}; }},
        // Experience (docs/experience.md): the store, the scenario's context and --context.
        BadCommand{"recommend_missing_store",
                   [](const Places& p) { return Args{"recommend", kObstacle, "--experience", (p.dir / "none.sqlite").string()}; },
                   [](const Places& p) { return Args{(p.dir / "none.sqlite").string(), "does not exist"}; }},
        BadCommand{"recommend_store_that_is_text",
                   [](const Places& p) { return Args{"recommend", kObstacle, "--experience", p.file()}; },
                   [](const Places& p) { return Args{p.file(), "is not an SQLite database or is damaged"}; }},
        BadCommand{"experience_without_context",
                   [](const Places& p) {
                     return Args{"optimize", std::string(WBTUNE_SOURCE_DIR) + "/scenarios/strider_reach.yaml", "--out", p.out(),
                                 "--experience", (p.dir / "s.sqlite").string()};
                   },
                   [](const Places&) { return Args{"strider_reach.yaml", "declares no context: section"}; }},
        BadCommand{"context_without_a_number",
                   [](const Places& p) { return Args{"rollout", kObstacle, "--out", p.out(), "--context", "plate_height_m=high"}; },
                   [](const Places&) { return Args{"--context 'plate_height_m=high'", "expected NAME=NUMBER"}; }},
        BadCommand{"context_name_not_declared",
                   [](const Places& p) { return Args{"rollout", kObstacle, "--out", p.out(), "--context", "plate_mass=1"}; },
                   [](const Places&) { return Args{"--context 'plate_mass=1'", "obstacle_avoidance.yaml", "'plate_mass' is not declared",
                                                   "plate_height_m, plate_time_s"}; }},
        BadCommand{"context_outside_its_range",
                   [](const Places& p) { return Args{"rollout", kObstacle, "--out", p.out(), "--context", "plate_time_s=3"}; },
                   [](const Places&) { return Args{"plate_time_s = 3 is outside its range [0.4, 1.4]"}; }}),
    [](const ::testing::TestParamInfo<BadCommand>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace wbtune::cli::testing
