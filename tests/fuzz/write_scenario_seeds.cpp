// Writes the fuzzer's seed corpus into a directory: the shipped scenarios and every case of
// the bad-scenario corpus (tests/scenario/bad_scenario_corpus.hpp), one file each.
#include "bad_scenario_corpus.hpp"
#include "scenario_test_support.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace wbtune::scenario::testing;
  if (argc != 2) {
    std::cerr << "usage: write_scenario_seeds DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir);
  int written = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(WBTUNE_SOURCE_DIR) / "scenarios"))
    if (entry.path().extension() == ".yaml") {
      fs::copy_file(entry.path(), dir / entry.path().filename(), fs::copy_options::overwrite_existing);
      ++written;
    }
  for (const BadCase& c : bad_scenario_corpus()) {
    const std::string text = obstacle_yaml();
    if (text.find(c.from) == std::string::npos) {
      std::cerr << "write_scenario_seeds: case " << c.name << ": '" << c.from << "' is not in the obstacle scenario\n";
      return 1;
    }
    std::ofstream(dir / (std::string("bad_") + c.name + ".yaml")) << edited(text, c.from, c.to);
    ++written;
  }
  std::cout << "write_scenario_seeds: " << written << " seeds in " << dir.string() << "\n";
  return written > 0 ? 0 : 1;
}
