#include "wbtune/bo/initial_design.hpp"

#include "wbtune/bo/sobol_sequence.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"

#include <numeric>
#include <vector>

namespace wbtune::bo {

namespace {
const EnumNames<InitialDesignType>& initial_design_type_names() {
  static const EnumNames<InitialDesignType> names{{InitialDesignType::none, "none"},
                                                  {InitialDesignType::sobol, "sobol"},
                                                  {InitialDesignType::latin_hypercube, "latin_hypercube"},
                                                  {InitialDesignType::uniform_random, "uniform_random"}};
  return names;
}
}  // namespace

std::string to_string(InitialDesignType value) { return initial_design_type_names().name(value); }

InitialDesignType initial_design_type_from_string(const std::string& name) {
  return initial_design_type_names().parse(name, "bo: initial design");
}

Eigen::MatrixXd make_initial_design(InitialDesignType type, int count, int dimension, Random& random) {
  if (count < 0) throw Error("bo: initial design point count must not be negative");
  if (type == InitialDesignType::none || count == 0) return Eigen::MatrixXd(0, dimension);
  Eigen::MatrixXd points(count, dimension);
  switch (type) {
    case InitialDesignType::sobol: {
      std::vector<std::uint32_t> shift(static_cast<std::size_t>(dimension));
      for (auto& s : shift) s = static_cast<std::uint32_t>(random.bits() >> 32);
      SobolSequence sequence(dimension, shift);
      for (int i = 0; i < count; ++i) points.row(i) = sequence.next().transpose();
      break;
    }
    case InitialDesignType::latin_hypercube: {
      std::vector<int> order(static_cast<std::size_t>(count));
      for (int j = 0; j < dimension; ++j) {
        std::iota(order.begin(), order.end(), 0);
        for (int i = count - 1; i > 0; --i)  // Fisher-Yates with our own RNG for reproducibility
          std::swap(order[static_cast<std::size_t>(i)], order[random.below(static_cast<std::uint64_t>(i) + 1)]);
        for (int i = 0; i < count; ++i)
          points(i, j) = (order[static_cast<std::size_t>(i)] + random.uniform()) / count;
      }
      break;
    }
    case InitialDesignType::uniform_random:
      for (int i = 0; i < count; ++i)
        for (int j = 0; j < dimension; ++j) points(i, j) = random.uniform();
      break;
    case InitialDesignType::none: break;
  }
  return points;
}

}  // namespace wbtune::bo
