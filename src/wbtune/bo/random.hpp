#pragma once
// The optimiser's only source of randomness. Uniform and normal variates are derived from
// the raw 64-bit engine output by our own formulas (not <random> distributions, whose output
// is implementation-defined), and the engine state round-trips through a string, so a saved
// and restored optimiser continues with exactly the same random stream.
#include "wbtune/common/error.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

namespace wbtune::bo {

class Random {
 public:
  explicit Random(std::uint64_t seed = 0) : engine_(seed) {}

  std::uint64_t bits() { return engine_(); }

  // Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  double uniform(double low, double high) { return low + (high - low) * uniform(); }

  // Standard normal by Box-Muller; one variate per call keeps the state simple to save.
  double normal() {
    const double u1 = 1.0 - uniform();  // in (0, 1], so the log is finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

  // Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : engine_() % n; }

  std::string state() const {
    std::ostringstream out;
    out << engine_;
    return out.str();
  }

  void set_state(const std::string& state) {
    std::istringstream in(state);
    std::mt19937_64 engine;
    in >> engine;
    if (in.fail()) throw Error("bo: random state string is not a valid mt19937_64 state");
    engine_ = engine;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace wbtune::bo
