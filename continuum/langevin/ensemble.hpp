#pragma once
// M independent realisations of the amplitude equation, integrated by one scheme.
//
// Plan once, execute many: run_ensemble() resolves the configuration (steps, burn-in,
// sampling stride, histogram range), then integrates realisation after realisation, each
// with its own random stream lf::Rng(seed, i) held in registers for its whole trajectory.
// Realisations are grouped in fixed blocks (the block size depends on M only); threads
// take blocks, per-block sums are reduced in block order and histograms are integer
// counts, so the result is bit-identical for any thread count.
//
// A realisation whose |a| exceeds divergence_radius (or turns NaN) stops there; it is
// counted in `diverged` with the time it happened and contributes nothing at all to the
// histograms, moments or traces.
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "continuum/langevin/equation.hpp"
#include "continuum/langevin/scheme.hpp"

namespace lf::langevin {

enum class Init { Zero, Mode, Stationary };
const char* name(Init i);
Init init_from_name(const std::string&);

struct EnsembleConfig {
  Equation eq;
  Scheme scheme = Scheme::Split;
  double dt = 0.01;
  double t_end = 100.0;
  double t_burn = -1.0;    // < 0: default min(10 relaxation times, t_end/2)
  double t_sample = -1.0;  // < 0: default relaxation time / 2 (at least dt)
  std::uint64_t realisations = 1000;
  std::uint64_t seed = 1;
  Init init = Init::Mode;  // |a|(0): 0, the exact mode (random phase), or drawn from P_s
  double r_min = -1.0, r_max = -1.0;  // histogram range; < 0: from the exact quantiles
  int bins = 64;
  int phase_bins = 64;
  int threads = 1;
  int acf_realisations = 16;              // realisations whose |a|(t) series are kept
  std::size_t acf_max_samples = 1 << 16;  // per series
  int trace_points = 256;                 // ensemble means vs time, at most this many
  double divergence_radius = -1.0;        // < 0: 1e3 * max(1, r_max)
  bool interleave = true;  // integrate 4 realisations in lockstep (same results, faster)
};

struct EnsembleResult {
  EnsembleConfig config;  // as resolved (defaults filled)
  std::int64_t steps = 0, burn_steps = 0, sample_every = 0;
  // |a| histogram: `bins` counts on [r_min, r_max] + what fell outside; the fine one
  // (bins * fine_factor) feeds the kernel density estimate.
  std::vector<double> edges;
  std::vector<std::int64_t> counts, fine_counts;
  std::int64_t below = 0, above = 0;
  int fine_factor = 1;
  std::vector<std::int64_t> phase_counts;  // on (-pi, pi]
  std::int64_t samples = 0;                // all |a| samples (in range or not)
  double mean_abs = 0.0, mean_abs2 = 0.0;
  // Ensemble means over surviving realisations vs time (from t = 0, burn-in included).
  std::vector<double> trace_t, trace_mean_abs, trace_mean_abs2;
  // |a|(t) of the first acf_realisations surviving realisations, after burn-in, every
  // t_sample (for the autocorrelation time).
  std::vector<std::vector<double>> series;
  // Divergence.
  std::uint64_t diverged = 0;
  double first_divergence_time = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t first_divergence_realisation = 0;
  bool interrupted = false;
  double wall_seconds = 0.0;
  double realisation_steps = 0.0;  // steps actually taken, all realisations
  double steps_per_second() const { return wall_seconds > 0 ? realisation_steps / wall_seconds : 0; }
};

// progress(fraction) is called now and then from a worker (serialised); stop() is polled
// between blocks: returning true ends the run early with interrupted = true.
struct EnsembleHooks {
  std::function<void(double)> progress;
  std::function<bool()> stop;
};

// Throws InputError for an invalid configuration.
EnsembleResult run_ensemble(const EnsembleConfig& cfg, const EnsembleHooks& hooks = {});
// Fills defaults and checks ranges (called by run_ensemble; exposed for the CLI and tests).
EnsembleConfig resolve(const EnsembleConfig& cfg);

}  // namespace lf::langevin
