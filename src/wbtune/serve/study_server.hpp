#pragma once
// `wbtune serve`: studies over HTTP with JSON, for a robot computer that runs its own loop
// (cpp-httplib, Debian's libcpp-httplib-dev). Every study is a results folder below the root,
// ROOT/NAME, written exactly as `wbtune optimize --out ROOT/NAME` writes one; ROOT/studies.json
// lists the studies, so that `serve --resume` reopens them after a restart and each continues
// its run (optimize --resume). The API (bodies and answers are JSON unless said):
//   POST /studies                        {"name", "scenario", ["optimizer", "preset", "max_trials", "seed"]}
//                                        -> 201 the study's status
//   GET  /studies                        -> {"studies": [status...]}
//   GET  /studies/NAME                   -> status {"study", "state", "folder", "scenario", "trials_logged", "error"}
//   POST /studies/NAME/ask[?wait=S]      -> 200 {"trial", "trial_id", "attempt", "reference", "reference_csv", "tell"}
//                                           (the same trial until its log is accepted; its timeout starts at the
//                                           first ask), or, after waiting up to S s (default 30) for the
//                                           optimiser, 202 {"state"} (ask again), or 200 {"done": true, "summary"}
//   POST /studies/NAME/trials/ID/log     the executed log as CSV (text/csv), or {"log": CSV, ["qpos": CSV]}
//                                        -> 200 {"accepted": true, "outcome"} or 422 {"error", "attempts_left"}
//   GET  /studies/NAME/summary           -> summary.json (404 before the study ends)
//   GET  /studies/NAME/trials            -> {"trials": [trials.jsonl records]}
// Refusals are {"error": message} with 400 (not JSON, a bad field), 401 (no or a wrong token),
// 404 (no such study or route), 409 (a study that exists; a tell for a trial not asked or told
// already), 413 (a body over the limit), 422 (a log refused: the trial may be told again).
// The server binds to 127.0.0.1 unless told otherwise; beyond the loopback it needs a token,
// and when it has one every request must carry it ("Authorization: Bearer TOKEN").
#include "wbtune/serve/study.hpp"

#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace httplib {
class Server;
}

namespace wbtune::serve {

struct ServeSettings {
  std::string root;
  std::string host = "127.0.0.1";
  int port = 8750;          // 0: any free port (bind() says which)
  std::string token;        // required when host is not a loopback address
  double trial_timeout_s = 600.0;
  int attempts = 3;
  bool resume = false;      // reopen the studies of ROOT/studies.json
  std::size_t max_body_bytes = 64u << 20;
};

bool is_loopback(const std::string& host);

class StudyServer {
 public:
  // Checks the settings (a token beyond the loopback) and the root (made when missing; one that
  // holds files is refused unless resume; with resume, its studies are reopened). Throws Error.
  explicit StudyServer(ServeSettings settings);
  ~StudyServer();

  int bind();     // binds host:port; returns the port. Throws Error naming the address.
  void listen();  // serves until stop()
  void stop();    // every study stops (interrupted), then the server

 private:
  void add_routes();
  void add_study(const StudySpec& spec, bool resume);
  void write_registry() const;
  std::shared_ptr<Study> find(const std::string& name) const;

  ServeSettings settings_;
  std::unique_ptr<httplib::Server> server_;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Study>> studies_;  // by name, in creation order of studies.json
  std::vector<StudySpec> specs_;
  std::shared_ptr<void> root_lock_;
};

}  // namespace wbtune::serve
