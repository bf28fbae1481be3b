// Inputs a user can get wrong raise wbtune::Error with a message, never NaN or clamping.
#include "wbtune/bo/bayesian_optimizer.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/record/bo_settings_json.hpp"
#include "wbtune/record/bo_state_json.hpp"

#include "../common/expect_error.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace wbtune::bo;
using wbtune::Error;
using wbtune::record::bo_settings_from_json;

TEST(BadInput, SearchSpaceBounds) {
  EXPECT_THROW(SearchSpace(Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 1.0)), Error);  // lower == upper
  EXPECT_THROW(SearchSpace(Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d(1.0, 1.0)), Error);  // lower > upper
  EXPECT_THROW(SearchSpace(Eigen::VectorXd(0), Eigen::VectorXd(0)), Error);
  EXPECT_THROW(SearchSpace(Eigen::Vector2d(0.0, 0.0), Eigen::Vector3d(1.0, 1.0, 1.0)), Error);
  EXPECT_THROW(SearchSpace(Eigen::Vector2d(0.0, std::nan("")), Eigen::Vector2d(1.0, 1.0)), Error);
}

TEST(BadInput, Observations) {
  BayesianOptimizer bo(SearchSpace(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 1.0)), paper_settings());
  EXPECT_THROW(bo.observe(Eigen::Vector3d(0.5, 0.5, 0.5), 1.0), Error);  // wrong size
  EXPECT_THROW(bo.observe(Eigen::Vector2d(0.5, 0.5), std::nan("")), Error);
  EXPECT_THROW(bo.observe(Eigen::Vector2d(0.5, 0.5), std::numeric_limits<double>::infinity()), Error);
  EXPECT_THROW(bo.observe(Eigen::Vector2d(1.5, 0.5), 1.0), Error);  // outside the box
  EXPECT_EQ(bo.evaluation_count(), 0u);                              // nothing half-added
  EXPECT_THROW(bo.best(), Error);
  EXPECT_THROW(BayesianOptimizer(SearchSpace(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)), paper_settings(),
                                 Eigen::Vector2d(0.5, 2.0)),
               Error);  // default point outside
}

TEST(BadInput, Settings) {
  const SearchSpace space(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 1.0));
  Settings s = paper_settings();
  s.grid_steps = {20, 0};  // zero grid steps
  EXPECT_THROW(BayesianOptimizer(space, s), Error);
  s.grid_steps = {20};  // wrong count
  EXPECT_THROW(BayesianOptimizer(space, s), Error);
  s = paper_settings();
  s.grid_steps_per_dimension = 1;
  EXPECT_THROW(BayesianOptimizer(space, s), Error);
  s = paper_settings();
  s.data_driven.factor = 0.0;
  EXPECT_THROW(BayesianOptimizer(space, s), Error);
  s = default_settings();
  s.likelihood.min_length_scale = 2.0;
  s.likelihood.max_length_scale = 1.0;
  EXPECT_THROW(BayesianOptimizer(space, s), Error);
  s = default_settings();
  s.standardize_outputs = false;  // warping needs standardised outputs
  expect_error_mentioning([&] { BayesianOptimizer(space, s); }, {"output_warping", "standardize_outputs"});
  s = default_settings();
  s.mean = MeanType::zero;  // ... and a centred (data or learned) mean
  expect_error_mentioning([&] { BayesianOptimizer(space, s); }, {"output_warping", "zero"});
  s = default_settings();
  s.likelihood.length_scale_prior_sigma = -1.0;
  expect_error_mentioning([&] { BayesianOptimizer(space, s); }, {"length_scale_prior_sigma", "-1"});
  EXPECT_THROW(bo_settings_from_json(nlohmann::json::parse(R"({"output_warping": "box_cox"})")), Error);
  EXPECT_THROW(bo_settings_from_json(nlohmann::json::parse(R"({"mean": "median"})")), Error);
  EXPECT_THROW(Grid({}), Error);
  EXPECT_THROW(Grid({5, 0}), Error);
  EXPECT_THROW(bo_settings_from_json(nlohmann::json::parse(R"({"kernel": "cubic"})")), Error);
  EXPECT_THROW(bo_settings_from_json(nlohmann::json::parse(R"({"grid_step": 20})")), Error);  // typo: unknown key
  EXPECT_THROW(bo_settings_from_json(nlohmann::json::parse(R"({"seed": "x"})")), Error);
  EXPECT_THROW(wbtune::record::bo_state_from_json(nlohmann::json::parse(R"({"format": "other"})")), Error);
}
