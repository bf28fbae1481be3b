// `wbtune recommend SCENARIO --experience FILE [--context NAME=VALUE ...] [--json]`: what an
// experience store (experience/) says to try first on this instance of the scenario: the omega
// the contextual model finds most likely to succeed in the scenario's context, and that
// probability. Runs no trial: the answer a user wants before the robot moves.
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/cli/context_flags.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/optim/experience_link.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

namespace {

struct RecommendArgs {
  std::string scenario, experience;
  std::vector<std::string> context;
  bool json = false;
};

void recommend(const RecommendArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  const wbtune::scenario::TrialRunner runner(wbtune::cli::load_in_context(args.scenario, args.context));
  const wbtune::scenario::Scenario& s = runner.scenario();
  const wbtune::optim::StoreAdvice advice = wbtune::optim::store_advice(runner, args.experience);
  const wbtune::experience::Recommendation& r = advice.recommendation;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<std::string> names = runner.variable_names();
  if (args.json) {
    nlohmann::json j;
    j["scenario"] = s.file;
    j["context"] = nlohmann::json::object();
    for (std::size_t i = 0; i < s.context.entries.size(); ++i) j["context"][s.context.entries[i].name] = s.context.values(static_cast<Eigen::Index>(i));
    j["omega"] = std::vector<double>(r.omega.data(), r.omega.data() + r.omega.size());
    j["omega_names"] = names;
    j["success_probability"] = r.success_probability;
    j["predicted_goal_error_m"] = r.goal_error_m;
    j["trials"] = advice.trials;
    j["runs"] = advice.runs;
    j["length_scales"] = std::vector<double>(advice.length_scales.data(), advice.length_scales.data() + advice.length_scales.size());
    j["wall_s"] = seconds;
    std::cout << j.dump() << std::endl;
    return;
  }
  std::cout << "recommend: " << s.file << " in context " << wbtune::scenario::context_text(s.context, s.context.values) << "\n"
            << "recommend: from " << advice.trials << " trials of " << advice.runs << " runs in " << args.experience << "\n";
  for (Eigen::Index i = 0; i < r.omega.size(); ++i)
    std::cout << "  " << names[static_cast<std::size_t>(i)] << " = " << wbtune::number_text(r.omega(i)) << "\n";
  std::cout << "recommend: predicted success probability " << wbtune::number_text(r.success_probability)
            << ", closest goal error " << wbtune::number_text(r.goal_error_m) << " m (tolerance "
            << wbtune::number_text(s.termination.goal_tolerance) << " m); " << wbtune::number_text(seconds) << " s\n";
  std::string context_flags;
  for (const std::string& assignment : args.context) context_flags += " --context " + assignment;
  std::cout << "recommend: try it with `wbtune rollout " << args.scenario << context_flags << " --omega "
            << wbtune::joined(std::vector<double>(r.omega.data(), r.omega.data() + r.omega.size()),
                              [](double v) { return wbtune::number_text(v); }, ",")
            << " --out DIR`\n";
}

const wbtune::cli::RegisterCommand recommend_command{{
    "", "recommend", "The omega an experience store finds most likely to succeed on this scenario's instance (runs nothing)",
    [](CLI::App& app) {
      static RecommendArgs args;
      app.add_option("scenario", args.scenario, "Scenario YAML file (with a context: section)")->required();
      app.add_option("--experience", args.experience, "Experience store (SQLite) written by `optimize --experience`")->required();
      wbtune::cli::add_context_option(app, args.context);
      app.add_flag("--json", args.json, "Print one JSON object");
      app.callback([] { recommend(args); });
    }}};

}  // namespace
