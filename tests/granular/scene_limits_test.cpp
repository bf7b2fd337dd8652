// Validate before work (issue 17): the sizes a scene implies, estimated from the scene
// alone, against counts written out by hand from the scene's definition; a scene over a
// limit is refused with the estimate and the limit in the message.
#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"
#include "common/scene.hpp"
#include "granular/scene_limits.hpp"
#include "granular/scene_schema.hpp"

using namespace lf::granular;

namespace {
lf::Scene scene(std::vector<std::string> sets) { return lf::Scene::defaults(granular_schema(), sets); }
}  // namespace

TEST(SceneLimits, NarrowBoxSizesByHand) {
  // l_x = 50, l_y = 5, F = 12: N = 3000; fields up to 4 F + 20 = 68 above the floor
  const auto z = estimate_scene_sizes(scene({}));
  EXPECT_EQ(z.spheres, 3000.0);
  EXPECT_EQ(z.columns, 50.0);              // 50 / column_dx 1
  EXPECT_EQ(z.field_bins, 50.0 * 68.0);    // bin 1
  EXPECT_EQ(z.window_bins, 25.0 * 34.0);   // bin 2
  EXPECT_EQ(z.cells, 50.0 * 5.0 * 68.0);   // cells of edge 1 up to 4 F + 20
  // raw output per time unit: columns 50 x 2 values x 8 B x 50 samples, windows
  // 850 bins x 4 x 8 B per window of 5 periods 2 pi / 33, com 4 x 8 B x 50, energy 6 x 8 B x 10,
  // blocks 3400 x 2 x 8 B per 50 time units
  const double window = 5 * 2 * 3.14159265358979323846 / 33.0;
  EXPECT_NEAR(z.output_bytes_per_time, 40000.0 + 850 * 32 / window + 1600.0 + 480.0 + 3400 * 16 / 50.0, 1e-6);
}

TEST(SceneLimits, ExplicitSphereCountAndPeriodicCube) {
  EXPECT_EQ(estimate_scene_sizes(scene({"particles.n=1234"})).spheres, 1234.0);
  const auto z = estimate_scene_sizes(scene({"box.z_boundary=\"pbc\"", "box.x_boundary=\"pbc\"",
                                              "box.y_boundary=\"pbc\"", "gravity.g=0.0", "particles.n=1000",
                                              "particles.number_density=0.125"}));
  // N / n = 8000 = 20^3: 20 cells per side
  EXPECT_NEAR(z.cells, 8000.0, 1e-6);
}

TEST(SceneLimits, GiantSceneRefusedWithEstimateAndLimit) {
  try {
    check_scene_limits(scene({"particles.n=100000000"}));
    FAIL() << "1e8 spheres in the narrow box were accepted";
  } catch (const lf::InputError& e) {
    const std::string m = e.what();
    // F = 1e8 / 250 = 4e5 layers: 50 x 5 x (4 F + 20) = 4.00005e8 cells
    EXPECT_NE(m.find("cells"), std::string::npos) << m;
    EXPECT_NE(m.find("estimate 4e+08"), std::string::npos) << m;
    EXPECT_NE(m.find("limit 2e+08"), std::string::npos) << m;
  }
}

TEST(SceneLimits, StatedLimitsApply) {
  SceneLimits tight;
  tight.columns = 10;
  EXPECT_THROW(check_scene_limits(scene({}), tight), lf::InputError);  // 50 columns
  tight.columns = 50;
  tight.memory_bytes = 1e12;
  EXPECT_NO_THROW(check_scene_limits(scene({}), tight));
  SceneLimits no_room;
  no_room.memory_bytes = 1e5;  // 3000 spheres need about 1 MB
  EXPECT_THROW(check_scene_limits(scene({}), no_room), lf::InputError);
}
