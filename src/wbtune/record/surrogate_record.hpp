#pragma once
// surrogate.json: the optimiser's surrogate (the GP's mean and standard deviation of the
// objective) on a grid over two omega components, the others held at the optimum. Written by
// optim/task_optimization for a BO run whose nominal trial failed; read by the report
// (report/results_reader, the surrogate figure).
//
// The JSON form (keys sorted): dims [i, j] (the omega components on the x and y axes), names
// (theirs), x, y (the grid values), mean, std (len(y) rows of len(x) values: mean[r][c] at
// (x[c], y[r])), samples (the omegas the optimiser observed, the replay left out), costs (their
// objectives), optimum (the omega the slice goes through), slice ({fixed: {"k": value} for each
// other component k} for an omega of more than two components, else null).
// Reading is strict: every field is required (every surrogate.json wbtune wrote has all of
// them), and shapes are checked: an Error names the file and the field.
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wbtune::record {

struct SurrogateRecord {
  std::array<int, 2> dims{0, 1};
  std::array<std::string, 2> names;
  std::vector<double> x, y;
  std::vector<std::vector<double>> mean;  // mean[r][c] at (x[c], y[r])
  std::vector<std::vector<double>> std;
  std::vector<std::vector<double>> samples;
  std::vector<double> costs;              // one per sample
  std::vector<double> optimum;
  std::map<int, double> slice_fixed;      // omega index -> value; empty for a 2-component omega
};

nlohmann::json to_json(const SurrogateRecord& surrogate);
// `where` names the source for messages (the file); throws Error naming it and the field.
SurrogateRecord surrogate_from_json(const nlohmann::json& j, const std::string& where);

SurrogateRecord read_surrogate_record(const std::filesystem::path& file);
// Writes FILE (write_json_file: replaced at once).
void write_surrogate_record(const std::filesystem::path& file, const SurrogateRecord& surrogate);

}  // namespace wbtune::record
