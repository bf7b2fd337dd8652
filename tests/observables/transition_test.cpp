// omega_c and the transition width (Sec. sec:ConvectionIntensity) on synthetic <C>(omega):
// three exact lines meeting at known frequencies, and a known crossing of A omega.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "granular/sweep/summary.hpp"
#include "granular/sweep/sweep_plan.hpp"
#include "granular/sweep/transition.hpp"

using namespace lf::granular::sweep;

TEST(Transition, ThreeLinesAndTheCrossing) {
  // lower branch C = 0.05 w + 1.0 (below A w = 0.1 w), steep C = 2 (w - 33) + 2.65 from
  // the kink at w1 = 33, saturated branch with slope 0.1 beyond w2 = 33.5
  auto C = [](double w) {
    const double low = 0.05 * w + 1.0;           // 2.65 at 33
    const double mid = 2.65 + 2.0 * (w - 33.0);  // 3.65 at 33.5
    const double high = 3.65 + 0.1 * (w - 33.5);
    return w <= 33.0 ? low : (w <= 33.5 ? mid : high);
  };
  std::vector<double> w, c;
  for (double x : {30.0, 31.0, 32.0, 32.5, 33.1, 33.25, 33.4, 34.0, 35.0, 36.0, 38.0}) {
    w.push_back(x);
    c.push_back(C(x));
  }
  const auto t = estimate_transition(w, c, 0.1);
  EXPECT_NEAR(t.omega_1, 33.0, 1e-9);
  EXPECT_NEAR(t.omega_2, 33.5, 1e-9);
  EXPECT_NEAR(t.delta_omega, 0.5, 1e-9);
  EXPECT_NEAR(t.omega_c_lines, 33.25, 1e-9);
  // crossing of A w = 0.1 w: on the steep line 2.65 + 2 (w - 33) = 0.1 w -> w = 33.3158;
  // linear interpolation between the points 33.25 and 33.4 (both on that line) is exact
  EXPECT_NEAR(t.omega_c, (2.0 * 33.0 - 2.65) / 1.9, 1e-9);
}

TEST(Transition, NoCrossingGivesNaN) {
  const std::vector<double> w{30, 31, 32}, c{1, 1.1, 1.2};
  const auto t = estimate_transition(w, c, 0.1);
  EXPECT_TRUE(std::isnan(t.omega_c));
  EXPECT_TRUE(std::isnan(t.delta_omega));
}

TEST(SweepPlan, SeedsDependOnThePointOnly) {
  const auto a = point_seed(1, "ebc", 33.0, 0);
  EXPECT_EQ(a, point_seed(1, "ebc", 33.0, 0));
  EXPECT_NE(a, point_seed(1, "ebc", 33.1, 0));
  EXPECT_NE(a, point_seed(1, "pbc", 33.0, 0));
  EXPECT_NE(a, point_seed(1, "ebc", 33.0, 1));
  EXPECT_NE(a, point_seed(2, "ebc", 33.0, 0));
  EXPECT_LT(a, 1ull << 63);
}

TEST(Transition, NoKinkGivesNoWidth) {
  // a gently rising straight line with noise-free points: no steep middle branch
  std::vector<double> w, c;
  for (int i = 0; i < 10; ++i) {
    w.push_back(30 + i);
    c.push_back(0.01 * (30 + i) + 0.001 * ((i * 7) % 3));
  }
  const auto t = estimate_transition(w, c, 0.1);
  // a straight line has no transition region: no width, no omega_c, and no crossing of A omega
  EXPECT_TRUE(std::isnan(t.omega_1)) << t.omega_1 << " .. " << t.omega_2;
  EXPECT_TRUE(std::isnan(t.omega_c_lines));
  EXPECT_TRUE(std::isnan(t.omega_c));
}

TEST(Transition, ANoisyConvectiveBranchDoesNotHideTheJump) {
  // As in the A = 0.2 narrow sweep (docs/validation/narrow_ebc.md): a flat Leidenfrost
  // branch C = 0.01 w up to 33.75, a jump to 34, then a rising convective branch with one
  // point in another roll state (37, low). The split with the least total squared residual
  // puts 34 ... 37 in the middle and {38, ..., 45} last, which crosses in the wrong order;
  // the construction must take the best split that describes a transition.
  const std::vector<double> w{30, 31, 32, 33, 33.25, 33.5, 33.75, 34, 35, 36, 37, 38, 40, 42, 45};
  std::vector<double> c;
  for (double x : w) c.push_back(x <= 33.75 ? 0.01 * x : (x == 37 ? 1.74 : 1.6 + 0.3 * (x - 34)));
  const auto t = estimate_transition(w, c, 0.1);
  // lines 1 and 2 are exact (the Leidenfrost points, and the two points of the jump), so
  // they cross at the last Leidenfrost point
  EXPECT_NEAR(t.omega_1, 33.75, 1e-9);
  // line 3: the least-squares line of the convective points 35 ... 45 (closed form), with
  // the jump's line through (33.75, 0.3375) and (34, 1.6)
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (std::size_t k = 8; k < w.size(); ++k) sx += w[k], sy += c[k], sxx += w[k] * w[k], sxy += w[k] * c[k], ++m;
  const double b3 = (m * sxy - sx * sy) / (m * sxx - sx * sx), a3 = (sy - b3 * sx) / m;
  const double b2 = (1.6 - 0.3375) / 0.25, a2 = 1.6 - b2 * 34.0;
  EXPECT_NEAR(t.omega_2, (a3 - a2) / (b2 - b3), 1e-9);
  EXPECT_GT(t.delta_omega, 0.0);
  // its middle group is the jump's two points, one in each state (0.3375 below, >= 1.6
  // above): the width is the grid's, a bound
  EXPECT_TRUE(t.step);
}

// The wide sweeps with two points inside the step of 32.5 ... 33 (docs/paper/wide.md): EBC's
// 32.65 lies halfway up (C 0.90 between 0.17 and 1.7), a transient point, so its delta omega
// is measured; PBC's 32.65 and 32.85 are still Leidenfrost, so its middle group is the
// step 32.85 -> 33 and its delta omega a bound.
TEST(Transition, PointsInsideTheTransientMeasureItsWidth) {
  const std::vector<double> w{31.5, 32.5, 32.65, 32.85, 33, 33.5, 34, 34.5, 35, 36.5};
  const std::vector<double> ebc{0.1657, 0.1717, 0.9023, 1.8245, 1.6976, 1.7347, 2.0234, 2.0464, 2.2266, 2.6724};
  const std::vector<double> pbc{0.1073, 0.1011, 0.1045, 0.0920, 1.5777, 1.3262, 1.4949, 1.7476, 1.337, 2.358};
  const auto e = estimate_transition(w, ebc, 0.2);
  EXPECT_FALSE(e.step);
  EXPECT_GT(e.omega_1, 32.5 - 0.5);  // the initial line meets the transient near its foot
  EXPECT_LT(e.omega_2, 33.0);
  EXPECT_GT(e.delta_omega, 0.15);
  const auto p = estimate_transition(w, pbc, 0.2);
  EXPECT_TRUE(p.step);
  EXPECT_GE(p.omega_1, 32.85 - 1e-9);
  EXPECT_LE(p.omega_2, 33.0 + 1e-9);
}

// The wide EBC sweep (docs/paper/wide.md, l_x = 400, A = 0.2, 2000 units a point): <C>_t of
// the time-averaged field, two points below the step and six above. No three disjoint
// groups describe a transition, so the step construction applies: the initial line through
// the two Leidenfrost points and the transient line through (32.5, C) and (33, C) meet at
// 32.5 exactly; the final line is the least-squares line of the six convective points.
TEST(Transition, AStepBetweenTwoSweepPointsBoundsTheWidth) {
  const std::vector<double> w{31.5, 32.5, 33, 33.5, 34, 34.5, 35, 36.5};
  const std::vector<double> c{0.1656588817, 0.1716801194, 1.697623358, 1.734740024,
                              2.023368284,  2.046414851,  2.226617127, 2.672432853};
  const auto t = estimate_transition(w, c, 0.2);
  EXPECT_TRUE(t.step);
  EXPECT_NEAR(t.omega_1, 32.5, 1e-9);
  double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
  for (std::size_t k = 2; k < w.size(); ++k) sx += w[k], sy += c[k], sxx += w[k] * w[k], sxy += w[k] * c[k], ++m;
  const double b3 = (m * sxy - sx * sy) / (m * sxx - sx * sx), a3 = (sy - b3 * sx) / m;
  const double b2 = (c[2] - c[1]) / (w[2] - w[1]), a2 = c[2] - b2 * w[2];
  const double w2 = (a3 - a2) / (b2 - b3);
  EXPECT_NEAR(t.omega_2, w2, 1e-9);
  EXPECT_GT(w2, 32.5);  // the final line crosses the step inside it: the width is below the spacing
  EXPECT_LT(w2, 33.0);
  EXPECT_NEAR(t.delta_omega, w2 - 32.5, 1e-9);
  EXPECT_NEAR(t.omega_c_lines, 0.5 * (32.5 + w2), 1e-9);
  // <C>_t stays below A omega (6.3 ... 7.3) everywhere: no crossing
  EXPECT_TRUE(std::isnan(t.omega_c));
  // a sweep resolved inside its transient keeps the three disjoint groups (no step)
  EXPECT_FALSE(estimate_transition(std::vector<double>{30, 31, 32, 32.5, 33.1, 33.25, 33.4, 34, 35, 36, 38},
                                   std::vector<double>{2.5, 2.55, 2.6, 2.625, 2.85, 3.15, 3.45, 3.7, 3.8, 3.9, 4.1}, 0.1)
                   .step);
}

TEST(Summary, EpsRefersToTheTwoLineOmegaCWithTheCrossingBeside) {
  // the three exact lines of ThreeLinesAndTheCrossing: omega_1 = 33, omega_2 = 33.5; the
  // paper's omega_c is their mean, (33 + 33.5) / 2, whatever A omega does
  auto C = [](double w) {
    return w <= 33.0 ? 0.05 * w + 1.0 : (w <= 33.5 ? 2.65 + 2.0 * (w - 33.0) : 3.65 + 0.1 * (w - 33.5));
  };
  std::vector<nlohmann::json> rows;
  for (double x : {30.0, 31.0, 32.0, 32.5, 33.1, 33.25, 33.4, 34.0, 35.0, 36.0, 38.0})
    rows.push_back({{"omega", x}, {"boundary", "ebc"}, {"C_mean", C(x)}, {"C_t_mean", 2.0 * C(x)}});
  const auto dir = std::filesystem::temp_directory_path() / "lf_summary_eps_test";
  std::filesystem::remove_all(dir);
  // A = 0.1: <C> crosses 0.1 omega on the steep line, at (2 x 33 - 2.65) / 1.9
  auto s = lf::granular::sweep::write_summary(rows, 0.1, dir);
  const auto& t = s["transitions"]["ebc"];
  EXPECT_EQ(t["eps_from"], "field two-line");
  EXPECT_NEAR(t["field"]["omega_cross"].get<double>(), (2.0 * 33.0 - 2.65) / 1.9, 1e-9);
  EXPECT_NEAR(t["field"]["omega_c_lines"].get<double>(), 33.25, 1e-9);
  // the time reading, twice the field one: the same kinks; it lies above 0.1 omega from the
  // first point (2 C(30) = 5 > 3), so it has no upward crossing
  EXPECT_NEAR(t["time"]["omega_c_lines"].get<double>(), 33.25, 1e-9);
  EXPECT_TRUE(std::isnan(t["time"]["omega_cross"].get<double>()));
  for (const auto& r : s["rows"]) EXPECT_NEAR(r["eps"].get<double>(), (r["omega"].get<double>() - 33.25) / 33.25, 1e-9);
  // no two lines anywhere (too few points): eps falls back to the crossing
  rows.resize(4);
  auto few = lf::granular::sweep::write_summary(rows, 0.1, dir);
  EXPECT_EQ(few["transitions"]["ebc"]["eps_from"], "none");  // 30..32.5 stay below 0.1 omega: no crossing either
  std::ifstream f(dir / "transition.csv");
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header, "branch,boundary,reading,A,omega_c_lines,omega_1,omega_2,delta_omega,omega_cross,eps_from,band_lo,"
                    "band_hi,"
                    "omega_half,omega_half_err,width,width_err,step,states_by");
  std::filesystem::remove_all(dir);
}

// Bistable runs: below 32.8 every run is in the Leidenfrost state (S_m ~ 0.4), above 33.6
// every run has rolls (S_m ~ 2-3), between them runs fall in either state. The band is
// [the first run with rolls, the last without] and eps refers to its centre. With periodic x
// runs are told apart by S_m, not by the time-averaged field's C: here the rolls of 33.2 and
// 34 drift, so their C is that of the Leidenfrost state, and they still count as rolls.
TEST(Summary, BistableRunsGiveTheBandAndItsCentre) {
  const double A = 0.2;
  std::vector<nlohmann::json> rows;
  auto add = [&](double w, int seed, bool rolls) {
    const bool drifting = rolls && (w == 33.2 || w == 34.0);
    const double c = (rolls && !drifting ? 0.2 + 0.01 * (w - 33.0) : 0.03 + 0.001 * (w - 30.0)) * A * w;
    const double sm = rolls ? 2.0 + 0.1 * (w - 33.0) : 0.4 + 0.005 * (w - 30.0);
    rows.push_back({{"omega", w}, {"boundary", "pbc"}, {"seed_index", seed}, {"C_mean", c}, {"C_t_mean", 4.0 * c},
                    {"S_m", sm}});
  };
  for (double w : {30.0, 31.0, 32.0, 32.5}) add(w, 0, false);
  add(32.8, 0, true);   // the first run with rolls
  add(32.8, 1, false);
  add(33.0, 0, false);
  add(33.2, 0, true);
  add(33.55, 0, false);  // the last run without
  for (double w : {33.6, 34.0, 35.0, 36.0, 38.0}) add(w, 0, true);
  // two runs caught part-way (they switched during the run): S_m between the states, no gap
  // of a factor 2 left in the sorted values; each goes to the nearer state (ln S_m)
  rows.push_back({{"omega", 32.6}, {"boundary", "pbc"}, {"seed_index", 1}, {"C_mean", 0.06 * A * 32.6},
                  {"C_t_mean", 0.24 * A * 32.6}, {"S_m", 0.57}});
  rows.push_back({{"omega", 33.3}, {"boundary", "pbc"}, {"seed_index", 1}, {"C_mean", 0.07 * A * 33.3},
                  {"C_t_mean", 0.28 * A * 33.3}, {"S_m", 1.0}});
  const auto dir = std::filesystem::temp_directory_path() / "lf_summary_band_test";
  std::filesystem::remove_all(dir);
  const auto s = lf::granular::sweep::write_summary(rows, A, dir);
  const auto& t = s["transitions"]["pbc"];
  EXPECT_DOUBLE_EQ(t["band_lo"].get<double>(), 32.8);
  EXPECT_DOUBLE_EQ(t["band_hi"].get<double>(), 33.55);
  // eps refers to where P(rolls) = 1/2 (roll_odds_test.cpp checks the estimator itself),
  // which lies inside the band
  EXPECT_EQ(t["eps_from"], "roll odds (S_m)");
  const double wc = t["omega_half"].get<double>();
  EXPECT_GT(wc, 32.8);
  EXPECT_LT(wc, 33.55);
  EXPECT_GT(t["omega_half_err"].get<double>(), 0);
  EXPECT_DOUBLE_EQ(t["omega_c_eps"].get<double>(), wc);
  for (const auto& r : s["rows"])
    EXPECT_NEAR(r["eps"].get<double>(), (r["omega"].get<double>() - wc) / wc, 1e-12);
  std::filesystem::remove_all(dir);
}

TEST(Transition, StateBandNeedsTwoSeparatedStatesAndAnOverlap) {
  using lf::granular::sweep::state_band;
  // one smooth branch: no two states
  EXPECT_FALSE(state_band(std::vector<double>{30, 31, 32, 33}, std::vector<double>{0.1, 0.12, 0.15, 0.19}).two_states);
  // a clean jump between neighbours: two states, no overlap, so not bistable
  const auto j = state_band(std::vector<double>{30, 31, 32, 33}, std::vector<double>{0.1, 0.11, 0.5, 0.55});
  EXPECT_TRUE(j.two_states);
  EXPECT_FALSE(j.bistable());
  EXPECT_DOUBLE_EQ(j.lo, 32.0);
  EXPECT_DOUBLE_EQ(j.hi, 31.0);
  // the gap must be a factor 2: 0.1 -> 0.19 is one state
  EXPECT_FALSE(state_band(std::vector<double>{30, 31}, std::vector<double>{0.1, 0.19}).two_states);
}

// With walls the rolls stand, and C* (the paper's order parameter) tells the states apart;
// S_m need not (the wide box: a slow mass imbalance dominates S(k)). The rows: the wide EBC
// sweep's C* and S_m (docs/paper/wide.md). By S_m, Otsu's split would put 34.5 and 36.5
// (S_m 4.6, 3.7) alone above and 35 (1.2) below: a false bistable band [34.5, 35]. By C* the
// two states are separated (0.026 below 33, >= 0.257 from 33), so eps comes from the step.
TEST(Summary, WallsTellTheStatesByCStar) {
  EXPECT_STREQ(state_order_parameter("ebc"), "C_star");
  EXPECT_STREQ(state_order_parameter("dbc"), "C_star");
  EXPECT_STREQ(state_order_parameter("pbc"), "S_m");
  EXPECT_STREQ(state_order_parameter("pbc", "C_star"), "C_star");  // the sweep's analysis.states_by
  EXPECT_STREQ(state_order_parameter("ebc", "S_m"), "S_m");
  const double A = 0.2;
  const std::vector<double> w{31.5, 32.5, 33, 33.5, 34, 34.5, 35, 36.5};
  const std::vector<double> c{0.1656588817, 0.1716801194, 1.697623358, 1.734740024,
                              2.023368284,  2.046414851,  2.226617127, 2.672432853};
  const std::vector<double> sm{0.479, 0.500, 1.053, 1.081, 1.250, 4.615, 1.222, 3.685};
  std::vector<nlohmann::json> rows;
  for (std::size_t i = 0; i < w.size(); ++i)
    rows.push_back({{"omega", w[i]}, {"boundary", "ebc"}, {"C_mean", c[i]}, {"C_star", c[i] / (A * w[i])},
                    {"C_t_mean", 6.0 + 0.2 * (w[i] - 31.5)}, {"S_m", sm[i]}});
  const auto S = state_band(w, sm);
  ASSERT_TRUE(S.bistable());  // the false band the S_m reading would give
  EXPECT_DOUBLE_EQ(S.lo, 34.5);
  EXPECT_DOUBLE_EQ(S.hi, 35.0);
  const auto dir = std::filesystem::temp_directory_path() / "lf_summary_walls_test";
  std::filesystem::remove_all(dir);
  const auto s = lf::granular::sweep::write_summary(rows, A, dir);
  const auto& t = s["transitions"]["ebc"];
  EXPECT_EQ(t["states_by"], "C_star");
  EXPECT_TRUE(std::isnan(t["band_lo"].get<double>()));
  EXPECT_EQ(t["eps_from"], "field step");
  const auto tr = estimate_transition(w, c, A);
  EXPECT_DOUBLE_EQ(t["omega_c_eps"].get<double>(), tr.omega_c_lines);
  EXPECT_GT(tr.omega_c_lines, 32.5);
  EXPECT_LT(tr.omega_c_lines, 33.0);
  // the same rows as periodic: by the boundary rule S_m would give the false band; with the
  // sweep's states_by = C_star they read as the walled ones
  for (auto& r : rows) r["boundary"] = "pbc";
  EXPECT_EQ(lf::granular::sweep::write_summary(rows, A, dir)["transitions"]["pbc"]["eps_from"], "roll odds (S_m)");
  const auto by_c = lf::granular::sweep::write_summary(rows, A, dir, "C_star");
  EXPECT_EQ(by_c["transitions"]["pbc"]["eps_from"], "field step");
  EXPECT_EQ(by_c["transitions"]["pbc"]["states_by"], "C_star");
  std::filesystem::remove_all(dir);
}
