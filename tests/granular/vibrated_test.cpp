// The vibrated bed: the paper's narrow scene (l_x = 50, l_y = 5, F = 12: N = 3000) at
// omega = 33 with the checking mode on (no overlap beyond 1e-9 d, nobody through the
// floor or a wall, energy balance closed after every check interval). The fast suite runs
// a few periods of every boundary kind; tests/granular/long/ runs 100 time units.
#include <gtest/gtest.h>

#include "granular/simulation.hpp"
#include "helpers.hpp"

namespace lf::granular {
namespace {

Scene narrow(const std::string& bc, const std::string& drive = "biparabolic") {
  return Scene::load(granular_schema(), std::string(LF_SOURCE_DIR) + "/configs/granular/narrow_" + bc + ".toml",
                     {"drive.kind=\"" + drive + "\""});
}

void run_checked(const Scene& sc, double until) {
  Simulation sim(sc);
  EXPECT_EQ(sim.n_particles(), 3000u);
  sim.set_checking(true, 0.25);
  ASSERT_NO_THROW(sim.run_until(until));
  ASSERT_NO_THROW(sim.check());
  const auto e = sim.energy();
  EXPECT_NEAR(e.residual(), 0.0, 1e-9 * (e.potential + e.floor_work));
  EXPECT_GT(sim.events().of(EventKind::Floor), 500u);
  EXPECT_GT(e.floor_work, 0.0);   // the floor feeds energy in ...
  EXPECT_GT(e.dissipated, 0.0);   // ... and the collisions take it out
}

TEST(VibratedNarrow, EbcBiParabolicChecked) { run_checked(narrow("ebc"), 10.0); }
TEST(VibratedNarrow, PbcBiParabolicChecked) { run_checked(narrow("pbc"), 6.0); }
TEST(VibratedNarrow, DbcSineChecked) { run_checked(narrow("dbc", "sine"), 6.0); }

}  // namespace
}  // namespace lf::granular
