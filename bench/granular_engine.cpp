// Speed of the event-driven engine: collisions (pair + wall + floor) per second on
//  - the elastic hard-sphere gas, N = 4000, packing fraction 0.3 (periodic cube);
//  - the paper's narrow (N = 3000) and wide (N = 24000) EBC scenes at omega = 33, after
//    20 time units of fluidisation;
// plus events per second (cell crossings included) and engine bytes per sphere;
//  - the drop in events per second from the narrow to the wide bed, measured paired: the
//    two beds run in alternation, about 70 ms of each in turn, so that both see the same
//    moments of a machine whose speed wanders by up to 30% over seconds (separate
//    benchmarks minutes apart gave drops scattered from -8% to -27%).
// Figures: bench/results/granular_engine.md.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "common/scene.hpp"
#include "granular/scene_schema.hpp"
#include "granular/simulation.hpp"

namespace {

using lf::granular::Simulation;

// Run from the repository root, or set LF_SOURCE_DIR.
std::string source_dir() {
  const char* d = std::getenv("LF_SOURCE_DIR");
  return d ? d : ".";
}

void measure(benchmark::State& st, Simulation& sim, double chunk) {
  const auto c0 = sim.events();
  for (auto _ : st) sim.run(chunk);
  const auto& c = sim.events();
  st.counters["collisions_per_s"] =
      benchmark::Counter(static_cast<double>(c.collisions() - c0.collisions()), benchmark::Counter::kIsRate);
  st.counters["events_per_s"] =
      benchmark::Counter(static_cast<double>(c.total() - c0.total()), benchmark::Counter::kIsRate);
  st.counters["bytes_per_sphere"] = static_cast<double>(sim.memory_bytes()) / sim.n_particles();
  st.counters["N"] = static_cast<double>(sim.n_particles());
}

void BM_ElasticGas4000Phi03(benchmark::State& st) {
  const auto sc = lf::Scene::defaults(
      lf::granular::granular_schema(),
      {"box.x_boundary=\"pbc\"", "box.y_boundary=\"pbc\"", "box.z_boundary=\"pbc\"", "gravity.g=0.0",
       "particles.n=4000", "particles.packing_fraction=0.3", "particles.restitution=1.0",
       "particles.tc=0.0"});
  Simulation sim(sc);
  sim.run(2.0);  // off the lattice
  measure(st, sim, 0.05);  // ~ 10^4 collisions per iteration
}

Simulation fluidised(const std::string& config) {
  Simulation sim(lf::Scene::load(lf::granular::granular_schema(),
                                 source_dir() + "/configs/granular/" + config));
  sim.run(20.0);  // fall onto the floor and fluidise
  return sim;
}

void vibrated(benchmark::State& st, const std::string& config) {
  Simulation sim = fluidised(config);
  measure(st, sim, 0.02);
}

void BM_NarrowEbcOmega33(benchmark::State& st) { vibrated(st, "narrow_ebc.toml"); }
void BM_WideEbcOmega33(benchmark::State& st) { vibrated(st, "wide_ebc.toml"); }

// Narrow and wide in turn: 2 time units of the narrow bed (~55 000 events per unit), then
// 0.25 of the wide one (8x the spheres); each turn is long against the time either bed
// needs to bring its data back into the caches (a few hundred microseconds).
void BM_NarrowToWidePaired(benchmark::State& st) {
  Simulation narrow = fluidised("narrow_ebc.toml");
  Simulation wide = fluidised("wide_ebc.toml");
  using Clock = std::chrono::steady_clock;
  double wall_n = 0, wall_w = 0;
  const auto en0 = narrow.events().total(), ew0 = wide.events().total();
  for (auto _ : st) {
    const auto t0 = Clock::now();
    narrow.run(2.0);
    const auto t1 = Clock::now();
    wide.run(0.25);
    const auto t2 = Clock::now();
    wall_n += std::chrono::duration<double>(t1 - t0).count();
    wall_w += std::chrono::duration<double>(t2 - t1).count();
  }
  const double rate_n = static_cast<double>(narrow.events().total() - en0) / wall_n;
  const double rate_w = static_cast<double>(wide.events().total() - ew0) / wall_w;
  st.counters["narrow_events_per_s"] = rate_n;
  st.counters["wide_events_per_s"] = rate_w;
  st.counters["drop_percent"] = 100.0 * (1.0 - rate_w / rate_n);
}

}  // namespace

BENCHMARK(BM_ElasticGas4000Phi03)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_NarrowEbcOmega33)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_WideEbcOmega33)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK(BM_NarrowToWidePaired)->Unit(benchmark::kMillisecond)->MinTime(6.0);
BENCHMARK_MAIN();
