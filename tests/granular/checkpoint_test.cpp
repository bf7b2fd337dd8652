// Checkpoint and resume: a run stopped at t1, saved, restored into a new Simulation and
// continued to t2 is bit-identical to an uninterrupted run to t2. Observing changes
// nothing either, and the same seed gives the same trajectory.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "common/h5.hpp"
#include "granular/simulation.hpp"
#include "helpers.hpp"

namespace lf::granular {
namespace {

Scene vibrated() {
  return test::scene({"box.lx=12.0", "box.x_boundary=\"dbc\"", "particles.layers=6.0", "run.seed=9"});
}

void expect_identical(const State& a, const State& b) {
  ASSERT_EQ(a.size(), b.size());
  const std::size_t bytes = a.size() * sizeof(double);
  for (auto f : {&Sphere::x, &Sphere::y, &Sphere::z, &Sphere::vx, &Sphere::vy, &Sphere::vz, &Sphere::t})
    EXPECT_EQ(std::memcmp(a.column(f).data(), b.column(f).data(), bytes), 0);
  EXPECT_EQ(a.column(&Sphere::counter), b.column(&Sphere::counter));
}

struct Heights : Observer {
  std::vector<double> zsum;
  std::string name() const override { return "heights"; }
  double sample_interval() const override { return 0.013; }
  void on_sample(const Sample& s) override {
    double z = 0;
    for (double v : s.z) z += v;
    zsum.push_back(z);
  }
};

TEST(Checkpoint, ResumedRunIsBitIdentical) {
  const Scene sc = vibrated();
  Simulation whole(sc);
  whole.run_until(6.0);

  const auto dir = std::filesystem::temp_directory_path() / "lf_granular_ckpt_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "ckpt.h5";
  {
    Simulation first(sc);
    first.run_until(2.5);
    H5Writer out(file);
    first.save_checkpoint(out, "/checkpoint");
    out.commit();
  }
  H5Reader in(file);
  Simulation resumed(sc, in, "/checkpoint");
  EXPECT_EQ(resumed.time(), 2.5);
  resumed.run_until(6.0);
  expect_identical(whole.state(), resumed.state());
  EXPECT_EQ(whole.events().total(), resumed.events().total());
  EXPECT_EQ(whole.energy().floor_work, resumed.energy().floor_work);
  EXPECT_EQ(whole.energy().dissipated, resumed.energy().dissipated);
  std::filesystem::remove_all(dir);
}

TEST(Checkpoint, ObserversAndStopsDoNotChangeTheTrajectory) {
  const Scene sc = vibrated();
  Simulation plain(sc);
  plain.run_until(4.0);
  Simulation watched(sc);
  Heights h;
  watched.attach(h);
  for (double t = 0.37; t < 4.0; t += 0.37) watched.run_until(t);  // stops at odd times
  watched.run_until(4.0);
  EXPECT_EQ(h.zsum.size(), static_cast<std::size_t>(4.0 / 0.013));
  expect_identical(plain.state(), watched.state());
}

TEST(Checkpoint, DifferentSeedsDifferentTrajectories) {
  Simulation a(vibrated());
  Simulation b(test::scene({"box.lx=12.0", "box.x_boundary=\"dbc\"", "particles.layers=6.0", "run.seed=10"}));
  a.run_until(1.0);
  b.run_until(1.0);
  EXPECT_NE(a.state().column(&Sphere::x), b.state().column(&Sphere::x));
}

}  // namespace
}  // namespace lf::granular
