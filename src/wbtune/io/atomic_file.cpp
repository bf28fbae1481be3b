#include "wbtune/io/atomic_file.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/io/checked_file.hpp"

#include <filesystem>
#include <system_error>

namespace wbtune::io {

namespace fs = std::filesystem;

void write_file_atomically(const std::string& path, std::string_view contents) {
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(path, ec)))
    throw Error(path + ": cannot write the file (a directory is in its place)");
  if (fs::symlink_status(tmp, ec).type() != fs::file_type::not_found && !fs::is_directory(fs::symlink_status(tmp, ec)))
    fs::remove(tmp, ec);
  CheckedFile out(tmp, CheckedFile::Mode::Exclusive);
  out.stream() << contents;
  out.close();
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(path + ": cannot write the file (" + ec.message() + ")");
  }
}

}  // namespace wbtune::io
