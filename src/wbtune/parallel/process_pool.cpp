#include "wbtune/parallel/process_pool.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/parallel/result_text.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace wbtune::parallel {

namespace fs = std::filesystem;

namespace {

fs::path result_file(const fs::path& dir, const std::string& name, int index) {
  return dir / (name + "_" + std::to_string(index) + ".result");
}

// In the child: never returns, never runs the parent's exit handlers or flushes its buffers.
[[noreturn]] void run_child(const Job& job, int index, const fs::path& file) {
  JobResult result;
  try {
    result.value = job(index);
  } catch (const std::exception& e) {
    result = {"", *e.what() ? e.what() : "unknown exception"};  // an error is never empty
  } catch (...) {
    result = {"", "unknown exception"};
  }
  int code = 0;
  try {
    const fs::path partial = file.string() + ".partial";
    {
      std::ofstream out(partial, std::ios::binary | std::ios::trunc);
      out << result_text(result);
      out.flush();
      if (!out) code = 3;
    }
    if (code == 0) fs::rename(partial, file);  // the parent never sees a half-written result
  } catch (...) {
    code = 4;
  }
  std::cerr.flush();
  _exit(code);
}

std::string describe_status(int status) {
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  return "ended with wait status " + std::to_string(status);
}

JobResult collect(const fs::path& file, int status, const std::string& name, int index) {
  std::ifstream in(file, std::ios::binary);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && in) {
    std::ostringstream text;
    text << in.rdbuf();
    if (std::optional<JobResult> result = result_from_text(text.str())) return *result;
    return {"", file.string() + ": unreadable result of " + name + " job " + std::to_string(index) +
                    " (it starts with neither 'value' nor 'error')"};
  }
  return {"", "the worker process of " + name + " job " + std::to_string(index) + " " + describe_status(status)};
}

}  // namespace

ChildJob start_child(const Job& job, int index, const fs::path& scratch_dir, const std::string& name) {
  ChildJob child{-1, index, name, result_file(scratch_dir, name, index)};
  std::error_code ec;
  fs::remove(child.file, ec);
  std::cout.flush();  // a child must not inherit (and later repeat) buffered output
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t parent = getpid();
  child.pid = fork();
  if (child.pid < 0) throw Error(std::string("fork() failed for a worker process: ") + std::strerror(errno));
  if (child.pid == 0) {
    // A worker dies with its parent (even by kill -9): an orphan would go on writing the
    // files of a trial that the next --resume runs again.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(5);
    run_child(job, index, child.file);
  }
  return child;
}

namespace {

JobResult collect_and_remove(const ChildJob& child, int status) {
  JobResult result = collect(child.file, status, child.name, child.index);
  std::error_code ec;
  fs::remove(child.file, ec);
  return result;
}

// The error of a waitpid() that failed for `child`.
JobResult wait_failed(const ChildJob& child) {
  return {"", std::string("waitpid() failed for the worker process of ") + child.name + " job " + std::to_string(child.index) +
                  ": " + std::strerror(errno)};
}

}  // namespace

std::optional<JobResult> poll_child(const ChildJob& child) {
  int status = 0;
  pid_t pid = 0;
  while ((pid = waitpid(child.pid, &status, WNOHANG)) < 0 && errno == EINTR) {
  }
  if (pid == 0) return std::nullopt;
  if (pid < 0) return wait_failed(child);
  return collect_and_remove(child, status);
}

JobResult wait_child(const ChildJob& child) {
  int status = 0;
  pid_t pid = 0;
  while ((pid = waitpid(child.pid, &status, 0)) < 0 && errno == EINTR) {
  }
  if (pid < 0) return wait_failed(child);
  return collect_and_remove(child, status);
}

void stop_child(const ChildJob& child) {
  if (child.pid <= 0) return;
  kill(child.pid, SIGTERM);
  int status = 0;
  while (waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::error_code ec;
  fs::remove(child.file, ec);
}

JobDone in_item_order(JobDone on_done) {
  struct State {
    int next = 0;
    std::map<int, JobResult> held;
  };
  auto state = std::make_shared<State>();
  return [state, on_done = std::move(on_done)](int index, const JobResult& result) {
    state->held[index] = result;
    for (auto it = state->held.find(state->next); it != state->held.end(); it = state->held.find(state->next)) {
      const JobResult ready = std::move(it->second);
      state->held.erase(it);
      on_done(state->next++, ready);
    }
  };
}

int worker_count(int requested, std::ostream* note) {
  if (requested < 1) throw Error("--jobs must be >= 1, got " + std::to_string(requested));
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  const int cores = online > 0 ? static_cast<int>(std::min<long>(online, 1 << 20)) : 1;
  const char* allow = std::getenv("WBTUNE_JOBS_OVERSUBSCRIBE");
  if (requested <= cores || (allow && std::string(allow) == "1")) return requested;
  if (note)
    *note << "--jobs " << requested << ": capped at " << cores << ", the number of cores of this machine (more workers "
          << "only compete for them; set WBTUNE_JOBS_OVERSUBSCRIBE=1 to start " << requested << ")" << std::endl;
  return cores;
}

void run_in_processes(int count, int workers, const fs::path& scratch_dir, const std::string& name, const Job& job,
                      const JobDone& on_done) {
  static bool noted = false;  // say it once per process, not once per pool
  workers = worker_count(workers, noted ? nullptr : &std::cerr);
  noted = true;
  std::error_code ec;
  fs::create_directories(scratch_dir, ec);
  if (ec || !fs::is_directory(scratch_dir))
    throw Error(scratch_dir.string() + ": cannot create the worker scratch folder (" + ec.message() + ")");

  std::map<pid_t, int> running;  // pid -> job index
  int next = 0;
  // After an error in the parent: stop the children still at work and wait for them.
  const auto reap_all = [&] {
    for (const auto& [pid, index] : running) kill(pid, SIGTERM);
    for (const auto& [pid, index] : running) {
      int status = 0;
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    running.clear();
  };
  try {
    while (next < count || !running.empty()) {
      while (next < count && static_cast<int>(running.size()) < workers) {
        const fs::path file = result_file(scratch_dir, name, next);
        fs::remove(file, ec);
        std::cout.flush();  // a child must not inherit (and later repeat) buffered output
        std::cerr.flush();
        std::fflush(nullptr);
        const pid_t pid = fork();
        if (pid < 0) throw Error(std::string("fork() failed for a benchmark worker: ") + std::strerror(errno));
        if (pid == 0) run_child(job, next, file);
        running[pid] = next++;
      }
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0) {
        if (errno == EINTR) continue;
        throw Error(std::string("waitpid() failed while running benchmark workers: ") + std::strerror(errno));
      }
      const auto it = running.find(pid);
      if (it == running.end()) continue;  // not one of ours
      const int index = it->second;
      running.erase(it);
      const fs::path file = result_file(scratch_dir, name, index);
      const JobResult result = collect(file, status, name, index);
      fs::remove(file, ec);
      on_done(index, result);
    }
  } catch (...) {
    reap_all();
    throw;
  }
}

}  // namespace wbtune::parallel
