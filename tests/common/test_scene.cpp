#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/scene.hpp"

using lf::InputError;
using lf::Scene;
using lf::SceneSchema;

namespace {
const SceneSchema& schema() {
  static const SceneSchema s = [] {
    SceneSchema s("test");
    s.real("drive.omega", 33.0, 0.0, 1000.0, "1/sqrt(d/g)", "angular frequency");
    s.real("drive.amplitude", 0.1, 0.0, 10.0, "d", "amplitude");
    s.integer("run.seed", 1, 0, 1000000, "seed");
    s.boolean("run.check", false, "checking mode");
    s.choice("box.x_boundary", "ebc", {"pbc", "ebc", "dbc"}, "x boundaries");
    s.real_list("sweep.omega", {30.0, 31.0}, 0.0, 1000.0, "1/sqrt(d/g)", "frequencies");
    s.string("output.name", "run", "file stem");
    return s;
  }();
  return s;
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Scene, DefaultsAreFilled) {
  const Scene sc = Scene::parse(schema(), "[drive]\nomega = 35\n", "x.toml");
  EXPECT_DOUBLE_EQ(sc.real("drive.omega"), 35.0);  // an integer literal is a valid real
  EXPECT_DOUBLE_EQ(sc.real("drive.amplitude"), 0.1);
  EXPECT_EQ(sc.str("box.x_boundary"), "ebc");
  EXPECT_TRUE(sc.given("drive.omega"));
  EXPECT_FALSE(sc.given("drive.amplitude"));
}

TEST(Scene, UnknownKeyNamesFileKeyAndSuggestion) {
  const auto m = message([] { Scene::parse(schema(), "[drive]\nomgea = 35\n", "narrow.toml"); });
  EXPECT_NE(m.find("narrow.toml"), std::string::npos) << m;
  EXPECT_NE(m.find("drive.omgea"), std::string::npos) << m;
  EXPECT_NE(m.find("drive.omega"), std::string::npos) << m;
  // right name in the wrong section
  const auto m2 = message([] { Scene::parse(schema(), "[run]\nomega = 35\n", "a.toml"); });
  EXPECT_NE(m2.find("did you mean 'drive.omega'"), std::string::npos) << m2;
}

TEST(Scene, OutOfRangeStatesTheRange) {
  const auto m = message([] { Scene::parse(schema(), "[drive]\nomega = -3\n", "a.toml"); });
  EXPECT_NE(m.find("a.toml"), std::string::npos);
  EXPECT_NE(m.find("drive.omega"), std::string::npos);
  EXPECT_NE(m.find("[0.0, 1000.0]"), std::string::npos) << m;
  EXPECT_FALSE(message([] { Scene::parse(schema(), "[box]\nx_boundary = \"pcb\"\n", "a.toml"); }).empty());
  EXPECT_FALSE(message([] { Scene::parse(schema(), "[run]\nseed = 1.5\n", "a.toml"); }).empty());
  EXPECT_FALSE(message([] { Scene::parse(schema(), "[sweep]\nomega = [30, -1]\n", "a.toml"); }).empty());
  EXPECT_FALSE(message([] { Scene::parse(schema(), "[drive\n", "a.toml"); }).empty());
}

TEST(Scene, SetOverridesWithTheSameValidation) {
  Scene sc = Scene::parse(schema(), "", "a.toml", {"drive.omega=40", "box.x_boundary=pbc", "sweep.omega=[1,2,3]"});
  EXPECT_DOUBLE_EQ(sc.real("drive.omega"), 40.0);
  EXPECT_EQ(sc.str("box.x_boundary"), "pbc");
  EXPECT_EQ(sc.real_list("sweep.omega").size(), 3u);
  EXPECT_FALSE(message([] { Scene::parse(schema(), "", "a.toml", {"drive.omega=2000"}); }).empty());
  EXPECT_FALSE(message([] { Scene::parse(schema(), "", "a.toml", {"drive.omegaa=2"}); }).empty());
  EXPECT_FALSE(message([] { Scene::parse(schema(), "", "a.toml", {"novalue"}); }).empty());
}

TEST(Scene, ResolvedTomlRoundTrips) {
  const Scene a = Scene::parse(schema(), "[drive]\nomega = 35.25\n[output]\nname = \"a \\\"b\\\"\"\n", "a.toml",
                               {"run.check=true"});
  const Scene b = Scene::parse(schema(), a.to_toml(), "resolved");
  for (auto& k : schema().keys()) EXPECT_TRUE(b.given(k.key)) << k.key;  // every key written out
  EXPECT_EQ(b.real("drive.omega"), 35.25);
  EXPECT_EQ(b.str("output.name"), "a \"b\"");
  EXPECT_TRUE(b.boolean("run.check"));
  EXPECT_EQ(a.to_toml().substr(a.to_toml().find('\n')), b.to_toml().substr(b.to_toml().find('\n')));
}
