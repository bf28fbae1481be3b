#pragma once
// A numeric CSV file with one header line (trial_NNNN.csv, trial_NNNN_qpos.csv).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wbtune::report {

struct CsvTable {
  std::filesystem::path file;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // each row has columns.size() values
  bool dropped_partial_last_row = false;

  std::optional<std::size_t> find_column(std::string_view name) const;
  // Throws wbtune::Error naming the file and the missing column.
  std::size_t column(std::string_view name) const;
  std::vector<double> values(std::string_view name) const;
};

// Header names are trimmed of spaces. A last row with too few fields (a run killed while
// writing) is dropped; any other malformed row throws wbtune::Error with file, line and column.
CsvTable read_csv(const std::filesystem::path& file);

}  // namespace wbtune::report
