#pragma once
// Writes a whole text file or throws wbtune::Error naming it (unwritable results directory).
#include <filesystem>
#include <string_view>

namespace wbtune::report {

void write_text_file(const std::filesystem::path& file, std::string_view text);

}  // namespace wbtune::report
