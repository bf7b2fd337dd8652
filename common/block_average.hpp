#pragma once
// Errors of time averages of correlated series.
//  * block_mean: Flyvbjerg & Petersen (J. Chem. Phys. 91, 461 (1989)) blocking: the series
//    is halved repeatedly (pairs averaged); the standard error of the mean at each level is
//    s / sqrt(n_b - 1); it grows with the level until the blocks are longer than the
//    correlation time, then stays flat. We report the largest value over the levels that
//    still hold at least `min_blocks` blocks (default 16), a conservative plateau estimate.
//  * over_blocks: mean and standard error of a statistic computed on B independent blocks
//    (e.g. C, S_m or tau_v of each block of the run): s_B / sqrt(B).
#include <span>
#include <vector>

namespace lf {

struct MeanError {
  double mean = 0;
  double error = 0;  // standard error of the mean (NaN when it cannot be estimated)
  std::size_t blocks = 0;  // blocks at the chosen level
};

MeanError block_mean(std::span<const double> x, std::size_t min_blocks = 16);
// The independent-sample count a correlated series is worth: n_eff = var / err^2, err its
// blocking error of the mean, at most x.size() (x.size() when the error cannot be estimated).
double effective_samples(std::span<const double> x);
MeanError over_blocks(std::span<const double> per_block);

}  // namespace lf
