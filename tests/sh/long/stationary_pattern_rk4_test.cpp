// The stationary-pattern check of tests/sh/stationary_pattern_test.cpp for explicit RK4,
// which needs dt < 2.785/max|lambda| = 7e-4 at N = 64, L = 8 pi (10^6 steps): long suite.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <numbers>

#include "../sh_test_util.hpp"

namespace {
using namespace lf::sh;

TEST(StationaryPatternLong, Rk4ReachesTheSameRollAsEtdrk4) {
  const double L = 8 * std::numbers::pi;
  SwiftHohenberg model(0.1, 1.0, 0.0);
  Solver a(model, test::options(L, 64, "rk4", 6e-4, 11));
  Solver b(model, test::options(L, 64, "etdrk4", 0.5, 11));
  a.set_random_state(1e-3);
  b.set_random_state(1e-3);
  a.advance(test::steps_for(500.0, 6e-4));
  b.advance(test::steps_for(500.0, 0.5));
  // both sit on the exact fixed point of the discrete equations (schemes preserve it)
  EXPECT_NEAR(std::abs(a.spectrum()[4]) / std::abs(b.spectrum()[4]), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(a.spectrum()[12]), std::abs(b.spectrum()[12]), 1e-10);
}

}  // namespace
