// The solid process's [solid] table: every bad input named with the file and the key.
#include <gtest/gtest.h>

#include "scene/solid_scene.hpp"
#include "support/scene_text.hpp"

using porefrac::dem::load_solid_scene;
using namespace porefrac::testing;

namespace {

std::string error_of(const std::string& text) {
  return porefrac::testing::error_of(text,
                                     [](const std::string& p) { load_solid_scene(p, "test"); });
}
std::string edit(const std::string& from, const std::string& to) {
  return porefrac::testing::edit(kGoodScene, from, to);
}

}  // namespace

TEST(SolidScene, GoodSceneLoads) {
  const auto s = load_solid_scene(write_scene(kGoodScene), "test");
  ASSERT_EQ(s.solid.spheres.size(), 1u);
  EXPECT_EQ(s.solid.builders.size(), 4u);  // one per effect
  ASSERT_TRUE(s.fluid_properties);
}

TEST(SolidScene, OutOfRangeValuesAreNamed) {
  EXPECT_NE(error_of(edit("density = 1500.0", "density = -2.0"))
                .find("'solid.spheres[0].density': must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of(edit("position = [0.004, 0.004, 0.006]", "position = [0.004, 0.004, 0.0112]"))
                .find("'solid.spheres[0].position': sphere does not lie inside"),
            std::string::npos);
  EXPECT_NE(error_of(edit("\"wall_contact\"]", "\"walls\"]")).find("unknown effect 'walls'"),
            std::string::npos);
  EXPECT_NE(error_of(edit("wall_stiffness = 50.0", "wall_stiffness = 50.0\nwalls = [\"x-\"]"))
                .find("'solid.walls': unknown entry 'x-'"),
            std::string::npos);
}

TEST(SolidScene, EffectNeedingFluidWithoutFluidIsRefused) {
  std::string text = kGoodScene;
  const auto a = text.find("[fluid]"), b = text.find("[solid]");
  text.erase(a, b - a);
  EXPECT_NE(error_of(text).find("'buoyancy' needs a [fluid] table"), std::string::npos);
}

TEST(SolidScene, ParticleSpeedEstimateIsTheStokesSpeedOfTheFastestSphere) {
  const auto s = load_solid_scene(write_scene(kGoodScene), "test");
  // u = 2/9 (rho_p - rho_f) g r^2 / (rho_f nu)
  const double stokes = 2.0 / 9.0 * 500.0 * 9.81 * 1.5e-3 * 1.5e-3 / (1000.0 * 1.0e-4);
  EXPECT_NEAR(porefrac::dem::expected_particle_speed(s, s.solid), stokes, 1e-12 * stokes);
}

TEST(SolidScene, ParticleCountsBeyondTheLimitAreRefused) {
  const std::string grid =
      "[[solid.prism_grid]]\nradius = 1e-5\ndensity = 2000.0\norigin = [0.0, 0.0, 0.0]\n"
      "cell = [1e-4, 1e-4, 1e-4]\nnx = 100000\nny = 100000\n";
  EXPECT_NE(error_of(kGoodScene + grid)
                .find("'solid.prism_grid': the scene has 20000000001 particles, more than the "
                      "limit of 1000000"),
            std::string::npos);
}
