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
#include <span>

namespace lf::granular::sweep {

struct Transition {
  double omega_c = 0;        // NaN when <C> never crosses A omega upwards
  double omega_1 = 0, omega_2 = 0, delta_omega = 0, omega_c_lines = 0;  // NaN with < 6 points
};

// omega ascending.
Transition estimate_transition(std::span<const double> omega, std::span<const double> C, double amplitude);

}  // namespace lf::granular::sweep
