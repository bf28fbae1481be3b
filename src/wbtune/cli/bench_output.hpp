#pragma once
// Benchmarks print human-readable lines, and with --json one JSON object as the very last
// line so scripts can read the figures with `tail -n 1` (record/bench_figures.hpp).
#include "wbtune/record/bench_figures.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace wbtune::cli {

inline void print_bench_result(const record::BenchFigures& figures, bool json) {
  if (json) std::cout << figures.json_line() << std::endl;
  else std::cout << figures.text() << std::flush;
}
// A benchmark whose figures are a results file of their own (bench sample-efficiency's summary)
// prints that file's JSON, on one line.
inline void print_bench_json_line(const std::string& json_object) { std::cout << json_object << std::endl; }

// Median and other quantiles of timing samples (copied, since nth_element reorders).
inline double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) throw std::invalid_argument("quantile of no samples");
  const auto k = static_cast<std::size_t>(q * static_cast<double>(samples.size() - 1) + 0.5);
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(k), samples.end());
  return samples[k];
}

// The scenarios the model and control benchmarks run when given no --scenario: the paper's
// two, a fixed-base and a floating-base robot.
inline std::vector<std::string> shipped_bench_scenarios() {
  const std::string dir = std::string(WBTUNE_SOURCE_DIR) + "/scenarios/";
  return {dir + "obstacle_avoidance.yaml", dir + "heavy_weight.yaml"};
}

// The key suffix of a benchmarked scenario: its name, or "fixed"/"floating" for the first
// scenario of each base kind (the figures' names before --scenario existed; scripts use them).
inline std::vector<std::string> bench_suffixes(const std::vector<std::string>& names, const std::vector<bool>& floating) {
  std::vector<std::string> out;
  bool seen_fixed = false, seen_floating = false;
  for (std::size_t i = 0; i < names.size(); ++i) {
    bool& seen = floating[i] ? seen_floating : seen_fixed;
    out.push_back(seen ? names[i] : (floating[i] ? "floating" : "fixed"));
    seen = true;
  }
  return out;
}

}  // namespace wbtune::cli
