#pragma once
// The robot files the project ships, listed from models/ rather than named in the tests, so a
// test runs on every model that is there and a renamed or added one is tested too:
//  * complete MJCF models: *.xml files whose <mujoco> element names the model
//    (<mujoco model="...">); include fragments (defaults, bodies, actuators) have no name;
//  * URDF models: *.urdf files (always a whole robot);
//  * robot descriptions: *.robot.yaml files.
// Each list is sorted. A shipped list that is empty is a failure for the caller to report, not a
// reason to skip: the tests that use these lists assert that they are not empty. A model file
// that fits none of the rules (an .xml that names no model and that no other file includes, a
// .yaml that is not *.robot.yaml) is listed by unclassified_model_files(), which a test
// requires to be empty, so a new model is never silently left out of the lists.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace wbtune::test {

inline std::filesystem::path shipped_model_dir() { return std::filesystem::path(WBTUNE_SOURCE_DIR) / "models"; }

inline std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// True when the file's first <mujoco ...> tag carries a model="..." attribute.
inline bool names_its_model(const std::filesystem::path& file) {
  const std::string text = file_text(file);
  const std::size_t tag = text.find("<mujoco");
  if (tag == std::string::npos) return false;
  const std::size_t end = text.find('>', tag);
  const std::string opening = text.substr(tag, end == std::string::npos ? std::string::npos : end - tag);
  return opening.find(" model=") != std::string::npos || opening.find("\tmodel=") != std::string::npos ||
         opening.find("\nmodel=") != std::string::npos;
}

// Every listing takes the folder to list (models/ by default; the rules' own test uses another).
inline std::vector<std::string> shipped_files(bool (*keep)(const std::filesystem::path&),
                                              const std::filesystem::path& dir = shipped_model_dir()) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && keep(entry.path())) files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

inline std::vector<std::string> shipped_mjcf_models(const std::filesystem::path& dir = shipped_model_dir()) {
  return shipped_files([](const std::filesystem::path& p) { return p.extension() == ".xml" && names_its_model(p); }, dir);
}

inline std::vector<std::string> shipped_urdf_models(const std::filesystem::path& dir = shipped_model_dir()) {
  return shipped_files([](const std::filesystem::path& p) { return p.extension() == ".urdf"; }, dir);
}

// Every file some .xml under models/ includes (<include file="..."/>, relative to the includer).
inline std::set<std::filesystem::path> included_model_files(const std::filesystem::path& dir = shipped_model_dir()) {
  std::set<std::filesystem::path> included;
  const std::string tag = "<include file=\"";
  for (const std::string& file : shipped_files([](const std::filesystem::path& p) { return p.extension() == ".xml"; }, dir)) {
    const std::string text = file_text(file);
    for (std::size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) {
      const std::size_t begin = at + tag.size();
      const std::filesystem::path target = std::filesystem::path(file).parent_path() / text.substr(begin, text.find('"', begin) - begin);
      included.insert(std::filesystem::weakly_canonical(target));
    }
  }
  return included;
}

inline std::vector<std::string> shipped_descriptions(const std::filesystem::path& dir = shipped_model_dir()) {
  return shipped_files([](const std::filesystem::path& p) {
    const std::string name = p.filename().string();
    return name.size() > 11 && name.ends_with(".robot.yaml");
  }, dir);
}

// Model-like files the lists above would miss (see the top of this file); empty when every
// shipped model is tested.
inline std::vector<std::string> unclassified_model_files(const std::filesystem::path& dir = shipped_model_dir()) {
  const std::set<std::filesystem::path> included = included_model_files(dir);
  std::vector<std::string> files = shipped_files([](const std::filesystem::path& p) {
    return p.extension() == ".xml" || p.extension() == ".yaml" || p.extension() == ".yml";
  }, dir);
  std::erase_if(files, [&](const std::string& file) {
    const std::filesystem::path p(file);
    if (p.extension() == ".xml") return names_its_model(p) || included.count(std::filesystem::weakly_canonical(p)) > 0;
    return p.filename().string().ends_with(".robot.yaml");
  });
  return files;
}

// A test-name-safe label: the path below models/ with every other character replaced by '_'.
inline std::string shipped_label(const std::string& file) {
  std::string label = std::filesystem::relative(file, shipped_model_dir()).string();
  for (char& c : label)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return label;
}

}  // namespace wbtune::test
