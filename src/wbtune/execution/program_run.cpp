#include "wbtune/execution/program_run.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/stop_request.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace wbtune::execution {

namespace {

using Clock = std::chrono::steady_clock;

void pause_briefly() {
  const timespec delay{0, 2'000'000};  // 2 ms: a trial takes seconds
  nanosleep(&delay, nullptr);
}

// The environment of the child: this process's, with `extra` set over it.
std::vector<std::string> child_environment(const std::map<std::string, std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    if (!extra.count(name)) env.push_back(entry);
  }
  for (const auto& [name, value] : extra) env.push_back(name + "=" + value);
  return env;
}

// Waits up to `grace` for the child; true when it was reaped.
bool reap_within(pid_t pid, int& status, std::chrono::milliseconds grace) {
  const auto until = Clock::now() + grace;
  while (Clock::now() < until) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid || (r < 0 && errno == ECHILD)) return true;
    pause_briefly();
  }
  return false;
}

void kill_group(pid_t pid, int& status) {
  kill(-pid, SIGTERM);
  if (reap_within(pid, status, std::chrono::milliseconds(2000))) {
    kill(-pid, SIGKILL);  // what the program started may outlive it
    return;
  }
  kill(-pid, SIGKILL);
  waitpid(pid, &status, 0);
}

}  // namespace

std::string ProgramRun::describe() const {
  switch (end) {
    case End::Exited: return "exited with status " + std::to_string(code);
    case End::Signalled: return "killed by signal " + std::to_string(code) + " (" + strsignal(code) + ")";
    case End::TimedOut: return "timed out";
    case End::Stopped: return "stopped on request";
  }
  return "ended";
}

ProgramRun run_program(const std::string& command, const std::map<std::string, std::string>& environment,
                       const std::string& output_file, double timeout_s) {
  const int out = open(output_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (out < 0) throw Error(output_file + ": cannot open the trial program's output file (" + std::strerror(errno) + ")");
  const std::vector<std::string> env_text = child_environment(environment);
  std::vector<char*> envp;
  for (const std::string& e : env_text) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const char* argv[] = {"sh", "-c", command.c_str(), nullptr};
  const pid_t parent = getpid();
  const auto started = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    close(out);
    throw Error(std::string("cannot start the trial program: fork() failed (") + std::strerror(errno) + ")");
  }
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(126);
    const int in = open("/dev/null", O_RDONLY);
    if (in >= 0) dup2(in, 0);
    dup2(out, 1);
    dup2(out, 2);
    execve("/bin/sh", const_cast<char* const*>(argv), envp.data());
    _exit(127);
  }
  close(out);
  setpgid(pid, pid);  // also here, so a kill right away reaches the group
  ProgramRun run;
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) throw Error(std::string("waitpid() failed for the trial program: ") + std::strerror(errno));
    if (stop_requested() || std::chrono::duration<double>(Clock::now() - started).count() > timeout_s) {
      run.end = stop_requested() ? ProgramRun::End::Stopped : ProgramRun::End::TimedOut;
      kill_group(pid, status);
      run.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
      return run;
    }
    pause_briefly();
  }
  run.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  if (WIFSIGNALED(status)) {
    run.end = ProgramRun::End::Signalled;
    run.code = WTERMSIG(status);
  } else {
    run.code = WEXITSTATUS(status);
  }
  return run;
}

std::string file_tail(const std::string& path, std::size_t max_chars) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.size() > max_chars ? "..." + s.substr(s.size() - max_chars) : s;
}

}  // namespace wbtune::execution
