#include "wbtune/report/text_file.hpp"

#include "wbtune/common/error.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

namespace wbtune::report {

void write_text_file(const std::filesystem::path& file, std::string_view text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot write " + file.string() + ": " + std::strerror(errno));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw Error("cannot write " + file.string() + ": " + std::strerror(errno));
}

}  // namespace wbtune::report
