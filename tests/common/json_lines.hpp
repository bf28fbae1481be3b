#pragma once
// Reads a JSON-lines file (trials.jsonl, runs.jsonl, a process's stdout) for the tests: one
// parsed value per non-empty line; a line that is not JSON fails the test with the parser's
// exception.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

inline std::vector<nlohmann::json> read_json_lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(nlohmann::json::parse(line));
  return lines;
}
