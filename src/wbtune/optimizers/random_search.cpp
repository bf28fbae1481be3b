#include "wbtune/optimizers/random_search.hpp"

#include "wbtune/bo/random.hpp"
#include "wbtune/common/error.hpp"

#include <algorithm>
#include <deque>
#include <limits>

namespace wbtune::optimizers {

namespace {

// Uniform random search within the bounds: the simplest baseline.
class RandomSearch final : public Optimizer {
 public:
  explicit RandomSearch(const OptimizerRequest& r) : lower_(r.lower), upper_(r.upper), random_(r.seed) {}
  std::string name() const override { return "random"; }
  Eigen::VectorXd suggest() override { return suggest_batch(1).front().omega; }
  // The same points, in the same order, whatever the batch size.
  std::vector<Suggestion> suggest_batch(int n) override {
    while (static_cast<int>(pending_.size()) < std::max(n, 1)) {
      Eigen::VectorXd x(lower_.size());
      for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = random_.uniform(lower_(i), upper_(i));
      pending_.push_back(x);
    }
    std::vector<Suggestion> batch;
    for (int k = 0; k < std::max(n, 1); ++k) batch.push_back({pending_[static_cast<std::size_t>(k)], std::nullopt});
    return batch;
  }
  // Independent draws: running beside anything.
  std::vector<Suggestion> suggest_alongside(const Eigen::VectorXd& /*running*/, int n) override {
    if (n < 1) return {};
    alongside_ = true;
    return suggest_batch(n);
  }
  void observe(const Eigen::VectorXd& omega, double cost) override {
    // The oldest point handed out is the one observed, except for the caller's nominal trial:
    // it comes first, before anything was handed out or beside the draws of suggest_alongside.
    if (alongside_)
      alongside_ = false;
    else if (!pending_.empty())
      pending_.pop_front();
    if (cost < best_cost_) {
      best_cost_ = cost;
      best_ = omega;
    }
  }
  Eigen::VectorXd recommendation() const override {
    if (best_.size() == 0) throw Error("random search: nothing observed yet");
    return best_;
  }

 private:
  Eigen::VectorXd lower_, upper_;
  bo::Random random_;
  std::deque<Eigen::VectorXd> pending_;  // drawn, not yet observed
  bool alongside_ = false;               // drawn beside a point that is observed first
  Eigen::VectorXd best_;
  double best_cost_ = std::numeric_limits<double>::infinity();
};

}  // namespace

std::unique_ptr<Optimizer> make_random_search(const OptimizerRequest& r) { return std::make_unique<RandomSearch>(r); }

}  // namespace wbtune::optimizers
