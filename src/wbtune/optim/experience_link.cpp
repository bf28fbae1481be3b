#include "wbtune/optim/experience_link.hpp"

#include "wbtune/common/error.hpp"

namespace wbtune::optim {

namespace {

std::vector<double> as_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

experience::StoreIdentity store_identity(const scenario::TrialRunner& runner) {
  const scenario::Scenario& s = runner.scenario();
  if (!s.context.declared())
    throw Error(s.file + ": declares no context: section, so its instances cannot be told apart for experience "
                "(see docs/experience.md and scenarios/heavy_weight.yaml)");
  return {s.context.identity, s.name, s.context.names(), runner.variable_names()};
}

experience::ModelBoxes model_boxes(const scenario::TrialRunner& runner) {
  const scenario::ScenarioContext& c = runner.scenario().context;
  experience::ModelBoxes boxes;
  boxes.omega_low = runner.bounds().lower;
  boxes.omega_high = runner.bounds().upper;
  boxes.context_low.resize(static_cast<Eigen::Index>(c.entries.size()));
  boxes.context_high.resize(boxes.context_low.size());
  for (std::size_t i = 0; i < c.entries.size(); ++i) {
    boxes.context_low(static_cast<Eigen::Index>(i)) = c.entries[i].low;
    boxes.context_high(static_cast<Eigen::Index>(i)) = c.entries[i].high;
  }
  boxes.goal_tolerance = runner.scenario().termination.goal_tolerance;
  return boxes;
}

experience::ContextualSample contextual_sample(const experience::StoredTrial& t) {
  experience::ContextualSample sample;
  sample.omega = Eigen::Map<const Eigen::VectorXd>(t.omega.data(), static_cast<Eigen::Index>(t.omega.size()));
  sample.context = Eigen::Map<const Eigen::VectorXd>(t.context.data(), static_cast<Eigen::Index>(t.context.size()));
  sample.closest_goal_error_m = t.closest_goal_error_m;
  sample.success = t.success;
  sample.failed = t.failure.has_value();
  return sample;
}

std::optional<experience::ContextualModel> experience_model(const scenario::TrialRunner& runner,
                                                            const std::vector<experience::StoredTrial>& trials, std::uint64_t seed) {
  std::vector<experience::ContextualSample> samples;
  bool any_goal_error = false;
  for (const experience::StoredTrial& t : trials) {
    samples.push_back(contextual_sample(t));
    any_goal_error = any_goal_error || t.closest_goal_error_m.has_value();
  }
  if (!any_goal_error) return std::nullopt;
  return experience::ContextualModel(model_boxes(runner), samples, seed);
}

StoreAdvice store_advice(const scenario::TrialRunner& runner, const std::string& store) {
  const experience::ExperienceStore opened = experience::ExperienceStore::open(store, store_identity(runner), experience::OpenMode::read_only);
  const std::vector<experience::StoredTrial> trials = opened.trials();
  const std::optional<experience::ContextualModel> model = experience_model(runner, trials);
  if (!model)
    throw Error(store + ": holds " + std::to_string(trials.size()) +
                " trials, none with a goal error to learn from: run `optimize --experience` on some instances first");
  return {model->best(runner.scenario().context.values), trials.size(), opened.runs().size(), model->length_scales()};
}

experience::StoredTrial stored_trial(std::int64_t run_id, const record::TrialRecord& record, const Eigen::VectorXd& context) {
  experience::StoredTrial t;
  t.run_id = run_id;
  t.trial = record.trial;
  t.context = as_std(context);
  t.omega = record.omega;
  t.objective = record.cost.objective;
  t.j_T = record.cost.j_T;
  t.success = record.success;
  t.fell = record.fell;
  t.failure = record.failure;
  t.goal_error_m = record.goal_error_m;
  t.closest_goal_error_m = record.closest_goal_error_m;
  return t;
}

ExperienceLink::ExperienceLink(const ExperienceOptions& options, const scenario::TrialRunner& runner, std::uint64_t seed,
                               std::ostream* progress, const std::optional<record::RunExperience>& resumed)
    : options_(options),
      runner_(runner),
      progress_(progress),
      store_(experience::ExperienceStore::open(options.store, store_identity(runner),
                                               options.learn ? experience::OpenMode::read_write : experience::OpenMode::read_only)),
      resumed_(resumed) {
  mark_ = resumed ? resumed->trials_up_to : store_.last_trial_mark();
  const std::vector<experience::StoredTrial> trials = store_.trials_up_to(mark_);
  model_ = experience_model(runner, trials, seed);
  used_ = model_ ? trials.size() : 0;
  if (progress_)
    *progress_ << "experience: " << options.store << ": " << trials.size() << " trials of " << store_.runs().size() << " runs"
               << (model_ ? ", warm start" : ", nothing to learn from yet: cold start") << "\n";
}

record::RunExperience ExperienceLink::begin(const experience::RunInfo& run) {
  if (resumed_)
    run_id_ = resumed_->run;
  else if (options_.learn)
    run_id_ = store_.begin_run(run);
  return {options_.store, mark_, run_id_};
}

std::string ExperienceLink::missed_warning() const {
  if (missed_ == 0) return {};
  return "warning: the experience store " + options_.store + " missed " + std::to_string(missed_) +
         " trials of this run; they are in its trials.jsonl";
}

std::unique_ptr<optimizers::Optimizer> ExperienceLink::wrap(std::unique_ptr<optimizers::Optimizer> inner) const {
  if (!model_) return inner;
  return std::make_unique<experience::WarmStartOptimizer>(std::move(inner), *model_, runner_.scenario().context.values, options_.warm);
}

void ExperienceLink::keep(const record::TrialRecord& record) {
  if (!options_.learn) return;
  try {
    store_.append(stored_trial(run_id_, record, runner_.scenario().context.values));
  } catch (const Error& e) {
    if (missed_++ == 0 && progress_)
      *progress_ << "warning: the experience store did not take trial " << record.trial << " (" << e.what()
                 << "); the run goes on and its trials.jsonl keeps every trial\n";
  }
}

}  // namespace wbtune::optim
