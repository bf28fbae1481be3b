#include "wbtune/io/line_log.hpp"

namespace wbtune::io {

LineLog::LineLog(const std::string& path, const std::vector<std::string>& kept_lines)
    : out_(path, CheckedFile::Mode::Truncate) {
  for (const std::string& line : kept_lines) out_.stream() << line << "\n";
  out_.flush();
}

void LineLog::append(const std::string& line) {
  out_.stream() << line << "\n";
  out_.flush();
}

}  // namespace wbtune::io
