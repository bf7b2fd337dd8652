// Cost of the analysis kernels on a run's worth of data: S(k) over n_t = 40000 column samples
// (800 time units at the default column_dt) for the narrow (n_x = 50) and wide (n_x = 400)
// boxes, on the continuous grid (8 points per harmonic, k <= 0.1) against the harmonics
// alone (per_harmonic = 1, the former cost), and with 5 blocks in the same pass; the LFO
// spectrum of z_cm over 5000 time units. Figures: bench/results/analysis_kernels.md.
//   build/bin/analysis_kernels --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "common/rng.hpp"
#include "granular/analysis/low_frequency_oscillation.hpp"
#include "granular/analysis/structure_factor.hpp"

namespace {
using namespace lf::granular::analysis;

std::vector<double> column_counts(std::size_t nx, std::size_t nt) {
  lf::Rng rng(1, 1);
  std::vector<double> n(nx * nt);
  for (auto& v : n) v = std::round(60 + 8 * rng.normal());
  return n;
}

void BM_structure_factor(benchmark::State& st) {
  const auto nx = static_cast<std::size_t>(st.range(0));
  const int per = static_cast<int>(st.range(1));
  const auto blocks = static_cast<std::size_t>(st.range(2));
  const std::size_t nt = 40000;
  const auto n = column_counts(nx, nt);
  StructureFactor sf(nx, 1.0, {per, 0.0});
  for (auto _ : st) {
    auto r = sf.compute_blocks(n, 0, nt, 60.0 * nx, 0.1, blocks);
    benchmark::DoNotOptimize(r.front().S_m);
  }
  st.counters["ns_per_sample"] = benchmark::Counter(
      static_cast<double>(st.iterations() * nt) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_structure_factor)
    ->ArgsProduct({{50, 400}, {1, 8}, {0, 5}})
    ->ArgNames({"nx", "per_harmonic", "blocks"})
    ->Unit(benchmark::kMillisecond);

void BM_lfo(benchmark::State& st) {
  const double dt = 0.02;
  lf::Rng rng(2, 2);
  std::vector<double> z(250000);
  double y = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    y = 0.999 * y + rng.normal();
    z[i] = y + 5 * std::sin(2 * std::numbers::pi * 0.1 * i * dt);
  }
  for (auto _ : st) {
    auto s = lfo_spectrum(z, dt, 30.0 / (4 * std::numbers::pi));
    benchmark::DoNotOptimize(s.f_peak);
  }
}
BENCHMARK(BM_lfo)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
