#include "wbtune/serve/study.hpp"

#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/optimizers/optimizer_registry.hpp"
#include "wbtune/record/json_fields.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/report/write_report.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace wbtune::serve {

namespace fs = std::filesystem;

bool valid_study_name(const std::string& name) {
  return !name.empty() && name.size() <= 64 &&
         std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
}

nlohmann::json to_json(const StudySpec& s) {
  nlohmann::json j{{"name", s.name}, {"scenario", s.scenario}};
  if (s.optimizer) j["optimizer"] = *s.optimizer;
  if (s.preset) j["preset"] = *s.preset;
  if (s.max_trials) j["max_trials"] = *s.max_trials;
  if (s.seed) j["seed"] = *s.seed;
  return j;
}

StudySpec study_spec_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw Error(where + ": expected a JSON object");
  for (const auto& [key, value] : j.items())
    if (key != "name" && key != "scenario" && key != "optimizer" && key != "preset" && key != "max_trials" && key != "seed")
      throw Error(where + ": unknown field '" + key + "' (the fields are name, scenario, optimizer, preset, max_trials, seed)");
  const record::JsonFields f(j, where);
  StudySpec s;
  s.name = f.string("name");
  if (!valid_study_name(s.name))
    throw Error(where + ": name '" + s.name + "': a study's name is 1 to 64 letters, digits, '_' or '-' (it names its folder)");
  s.scenario = fs::absolute(f.string("scenario")).lexically_normal().string();
  s.optimizer = f.optional_string("optimizer");
  const auto names = optimizers::optimizer_names();
  if (s.optimizer && std::find(names.begin(), names.end(), *s.optimizer) == names.end())
    throw Error(where + ": optimizer '" + *s.optimizer + "' is not one of:" + optimizers::optimizer_names_help());
  s.preset = f.optional_string("preset");
  const auto presets = optimizers::preset_names();
  if (s.preset && std::find(presets.begin(), presets.end(), *s.preset) == presets.end())
    throw Error(where + ": preset '" + *s.preset + "' is not one of " + joined(presets));
  s.max_trials = f.optional_integer("max_trials");
  if (s.max_trials && *s.max_trials < 1) throw Error(where + ": max_trials " + std::to_string(*s.max_trials) + ": expected at least 1");
  if (f.has("seed")) s.seed = f.unsigned_integer("seed");
  return s;
}

std::string to_string(Study::State state) {
  switch (state) {
    case Study::State::Running: return "running";
    case Study::State::Finished: return "finished";
    case Study::State::Failed: return "failed";
    case Study::State::Interrupted: return "interrupted";
  }
  return "unknown";
}

Study::Study(StudySpec spec, std::string folder, double trial_timeout_s, int attempts, bool resume)
    : spec_(std::move(spec)),
      folder_(std::move(folder)),
      runner_(scenario::load_scenario(spec_.scenario)),
      executor_(trial_timeout_s, attempts),
      thread_([this, resume] { run(resume); }) {}

Study::~Study() {
  close();
  if (thread_.joinable()) thread_.join();
}

void Study::close() { executor_.close(); }

void Study::run(bool resume) {
  std::ofstream progress(folder_ + ".progress.txt", std::ios::app);
  try {
    optim::TaskOptimizationOptions options;
    options.out_dir = folder_;
    options.optimizer = spec_.optimizer;
    options.preset = spec_.preset;
    options.max_trials = spec_.max_trials;
    options.seed = spec_.seed;
    options.resume = resume;
    options.executor = &executor_;
    options.progress = &progress;
    const record::RunSummary summary = optim::optimize_task(runner_, options);
    if (summary.optimisation && summary.optimisation->interrupted) {
      state_ = State::Interrupted;
    } else {
      if (!summary.already_finished) {
        try {
          report::write_report(folder_);
        } catch (const Error& e) {
          progress << "serve: the report could not be written: " << e.what() << std::endl;
        }
      }
      state_ = State::Finished;
    }
  } catch (const Interrupted& e) {
    std::lock_guard lock(mutex_);
    error_ = e.what();
    state_ = State::Interrupted;
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    error_ = e.what();
    state_ = State::Failed;
    progress << "serve: study " << spec_.name << " failed: " << e.what() << std::endl;
  }
  executor_.close();  // the loop has ended: an ask waiting for a trial answers now
}

nlohmann::json Study::status() const {
  nlohmann::json j{{"study", spec_.name}, {"state", to_string(state_)}, {"folder", folder_}, {"scenario", spec_.scenario}};
  std::size_t logged = 0;
  std::error_code ec;
  if (fs::exists(fs::path(folder_) / "trials.jsonl", ec)) logged = record::read_trial_log(fs::path(folder_) / "trials.jsonl").records.size();
  j["trials_logged"] = logged;
  std::lock_guard lock(mutex_);
  j["error"] = error_.empty() ? nlohmann::json(nullptr) : nlohmann::json(error_);
  return j;
}

}  // namespace wbtune::serve
