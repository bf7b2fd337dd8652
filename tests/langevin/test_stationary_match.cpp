// The sampled histogram of |a| against the exact P_s (continuum/stationary), fast version:
// four of the sixteen (eps, D, model) cases of the long suite, with the weak-order-2
// splitting, plus a check that the L1 measure can tell a wrong distribution apart.
#include <gtest/gtest.h>

#include "stationary_case.hpp"

using namespace lf::langevin;
using lf::langevin::testing::stationary_case;

namespace {
struct Case {
  Model m;
  double eps, D;
};
}  // namespace

TEST(StationaryMatch, SplitMatchesExactPs) {
  const Case cases[] = {{Model::Cubic, -0.1, 1e-4},
                        {Model::Cubic, 0.02, 1e-3},
                        {Model::Quintic, 0.0, 1e-4},
                        {Model::Quintic, 0.1, 1e-3}};
  for (const auto& k : cases) {
    const auto r = stationary_case(k.m, k.eps, k.D, Scheme::Split, 0.1, 20000, 25);
    SCOPED_TRACE(std::string(name(k.m)) + " eps=" + std::to_string(k.eps) + " D=" + std::to_string(k.D));
    EXPECT_EQ(r.run.diverged, 0u);
    EXPECT_LT(r.l1, 0.01) << "noise floor " << r.floor;
    EXPECT_NEAR(r.mean_abs / r.mean_exact, 1.0, 0.005);
  }
}

TEST(StationaryMatch, L1DetectsAWrongNoiseIntensity) {
  // Samples of the D = 1e-3 process compared with P_s at D = 1.2e-3 must be far off.
  const auto r = stationary_case(Model::Quintic, 0.02, 1e-3, Scheme::Split, 0.1, 20000, 10);
  const RadialReference wrong(Equation{Model::Quintic, 0.02, 1.2e-3});
  const double l1 = l1_to_exact(r.run.counts, r.run.below, r.run.above, r.run.edges, wrong);
  EXPECT_LT(r.l1, 0.015);
  EXPECT_GT(l1, 0.04);
}

TEST(StationaryMatch, KdeModeAndPhase) {
  // Cubic eps = 0.1, D = 1e-4: a narrow peak near sqrt(eps); the KDE mode finds the exact
  // mode (eq. a_max) and the phase is uniform.
  const auto r = stationary_case(Model::Cubic, 0.1, 1e-4, Scheme::Split, 0.1, 20000, 25);
  EXPECT_NEAR(r.mode_kde / r.mode_exact, 1.0, 0.003);
  EXPECT_NEAR(r.mode_exact, lf::stationary::cubic_mode_paper(0.1, 1e-4), 1e-12);
  EXPECT_LT(phase_l1_to_uniform(r.run.phase_counts), 0.02);
}
