#include "wbtune/optim/results_folder.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string_view>

namespace wbtune::optim {

namespace fs = std::filesystem;

namespace {

std::optional<fs::path> canonical_or_none(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::canonical(p, ec);
  if (ec) return std::nullopt;
  return c;
}

// True when `ancestor` is `path` or one of its parents (both canonical).
bool is_same_or_ancestor(const fs::path& ancestor, const fs::path& path) {
  auto a = ancestor.begin(), p = path.begin();
  for (; a != ancestor.end(); ++a, ++p)
    if (p == path.end() || *a != *p) return false;
  return true;
}

// The git repository holding `start` (the nearest folder above it with a .git entry), if any.
std::optional<fs::path> repository_of(fs::path start) {
  std::error_code ec;
  for (fs::path p = start; !p.empty(); p = p.parent_path()) {
    if (fs::exists(p / ".git", ec)) return p;
    if (p == p.root_path()) break;
  }
  return std::nullopt;
}

bool is_home(const fs::path& dir) {
  const char* home = std::getenv("HOME");
  if (!home || !*home) return false;
  const auto h = canonical_or_none(home);
  return h && *h == dir;
}

// A tree that results must never be written into or above, and what to call it in a message.
struct ProtectedTree {
  fs::path path;
  std::string label;  // "wbtune's source tree", "the repository"
};

// wbtune's source tree, then the repositories holding the working directory and the inputs,
// each named once (the checkout is usually both the source tree and the working repository).
std::vector<ProtectedTree> protected_trees(const ResultsFolderRequest& r) {
  std::vector<ProtectedTree> trees;
  const auto add = [&trees](const fs::path& path, const char* label) {
    for (const ProtectedTree& t : trees)
      if (t.path == path) return;
    trees.push_back({path, label});
  };
  if (const auto source = canonical_or_none(WBTUNE_SOURCE_DIR)) add(*source, "wbtune's source tree");
  std::error_code ec;
  std::vector<fs::path> starts{fs::current_path(ec)};
  for (const std::string& input : r.inputs)
    if (const auto c = canonical_or_none(input)) starts.push_back(c->parent_path());
  for (const fs::path& start : starts)
    if (const auto repo = repository_of(start)) add(*repo, "the repository");
  return trees;
}

// Every reason (the header's order) why `dir` (canonical) must not hold results.
std::vector<std::string> refusal_reasons(const ResultsFolderRequest& r, const fs::path& dir) {
  std::vector<std::string> reasons;
  if (dir == dir.root_path()) reasons.push_back("it is the root folder");
  if (is_home(dir)) reasons.push_back("it is the home folder ($HOME)");
  std::error_code ec;
  const bool git = fs::exists(dir / ".git", ec);
  if (git) reasons.push_back("it is a git repository (it holds .git)");
  for (const ProtectedTree& tree : protected_trees(r)) {
    if (tree.path == dir && !git) reasons.push_back("it is " + tree.label + " " + tree.path.string());
    if (tree.path != dir && is_same_or_ancestor(dir, tree.path))
      reasons.push_back("it is an ancestor of " + tree.label + " " + tree.path.string());
  }
  return reasons;
}

void refuse_dangerous(const ResultsFolderRequest& r, const fs::path& dir) {
  const std::vector<std::string> reasons = refusal_reasons(r, dir);
  if (reasons.empty()) return;
  // Below $HOME is where results usually go; the other reasons suggest no place.
  throw Error(r.flag + " " + r.dir + ": refusing to write results into this folder: " + joined(reasons, std::string_view("; ")) +
              "; name a new folder" + (is_home(dir) ? " below it" : ""));
}

std::vector<fs::path> entries_of(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.path().filename() != kLockFileName) out.push_back(e.path());
  return out;
}

// Removes everything but the lock (taken by now, so no other run is writing there).
void clear_previous_run(const fs::path& dir) {
  std::error_code ec;
  for (const fs::path& e : entries_of(dir)) {
    fs::remove_all(e, ec);  // removes a link itself, never what it points to
    if (ec) throw Error(e.string() + ": --overwrite: cannot remove (" + ec.message() + ")");
  }
}

int take_lock(const ResultsFolderRequest& r, const fs::path& dir) {
  const std::string path = (dir / kLockFileName).string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK, 0644);
  if (fd < 0) throw Error(path + ": cannot create the results folder's lock file (" + std::strerror(errno) + ")");
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    char text[32] = {};
    const ssize_t n = pread(fd, text, sizeof text - 1, 0);
    ::close(fd);
    const std::string pid = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string("unknown");
    if (e == EWOULDBLOCK)
      throw Error(r.flag + " " + r.dir + ": another wbtune run (process " + pid.substr(0, pid.find('\n')) +
                  ") is writing to this folder; wait for it to finish or name another folder");
    throw Error(path + ": cannot lock (" + std::strerror(e) + ")");
  }
  const std::string pid = std::to_string(getpid()) + "\n";
  if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int e = errno;
    ::close(fd);
    throw Error(path + ": cannot write the lock file (" + std::strerror(e) + ")");
  }
  return fd;
}

}  // namespace

ResultsFolder::ResultsFolder(const ResultsFolderRequest& r) {
  if (r.dir.empty()) throw Error("no output directory given (" + r.flag + " DIR)");
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(r.dir, ec);
  if (ec && status.type() != fs::file_type::not_found)  // a name too long, a loop of links, no permission
    throw Error(r.flag + " " + r.dir + ": cannot use the output directory (" + ec.message() + ")");
  if (r.resume && !fs::is_directory(fs::status(r.dir, ec)))
    throw Error("--resume: " + r.dir + " is not a directory of a run (nothing to resume)");
  if (status.type() != fs::file_type::not_found && !fs::is_directory(fs::status(r.dir, ec)))
    throw Error(r.flag + " " + r.dir + ": cannot create the output directory (something that is not a folder is in its place)");
  fs::create_directories(r.dir, ec);
  if (ec || !fs::is_directory(r.dir, ec))
    throw Error(r.flag + " " + r.dir + ": cannot create the output directory (" + (ec ? ec.message() : "not a directory") + ")");
  const auto dir = canonical_or_none(r.dir);
  if (!dir) throw Error(r.flag + " " + r.dir + ": cannot resolve the folder's path");
  refuse_dangerous(r, *dir);
  if (::access(dir->c_str(), W_OK) != 0) throw Error(r.flag + " " + r.dir + ": the output directory is not writable");
  // Refused before anything (even the lock file) is created in it.
  const std::vector<fs::path> entries = entries_of(*dir);
  if (!entries.empty() && !r.resume && !r.overwrite)
    throw Error(r.flag + " " + r.dir + ": the folder is not empty (it holds " + entries.front().filename().string() +
                (entries.size() > 1 ? " and " + std::to_string(entries.size() - 1) + " more" : std::string()) +
                "); continue that run with --resume, replace it with --overwrite, or name a new folder");
  if (!entries.empty() && !r.resume) {
    std::error_code ec;
    bool looks_like_results = false;
    for (const char* name : {"run.json", "trials.jsonl", "summary.json"})
      looks_like_results = looks_like_results || fs::symlink_status(*dir / name, ec).type() != fs::file_type::not_found;
    if (!looks_like_results)
      throw Error(r.flag + " " + r.dir + ": --overwrite: the folder holds " + std::to_string(entries.size()) +
                  " entries but no run.json, trials.jsonl or summary.json; it does not look like a wbtune results folder, "
                  "so it is not cleared; name a new folder");
  }
  lock_fd_ = take_lock(r, *dir);
  try {
    if (!entries.empty() && !r.resume) clear_previous_run(*dir);
  } catch (...) {
    ::close(lock_fd_);
    throw;
  }
  dir_ = r.dir;
}

ResultsFolder::~ResultsFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // closing the descriptor releases the flock
}

}  // namespace wbtune::optim
