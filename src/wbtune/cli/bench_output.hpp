#pragma once
// Benchmarks print human-readable lines, and with --json one JSON object as the very last
// line so scripts can read the figures with `tail -n 1`.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <vector>

namespace wbtune::cli {

inline void print_bench_result(const nlohmann::json& figures, bool json) {
  if (json) {
    std::cout << figures.dump() << std::endl;
    return;
  }
  for (const auto& [key, value] : figures.items()) std::cout << "  " << key << " = " << value << "\n";
  std::cout.flush();
}

// Median and other quantiles of timing samples (copied, since nth_element reorders).
inline double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) throw std::invalid_argument("quantile of no samples");
  const auto k = static_cast<std::size_t>(q * static_cast<double>(samples.size() - 1) + 0.5);
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(k), samples.end());
  return samples[k];
}

}  // namespace wbtune::cli
