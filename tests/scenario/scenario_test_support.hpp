#pragma once
// Scenario variants for tests: the shipped obstacle scenario with one edit, written to a
// temporary file whose model paths point into the source tree.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace wbtune::scenario::testing {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A shipped scenario (file name under scenarios/) with its model paths made absolute.
inline std::string shipped_yaml(const std::string& file) {
  std::string text = read_text(std::string(WBTUNE_SOURCE_DIR) + "/scenarios/" + file);
  const std::string relative = "../models/";
  const std::string absolute = std::string(WBTUNE_SOURCE_DIR) + "/models/";
  for (std::size_t at = text.find(relative); at != std::string::npos; at = text.find(relative, at + absolute.size()))
    text.replace(at, relative.size(), absolute);
  return text;
}

inline std::string obstacle_yaml() { return shipped_yaml("obstacle_avoidance.yaml"); }

// Replaces the first occurrence of `from` (which must exist) by `to`.
inline std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the scenario";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The tests' temporary folder, one per process: test binaries of several build trees (or
// ctest -j) may run at once and must not write into each other's runs.
inline std::filesystem::path temp_root_path() {
  return std::filesystem::temp_directory_path() / ("wbtune-scenario-tests-" + std::to_string(::getpid()));
}

// Removes the process's temporary folder after the last test if every test passed; a failed
// run keeps it, with the files that show what went wrong.
class TempRootCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    std::error_code ignored;
    std::filesystem::remove_all(temp_root_path(), ignored);
  }
};
inline const bool temp_root_cleanup_registered = (::testing::AddGlobalTestEnvironment(new TempRootCleanup), true);

inline std::filesystem::path temp_root() {
  const auto root = temp_root_path();
  std::filesystem::create_directories(root);
  return root;
}

inline std::string write_temp(const std::string& name, const std::string& text) {
  const auto dir = temp_root();
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// A fresh path below the tests' temporary folder (which exists afterwards); nothing is at it.
inline std::string temp_dir(const std::string& name) {
  const auto dir = temp_root() / name;
  std::filesystem::remove_all(dir);
  return dir.string();
}

}  // namespace wbtune::scenario::testing
