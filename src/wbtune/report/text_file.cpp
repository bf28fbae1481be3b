#include "wbtune/report/text_file.hpp"

#include "wbtune/common/error.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace wbtune::report {

ResultFile open_result_file(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int reason = errno;
    if (reason == ELOOP)
      throw Error("cannot write " + file.string() + ": a symbolic link is in its place (not followed)");
    throw Error("cannot write " + file.string() + ": " + std::strerror(reason));
  }
  std::FILE* stream = ::fdopen(fd, "wb");
  if (!stream) {
    const int reason = errno;
    ::close(fd);
    throw Error("cannot write " + file.string() + ": " + std::strerror(reason));
  }
  return ResultFile(stream);
}

void close_result_file(ResultFile file, const std::filesystem::path& path) {
  std::FILE* stream = file.release();
  const bool written = std::fflush(stream) == 0 && !std::ferror(stream);
  const int reason = errno;
  const bool closed = std::fclose(stream) == 0;
  if (!written || !closed) throw Error("cannot write " + path.string() + ": " + std::strerror(written ? errno : reason));
}

void write_text_file(const std::filesystem::path& file, std::string_view text) {
  ResultFile out = open_result_file(file);
  if (!text.empty() && std::fwrite(text.data(), 1, text.size(), out.get()) != text.size())
    throw Error("cannot write " + file.string() + ": " + std::strerror(errno));
  close_result_file(std::move(out), file);
}

}  // namespace wbtune::report
