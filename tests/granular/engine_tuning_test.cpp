// Every EngineTuning gives the same trajectory bit for bit, in one process: the pair
// scan's instruction sets (best the CPU has, AVX2, plain loops) and the early loads on or
// off, on the vibrated bed with walls, with a periodic x boundary, and on the periodic gas
// (minimum image in x, y and z). Same event counts and the same final state.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "granular/simulation.hpp"
#include "helpers.hpp"

namespace lf::granular {
namespace {

struct Outcome {
  EventCounts counts;
  std::vector<double> x, y, z, vx, vy, vz;
};

Outcome run(const Scene& sc, const EngineTuning& tuning, double duration) {
  Simulation sim(sc, tuning);
  sim.run_until(duration);
  const Sample s = sim.sample();
  return {sim.events(),
          {s.x.begin(), s.x.end()},   {s.y.begin(), s.y.end()},   {s.z.begin(), s.z.end()},
          {s.vx.begin(), s.vx.end()}, {s.vy.begin(), s.vy.end()}, {s.vz.begin(), s.vz.end()}};
}

void expect_same_whatever_the_tuning(const Scene& sc, double duration) {
  using T = EngineTuning;
  const Outcome ref = run(sc, T{}, duration);
  ASSERT_GT(ref.counts.of(EventKind::Pair), 1000u);
  for (T::Prefetch p : {T::Prefetch::On, T::Prefetch::Off})
    for (T::Scan s : {T::Scan::Best, T::Scan::Avx2, T::Scan::Scalar}) {
      const Outcome o = run(sc, T{p, s}, duration);
      const std::string what = "prefetch " + std::to_string(static_cast<int>(p)) + ", scan " +
                               std::to_string(static_cast<int>(s));
      EXPECT_EQ(o.counts.by_kind, ref.counts.by_kind) << what;
      EXPECT_EQ(o.counts.invalid, ref.counts.invalid) << what;
      EXPECT_EQ(o.x, ref.x) << what;
      EXPECT_EQ(o.y, ref.y) << what;
      EXPECT_EQ(o.z, ref.z) << what;
      EXPECT_EQ(o.vx, ref.vx) << what;
      EXPECT_EQ(o.vy, ref.vy) << what;
      EXPECT_EQ(o.vz, ref.vz) << what;
    }
}

TEST(EngineTuning, SameTrajectoryOnTheWalledBed) {
  expect_same_whatever_the_tuning(test::scene({"box.lx=10.0", "particles.layers=6.0"}), 5.0);
}

TEST(EngineTuning, SameTrajectoryWithAPeriodicX) {
  expect_same_whatever_the_tuning(
      test::scene({"box.lx=10.0", "particles.layers=6.0", "box.x_boundary=\"pbc\""}), 5.0);
}

TEST(EngineTuning, SameTrajectoryInThePeriodicGas) {
  expect_same_whatever_the_tuning(test::gas(1000, 0.3), 2.0);
}

}  // namespace
}  // namespace lf::granular
