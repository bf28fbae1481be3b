#pragma once
// Trials run by a robot computer that asks for them over HTTP (`wbtune serve`): the study's
// optimisation loop (optim/) runs in a thread of its own, and each trial it wants is published
// here as the pending trial; the robot computer asks for it (take_ask), runs it in its own loop
// and tells its log (tell), which is read, scored and kept as for every route outside wbtune
// (execution/external_executor.hpp), and the verdict goes back to the teller. The timeout of a
// trial counts from its first ask: until a robot has asked, the trial waits (the robot computer
// may not be connected yet). A trial whose log is refused is pending again, for another tell,
// up to the attempts. close() ends a wait at once (Interrupted), as a stop request does.
// Thread-safe: the loop's thread and any number of server threads.
#include "wbtune/execution/external_executor.hpp"

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>

namespace wbtune::serve {

// What a tell got back: the trial's outcome, or why its log was refused (and whether the
// trial may be told again).
struct TellVerdict {
  bool accepted = false;
  scenario::TrialOutcome outcome;  // when accepted
  std::string refusal;             // when not
  int attempts_left = 0;
};

// The pending trial as the robot computer is given it.
struct AskedTrial {
  int index = 0;
  int attempt = 1;
  std::string trial_id;
  nlohmann::json reference;
  std::string reference_csv;
};

class RemoteExecutor : public execution::ExternalExecutor {
 public:
  RemoteExecutor(double timeout_s, int attempts);
  std::string route() const override { return "http"; }

  // The pending trial (the same one until its log is accepted), its timeout started at the first
  // ask; nullopt when none is pending.
  std::optional<AskedTrial> take_ask();
  // Waits up to wait_s for a trial to be pending (or for close()); true when one is.
  bool wait_for_pending(double wait_s);
  // Hands a log over for trial_id and waits for its verdict. Throws TellRefused when no such
  // trial is pending: never asked, told already, or being judged.
  struct TellRefused : Error {
    using Error::Error;
  };
  TellVerdict tell(const std::string& trial_id, std::string log_text, std::string qpos_text);
  void close();  // every wait ends (also when the loop has ended); the loop's next attempt throws Interrupted

 protected:
  execution::TrialAnswer attempt(const execution::TrialRequest& request, int attempt) const override;
  std::string log_name(const execution::TrialRequest& request) const override;
  void on_verdict(const execution::TrialRequest& request, const scenario::TrialOutcome* outcome,
                  const std::string& refusal) const override;

 private:
  struct Tell {
    std::string log, qpos;
    std::optional<TellVerdict> verdict;
  };
  struct Pending {
    AskedTrial asked;
    std::optional<std::chrono::steady_clock::time_point> first_ask;
    std::shared_ptr<Tell> tell;  // handed over, waiting to be judged
  };

  const double timeout_s_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  mutable std::optional<Pending> pending_;
  mutable std::shared_ptr<Tell> judging_;  // the tell whose log the loop took, until its verdict
  mutable std::string judging_id_;
  mutable int judging_attempt_ = 0;
  mutable std::set<std::string> told_;     // trial ids whose log was accepted
  bool closed_ = false;
};

}  // namespace wbtune::serve
