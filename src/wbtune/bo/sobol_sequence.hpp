#pragma once
// Sobol low-discrepancy points in up to 21 dimensions (direction numbers of Joe and Kuo,
// "new-joe-kuo-6.21201", dimensions 1-21), generated in Gray-code order. An optional random
// digital shift (XOR of a fixed random bit pattern per dimension) gives a different point set
// per seed while keeping the net structure of the sequence.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace wbtune::bo {

class SobolSequence {
 public:
  static constexpr int max_dimension = 21;

  // Throws wbtune::Error unless 1 <= dimension <= max_dimension. `shift` has one entry per
  // dimension (empty = no shift).
  explicit SobolSequence(int dimension, std::vector<std::uint32_t> shift = {});

  int dimension() const { return dimension_; }
  std::uint64_t index() const { return index_; }

  // The next point in [0, 1)^dimension. The unshifted sequence starts at the origin.
  Eigen::VectorXd next();

 private:
  int dimension_;
  std::uint64_t index_ = 0;
  std::vector<std::array<std::uint32_t, 32>> directions_;
  std::vector<std::uint32_t> state_;
  std::vector<std::uint32_t> shift_;
};

}  // namespace wbtune::bo
