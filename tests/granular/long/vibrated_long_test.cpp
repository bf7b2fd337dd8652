// Long validation: the narrow EBC scene at omega = 33 for 100 time units with the checking
// mode on (no overlap beyond 1e-9 d, no tunnelling through floor or walls, energy balance
// closed at every check), for both drives; and the Lue (2005) hard-sphere gas.
#include <gtest/gtest.h>

#include "granular/scene_schema.hpp"
#include "granular/simulation.hpp"

namespace lf::granular {
namespace {

void narrow_100(const std::string& drive) {
  const Scene sc = Scene::load(granular_schema(), std::string(LF_SOURCE_DIR) + "/configs/granular/narrow_ebc.toml",
                               {"drive.kind=\"" + drive + "\""});
  Simulation sim(sc);
  sim.set_checking(true, 1.0);
  ASSERT_NO_THROW(sim.run_until(100.0));
  ASSERT_NO_THROW(sim.check());
  const auto e = sim.energy();
  EXPECT_NEAR(e.residual(), 0.0, 1e-9 * (e.potential + e.floor_work));
  std::printf("%s: %llu collisions, floor work %.6g, dissipated %.6g, residual %.3g\n", drive.c_str(),
              static_cast<unsigned long long>(sim.events().collisions()), e.floor_work, e.dissipated,
              e.residual());
}

TEST(VibratedNarrowLong, BiParabolic100TimeUnitsChecked) { narrow_100("biparabolic"); }
TEST(VibratedNarrowLong, Sine100TimeUnitsChecked) { narrow_100("sine"); }

TEST(HardSphereGasLong, MeanFreeTimeMatchesLue2005) {
  const Scene sc = Scene::load(granular_schema(), std::string(LF_SOURCE_DIR) + "/configs/validation/hard_sphere_gas.toml");
  Simulation sim(sc);
  sim.run_until(5.0);  // equilibrate
  const auto c0 = sim.events().of(EventKind::Pair);
  sim.run_until(105.0);
  const double pairs = static_cast<double>(sim.events().of(EventKind::Pair) - c0);
  const double mean_free_time = sim.n_particles() * 100.0 / (2.0 * pairs);
  std::printf("mean free time %.5f (Lue 2005: 0.13031)\n", mean_free_time);
  EXPECT_NEAR(mean_free_time, 0.13031, 0.003 * 0.13031);
}

}  // namespace
}  // namespace lf::granular
