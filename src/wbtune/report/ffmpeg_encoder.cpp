#include "wbtune/report/ffmpeg_encoder.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace wbtune::report {
namespace fs = std::filesystem;

namespace {

bool is_executable_file(const fs::path& path) {
  struct stat info {};
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) && access(path.c_str(), X_OK) == 0;
}

// The last lines of ffmpeg's messages, for an error.
std::string tail_of(const fs::path& log) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  std::string text;
  for (std::size_t i = lines.size() > 6 ? lines.size() - 6 : 0; i < lines.size(); ++i) text += "\n  " + lines[i];
  return text.empty() ? " (it printed nothing)" : ":" + text;
}

// Writes all of `size` bytes, with SIGPIPE blocked in this thread so that a dead ffmpeg shows
// up as EPIPE instead of killing the process. False when ffmpeg stopped reading.
bool write_all(int fd, const std::uint8_t* bytes, std::size_t size) {
  sigset_t pipe_signal, previous;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &previous);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(fd, bytes, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  if (!ok && errno == EPIPE) {  // take the pending SIGPIPE before unblocking it
    const timespec zero{0, 0};
    sigtimedwait(&pipe_signal, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return ok;
}

}  // namespace

std::string find_executable(const std::string& program) {
  if (program.empty()) return {};
  if (program.find('/') != std::string::npos) return is_executable_file(program) ? fs::absolute(program).string() : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (is_executable_file(candidate)) return candidate.string();
  }
  return {};
}

FfmpegEncoder::FfmpegEncoder(const fs::path& file, int width, int height, const EncoderSettings& settings)
    : file_(file), partial_(file.string() + ".partial.mp4"), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    throw Error("movie frame size must be positive and even, got " + std::to_string(width) + " x " + std::to_string(height));
  if (!(settings.fps > 0.0 && settings.fps <= 240.0))
    throw Error("movie frame rate must be in (0, 240] frames per second, got " + number_text(settings.fps));
  ffmpeg_ = find_executable(settings.ffmpeg);
  if (ffmpeg_.empty())
    throw Error("'" + settings.ffmpeg + "' not found" + (settings.ffmpeg.find('/') == std::string::npos ? " on PATH" : "") +
                ": movies are encoded by ffmpeg (Debian package ffmpeg; scripts/install-deps.sh installs it)");
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(file.string() + ": cannot write the movie: folder " + dir.string() + " does not exist");
  log_ = file.string() + ".ffmpeg-log.txt";
  // ffmpeg -y would write through a link planted at its output: remove the link (never a target).
  if (fs::is_symlink(partial_, ec)) fs::remove(partial_, ec);

  char size[32], rate[32], crf[16];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", settings.fps);
  std::snprintf(crf, sizeof crf, "%d", settings.crf);
  std::vector<std::string> args{ffmpeg_, "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", rate, "-i", "pipe:0",
                                "-an", "-c:v", "libx264", "-preset", settings.preset, "-crf", crf,
                                "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", partial_.string()};
  // -nostdin only stops ffmpeg reading keyboard commands; the frames still come on pipe:0.
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw Error(std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, ffmpeg_.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (spawned != 0) {
    close(fds[1]);
    throw Error("cannot start " + ffmpeg_ + ": " + std::strerror(spawned));
  }
  pid_ = pid;
  pipe_ = fds[1];
}

FfmpegEncoder::~FfmpegEncoder() {
  if (pid_ < 0) return;
  stop_child();
  std::error_code ec;
  fs::remove(partial_, ec);
  fs::remove(log_, ec);
}

void FfmpegEncoder::stop_child() {
  if (pipe_ >= 0) close(pipe_);
  pipe_ = -1;
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
  }
  pid_ = -1;
}

void FfmpegEncoder::fail(const std::string& what) {
  const std::string messages = tail_of(log_);
  stop_child();
  std::error_code ec;
  fs::remove(partial_, ec);
  fs::remove(log_, ec);
  throw Error(file_.string() + ": " + what + "; ffmpeg (" + ffmpeg_ + ") said" + messages);
}

void FfmpegEncoder::write(const RgbImage& frame) {
  if (pid_ < 0) throw Error(file_.string() + ": the movie is already finished");
  if (frame.width != width_ || frame.height != height_)
    throw Error(file_.string() + ": frame " + std::to_string(frames_) + " is " + std::to_string(frame.width) + " x " +
                std::to_string(frame.height) + ", the movie is " + std::to_string(width_) + " x " + std::to_string(height_));
  if (!write_all(pipe_, frame.pixels.data(), frame.pixels.size())) fail("ffmpeg stopped reading frames");
  ++frames_;
}

void FfmpegEncoder::finish() {
  if (pid_ < 0) throw Error(file_.string() + ": the movie is already finished");
  close(pipe_);
  pipe_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
  pid_ = -1;
  std::error_code ec;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string messages = tail_of(log_);
    fs::remove(partial_, ec);
    fs::remove(log_, ec);
    throw Error(file_.string() + ": ffmpeg (" + ffmpeg_ + ") failed with " +
                (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status)) : std::string("a signal")) +
                messages);
  }
  fs::remove(log_, ec);
  fs::rename(partial_, file_, ec);
  if (ec) throw Error(file_.string() + ": cannot move the finished movie into place (" + ec.message() + ")");
}

}  // namespace wbtune::report
