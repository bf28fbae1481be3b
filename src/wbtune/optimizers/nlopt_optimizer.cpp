#include "wbtune/optimizers/nlopt_optimizer.hpp"

#include "wbtune/bo/random.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <nlopt.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace wbtune::optimizers {

namespace {

nlopt_algorithm to_nlopt(NloptAlgorithm algorithm) {
  switch (algorithm) {
    case NloptAlgorithm::bobyqa: return NLOPT_LN_BOBYQA;
    case NloptAlgorithm::sbplx: return NLOPT_LN_SBPLX;
    case NloptAlgorithm::nelder_mead: return NLOPT_LN_NELDERMEAD;
    case NloptAlgorithm::crs2: return NLOPT_GN_CRS2_LM;
    case NloptAlgorithm::direct_l: return NLOPT_GN_DIRECT_L;
  }
  throw Error("nlopt: unknown algorithm");
}

bool is_local(NloptAlgorithm algorithm) {
  return algorithm == NloptAlgorithm::bobyqa || algorithm == NloptAlgorithm::sbplx || algorithm == NloptAlgorithm::nelder_mead;
}

std::string describe(nlopt_result result) {
  switch (result) {
    case NLOPT_SUCCESS: return "success";
    case NLOPT_STOPVAL_REACHED: return "stopval reached";
    case NLOPT_FTOL_REACHED: return "ftol reached";
    case NLOPT_XTOL_REACHED: return "xtol reached";
    case NLOPT_MAXEVAL_REACHED: return "maxeval reached";
    case NLOPT_MAXTIME_REACHED: return "maxtime reached";
    case NLOPT_FAILURE: return "generic failure";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_ROUNDOFF_LIMITED: return "roundoff limited";
    case NLOPT_FORCED_STOP: return "forced stop";
    default: return "result code " + std::to_string(static_cast<int>(result));
  }
}

// A real error, as opposed to an ordinary end of the search (roundoff-limited is an end).
bool is_error(nlopt_result result) {
  return result == NLOPT_FAILURE || result == NLOPT_INVALID_ARGS || result == NLOPT_OUT_OF_MEMORY;
}

}  // namespace

// One table for both directions (common/text.hpp).
const EnumNames<NloptAlgorithm>& algorithm_names() {
  static const EnumNames<NloptAlgorithm> names{{NloptAlgorithm::bobyqa, "bobyqa"},
                                               {NloptAlgorithm::sbplx, "sbplx"},
                                               {NloptAlgorithm::nelder_mead, "neldermead"},
                                               {NloptAlgorithm::crs2, "crs2"},
                                               {NloptAlgorithm::direct_l, "direct-l"}};
  return names;
}

std::optional<NloptAlgorithm> nlopt_algorithm_from_name(const std::string& name) { return algorithm_names().value(name); }

std::string nlopt_algorithm_name(NloptAlgorithm algorithm) { return algorithm_names().name(algorithm); }

NloptOptimizer::NloptOptimizer(NloptAlgorithm algorithm, Eigen::VectorXd lower, Eigen::VectorXd upper,
                               std::optional<Eigen::VectorXd> start, std::uint64_t seed, NloptSettings settings)
    : algorithm_(algorithm), lower_(std::move(lower)), upper_(std::move(upper)), settings_(settings), seed_(seed) {
  const std::string who = "nlopt " + nlopt_algorithm_name(algorithm_) + ": ";
  if (lower_.size() == 0 || lower_.size() != upper_.size())
    throw Error(who + "bounds must be non-empty and of one size, got " + std::to_string(lower_.size()) + " lower and " +
                std::to_string(upper_.size()) + " upper values");
  for (Eigen::Index i = 0; i < lower_.size(); ++i)
    if (!std::isfinite(lower_(i)) || !std::isfinite(upper_(i)) || !(lower_(i) < upper_(i))) {
      std::ostringstream msg;
      msg << who << "bounds of variable " << i << " are [" << lower_(i) << ", " << upper_(i)
          << "]; expected finite values with lower < upper";
      throw Error(msg.str());
    }
  if (algorithm_ == NloptAlgorithm::bobyqa && lower_.size() < 2)
    throw Error(who + "needs at least 2 variables, got " + std::to_string(lower_.size()));
  if (!(settings_.initial_step > 0.0 && settings_.initial_step <= 0.5))
    throw Error(who + "initial_step is " + number_text(settings_.initial_step) + "; expected a value in (0, 0.5]");
  if (start) {
    if (start->size() != lower_.size())
      throw Error(who + "start point has " + std::to_string(start->size()) + " values, expected " + std::to_string(lower_.size()));
    start_ = to_unit(*start);
    if (!start_.allFinite() || (start_.array() < 0.0).any() || (start_.array() > 1.0).any())
      throw Error(who + "the start point lies outside the bounds");
  } else {
    start_ = Eigen::VectorXd::Constant(lower_.size(), 0.5);
  }
}

NloptOptimizer::~NloptOptimizer() {
  {
    std::lock_guard lock(mutex_);
    shutdown_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

Eigen::VectorXd NloptOptimizer::to_real(const Eigen::VectorXd& unit) const {
  return (lower_.array() + unit.array() * (upper_ - lower_).array()).min(upper_.array()).max(lower_.array()).matrix();
}

Eigen::VectorXd NloptOptimizer::to_unit(const Eigen::VectorXd& real) const {
  return ((real - lower_).array() / (upper_ - lower_).array()).matrix();
}

std::optional<double> NloptOptimizer::cached(const Eigen::VectorXd& unit) const {
  // NLopt may rescale x internally, so a point it asks for again can differ in the last bits.
  for (const auto& [x, y] : observed_)
    if ((x - unit).cwiseAbs().maxCoeff() <= 1e-12) return y;
  return std::nullopt;
}

void NloptOptimizer::start_worker() {
  Eigen::VectorXd x0 = start_;
  if (runs_ > 0) {
    // A restart: a fresh uniformly random start point, drawn from the optimiser's own stream.
    bo::Random random(seed_ + 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(runs_));
    for (Eigen::Index i = 0; i < x0.size(); ++i) x0(i) = random.uniform();
  }
  // NLopt's Mersenne Twister keeps the low 32 bits of its seed: fold the high half in, so that
  // seeds 2^32 or 2^63 apart (the benchmark's held-out range) give other runs. Seeds below
  // 2^32 pass unchanged.
  const std::uint64_t seed = seed_ + static_cast<std::uint64_t>(runs_);
  const auto nlopt_seed = static_cast<unsigned long>((seed ^ (seed >> 32)) & 0xffffffffULL);
  ++runs_;
  new_points_in_run_ = 0;
  phase_ = Phase::running;
  thread_ = std::thread(&NloptOptimizer::worker, this, std::move(x0), nlopt_seed);
}

void NloptOptimizer::join_worker() {
  if (thread_.joinable()) thread_.join();
}

void NloptOptimizer::worker(Eigen::VectorXd x0, unsigned long seed) {
  nlopt_srand(seed);  // NLopt's generator is thread-local: seed it in the thread that uses it
  const unsigned n = static_cast<unsigned>(x0.size());
  nlopt_opt opt = nlopt_create(to_nlopt(algorithm_), n);
  current_opt_ = opt;
  nlopt_result result = NLOPT_OUT_OF_MEMORY;
  if (opt) {
    const std::vector<double> zeros(n, 0.0), ones(n, 1.0), steps(n, settings_.initial_step);
    result = nlopt_set_lower_bounds(opt, zeros.data());
    if (result > 0) result = nlopt_set_upper_bounds(opt, ones.data());
    if (result > 0) result = nlopt_set_min_objective(opt, &NloptOptimizer::nlopt_callback, this);
    if (result > 0) result = nlopt_set_xtol_rel(opt, settings_.xtol_rel);
    if (result > 0 && is_local(algorithm_)) result = nlopt_set_initial_step(opt, steps.data());
    if (result > 0) {
      std::vector<double> x(x0.data(), x0.data() + n);
      double f = 0.0;
      result = nlopt_optimize(opt, x.data(), &f);
    }
    nlopt_destroy(opt);
  }
  {
    std::lock_guard lock(mutex_);
    phase_ = Phase::finished;
    finish_message_ = describe(result);
    failed_ = is_error(result);
    if (result == NLOPT_FORCED_STOP && !shutdown_) {
      finish_message_ = "stopped by an error in the objective callback";
      failed_ = true;
    }
  }
  changed_.notify_all();
}

double NloptOptimizer::nlopt_callback(unsigned /*n*/, const double* x, double* /*gradient*/, void* data) {
  auto* self = static_cast<NloptOptimizer*>(data);
  try {
    bool stop = false;
    const double y = self->evaluate(x, stop);
    if (stop) nlopt_force_stop(static_cast<nlopt_opt>(self->current_opt_));
    return y;
  } catch (...) {
    // Nothing may unwind through NLopt's C frames; the worker reports the forced stop as a failure.
    nlopt_force_stop(static_cast<nlopt_opt>(self->current_opt_));
    return HUGE_VAL;
  }
}

double NloptOptimizer::evaluate(const double* x, bool& stop) {
  const Eigen::Index n = lower_.size();
  const Eigen::VectorXd unit = Eigen::Map<const Eigen::VectorXd>(x, n).cwiseMax(0.0).cwiseMin(1.0);
  std::unique_lock lock(mutex_);
  stop = shutdown_;
  if (stop) return HUGE_VAL;
  if (const std::optional<double> y = cached(unit)) {
    ++cache_hits_;
    return *y;
  }
  request_ = unit;
  answer_.reset();
  handed_out_ = false;
  ++new_points_in_run_;
  phase_ = Phase::waiting_for_cost;
  changed_.notify_all();
  changed_.wait(lock, [&] { return answer_.has_value() || shutdown_; });
  stop = shutdown_;
  if (stop) return HUGE_VAL;
  const double y = *answer_;
  answer_.reset();
  return y;
}

// Lets the worker take its turn, then deals with its outcome: restarts after an ordinary end,
// a stop reason after an error or too many restarts that proposed nothing new.
void NloptOptimizer::advance(std::unique_lock<std::mutex>& lock) {
  for (;;) {
    changed_.wait(lock, [&] { return phase_ != Phase::running; });
    if (phase_ != Phase::finished) return;
    join_worker();
    const std::string who = "nlopt " + nlopt_algorithm_name(algorithm_);
    if (failed_) {
      stop_reason_ = who + " failed: " + finish_message_;
      phase_ = Phase::idle;
      return;
    }
    idle_restarts_ = new_points_in_run_ == 0 ? idle_restarts_ + 1 : 0;
    if (idle_restarts_ > settings_.max_idle_restarts) {
      stop_reason_ = who + ": ended (" + finish_message_ + ") and " + std::to_string(idle_restarts_) +
                     " runs in a row proposed no new point";
      phase_ = Phase::idle;
      return;
    }
    ++restarts_;
    start_worker();
  }
}

Eigen::VectorXd NloptOptimizer::suggest() {
  std::unique_lock lock(mutex_);
  if (phase_ == Phase::idle && stop_reason_.empty()) {
    start_worker();
    advance(lock);
  }
  if (!stop_reason_.empty()) throw Error("suggest() after the run stopped: " + stop_reason_);
  handed_out_ = true;
  return to_real(request_);
}

void NloptOptimizer::observe(const Eigen::VectorXd& omega, double cost) {
  const std::string who = "nlopt " + nlopt_algorithm_name(algorithm_) + ": ";
  if (omega.size() != lower_.size())
    throw Error(who + "observed point has " + std::to_string(omega.size()) + " values, expected " + std::to_string(lower_.size()));
  if (!std::isfinite(cost)) throw Error(who + "observed cost is not finite");
  std::unique_lock lock(mutex_);
  if (handed_out_) {
    const Eigen::VectorXd expected = to_real(request_);
    if ((omega - expected).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff()))
      throw Error(who + "observed a point other than the one suggested");
  }
  if (best_.size() == 0 || cost < best_cost_) {
    best_cost_ = cost;
    best_ = omega;
  }
  if (!handed_out_) {
    // Not one of ours (e.g. the nominal trial): remembered, so NLopt asking for it costs no trial.
    observed_.emplace_back(to_unit(omega), cost);
    return;
  }
  observed_.emplace_back(request_, cost);
  handed_out_ = false;
  answer_ = cost;
  phase_ = Phase::running;
  changed_.notify_all();
  advance(lock);
}

std::string NloptOptimizer::stop_reason() const {
  std::lock_guard lock(mutex_);
  return stop_reason_;
}

Eigen::VectorXd NloptOptimizer::recommendation() const {
  std::lock_guard lock(mutex_);
  if (best_.size() == 0) throw Error("nlopt " + nlopt_algorithm_name(algorithm_) + ": nothing observed yet");
  return best_;
}

int NloptOptimizer::restarts() const {
  std::lock_guard lock(mutex_);
  return restarts_;
}

int NloptOptimizer::cache_hits() const {
  std::lock_guard lock(mutex_);
  return cache_hits_;
}

}  // namespace wbtune::optimizers
