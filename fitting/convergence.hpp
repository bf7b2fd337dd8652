#pragma once
// Speed against accuracy for the particles: how the answers of a sweep (<A_c> at a point,
// sigma and omega_c of the quintic fit) and their errors depend on how long each point ran.
//
// Every point's A_c(t) is cut to its first L time units after the transient, for a ladder of
// L (halving from the longest that every point has); <A_c> and its blocking error are taken
// on the cut series, and the quintic mode (fitting/least_squares.hpp) is fitted to <A_c>(omega)
// with omega_c free, weighted by those errors. The cost of a rung is the sweep's summed wall
// time scaled to its length: sum_i wall_i (transient_i + L) / t_end_i.
// What it shows is the statistical error only. The difference of a rung's estimate from the
// longest rung's is given too: where it exceeds the stated error, the short runs are biased
// (their transient not over, or a metastable state not yet left).
#include <string>
#include <vector>

namespace lf::fitting {

struct PointSeries {
  double omega = 0;
  std::vector<double> t, A;  // A_c(t) after the transient
  double t0 = 0;             // the transient (where the series starts)
  double wall_per_time = 0;  // wall seconds per simulated time unit of the whole run
};

struct ConvergenceRung {
  double L = 0;             // simulated time per point after the transient
  double wall_seconds = 0;  // the sweep's cost at this length
  double A_ref = 0, A_ref_err = 0;  // <A_c> at the reference point (nearest omega_ref)
  bool fitted = false;
  double sigma = 0, sigma_err = 0, omega_c = 0, omega_c_err = 0;
  std::string why;  // why there is no fit, when there is none
};

// `rungs` lengths, halving from the longest length every point has; `omega_ref` picks the
// reference point for <A_c>. Points with fewer than 64 samples in a rung are left out of it.
std::vector<ConvergenceRung> convergence_ladder(const std::vector<PointSeries>& points, double omega_ref,
                                                int rungs = 6);

}  // namespace lf::fitting
