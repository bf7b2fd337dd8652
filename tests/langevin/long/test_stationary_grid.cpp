// The full grid of issue 6: the |a| histogram against the exact P_s for eps in
// {-0.1, 0, 0.02, 0.1}, D in {1e-4, 1e-3}, cubic and quintic, for every scheme, with
// 1e6 samples one relaxation time apart (L1 noise floor ~0.005 on 40 bins): L1 < 0.01,
// <|a|> within 0.3% and the KDE mode within 3% of the exact values.
#include <gtest/gtest.h>

#include <cstdio>

#include "../stationary_case.hpp"

using namespace lf::langevin;
using lf::langevin::testing::stationary_case;

namespace {
void grid(Scheme s, double dt_over_tau) {
  for (Model m : {Model::Cubic, Model::Quintic})
    for (double D : {1e-4, 1e-3})
      for (double eps : {-0.1, 0.0, 0.02, 0.1}) {
        const auto r = stationary_case(m, eps, D, s, dt_over_tau, 40000, 25);
        std::printf("%-6s %-8s eps=%5.2f D=%g: L1 %.4f (floor %.4f)  <|a|> %.5g/%.5g  mode %.5g/%.5g\n",
                    name(s), name(m), eps, D, r.l1, r.floor, r.mean_abs, r.mean_exact, r.mode_kde,
                    r.mode_exact);
        SCOPED_TRACE(std::string(name(m)) + " eps=" + std::to_string(eps) + " D=" + std::to_string(D));
        EXPECT_EQ(r.run.diverged, 0u);
        EXPECT_LT(r.l1, 0.01);
        EXPECT_NEAR(r.mean_abs / r.mean_exact, 1.0, 0.003);
        EXPECT_NEAR(r.mode_kde / r.mode_exact, 1.0, 0.03);
      }
}
}  // namespace

TEST(StationaryGrid, Split) { grid(Scheme::Split, 0.05); }
TEST(StationaryGrid, Heun) { grid(Scheme::Heun, 0.05); }
TEST(StationaryGrid, SRA1) { grid(Scheme::SRA1, 0.05); }
TEST(StationaryGrid, EulerMaruyama) { grid(Scheme::EulerMaruyama, 0.01); }
TEST(StationaryGrid, Tamed) { grid(Scheme::Tamed, 0.01); }
