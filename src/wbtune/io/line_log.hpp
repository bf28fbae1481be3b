#pragma once
// A JSON-lines results file (trials.jsonl, instances.jsonl, runs.jsonl) written as a run goes:
// opened anew (a checked file, io/checked_file.hpp: no symbolic link followed), then one line per
// append, flushed at once, so a killed run keeps every line it finished. The one way src/ writes
// such files.
// Errors: the constructor and append throw wbtune::Error naming the file and the system's reason
// ("No space left on device") when the file cannot be created or a line cannot be written.
#include "wbtune/io/checked_file.hpp"

#include <string>
#include <vector>

namespace wbtune::io {

class LineLog {
 public:
  // Creates (or empties) PATH and writes `kept_lines` first (a resumed run's intact lines).
  explicit LineLog(const std::string& path, const std::vector<std::string>& kept_lines = {});
  // One line (without its newline), flushed.
  void append(const std::string& line);
  // Flushes and closes; throws as append does when anything written failed.
  void close() { out_.close(); }
  const std::string& path() const { return out_.path(); }

 private:
  CheckedFile out_;
};

}  // namespace wbtune::io
