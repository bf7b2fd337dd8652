#pragma once
// The critical frequency and the width of the transition from <C>(omega), as in the paper's
// Sec. sec:ConvectionIntensity:
//  * omega_c (interpolated): where <C>(omega) crosses the shaking velocity A omega, by linear
//    interpolation between the two sweep points around the first upward crossing;
//  * the two-line construction: the points are split into three consecutive groups (the
//    Leidenfrost branch, the steep transient, the saturated convective branch; each >= 2
//    points), one least-squares line per group; of the splits that describe a transition
//    (a middle line steeper than both branches, crossing them in order inside the range)
//    the one with the smallest total squared residual wins; omega_1 = intersection of
//    lines 1 and 2, omega_2 = of lines 2 and 3, delta_omega = omega_2 - omega_1 and omega_c_lines = (omega_1 + omega_2) / 2.
//  * the step, when no such split exists because the whole transient falls between two
//    adjacent sweep points (the wide box at A = 0.2: <C>* jumps tenfold from omega = 32.5 to
//    33 with only two points below): the "increasing transient behaviour" is then the line
//    through those two points, and the initial and final lines are fitted through the points
//    up to and from them (each >= 2 points, so they share the step's points). A step must
//    separate two states: every point below it a factor 2 under every point above (the
//    factor of state_band below; the wide EBC step is tenfold). Of the steps that describe
//    a transition (as above) the steepest wins. omega_1 and omega_2 then lie
//    at (or near) the step's two points: delta_omega is an upper bound set by the sweep's
//    resolution, not a measured width, and `step` says so. The same holds when the three
//    disjoint groups win with a middle group of two points that separate the two states
//    (wide PBC: 32.85 still Leidenfrost, 33 with rolls): `step` is set there too.
#include <span>
#include <string_view>

namespace lf::granular::sweep {

struct Transition {
  double omega_c = 0;        // NaN when <C> never crosses A omega upwards
  double omega_1 = 0, omega_2 = 0, delta_omega = 0, omega_c_lines = 0;  // NaN with < 4 points
  bool step = false;  // omega_1, omega_2 from the step fall-back: delta_omega is a bound
};

// omega ascending.
Transition estimate_transition(std::span<const double> omega, std::span<const double> C, double amplitude);

// Bistability. The construction above assumes <C>(omega) rises through one steep transient
// ("the intersection of the initial and final linear behaviors with the increasing transient
// behaviour", Sec. sec:ConvectionIntensity). Near threshold a run can instead stay in either
// state for its whole length (the Leidenfrost state, or rolls): then the runs' order
// parameter falls in two clusters, and a least-squares middle line through them means
// nothing. The clusters: Otsu's split of the logarithm of the order parameter (the cut of the
// sorted runs that maximises the between-cluster variance), taken as two states when the
// clusters' geometric means differ by at least a factor 2 (the narrow sweeps show 4-6). A run
// that switched state part-way lies between the clusters and goes to the nearer one (narrow
// EBC, second seeds: S_m 0.57 and 0.75, between 0.45 and 1.2; a largest-gap rule found no
// gap of a factor 2 once they were in). The band where both states occur is [lo, hi] = [the lowest omega of a
// run in the upper state, the highest omega of a run in the lower]; it is bistable when
// lo < hi. One value per run (seeds apart), any order.
// Which order parameter tells the states apart depends on the x boundary
// (state_order_parameter):
//  * periodic x: S_m, not C of the time-averaged field. The rolls drift, and "the lack of a
//    fixed reference frame makes <n(x,t)>_t homogeneous even in the buoyancy-driven
//    convective state" (Sec. sec:StaticStructure), so a drifting pattern's time-averaged v_z
//    is flat too (narrow PBC at omega = 34.35: C* = 0.024, as in the Leidenfrost state, with
//    S_m = 5.4 and <A_c> = 0.023, as with rolls). S(k) is taken from n^(k,t) - <n^(k,t)>_t at
//    each time, which a drift does not wash out.
//  * walls (EBC, DBC): C* = <C>_t / A omega, the paper's own order parameter ("a shape
//    characteristic of a supercritical pitchfork bifurcation"): walls pin the rolls, so the
//    time average keeps them. S_m does not tell the states apart in the wide box: its S(k)
//    is dominated by a slow left-right mass imbalance of the whole bed (docs/paper/wide.md),
//    and the wide EBC runs give S_m = 0.48, 0.50 below the step and 1.05 ... 4.6 above it
//    with no gap, while C* goes from 0.026 to >= 0.257. In the narrow EBC box the two agree
//    but for runs caught part-way (C* 0.063 ... 0.078, S_m 0.57 ... 0.75).
struct StateBand {
  bool two_states = false;
  double lo = 0, hi = 0;   // NaN without two states
  double split = 0;        // a run is in the upper state when its value >= split (NaN without two states)
  bool bistable() const { return two_states && lo < hi; }
};
StateBand state_band(std::span<const double> omega, std::span<const double> C);

// The summary column whose per-run values state_band splits: with states_by = "boundary",
// "S_m" for a periodic x boundary ("pbc"), "C_star" for walls; states_by = "C_star" or "S_m"
// names it for every branch (the sweep's analysis.states_by). The wide plan sets C_star: there
// the rolls do not drift within 2000 units with periodic x either (wide PBC: C* 0.016 at
// omega = 32.5, 0.239 at 33), while S_m is 1.67 at 33 and 0.77 at 33.5, between the states.
const char* state_order_parameter(std::string_view boundary, std::string_view states_by = "boundary");

}  // namespace lf::granular::sweep
