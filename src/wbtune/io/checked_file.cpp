#include "wbtune/io/checked_file.hpp"

#include "wbtune/common/error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <streambuf>
#include <vector>

namespace wbtune::io {

std::string file_kind(const std::string& path, LinkPolicy links) {
  struct stat st {};
  const int status = links == LinkPolicy::Follow ? stat(path.c_str(), &st) : lstat(path.c_str(), &st);
  if (status != 0) return "";  // missing: the caller says so
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISLNK(st.st_mode)) return "a symbolic link";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISFIFO(st.st_mode)) return "a named pipe (FIFO)";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

namespace {

std::string reason(int error) { return std::strerror(error); }

// A stream buffer over a file descriptor that remembers the first failed write's errno.
class FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd), buffer_(1 << 16) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  int error() const { return error_; }
  void set_error(int e) {
    if (!error_) error_ = e;
  }
  bool drain() {
    const char* p = pbase();
    while (p < pptr()) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        set_error(n < 0 ? errno : EIO);
        break;
      }
      p += n;
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return error_ == 0;
  }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
};

}  // namespace

struct CheckedFile::State {
  std::string path;
  int fd = -1;
  FdBuffer buffer;
  std::ostream stream;
  bool closed = false;
  State(std::string p, int f) : path(std::move(p)), fd(f), buffer(f), stream(&buffer) {}
};

CheckedFile::CheckedFile(std::string path, Mode mode) {
  const int flags = O_WRONLY | O_CREAT | O_NOFOLLOW | O_CLOEXEC | (mode == Mode::Exclusive ? O_EXCL : mode == Mode::Append ? O_APPEND : O_TRUNC);
  // O_NONBLOCK: a named pipe in the file's place is refused below instead of blocking the open.
  const int fd = ::open(path.c_str(), flags | O_NONBLOCK, 0644);
  if (fd < 0) {
    const int e = errno;
    const std::string there = file_kind(path, LinkPolicy::Describe);
    throw Error(path + ": cannot create the file (" + (there.empty() ? reason(e) : there + " is in its place; not followed") + ")");
  }
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error(path + ": cannot create the file (" + file_kind(path, LinkPolicy::Describe) + " is in its place)");
  }
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  state_ = std::make_unique<State>(std::move(path), fd);
  state_->stream.precision(9);
}

CheckedFile::CheckedFile(CheckedFile&&) noexcept = default;
CheckedFile& CheckedFile::operator=(CheckedFile&& other) noexcept {
  if (this != &other) {
    if (state_ && !state_->closed) {
      state_->buffer.drain();
      ::close(state_->fd);
    }
    state_ = std::move(other.state_);
  }
  return *this;
}

CheckedFile::~CheckedFile() {
  if (state_ && !state_->closed) {
    state_->buffer.drain();
    ::close(state_->fd);
  }
}

std::ostream& CheckedFile::stream() { return state_->stream; }

bool CheckedFile::failed() const { return state_->buffer.error() != 0 || state_->stream.bad(); }

std::string CheckedFile::error() const {
  if (!failed()) return "";
  const int e = state_->buffer.error();
  return state_->path + ": write failed (" + (e ? reason(e) : std::string("stream error")) + ")";
}

void CheckedFile::flush() {
  state_->stream.flush();
  state_->buffer.drain();
  if (failed()) throw Error(error());
}

void CheckedFile::close() {
  if (state_->closed) return;
  state_->stream.flush();
  state_->buffer.drain();
  state_->closed = true;
  if (::close(state_->fd) != 0) state_->buffer.set_error(errno);
  if (failed()) throw Error(error());
}

const std::string& CheckedFile::path() const { return state_->path; }

}  // namespace wbtune::io
