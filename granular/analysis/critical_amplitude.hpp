#pragma once
// Amplitude of the critical mode in the vertical velocity (Sec. sec:Amplitude, eq.
// eq:solution): w(x, t) = v_z(x, t) - <v_z(x)>_t on the columns x_j = (j + 1/2) dx,
//   w^(k, t) = (1/N_x) sum_j w(x_j, t) e^(-2 pi i k x_j),   A_c(t) = sqrt(3) |w^(k_c, t)| / omega,
// so that w = omega (a/sqrt3) e^(2 pi i k_c x) + c.c. gives A_c = |a| (the amplitude of
// the mode k_c in v_z / omega that the amplitude equations and the fits use).
#include <cstddef>
#include <span>
#include <vector>

namespace lf::granular::analysis {

// vz: [t][x], samples t in [t0, t1).
std::vector<double> critical_amplitude(std::span<const double> vz, std::size_t nx, double dx, std::size_t t0,
                                       std::size_t t1, double k_c, double omega);

struct Histogram {
  std::vector<double> edges, density;  // density integrates to 1 over the edges
};
// n_bins equal bins from 0 to the largest value (a little beyond).
Histogram histogram(std::span<const double> x, std::size_t n_bins);

}  // namespace lf::granular::analysis
