#include "wbtune/serve/remote_executor.hpp"

#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"

#include <chrono>

namespace wbtune::serve {

namespace {
using Clock = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::milliseconds(50);  // how often a wait looks at stop requests
}  // namespace

RemoteExecutor::RemoteExecutor(double timeout_s, int attempts) : ExternalExecutor(attempts), timeout_s_(timeout_s) {
  if (!(timeout_s > 0.0)) throw Error("--trial-timeout " + number_text(timeout_s) + ": expected a number of seconds > 0");
}

execution::TrialAnswer RemoteExecutor::attempt(const execution::TrialRequest& request, int attempt) const {
  std::unique_lock lock(mutex_);
  pending_ = Pending{AskedTrial{request.index, attempt, request.trial_id, request.reference_json, request.reference_csv}, {}, {}};
  changed_.notify_all();
  for (;;) {
    if (closed_ || stop_requested()) {
      pending_.reset();
      throw Interrupted("interrupted during trial " + std::to_string(request.index) +
                        " (the server stopped; continue with `wbtune serve --resume`)");
    }
    if (pending_->tell) {
      judging_ = pending_->tell;
      judging_id_ = request.trial_id;
      judging_attempt_ = attempt;
      const double wall_s = pending_->first_ask ? std::chrono::duration<double>(Clock::now() - *pending_->first_ask).count() : 0.0;
      execution::TrialAnswer answer{execution::TrialAnswer::Kind::Log, judging_->log, judging_->qpos, {}, wall_s};
      pending_.reset();
      return answer;
    }
    if (pending_->first_ask && std::chrono::duration<double>(Clock::now() - *pending_->first_ask).count() > timeout_s_) {
      pending_.reset();
      return {execution::TrialAnswer::Kind::TimedOut, {}, {}, "no log was told within " + number_text(timeout_s_) + " s of the trial's first ask", timeout_s_};
    }
    changed_.wait_for(lock, kPoll);
  }
}

std::string RemoteExecutor::log_name(const execution::TrialRequest& request) const {
  return "the log told for trial " + std::to_string(request.index) + " (" + request.trial_id + ")";
}

void RemoteExecutor::on_verdict(const execution::TrialRequest& request, const scenario::TrialOutcome* outcome,
                                const std::string& refusal) const {
  std::lock_guard lock(mutex_);
  if (outcome && outcome->failure.rfind("timeout:", 0) != 0) told_.insert(request.trial_id);
  if (!judging_) return;
  TellVerdict verdict;
  verdict.accepted = outcome != nullptr;
  if (outcome) verdict.outcome = *outcome;
  verdict.refusal = refusal;
  verdict.attempts_left = outcome ? 0 : attempts() - judging_attempt_;
  judging_->verdict = verdict;
  judging_.reset();
  judging_id_.clear();
  changed_.notify_all();
}

std::optional<AskedTrial> RemoteExecutor::take_ask() {
  std::lock_guard lock(mutex_);
  if (!pending_ || pending_->tell) return std::nullopt;
  if (!pending_->first_ask) pending_->first_ask = Clock::now();
  return pending_->asked;
}

bool RemoteExecutor::wait_for_pending(double wait_s) {
  std::unique_lock lock(mutex_);
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::max(0.0, wait_s)));
  for (;;) {
    if (pending_ && !pending_->tell) return true;
    if (closed_ || stop_requested() || Clock::now() >= until) return false;
    changed_.wait_until(lock, std::min(until, Clock::now() + kPoll));
  }
}

TellVerdict RemoteExecutor::tell(const std::string& trial_id, std::string log_text, std::string qpos_text) {
  std::unique_lock lock(mutex_);
  if (told_.count(trial_id)) throw TellRefused("trial " + trial_id + " was told already and its log accepted; a trial is told once");
  if (judging_ && judging_id_ == trial_id) throw TellRefused("a log for trial " + trial_id + " is being judged; wait for its verdict");
  if (!pending_ || pending_->asked.trial_id != trial_id)
    throw TellRefused("trial " + trial_id + " was not asked" +
                      (pending_ ? " (the trial asked is " + pending_->asked.trial_id + ")" : std::string(" (no trial is asked now)")));
  if (pending_->tell) throw TellRefused("a log for trial " + trial_id + " is being judged; wait for its verdict");
  if (!pending_->first_ask) pending_->first_ask = Clock::now();
  const auto tell = std::make_shared<Tell>(Tell{std::move(log_text), std::move(qpos_text), {}});
  pending_->tell = tell;
  changed_.notify_all();
  changed_.wait(lock, [&] { return tell->verdict.has_value() || closed_; });
  if (!tell->verdict) throw Error("the server stopped before trial " + trial_id + "'s log was judged; tell it again after `wbtune serve --resume`");
  return *tell->verdict;
}

void RemoteExecutor::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  changed_.notify_all();
}


}  // namespace wbtune::serve
