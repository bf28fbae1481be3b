#include "wbtune/report/html_report.hpp"

#include "wbtune/common/markup_escape.hpp"
#include "wbtune/common/text.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <utility>
#include <vector>

namespace wbtune::report {

namespace {

std::string fixed(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

std::string general(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

std::string optional_number(const std::optional<double>& x, const std::string& unit = "") {
  return x ? general(*x) + unit : "&ndash;";
}

// A distance in metres shown in millimetres, or a dash when the log does not have it.
std::string millimetres(const std::optional<double>& metres) {
  return metres ? fixed(*metres * 1000.0, 1) + " mm" : "&ndash;";
}

std::string yes_no(bool value) { return value ? "<span class=ok>yes</span>" : "<span class=bad>no</span>"; }

std::string omega_text(const std::vector<double>& omega, const Summary& summary) {
  std::string out;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (i) out += ", ";
    if (i < summary.omega_names.size()) out += html_escape(summary.omega_names[i]) + " = ";
    out += general(omega[i]);
    if (i < summary.omega_units.size() && !summary.omega_units[i].empty()) {
      out += ' ';
      out += html_escape(summary.omega_units[i]);
    }
  }
  return out;
}

const char* kStyle = R"(
body { font-family: sans-serif; margin: 2em auto; max-width: 1300px; color: #222; padding: 0 1em; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #f0f0f0; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
tr.odd-batch td { background: #f2f4f8; } tr.success td { background: #eef8ee; } tr.optimized td { font-weight: bold; }
.ok { color: #1a7f37; font-weight: bold; } .bad { color: #c62828; font-weight: bold; }
figure { margin: 1em 0 2em 0; } figure img, figure video { max-width: 100%; border: 1px solid #ddd; }
figcaption { color: #444; font-size: 0.92em; margin-top: 0.3em; max-width: 1100px; }
.warning { background: #fff4e5; border-left: 4px solid #f0a030; padding: 0.4em 0.8em; margin: 0.3em 0; }
dl { display: grid; grid-template-columns: max-content auto; gap: 0.2em 1em; } dt { font-weight: bold; } dd { margin: 0; }
)";

// The failure classifier's prediction for a trial, flagged when no candidate met the bound.
std::string risk_text(const record::TrialRecord& r) {
  if (!r.predicted_failure_probability) return "&ndash;";
  const std::string risk = fixed(100.0 * *r.predicted_failure_probability, 0) + " %";
  return r.safety_bound_met == false ? "<span class=bad title=\"no candidate met the bound: the least risky point\">" + risk + "</span>" : risk;
}

}  // namespace

std::string html_escape(std::string_view text) { return markup_escape(text); }

namespace {

// One row per trials.jsonl record.
void trials_table(std::ostream& h, const Summary& s, const TrialHistory& log) {
  h << "<h2>Trials</h2>\n";
  if (log.trials.empty()) {
    h << "<p>No trials recorded.</p>\n";
  } else {
    // A --parallel run: which trials ran together (the rows of one batch share a shade).
    const bool batched = std::any_of(log.trials.begin(), log.trials.end(), [](const TrialRecord& r) { return r.batch.has_value(); });
    h << "<table>\n<tr><th>trial</th>" << (batched ? "<th>batch</th>" : "") << "<th>omega</th><th>j_T (normalised)</th><th>j_T</th><th>tracking</th>"
         "<th>goal</th><th>energy</th><th>success</th><th>goal error</th><th>closest approach</th><th>fell</th><th>failure</th>"
         "<th>sim time</th><th>rollout wall</th><th>BO update</th><th>confidence</th><th>predicted risk</th></tr>\n";
    for (const TrialRecord& r : log.trials) {
      const bool optimized = r.trial == s.optimized.trial;
      h << "<tr class=\"" << (r.success ? "success" : "") << (optimized ? " optimized" : "")
        << (r.batch && *r.batch % 2 == 1 ? " odd-batch" : "") << "\" id=\"trial-" << r.trial << "\"><td class=num>"
        << r.trial << "</td>";
      if (batched) h << "<td class=num>" << (r.batch ? std::to_string(*r.batch) : "&ndash;") << "</td>";
      h << "<td>" << omega_text(r.omega, s) << "</td><td class=num>"
        << optional_number(r.cost.j_T_normalised) << "</td><td class=num>" << optional_number(r.cost.j_T)
        << "</td><td class=num>" << optional_number(r.cost.tracking) << "</td><td class=num>"
        << optional_number(r.cost.goal) << "</td><td class=num>" << optional_number(r.cost.energy) << "</td><td>"
        << yes_no(r.success) << "</td><td class=num>"
        << millimetres(r.goal_error_m) << "</td><td class=num>" << millimetres(r.closest_goal_error_m) << "</td><td>"
        << (r.fell ? "<span class=bad>fell</span>" : "no") << "</td><td>"
        << (r.failure ? html_escape(*r.failure) : "") << "</td><td class=num>" << optional_number(r.sim_s, " s")
        << "</td><td class=num>" << optional_number(r.rollout_wall_s, " s") << "</td><td class=num>"
        << optional_number(r.bo_update_s, " s") << "</td><td class=num>"
        << (r.confidence ? fixed(*r.confidence, 1) + " %" : "&ndash;") << "</td><td class=num>"
        << risk_text(r) << "</td></tr>\n";
    }
    h << "</table>\n";
  }

}

// Wall, simulated and BO update times, summed over the trials.
void timings_list(std::ostream& h, const Summary& s, const TrialHistory& log) {
  h << "<h2>Timings</h2>\n<dl>\n";
  h << "<dt>wall time</dt><dd>" << fixed(s.wall_s, 1) << " s</dd>\n";
  if (s.optimisation && s.optimisation->parallel) {
    const ParallelRun& p = *s.optimisation->parallel;
    h << "<dt>trials at a time</dt><dd>" << p.width << " (" << (p.workers == "mpi_ranks" ? "on MPI ranks" : "in worker processes")
      << "), " << p.batches << " batches after the nominal one's; the workers' overhead (process start, transfer) "
      << fixed(100.0 * p.worker_overhead_fraction, 1) << " % of their rollout time</dd>\n";
  }
  h << "<dt>rollout realtime factor</dt><dd>" << general(s.rollout_realtime_factor)
    << " (simulated seconds per wall-clock second)</dd>\n";
  const auto total = [&](double TrialRecord::*member) {
    std::vector<double> v;
    for (const TrialRecord& r : log.trials) v.push_back(r.*member);
    return v;
  };
  const std::vector<double> sim = total(&TrialRecord::sim_s);
  const std::vector<double> rollout = total(&TrialRecord::rollout_wall_s);
  const std::vector<double> bo = total(&TrialRecord::bo_update_s);
  const auto sum = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); };
  if (!sim.empty()) h << "<dt>simulated time</dt><dd>" << fixed(sum(sim), 2) << " s in " << sim.size() << " rollouts</dd>\n";
  if (!rollout.empty())
    h << "<dt>rollout wall time</dt><dd>" << fixed(sum(rollout), 2) << " s total, "
      << fixed(sum(rollout) / static_cast<double>(rollout.size()), 3) << " s per rollout</dd>\n";
  if (!bo.empty())
    h << "<dt>BO update time</dt><dd>" << fixed(sum(bo), 3) << " s total, mean "
      << fixed(sum(bo) / static_cast<double>(bo.size()) * 1000.0, 1) << " ms, max "
      << fixed(*std::max_element(bo.begin(), bo.end()) * 1000.0, 1) << " ms over " << bo.size() << " updates</dd>\n";
}

// The nominal, best observed and recommended trials, and how the run ended.
void outcome_section(std::ostream& h, const Summary& s) {
  h << "<h2>Outcome</h2>\n<table>\n<tr><th></th><th>trial</th><th>success</th><th>goal error</th><th>omega</th></tr>\n";
  // The result is the best trial observed; the optimiser's recommendation (the paper's result)
  // is its own row, since a run ended at max_trials may recommend a worse trial.
  std::vector<std::pair<const char*, const TrialOutcome*>> rows{{"nominal", &s.nominal},
                                                                 {"optimised (best observed)", &s.optimized}};
  if (s.optimisation && s.optimisation->recommended) rows.emplace_back("optimiser's recommendation", &*s.optimisation->recommended);
  for (const auto& [label, o] : rows)
    h << "<tr><th>" << html_escape(label) << "</th><td class=num>" << o->trial << "</td><td>" << yes_no(o->success)
      << "</td><td class=num>" << millimetres(o->goal_error_m) << "</td><td>" << omega_text(o->omega, s)
      << "</td></tr>\n";
  h << "</table>\n<dl>\n";
  h << "<dt>trials</dt><dd>" << s.trials << "</dd>\n";
  h << "<dt>trials to success</dt><dd>"
    << (s.trials_to_success ? std::to_string(*s.trials_to_success) : std::string("none succeeded")) << "</dd>\n";
  if (s.failed_trials) {
    const auto counts = [](const record::FailedTrialCounts& c) {
      return std::to_string(c.falls) + " falls, " + std::to_string(c.qp_failures) + " QP failures, " +
             std::to_string(c.other_failures) + " other";
    };
    h << "<dt>failed trials before the first success</dt><dd>" << counts(s.failed_trials->before_first_success) << "</dd>\n";
    h << "<dt>failed trials over the run</dt><dd>" << counts(s.failed_trials->over_run) << "</dd>\n";
  }
  h << "<dt>converged</dt><dd>" << yes_no(s.converged) << "</dd>\n";
  if (s.optimisation && !s.optimisation->stop_reason.empty())
    h << "<dt>stopped</dt><dd>" << html_escape(s.optimisation->stop_reason) << "</dd>\n";
  if (s.confidence) h << "<dt>confidence</dt><dd>" << fixed(*s.confidence, 1) << " %</dd>\n";
  h << "</dl>\n";
}

}  // namespace

std::string render_html(const Summary& s, const TrialHistory& log, const std::vector<Figure>& figures,
                        const std::vector<std::string>& warnings) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=en>\n<head>\n<meta charset=utf-8>\n<title>wbtune report: "
    << html_escape(s.scenario) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  h << "<h1>wbtune report: " << html_escape(s.scenario) << "</h1>\n<dl>\n"
    << "<dt>scenario</dt><dd>" << html_escape(s.scenario) << "</dd>\n";
  if (!s.scenario_file.empty()) h << "<dt>scenario file</dt><dd><code>" << html_escape(s.scenario_file) << "</code></dd>\n";
  if (!s.robot_description.empty())
    h << "<dt>robot description</dt><dd><code>" << html_escape(s.robot_description) << "</code></dd>\n";
  if (!s.robot_model.empty()) h << "<dt>robot model</dt><dd><code>" << html_escape(s.robot_model) << "</code></dd>\n";
  if (!s.scene_model.empty()) h << "<dt>scene model</dt><dd><code>" << html_escape(s.scene_model) << "</code></dd>\n";
  h << "<dt>preset</dt><dd>" << html_escape(s.preset.empty() ? "-" : s.preset) << "</dd>\n"
    << "<dt>optimizer</dt><dd>" << html_escape(s.optimizer.empty() ? "-" : s.optimizer) << "</dd>\n";
  if (s.optimisation) h << "<dt>seed</dt><dd>" << s.optimisation->seed << "</dd>\n";
  h << "<dt>trials run by</dt><dd>"
    << (s.trials_run_by.empty() ? "wbtune's own MuJoCo rollout"
                                : "a program outside wbtune (" + html_escape(s.trials_run_by) + " route): the logs it gave back, scored by wbtune")
    << "</dd>\n";
  if (!s.context.empty()) {
    h << "<dt>context</dt><dd>";
    bool first = true;
    for (const auto& [name, value] : s.context) {
      h << (first ? "" : ", ") << html_escape(name) << " = " << number_text(value);
      first = false;
    }
    h << "</dd>\n";
  }
  if (s.experience)
    h << "<dt>experience</dt><dd><code>" << html_escape(s.experience->store) << "</code>: "
      << (s.experience->trials_learned_from > 0 ? "warm start from " + std::to_string(s.experience->trials_learned_from) + " earlier trials"
                                                 : std::string("nothing to learn from yet (cold start)"))
      << "; this run's trials added</dd>\n";
  h << "<dt>parameters</dt><dd>";
  for (std::size_t i = 0; i < s.omega_names.size(); ++i) {
    h << (i ? ", " : "") << html_escape(s.omega_names[i]);
    if (!s.omega_units[i].empty()) h << " [" << html_escape(s.omega_units[i]) << "]";
    if (!s.lower.empty()) h << " in [" << general(s.lower[i]) << ", " << general(s.upper[i]) << "]";
  }
  h << "</dd>\n</dl>\n";

  for (const std::string& w : warnings) h << "<p class=warning>" << html_escape(w) << "</p>\n";

  outcome_section(h, s);

  h << "<h2>Figures</h2>\n";
  if (figures.empty()) h << "<p>No figures were produced.</p>\n";
  for (const Figure& f : figures) {
    h << "<figure id=\"" << html_escape(f.file) << "\">\n<h3>" << html_escape(f.title) << "</h3>\n";
    if (f.file.ends_with(".mp4"))  // a movie (report/movie.hpp): HTML5 video, with a link for browsers without H.264
      h << "<video controls preload=metadata src=\"" << html_escape(f.file) << "\"><a href=\"" << html_escape(f.file)
        << "\">" << html_escape(f.file) << "</a></video>\n";
    else
      h << "<a href=\"" << html_escape(f.file) << "\"><img src=\"" << html_escape(f.file) << "\" alt=\"" << html_escape(f.title)
        << "\"></a>\n";
    h << "<figcaption>" << html_escape(f.caption) << "</figcaption>\n</figure>\n";
  }

  trials_table(h, s, log);
  timings_list(h, s, log);
  h << "</dl>\n<p style=\"color:#888;font-size:0.8em\">Generated by wbtune report. Figures are drawn by gnuplot "
       "from the scripts and data in report_files/.</p>\n</body>\n</html>\n";
  return h.str();
}

}  // namespace wbtune::report
