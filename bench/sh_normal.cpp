// Cost of the standard normal deviates the Swift-Hohenberg noise draws (N per step):
// the ziggurat (continuum/sh/normal.hpp) one call at a time, as the noise draws them, and
// lf::Rng::normal() (polar method) for scale.
//   build/bin/sh_normal --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <vector>

#include "continuum/sh/normal.hpp"

namespace {
using namespace lf::sh;

void BM_ziggurat_scalar(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  lf::Rng g(1, 0);
  Ziggurat z;
  std::vector<double> x(n);
  for (auto _ : st) {
    for (auto& v : x) v = z(g);
    benchmark::DoNotOptimize(x.data());
  }
  st.SetItemsProcessed(st.iterations() * n);
}

void BM_rng_polar(benchmark::State& st) {
  const auto n = static_cast<std::size_t>(st.range(0));
  lf::Rng g(1, 0);
  std::vector<double> x(n);
  for (auto _ : st) {
    for (auto& v : x) v = g.normal();
    benchmark::DoNotOptimize(x.data());
  }
  st.SetItemsProcessed(st.iterations() * n);
}

BENCHMARK(BM_ziggurat_scalar)->Arg(514)->Arg(2050);
BENCHMARK(BM_rng_polar)->Arg(514)->Arg(2050);

}  // namespace

BENCHMARK_MAIN();
