// Speed against accuracy (issue 6): for each scheme and dt, the L1 distance of the |a|
// histogram from the exact P_s against the CPU time of the run (a work-precision diagram),
// and the largest dt each scheme survives (no realisation diverges) for the quintic at
// D = 1e-3. Every run has the same samples (M realisations x 100 samples one relaxation
// time apart), so the statistical floor of L1 is the same for all points.
//   build/bin/langevin_work_precision --benchmark_out=bench/results/langevin_work_precision.json
//       --benchmark_out_format=json
//   (and --benchmark_filter=BM_Survival --benchmark_out=bench/results/langevin_survival.json ...)
//   /usr/bin/python3 bench/results/langevin_plot.py
// (commands and figures: bench/results/langevin_results.md)
#include <benchmark/benchmark.h>

#include <cmath>

#include "continuum/langevin/ensemble.hpp"
#include "continuum/langevin/reference.hpp"
#include "continuum/langevin/statistics.hpp"

using namespace lf::langevin;

namespace {
constexpr double kDt[] = {0.05, 0.1, 0.2, 0.4, 0.8, 1.6, 3.2, 6.4};
const Equation kEq{Model::Quintic, 0.02, 1e-3};  // the paper's sigma for the wide boxes
}  // namespace

static void BM_WorkPrecision(benchmark::State& st) {
  EnsembleConfig c;
  c.eq = kEq;
  c.scheme = static_cast<Scheme>(st.range(0));
  c.dt = kDt[st.range(1)];
  const double tau = c.eq.relaxation_time();
  c.t_sample = c.dt * std::max(1.0, std::round(tau / c.dt));
  c.t_burn = 5 * tau;
  c.t_end = c.t_burn + 100 * c.t_sample + 0.5 * c.dt;
  c.realisations = 20000;
  c.bins = 40;
  c.seed = 3;
  c.init = Init::Mode;
  c.threads = 1;
  EnsembleResult r;
  for (auto _ : st) r = run_ensemble(c);
  const RadialReference ref(c.eq);
  st.counters["dt"] = c.dt;
  st.counters["l1"] = r.diverged ? NAN : l1_to_exact(r.counts, r.below, r.above, r.edges, ref);
  st.counters["l1_floor"] = l1_noise_floor(r.edges, ref, double(r.samples));
  st.counters["wall_s"] = r.wall_seconds;
  st.counters["diverged"] = double(r.diverged);
  st.counters["abs2_rel_err"] = r.mean_abs2 / ref.mean_abs2() - 1.0;
  st.counters["steps_per_s"] = r.steps_per_second();
  st.SetLabel(name(c.scheme));
}
BENCHMARK(BM_WorkPrecision)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1, 2, 3, 4, 5, 6, 7}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// Largest surviving dt: doubling dt from 0.125 (to 2048 at most) until a realisation of M = 10000 diverges
// within max(20 relaxation times, 50 steps), started from the exact P_s.
static void BM_Survival(benchmark::State& st) {
  EnsembleConfig c;
  c.eq = {Model::Quintic, st.range(1) / 100.0, 1e-3};
  c.scheme = static_cast<Scheme>(st.range(0));
  c.realisations = 10000;
  c.init = Init::Stationary;
  c.acf_realisations = 0;
  double survived = 0, failed = NAN;
  for (auto _ : st) {
    for (double dt = 0.125; dt <= 2048; dt *= 2) {  // split needs eps dt <= 300
      c.dt = dt;
      c.t_end = std::max(20 * c.eq.relaxation_time(), 50 * dt);
      c.t_burn = 0.5 * c.t_end;
      c.t_sample = dt;
      if (run_ensemble(c).diverged) {
        failed = dt;
        break;
      }
      survived = dt;
    }
  }
  st.counters["eps"] = c.eq.eps;
  st.counters["largest_dt_survived"] = survived;
  st.counters["first_dt_diverged"] = failed;
  st.SetLabel(name(c.scheme));
}
BENCHMARK(BM_Survival)->ArgsProduct({{0, 1, 2, 3, 4}, {0, 2, 10}})->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
