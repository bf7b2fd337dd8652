#pragma once
// Convection intensity, eq. eq:convection_intensity of the paper:
//   C = 1/2 max_z ( max_x v_z(x, z) - min_x v_z(x, z) )
// of a v_z field on a (z, x) grid, row-major [z][x]: "C corresponds to half the highest
// difference of the vertical velocities at a particular height of the container".
// "<C>_t" has two readings, both built (docs/observables.md tests each against the paper's
// statements about it):
//  * C of the time-averaged field <v_z(x, z)>_t (convection_intensity on the run's fields);
//  * the time average of C(t), C taken from each short-time field (convection_series on the
//    windows: "the short-time-averaged transient velocity fields", Fig.
//    fig:FluctuatingConvection, "each averaged over 5 oscillation periods").
// Bins with too few samples are ignored: a bin counts only if it held on average at
// least `min_occupancy` particles per sample (count / samples >= min_occupancy, default
// 0.1) -- the dilute gas high above the bed (and empty bins) would otherwise dominate the
// maximum with pure noise. A row (height) needs at least 2 valid bins.
#include <cstddef>
#include <span>
#include <vector>

namespace lf::granular::analysis {

struct ConvectionIntensity {
  double C = 0;            // NaN when no row has two valid bins
  std::ptrdiff_t row = -1; // the z row where the maximum is reached
};

ConvectionIntensity convection_intensity(std::span<const double> vz, std::span<const double> count,
                                         std::size_t nz, std::size_t nx, double samples,
                                         double min_occupancy = 0.1);

// C(t) of each short-time window: vz and count are [window][z][x], samples[window] the
// samples each window averaged; the same occupancy rule per window. NaN for a window with
// no row of two valid bins.
std::vector<double> convection_series(std::span<const double> vz, std::span<const double> count,
                                      std::span<const double> samples, std::size_t nz, std::size_t nx,
                                      double min_occupancy = 0.1);

}  // namespace lf::granular::analysis
