#include "wbtune/io/scratch_folder.hpp"

#include "wbtune/common/error.hpp"

#include <stdlib.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace wbtune::io {

namespace fs = std::filesystem;

namespace {

// The system's temporary folder; an Error naming it when the environment names no folder.
fs::path system_temp_folder() {
  try {
    return fs::temp_directory_path();
  } catch (const fs::filesystem_error& e) {
    // The variables temp_directory_path() reads, in its order (its error names no path).
    std::string folder = "/tmp", source;
    for (const char* variable : {"TMPDIR", "TMP", "TEMP", "TEMPDIR"})
      if (const char* value = std::getenv(variable)) {
        folder = value;
        source = std::string(" ($") + variable + ")";
        break;
      }
    throw Error("cannot make a scratch folder under '" + folder + "', the system's temporary folder" + source + ": " +
                e.code().message());
  }
}

}  // namespace

ScratchFolder::ScratchFolder(const std::string& prefix) : ScratchFolder(prefix, system_temp_folder()) {}

ScratchFolder::ScratchFolder(const std::string& prefix, const fs::path& parent) {
  if (prefix.find('/') != std::string::npos)
    throw Error("scratch folder prefix '" + prefix + "' holds a '/'; expected a plain name");
  std::string pattern = (parent / (prefix + "XXXXXX")).string();
  if (!mkdtemp(pattern.data()))
    throw Error("cannot make a scratch folder under '" + parent.string() + "': " + std::strerror(errno));
  path_ = pattern;
}

ScratchFolder::ScratchFolder(ScratchFolder&& other) noexcept : path_(std::move(other.path_)), keep_(other.keep_) {
  other.path_.clear();
}

ScratchFolder::~ScratchFolder() {
  if (keep_ || path_.empty()) return;
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

}  // namespace wbtune::io
