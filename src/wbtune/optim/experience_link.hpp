#pragma once
// A run's link to an experience store (experience/experience_store.hpp): the store's identity
// for a scenario, the model of its earlier trials (experience/contextual_model.hpp), the warm
// start that model gives the run's optimiser, and the run's own trials appended as they finish.
//   optimize --experience FILE        use and extend it
//   recommend SCENARIO --experience   use it, run nothing
// A scenario without a `context:` section is refused (there is nothing to tell its instances
// apart), as is a store of another scenario (StoreRefused, naming what differs). A resumed run
// learns from the trials its run.json says it began with and appends to its own row again. A store that
// cannot take a trial later (locked past its timeout, disk full) does not stop the run: the
// trial stays in trials.jsonl, and a warning says so (once) and, at the end, how many it missed.
#include "wbtune/experience/contextual_model.hpp"
#include "wbtune/experience/experience_store.hpp"
#include "wbtune/experience/warm_start_optimizer.hpp"
#include "wbtune/optimizers/optimizer.hpp"
#include "wbtune/record/run_info.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace wbtune::optim {

struct ExperienceOptions {
  std::string store;          // the SQLite file; created when absent (read_write)
  bool learn = true;          // append this run's trials
  experience::WarmStartSettings warm;
};

// What a store of this scenario is: its identity (scenario/scenario_context.hpp) and names.
// Throws Error naming the file when the scenario declares no context.
experience::StoreIdentity store_identity(const scenario::TrialRunner& runner);
// The model's boxes: the run's bounds, the context's declared ranges, the goal tolerance.
experience::ModelBoxes model_boxes(const scenario::TrialRunner& runner);
experience::ContextualSample contextual_sample(const experience::StoredTrial& trial);
// The model of the store's trials, none when it holds no trial with a goal error yet.
std::optional<experience::ContextualModel> experience_model(const scenario::TrialRunner& runner,
                                                            const std::vector<experience::StoredTrial>& trials, std::uint64_t seed = 1);
// What a store says to try first on the runner's instance (`recommend`, the Python module's
// recommend()): the model's best omega in the scenario's context, and what it learned from.
// Throws StoreRefused as ExperienceStore::open does, and Error for a store without a trial
// with a goal error.
struct StoreAdvice {
  experience::Recommendation recommendation;
  std::size_t trials = 0, runs = 0;
  Eigen::VectorXd length_scales;  // the model's, unit cube: omega's, then the context's
};
StoreAdvice store_advice(const scenario::TrialRunner& runner, const std::string& store);
// The store's form of one trial of a run in `context`.
experience::StoredTrial stored_trial(std::int64_t run_id, const record::TrialRecord& record, const Eigen::VectorXd& context);

class ExperienceLink {
 public:
  // Opens (or creates) the store and reads its trials: all of them for a new run, those up to
  // `resumed`'s mark for a resumed one (the same the run learned from when it began, whatever
  // was added since). `progress` gets one line saying what the run starts from. `seed` makes
  // the model's fit reproducible.
  ExperienceLink(const ExperienceOptions& options, const scenario::TrialRunner& runner, std::uint64_t seed, std::ostream* progress,
                 const std::optional<record::RunExperience>& resumed = std::nullopt);
  // The run's row in the store (a new row for a new run that learns, the row a resumed run
  // began with), before its first trial; what run.json records of it.
  record::RunExperience begin(const experience::RunInfo& run);

  // `inner` warm-started when the store had trials to learn from, else `inner` itself.
  std::unique_ptr<optimizers::Optimizer> wrap(std::unique_ptr<optimizers::Optimizer> inner) const;
  // Appends one finished trial (learn only); a store that refuses it is warned about, once.
  void keep(const record::TrialRecord& record);

  std::size_t trials_used() const { return used_; }
  bool resumed() const { return resumed_.has_value(); }
  std::size_t trials_missed() const { return missed_; }
  // The warning for trials the store missed; empty when it took them all.
  std::string missed_warning() const;

 private:
  ExperienceOptions options_;
  const scenario::TrialRunner& runner_;
  std::ostream* progress_;
  experience::ExperienceStore store_;
  std::int64_t run_id_ = 0;
  std::int64_t mark_ = 0;  // the last trial learned from
  std::optional<record::RunExperience> resumed_;
  std::size_t used_ = 0;
  std::size_t missed_ = 0;
  std::optional<experience::ContextualModel> model_;
};

}  // namespace wbtune::optim
