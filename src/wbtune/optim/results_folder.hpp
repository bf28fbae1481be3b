#pragma once
// The results folder of a run (`--out DIR`), made safe before anything is written to it:
//  - refused outright: the root folder, the home folder ($HOME), a folder that is a git
//    repository (holds .git), wbtune's own source tree, and the repository holding the working
//    directory or an input file (request.inputs), or any ancestor of these (all compared as
//    canonical paths, so a link to one is refused too). A folder below them is fine. When a
//    folder is refused for several of these reasons the one message names every one of them,
//    in that order, e.g. "--out /root: refusing to write results into this folder: it is the
//    home folder ($HOME); it is an ancestor of wbtune's source tree /root/wbtune; name a new
//    folder below it" (no reason hides another, wherever the checkout is);
//  - a folder that already holds files is refused unless the run resumes it, or the user asked
//    to overwrite it (then it is cleared first, and only if it looks like a wbtune results
//    folder: it holds run.json, trials.jsonl or summary.json);
//  - locked for the life of the object with an advisory lock (flock on DIR/.wbtune.lock, which
//    holds the owner's process id): a second run on the same folder fails at once, naming the
//    first run's process.
// Every failure is an Error that names the flag, the folder and what to do.
#include <string>
#include <vector>

namespace wbtune::optim {

struct ResultsFolderRequest {
  std::string dir;
  std::string flag = "--out";         // how the user named the folder, for messages
  bool resume = false;                 // the folder is expected to hold the run
  bool overwrite = false;              // clear a previous run's folder first
  std::vector<std::string> inputs;     // files the run reads (a repository holding them is refused)
};

class ResultsFolder {
 public:
  explicit ResultsFolder(const ResultsFolderRequest& request);
  ResultsFolder(const ResultsFolder&) = delete;
  ResultsFolder& operator=(const ResultsFolder&) = delete;
  ~ResultsFolder();  // releases the lock

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  int lock_fd_ = -1;
};

// The name of the lock file inside a results folder (ignored when checking it is empty).
inline constexpr const char* kLockFileName = ".wbtune.lock";

}  // namespace wbtune::optim
