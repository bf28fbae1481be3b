// Writes the seed corpus of fuzz_executed_log into a directory: the executed logs of two
// obstacle-scenario trials (the nominal one, and one that reaches the goal) with trial id
// "fuzz", and a short piece of each.
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 2) {
    std::cerr << "usage: write_log_seeds DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir);
  const wbtune::scenario::TrialRunner runner(wbtune::scenario::load_scenario(WBTUNE_SOURCE_DIR "/scenarios/obstacle_avoidance.yaml"));
  const Eigen::Vector2d success(0.1875, 0.5029);
  int written = 0;
  for (const auto& [name, omega] : {std::pair<const char*, Eigen::VectorXd>{"nominal", runner.default_omega()}, {"success", success}}) {
    wbtune::scenario::TrialLogFiles logs;
    logs.executed_csv = (dir / (std::string(name) + ".csv")).string();
    logs.trial_id = "fuzz";
    runner.run(omega, logs);
    std::ifstream in(logs.executed_csv);
    std::stringstream text;
    text << in.rdbuf();
    std::ofstream(dir / (std::string(name) + "_short.csv")) << text.str().substr(0, 4000);
    written += 2;
  }
  std::cout << "write_log_seeds: " << written << " seeds in " << dir << "\n";
  return 0;
}
