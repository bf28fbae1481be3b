#pragma once
// One study of `wbtune serve`: a scenario optimised in a results folder of its own, exactly as
// `wbtune optimize` would (trials.jsonl, the CSV logs, summary.json, the report), its trials run
// by a robot computer over HTTP (remote_executor.hpp). The optimisation loop runs in a thread
// of the study's own from construction until it ends: finished (summary written, then the
// report), failed (an Error, e.g. a log refused every time: continue with `serve --resume`), or
// interrupted (the server stopped).
#include "wbtune/scenario/trial_runner.hpp"
#include "wbtune/serve/remote_executor.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace wbtune::serve {

// What a study is created with (POST /studies; kept in the root's studies.json).
struct StudySpec {
  std::string name;      // [A-Za-z0-9_-], 1 to 64 characters
  std::string scenario;  // absolute path
  std::optional<std::string> optimizer, preset;
  std::optional<int> max_trials;
  std::optional<std::uint64_t> seed;
};
nlohmann::json to_json(const StudySpec& spec);
// Strict: an unknown or mistyped field, a bad name or optimiser is an Error naming `where` and the field.
StudySpec study_spec_from_json(const nlohmann::json& j, const std::string& where);
bool valid_study_name(const std::string& name);

class Study {
 public:
  enum class State { Running, Finished, Failed, Interrupted };

  // Loads the scenario (an Error names its file) and starts the loop; `resume` continues the run
  // already in `folder`.
  Study(StudySpec spec, std::string folder, double trial_timeout_s, int attempts, bool resume);
  ~Study();  // closes and joins
  Study(const Study&) = delete;
  Study& operator=(const Study&) = delete;

  const StudySpec& spec() const { return spec_; }
  const std::string& folder() const { return folder_; }
  RemoteExecutor& executor() { return executor_; }
  State state() const { return state_; }
  nlohmann::json status() const;  // {"study", "state", "folder", "scenario", "trials_logged", "error"}
  void close();                   // the loop ends at its next wait (interrupted)

 private:
  void run(bool resume);

  const StudySpec spec_;
  const std::string folder_;
  const scenario::TrialRunner runner_;
  RemoteExecutor executor_;
  std::atomic<State> state_{State::Running};
  mutable std::mutex mutex_;
  std::string error_;
  std::thread thread_;
};

std::string to_string(Study::State state);

}  // namespace wbtune::serve
