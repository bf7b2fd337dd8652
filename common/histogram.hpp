#pragma once
// The one histogram convention of the project, used alike for the particles' A_c(t), the
// Swift-Hohenberg |a| and the Langevin |a| (so that densities overlaid in one P_s figure
// mean the same thing):
//  * `bins` equal bins between edges lo and hi; bin i is [e_i, e_(i+1)), the last bin is
//    closed, [e_(n-1), e_n], so a sample equal to hi is counted in it;
//  * samples below lo or above hi are counted apart (below, above), never dropped silently;
//  * density_i = counts_i / (total * width_i), total = every sample including those
//    outside, so the density integrates to the fraction of samples inside [lo, hi] (1 when
//    the range holds them all) and is directly comparable with an exact P_s.
// A range "from zero" is [0, max(x)]: the largest sample sits in the closed top bin.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace lf {

struct Histogram {
  std::vector<double> edges;          // bins + 1 values, ascending
  std::vector<std::int64_t> counts;   // per bin
  std::int64_t below = 0, above = 0;  // samples outside [edges.front(), edges.back()]

  std::int64_t total() const;
  std::vector<double> centres() const;
  std::vector<double> density() const;  // as above; zeros when total() == 0
};

// Uniform bins on [lo, hi] (hi > lo, bins >= 1); NaN samples count as neither inside nor
// outside and are not part of the total. Throws std::invalid_argument on a bad range.
Histogram histogram(std::span<const double> x, double lo, double hi, std::size_t bins);
// [0, max(x)] (or [0, 1] when x is empty or all zero); negative samples count as below.
Histogram histogram_from_zero(std::span<const double> x, std::size_t bins);
// Bin index of v on uniform edges [lo, hi] with `bins` bins, the top edge closed; -1 below,
// `bins` above. The single rule that every counter of the project uses.
std::ptrdiff_t uniform_bin(double v, double lo, double hi, std::size_t bins);
// The L1 distance a histogram of n_eff independent samples shows from its own law by chance
// (expected value, normal limit of each bin's binomial fraction): sum_i sqrt(2 p_i (1 - p_i) /
// (pi n_eff)) over the law's bin probabilities p_i (including any mass outside the bins).
double l1_noise_floor(std::span<const double> bin_probabilities, double n_eff);
// density_i = counts_i / (n * width_i), n = sum(counts) + below + above.
std::vector<double> histogram_density(std::span<const std::int64_t> counts, std::span<const double> edges,
                                      std::int64_t below = 0, std::int64_t above = 0);

}  // namespace lf
