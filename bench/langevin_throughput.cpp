// Realisation-steps per second of each scheme on one core (threads = 1), cubic and quintic,
// M = 8192 realisations, sampling |a| only every 100 steps (the integrator, not the
// histogram, is what is timed), per CPU second. Target: >= 5e7 /s for cubic Euler-Maruyama.
//   build/bin/langevin_throughput --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "continuum/langevin/ensemble.hpp"

using namespace lf::langevin;

static void BM_Throughput(benchmark::State& st) {
  EnsembleConfig c;
  c.eq = {st.range(0) == 1 ? Model::Cubic : Model::Quintic, 0.02, 1e-3};
  c.scheme = static_cast<Scheme>(st.range(1));
  c.dt = 0.05;
  c.t_sample = 100 * c.dt;
  c.t_burn = 0;
  c.t_end = 2000 * c.dt;
  c.realisations = 8192;
  c.acf_realisations = 0;
  c.threads = 1;
  double steps = 0;
  for (auto _ : st) {
    const auto r = run_ensemble(c);
    steps += r.realisation_steps;
    benchmark::DoNotOptimize(r.mean_abs2);
  }
  // Per CPU second of this (single) thread: the machine is shared, so wall time would
  // count the other jobs' time slices too.
  st.counters["realisation_steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  st.SetLabel(std::string(name(c.eq.model)) + "/" + name(c.scheme));
}
BENCHMARK(BM_Throughput)
    ->ArgsProduct({{1, 2}, {0, 1, 2, 3, 4}})
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
