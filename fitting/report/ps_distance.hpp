#pragma once
// L1 distances between a measured |a| histogram and the descriptions beside it in the report:
// the exact P_s, another histogram (a Langevin ensemble, a Swift-Hohenberg run), each
// possibly on another scale. The distance is that of the two probability measures on the
// histogram's bins, sum_i |m_i - q_i| + (the mass q puts outside the histogram's range), so it
// lies in [0, 2] and does not depend on the unit of |a| when both sides are rescaled alike.
#include <span>

#include "continuum/stationary/stationary.hpp"

namespace lf::fitting::report {

// Bin masses m_i = density_i * width_i of a histogram (edges ascending, one more than densities).
// q_i = P(e_i / scale < r < e_{i+1} / scale): the model describes r = a / scale.
double l1_to_distribution(std::span<const double> edges, std::span<const double> density,
                          const stationary::Distribution& P, double scale = 1.0);

// Histogram b describes a = scale_b * r_b: its edges are multiplied by scale_b, its mass is
// spread uniformly inside each of its bins, and its CDF is read at a's edges.
double l1_between(std::span<const double> edges_a, std::span<const double> density_a,
                  std::span<const double> edges_b, std::span<const double> density_b, double scale_b = 1.0);

// The L1 distance expected from sampling noise alone (common/histogram.hpp's l1_noise_floor),
// with this histogram's own bin masses standing for the law's. A distance at or below it says
// the histogram cannot tell the two apart.
double l1_noise_floor(std::span<const double> edges, std::span<const double> density, double n_eff);

// The mean of |a| of a histogram (mass-weighted bin centres); NaN when it holds no mass.
double histogram_mean(std::span<const double> edges, std::span<const double> density);

}  // namespace lf::fitting::report
