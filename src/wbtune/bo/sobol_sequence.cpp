#include "wbtune/bo/sobol_sequence.hpp"

#include "wbtune/common/error.hpp"

#include <bit>
#include <sstream>

namespace wbtune::bo {
namespace {

// Primitive-polynomial degree s, its coefficient code a, and initial numbers m_1..m_s for
// dimensions 2..21 (dimension 1 is the van der Corput sequence).
struct DirectionSeed {
  int degree;
  std::uint32_t coefficients;
  std::array<std::uint32_t, 7> initial;
};

constexpr std::array<DirectionSeed, 20> kSeeds{{
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
    {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},
}};

}  // namespace

SobolSequence::SobolSequence(int dimension, std::vector<std::uint32_t> shift)
    : dimension_(dimension), shift_(std::move(shift)) {
  if (dimension < 1 || dimension > max_dimension) {
    std::ostringstream msg;
    msg << "bo: Sobol sequence dimension is " << dimension << "; expected 1.." << max_dimension;
    throw Error(msg.str());
  }
  if (!shift_.empty() && static_cast<int>(shift_.size()) != dimension)
    throw Error("bo: Sobol digital shift needs one entry per dimension");
  if (shift_.empty()) shift_.assign(static_cast<std::size_t>(dimension), 0u);

  directions_.resize(static_cast<std::size_t>(dimension));
  for (int k = 0; k < 32; ++k) directions_[0][static_cast<std::size_t>(k)] = 1u << (31 - k);
  for (int j = 1; j < dimension; ++j) {
    const DirectionSeed& seed = kSeeds[static_cast<std::size_t>(j - 1)];
    auto& v = directions_[static_cast<std::size_t>(j)];
    const int s = seed.degree;
    for (int k = 0; k < s; ++k) v[static_cast<std::size_t>(k)] = seed.initial[static_cast<std::size_t>(k)] << (31 - k);
    for (int k = s; k < 32; ++k) {
      std::uint32_t value = v[static_cast<std::size_t>(k - s)] ^ (v[static_cast<std::size_t>(k - s)] >> s);
      for (int i = 1; i < s; ++i)
        if ((seed.coefficients >> (s - 1 - i)) & 1u) value ^= v[static_cast<std::size_t>(k - i)];
      v[static_cast<std::size_t>(k)] = value;
    }
  }
  state_.assign(static_cast<std::size_t>(dimension), 0u);
}

Eigen::VectorXd SobolSequence::next() {
  Eigen::VectorXd point(dimension_);
  for (int j = 0; j < dimension_; ++j)
    point[j] = static_cast<double>(state_[static_cast<std::size_t>(j)] ^ shift_[static_cast<std::size_t>(j)]) * 0x1.0p-32;
  // Gray-code step: flip the direction number of the lowest zero bit of the index.
  const int bit = std::countr_one(index_);
  if (bit >= 32) throw Error("bo: Sobol sequence exhausted (2^32 points)");
  for (int j = 0; j < dimension_; ++j)
    state_[static_cast<std::size_t>(j)] ^= directions_[static_cast<std::size_t>(j)][static_cast<std::size_t>(bit)];
  ++index_;
  return point;
}

}  // namespace wbtune::bo
