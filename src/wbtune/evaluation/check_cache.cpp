#include "wbtune/evaluation/check_cache.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/io/file_hash.hpp"

#include <fstream>
#include <sstream>

namespace wbtune::evaluation {

std::string file_fingerprint(const std::string& file) {
  std::ostringstream text;
  text << std::hex << io::fnv1a_of_file(file).value_or(0xcbf29ce484222325ULL);  // unreadable: the hash of nothing
  return text.str();
}

record::CheckKey check_key(const std::string& scenario_file, const std::string& fingerprint, const InstanceParameters& parameters,
                           int levels) {
  return {scenario_file, fingerprint, parameters, levels};
}

std::map<std::string, InstanceCheck> earlier_checks(const std::string& file) {
  std::map<std::string, InstanceCheck> checks;
  if (file.empty()) return checks;
  std::ifstream in(file);
  if (!in) throw Error("--reuse-checks: cannot read " + file);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    record::InstanceLine earlier;
    try {
      earlier = record::instance_line_from_text(line, file + " line " + std::to_string(number));
    } catch (const Error& e) {
      throw Error(std::string("--reuse-checks: ") + e.what());
    }
    // A check that could not run (a crash, a setup error) says nothing about the instance.
    if (!earlier.check_key || earlier.check.reason.rfind("dropped: the check could not run", 0) == 0) continue;
    checks[record::to_text(*earlier.check_key)] = earlier.check;
  }
  return checks;
}

}  // namespace wbtune::evaluation
