#include "wbtune/report/gnuplot.hpp"

#include <cstdio>

#include "wbtune/common/error.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace wbtune::report {
namespace fs = std::filesystem;

std::string gnuplot_quote(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') out += "''";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out + "'";
}

std::string axis_label(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " [" + unit + "]";
}

void run_gnuplot(const std::string& executable, const fs::path& script, const fs::path& expected_output) {
  const fs::path log = fs::path(script).replace_extension(".log");
  std::error_code ec;
  fs::remove(expected_output, ec);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // The script names its files relative to its own folder.
  const fs::path absolute_script = fs::absolute(script);
  posix_spawn_file_actions_addchdir_np(&actions, absolute_script.parent_path().c_str());
  std::string program = executable;
  std::string script_name = absolute_script.filename().string();
  std::vector<char*> argv{program.data(), script_name.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, executable.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    if (spawned == ENOENT)
      throw Error("cannot run '" + executable + "' to draw " + expected_output.filename().string() +
                  ": not found; install gnuplot (Debian package gnuplot-nox, see scripts/install-deps.sh)");
    throw Error("cannot run '" + executable + "' to draw " + expected_output.filename().string() + ": " +
                std::strerror(spawned));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error("waiting for gnuplot failed: " + std::string(std::strerror(errno)));
  }
  const auto output = [&] {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    if (s.size() > 2000) s = s.substr(0, 2000) + "...";
    return s;
  };
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string code = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status)) : "a signal";
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
      throw Error("cannot run '" + executable + "': not found; install gnuplot (Debian package gnuplot-nox)");
    throw Error("gnuplot failed (" + code + ") on " + script.string() + ":\n" + output());
  }
  if (!fs::exists(expected_output) || fs::file_size(expected_output) == 0)
    throw Error("gnuplot ran " + script.string() + " but wrote no " + expected_output.string() + ":\n" + output());
}

std::string gnuplot_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

}  // namespace wbtune::report
