#pragma once
// What a run reports about its samples of |a|: the normalised histogram, its L1 distance
// from the exact P_s, the most probable |a| from a kernel density estimate and the
// integrated autocorrelation time of |a|(t).
#include <cstdint>
#include <vector>

#include "common/histogram.hpp"
#include "continuum/langevin/ensemble.hpp"
#include "continuum/langevin/reference.hpp"

namespace lf::langevin {

// Densities on the bins: common/histogram.hpp (lf::histogram_density).

// L1 distance between the sampled and the exact distribution of |a| on the histogram's
// partition: sum over bins |n_i/N - P_i| plus the same for the mass below and above the
// range, P_i = F(e_{i+1}) - F(e_i) from the exact CDF. In [0, 2]; binning adds no bias.
double l1_to_exact(const std::vector<std::int64_t>& counts, std::int64_t below, std::int64_t above,
                   const std::vector<double>& edges, const RadialReference& ref);
// The L1 a perfect sampler with n_eff independent samples would show on the same bins
// (expected value, normal approximation): sum sqrt(2 P_i (1 - P_i) / (pi n_eff)).
double l1_noise_floor(const std::vector<double>& edges, const RadialReference& ref, double n_eff);

// Most probable |a|: maximum of a Gaussian kernel density estimate on the fine histogram
// (bandwidth 0.9 min(sd, IQR/1.34) n^(-1/7), the mode-estimation rate), refined by a parabola.
double kde_mode(const std::vector<std::int64_t>& fine_counts, double lo, double hi);

// Integrated autocorrelation time of series sampled every dt_sample (pooled over the
// series, mean removed per series), tau = dt_sample (1/2 + sum_k rho_k) with Sokal's
// automatic window (smallest W >= 5 tau(W)/dt_sample). NaN when no series has 4+ samples;
// *window_ok = false when the window hit half the series length (tau unresolved).
double autocorrelation_time(const std::vector<std::vector<double>>& series, double dt_sample,
                            bool* window_ok = nullptr);

// Phase histogram's L1 distance from the uniform density on (-pi, pi].
double phase_l1_to_uniform(const std::vector<std::int64_t>& counts);

}  // namespace lf::langevin
