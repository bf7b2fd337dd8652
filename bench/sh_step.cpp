// Cost of one stochastic Swift-Hohenberg step per scheme and N (FFTW_MEASURE plans,
// noise on): the per-step times the XMDS2 comparison (bench/peers/xmds2_sh.sh) and the
// work-precision diagram (bench/sh_work_precision.cpp) rest on.
//   build/bin/sh_step --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "continuum/sh/solver.hpp"

namespace {
using namespace lf::sh;

void BM_step(benchmark::State& st, const char* scheme) {
  const auto N = static_cast<std::size_t>(st.range(0));
  const bool noise = st.range(1) != 0;
  // dx = pi/8 (16 points per roll wavelength), eps = 0.1, weak noise (or none)
  SwiftHohenberg model(0.1, 1.0, noise ? 1e-3 : 0.0);
  SolverOptions o;
  o.grid.N = N;
  o.grid.L = N * std::numbers::pi / 8;
  o.scheme = scheme;
  o.dt = std::string(scheme) == "rk4" ? 5e-4 : 0.05;
  o.planner = Planner::Measure;
  Solver s(model, o);
  s.set_random_state(0.1);
  for (auto _ : st) {
    s.step();
    benchmark::DoNotOptimize(s.spectrum().data());
  }
  st.SetItemsProcessed(st.iterations());
  st.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

#define LF_SH_STEP(name)                                                         \
  BENCHMARK_CAPTURE(BM_step, name, #name)->ArgsProduct({{256, 512, 1024, 2048, 4096}, {1, 0}})->ArgNames({"N", "noise"})->Unit(benchmark::kMicrosecond)
LF_SH_STEP(etd1);
LF_SH_STEP(etdrk4);
LF_SH_STEP(imex_euler);
LF_SH_STEP(rk4);

}  // namespace

BENCHMARK_MAIN();
