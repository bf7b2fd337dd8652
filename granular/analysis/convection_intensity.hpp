#pragma once
// Convection intensity, eq. eq:convection_intensity of the paper:
//   C = 1/2 max_z ( max_x v_z(x, z) - min_x v_z(x, z) )
// of a time-averaged v_z field on a (z, x) grid, row-major [z][x].
// Bins with too few samples are ignored: a bin counts only if it held on average at
// least `min_occupancy` particles per sample (count / samples >= min_occupancy, default
// 0.1) -- the dilute gas high above the bed (and empty bins) would otherwise dominate the
// maximum with pure noise. A row (height) needs at least 2 valid bins.
#include <cstddef>
#include <span>

namespace lf::granular::analysis {

struct ConvectionIntensity {
  double C = 0;            // NaN when no row has two valid bins
  std::ptrdiff_t row = -1; // the z row where the maximum is reached
};

ConvectionIntensity convection_intensity(std::span<const double> vz, std::span<const double> count,
                                         std::size_t nz, std::size_t nx, double samples,
                                         double min_occupancy = 0.1);

}  // namespace lf::granular::analysis
