#pragma once
// The robot files the project ships, listed from models/ rather than named in the tests, so a
// test runs on every model that is there and a renamed or added one is tested too:
//  * complete MJCF models: *.xml files whose <mujoco> element names the model
//    (<mujoco model="...">); include fragments (defaults, bodies, actuators) have no name;
//  * robot descriptions: *.robot.yaml files.
// Each list is sorted. A shipped list that is empty is a failure for the caller to report, not a
// reason to skip: the tests that use these lists assert that they are not empty.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace wbtune::test {

inline std::filesystem::path shipped_model_dir() { return std::filesystem::path(WBTUNE_SOURCE_DIR) / "models"; }

// True when the file's first <mujoco ...> tag carries a model="..." attribute.
inline bool names_its_model(const std::filesystem::path& file) {
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t tag = text.find("<mujoco");
  if (tag == std::string::npos) return false;
  const std::size_t end = text.find('>', tag);
  const std::string opening = text.substr(tag, end == std::string::npos ? std::string::npos : end - tag);
  return opening.find(" model=") != std::string::npos || opening.find("\tmodel=") != std::string::npos ||
         opening.find("\nmodel=") != std::string::npos;
}

inline std::vector<std::string> shipped_files(bool (*keep)(const std::filesystem::path&)) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(shipped_model_dir()))
    if (entry.is_regular_file() && keep(entry.path())) files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

inline std::vector<std::string> shipped_mjcf_models() {
  return shipped_files([](const std::filesystem::path& p) { return p.extension() == ".xml" && names_its_model(p); });
}

inline std::vector<std::string> shipped_descriptions() {
  return shipped_files([](const std::filesystem::path& p) {
    const std::string name = p.filename().string();
    return name.size() > 11 && name.ends_with(".robot.yaml");
  });
}

// A test-name-safe label: the path below models/ with every other character replaced by '_'.
inline std::string shipped_label(const std::string& file) {
  std::string label = std::filesystem::relative(file, shipped_model_dir()).string();
  for (char& c : label)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return label;
}

}  // namespace wbtune::test
