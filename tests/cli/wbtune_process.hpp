#pragma once
// The real `wbtune` executable (WBTUNE_BINARY, set by CMake) as a child process: started with
// arguments, its stdout and stderr captured in files, waited for or signalled, so tests see
// exactly what a user sees: the exit status, the messages, a signal.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace wbtune::cli::testing {

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Complete lines (ending in a newline) of a file that is being written.
inline std::vector<std::string> complete_lines(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  std::vector<std::string> lines;
  for (std::size_t start = 0, end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(text.substr(start, end - start));
  return lines;
}

// The size of a file that may not exist yet (0 then).
inline std::uintmax_t size_of(const std::filesystem::path& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  return ec ? 0 : size;
}

// A fresh, empty directory below the system's temporary folder.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "wbtune-cli-tests" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct Finished {
  bool exited = false;  // false: killed by a signal
  int exit_code = -1;
  int signal = 0;
  bool core_dumped = false;
  std::string out, err;
};

class WbtuneProcess {
 public:
  // Starts `wbtune args...` in `work_dir` (where a core file or MUJOCO_LOG.TXT would land).
  WbtuneProcess(const std::vector<std::string>& args, const std::filesystem::path& work_dir)
      : out_path_(work_dir / "stdout.txt"), err_path_(work_dir / "stderr.txt") {
    std::vector<std::string> argv_text{WBTUNE_BINARY};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    pid_ = fork();
    if (pid_ == 0) {
      // Child: only async-signal-safe calls until exec.
      std::vector<char*> argv;
      for (std::string& a : argv_text) argv.push_back(a.data());
      argv.push_back(nullptr);
      const int out = open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0 || chdir(work_dir.c_str()) != 0) _exit(126);
      execv(argv[0], argv.data());
      _exit(127);
    }
    EXPECT_GT(pid_, 0) << "fork failed";
  }
  WbtuneProcess(const WbtuneProcess&) = delete;
  WbtuneProcess& operator=(const WbtuneProcess&) = delete;
  ~WbtuneProcess() {
    if (pid_ > 0 && !waited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  void send(int signal) const { kill(pid_, signal); }
  bool running() const {
    return !waited_ && waitpid(pid_, nullptr, WNOHANG) == 0;
  }

  Finished wait() {
    Finished f;
    int status = 0;
    if (!waited_ && waitpid(pid_, &status, 0) == pid_) {
      f.exited = WIFEXITED(status);
      f.exit_code = f.exited ? WEXITSTATUS(status) : -1;
      f.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      f.core_dumped = WIFSIGNALED(status) && WCOREDUMP(status);
    }
    waited_ = true;
    f.out = read_file(out_path_);
    f.err = read_file(err_path_);
    return f;
  }

 private:
  std::filesystem::path out_path_, err_path_;
  pid_t pid_ = -1;
  bool waited_ = false;
};

// Runs `wbtune args...` to the end.
inline Finished run_wbtune(const std::vector<std::string>& args, const std::filesystem::path& work_dir) {
  WbtuneProcess process(args, work_dir);
  return process.wait();
}

}  // namespace wbtune::cli::testing
