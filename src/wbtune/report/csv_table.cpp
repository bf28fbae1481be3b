#include "wbtune/report/csv_table.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace wbtune::report {

namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(std::string_view(line).substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

}  // namespace

std::optional<std::size_t> CsvTable::find_column(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  return std::nullopt;
}

std::size_t CsvTable::column(std::string_view name) const {
  if (const auto index = find_column(name)) return *index;
  const std::string known = joined(columns);
  throw Error(file.string() + ": no column '" + std::string(name) + "' (columns: " + known + ")");
}

std::vector<double> CsvTable::values(std::string_view name) const {
  const std::size_t index = column(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(row[index]);
  return out;
}

CsvTable read_csv(const std::filesystem::path& file) {
  std::error_code ec;  // a named pipe or a device in a results folder would block the report: not opened
  if (std::filesystem::exists(file, ec) && !std::filesystem::is_regular_file(file, ec))
    throw Error(file.string() + ": is not a regular file (a named pipe, a device or a folder is not read)");
  std::ifstream in(file);
  if (!in) throw Error("cannot open " + file.string());
  CsvTable table;
  table.file = file;
  std::string line;
  if (!std::getline(in, line) || trim(line).empty()) throw Error(file.string() + ": empty file, expected a header line");
  table.columns = split(line);
  for (std::size_t i = 0; i < table.columns.size(); ++i)
    if (table.columns[i].empty())
      throw Error(file.string() + ": header column " + std::to_string(i + 1) + " has no name");

  std::vector<std::pair<int, std::string>> lines;
  for (int number = 2; std::getline(in, line); ++number)
    if (!trim(line).empty()) lines.emplace_back(number, line);

  for (std::size_t k = 0; k < lines.size(); ++k) {
    const auto& [number, text] = lines[k];
    const std::vector<std::string> fields = split(text);
    const bool last = k + 1 == lines.size();
    if (fields.size() != table.columns.size()) {
      if (last && fields.size() < table.columns.size()) {
        table.dropped_partial_last_row = true;
        break;
      }
      throw Error(file.string() + " line " + std::to_string(number) + ": " + std::to_string(fields.size()) +
                  " fields, expected " + std::to_string(table.columns.size()) + " (one per header column)");
    }
    std::vector<double> row(fields.size());
    bool partial = false;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      char* end = nullptr;
      errno = 0;
      row[i] = std::strtod(fields[i].c_str(), &end);
      if (fields[i].empty() || *end != '\0' || !std::isfinite(row[i])) {
        if (last && i + 1 == fields.size()) {  // the final number may be cut short; a cut number still parses
          partial = true;
          break;
        }
        throw Error(file.string() + " line " + std::to_string(number) + ", column '" + table.columns[i] +
                    "': expected a finite number, got '" + fields[i] + "'");
      }
    }
    if (partial) {
      table.dropped_partial_last_row = true;
      break;
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace wbtune::report
