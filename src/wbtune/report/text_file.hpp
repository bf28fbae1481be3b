#pragma once
// Result files of the report (report.html, figures): written into the results folder as the
// run's own files are (scenario/checked_file.hpp), never through a symbolic link planted in
// their place, every write and the close checked; failures are wbtune::Error naming the file
// and the system's reason.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string_view>

namespace wbtune::report {

struct ResultFileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using ResultFile = std::unique_ptr<std::FILE, ResultFileCloser>;

// Creates or truncates `file` for writing (O_NOFOLLOW: a link in its place is refused).
ResultFile open_result_file(const std::filesystem::path& file);
// Flushes and closes, throwing Error("cannot write FILE: reason") when that fails.
void close_result_file(ResultFile file, const std::filesystem::path& path);

// Writes a whole text file.
void write_text_file(const std::filesystem::path& file, std::string_view text);

}  // namespace wbtune::report
