// ColumnsObserver: counts and mean v_z per column of a known configuration; the
// centre-of-mass observer: z_cm and kinetic energy by brute force.
#include <gtest/gtest.h>

#include "granular/observers/centre_of_mass_observer.hpp"
#include "granular/observers/columns_observer.hpp"
#include "synthetic.hpp"

using namespace lf::granular;

TEST(ColumnsObserver, CountsAndMeanVerticalVelocity) {
  test::OwnedSample s;
  s.box.lx = 10;
  s.box.ly = 5;
  // column j (dx = 0.5) holds j % 3 particles at all heights with v_z = j, and -j
  for (int j = 0; j < 20; ++j)
    for (int p = 0; p < j % 3; ++p) s.add(0.5 * j + 0.25, 1, 3.0 + 7 * p, 0, 0, p == 0 ? 2.0 * j : 0.0);
  ColumnsObserver c({0.5, 0.5, 1.0});
  c.on_start(s.info(), s.view());
  s.t = 0.5;  // before the transient: ignored
  c.on_sample(s.view());
  EXPECT_TRUE(c.times().empty());
  s.t = 1.0;
  c.on_sample(s.view());
  s.t = 1.5;
  c.on_sample(s.view());
  ASSERT_EQ(c.nx(), 20u);
  ASSERT_EQ(c.times().size(), 2u);
  for (int j = 0; j < 20; ++j) {
    const int m = j % 3;
    EXPECT_EQ(c.counts()[20 + j], m);
    const double expect = m == 0 ? 0.0 : 2.0 * j / m;  // mean of {2j} or {2j, 0}
    EXPECT_NEAR(c.vz()[20 + j], expect, 1e-12);
  }
}

TEST(CentreOfMassObserver, HeightAndKineticEnergy) {
  test::OwnedSample s;
  s.add(1, 1, 1.0, 1, 0, 0);
  s.add(2, 1, 2.0, 0, 2, 0);
  s.add(3, 1, 6.0, 0, 0, -3);
  s.floor_z = 0.25;
  CentreOfMassObserver c(0.1);
  c.on_start(s.info(), s.view());
  ASSERT_EQ(c.times().size(), 1u);
  EXPECT_DOUBLE_EQ(c.z_cm()[0], 3.0);
  EXPECT_DOUBLE_EQ(c.z_cm_floor()[0], 2.75);
  EXPECT_DOUBLE_EQ(c.kinetic()[0], 0.5 * (1 + 4 + 9));
}
