// The fluid process's [fluid] table: derived lattice values, and every bad input named with
// the file and the key.
#include <gtest/gtest.h>

#include "psm_permeability.hpp"
#include "scene/fluid_scene.hpp"
#include "support/scene_text.hpp"

using porefrac::lbm::load_fluid_scene;
using namespace porefrac::testing;
namespace lbm = porefrac::lbm;

namespace {

std::string error_of(const std::string& text) {
  return porefrac::testing::error_of(text,
                                     [](const std::string& p) { load_fluid_scene(p, "test"); });
}
std::string edit(const std::string& from, const std::string& to) {
  return porefrac::testing::edit(kGoodScene, from, to);
}

}  // namespace

TEST(FluidScene, GoodSceneLoadsWithDerivedLatticeValues) {
  const auto s = load_fluid_scene(write_scene(kGoodScene), "test");
  EXPECT_EQ(s.fluid.cells, (std::array<int, 3>{16, 16, 24}));
  EXPECT_NEAR(s.fluid.tau, 0.8, 1e-12);
  EXPECT_EQ(s.fluid.density, 1000.0);
}

TEST(FluidScene, UnknownAndMissingKeysAreNamed) {
  EXPECT_NE(error_of(edit("dx = 5.0e-4", "dx = 5.0e-4\ndensty = 3.0"))
                .find("'fluid.lattice.densty': unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(edit("viscosity = 1.0e-4", "viscosity = 1.0e-4\ndx = 5.0e-4"))
                .find("'fluid.dx': unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(edit("[fluid.lattice]\ndx = 5.0e-4\n", "")).find("'fluid.lattice': missing"),
            std::string::npos);
}

TEST(FluidScene, OutOfRangeValuesAreNamed) {
  EXPECT_NE(error_of(edit("viscosity = 1.0e-4", "viscosity = 1.0e-9"))
                .find("'fluid.lattice.dx': with fluid.viscosity gives tau"),
            std::string::npos);
  EXPECT_NE(
      error_of(edit("dx = 5.0e-4", "dx = 3.0e-4")).find("'fluid.lattice.dx': domain.size must be"),
      std::string::npos);
  EXPECT_NE(error_of(edit("dx = 5.0e-4", "dx = 5.0e-4\ncollision = \"mrt\""))
                .find("'fluid.lattice.collision': 'mrt' is not one of bgk, trt"),
            std::string::npos);
  for (const std::string key : {"solid_operator", "solid_weight"})
    EXPECT_NE(error_of(edit("dx = 5.0e-4", "dx = 5.0e-4\n" + key + " = \"other\""))
                  .find("'fluid.lattice." + key + "': 'other' is not one of"),
              std::string::npos)
        << key;
}

TEST(FluidScene, ASceneWithoutFluidIsRefusedNamingTheProgram) {
  std::string text = kGoodScene;
  const auto a = text.find("[fluid]"), b = text.find("[solid]");
  text.erase(a, b - a);
  EXPECT_NE(error_of(text).find("'fluid': missing (test needs it)"), std::string::npos);
}

TEST(FluidScene, ExcessiveMachNumberIsRefusedWithTheKnobToTurn) {
  // From the fluid's own velocity scale, at --check ...
  const std::string msg = error_of(edit("dx = 5.0e-4", "dx = 5.0e-4\nvelocity_scale = 2.0"));
  EXPECT_NE(msg.find("expected Mach number"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lower run.dt"), std::string::npos) << msg;
  // ... and from the solid's estimate in SHAPES, once it arrives.
  const auto s = load_fluid_scene(write_scene(kGoodScene), "test");
  EXPECT_NO_THROW(porefrac::lbm::check_mach(s, 0.1));
  EXPECT_THROW(porefrac::lbm::check_mach(s, 2.0), porefrac::scene::SceneError);
}

// A velocity face or inlet sets the fluid's speed itself: dx / dt = 2 m/s here, so 0.5 m/s is
// lattice Mach 0.43 (refused, max_mach 0.3) and 0.2 m/s is Mach 0.17.
TEST(FluidScene, VelocityInletsBeyondTheMachBoundAreRefused) {
  const auto face = [](const std::string& u) {
    return kGoodScene + "[fluid.boundaries]\nx_low = { type = \"velocity\", velocity = [" + u +
           ", 0.0, 0.0] }\n";
  };
  EXPECT_EQ(error_of(face("0.2")), "");
  EXPECT_NE(error_of(face("0.5")).find("'fluid.boundaries.x_low': velocity gives lattice Mach"),
            std::string::npos)
      << error_of(face("0.5"));
  const std::string inlet =
      "[[fluid.inlets]]\nface = \"x_low\"\ntype = \"velocity\"\nvelocity = [0.5, 0.0, 0.0]\n"
      "min = [0.001, 0.001]\nmax = [0.004, 0.004]\n";
  EXPECT_NE(
      error_of(kGoodScene + inlet).find("'fluid.inlets': a velocity inlet gives lattice Mach"),
      std::string::npos)
      << error_of(kGoodScene + inlet);
  const auto s = load_fluid_scene(write_scene(face("0.2")), "test");
  EXPECT_NEAR(s.expected_lattice_speed(0.0), 0.1, 1e-12);
}

TEST(FluidScene, BoundaryInletAndProbeErrorsAreNamed) {
  EXPECT_NE(error_of(kGoodScene + "[fluid.boundaries]\nx_low = \"sticky\"\n")
                .find("'fluid.boundaries.x_low': 'sticky' is not a boundary"),
            std::string::npos);
  EXPECT_NE(error_of(kGoodScene + "[fluid.boundaries]\nx_low = \"periodic\"\n")
                .find("periodic must be set on both faces"),
            std::string::npos);
  const std::string inlet =
      "[[fluid.inlets]]\nface = \"x_low\"\ntype = \"pressure\"\npressure = 1.0\n"
      "min = [0.001, 0.001]\nmax = [0.004, 0.004]\n";
  EXPECT_EQ(error_of(kGoodScene + inlet), "");
  EXPECT_NE(
      error_of(kGoodScene + inlet + inlet).find("'fluid.inlets[1].min': overlaps fluid.inlets[0]"),
      std::string::npos);
  EXPECT_NE(error_of(kGoodScene + "[[fluid.inlets]]\nface = \"top\"\n").find("'top' is not a face"),
            std::string::npos);
  EXPECT_NE(error_of(kGoodScene + "[[fluid.probes]]\nname = \"p\"\nposition = [0.1, 0.0, 0.0]\n")
                .find("'fluid.probes[0].position': probe lies outside the domain"),
            std::string::npos);
}

TEST(FluidScene, OperatorsAndConditionsReadTheirOwnKeys) {
  EXPECT_NE(error_of(edit("dx = 5.0e-4", "dx = 5.0e-4\ncollision = \"trt\"\ntrt_magic = 0.0"))
                .find("'fluid.lattice.trt_magic': must be > 0"),
            std::string::npos);
  const auto trt = load_fluid_scene(
      write_scene(edit("dx = 5.0e-4", "dx = 5.0e-4\ncollision = \"trt\"\ntrt_magic = 0.25")),
      "test");
  EXPECT_EQ(std::get<lbm::Trt>(trt.fluid.collision).magic, 0.25);
  EXPECT_NE(error_of(kGoodScene + "[fluid.boundaries]\nx_low = { type = \"pressure\" }\n")
                .find("'fluid.boundaries.x_low.pressure': missing"),
            std::string::npos);
  EXPECT_NE(error_of(kGoodScene + "[[fluid.inlets]]\nface = \"x_low\"\ntype = \"wall\"\n")
                .find("'fluid.inlets[0].type': 'wall' is not velocity or pressure"),
            std::string::npos);
  // Each condition converts its keys to lattice units as it reads them.
  const auto s = load_fluid_scene(
      write_scene(kGoodScene +
                  "[fluid.boundaries]\nx_low = { type = \"pressure\", pressure = 2.0 }\n"
                  "x_high = { type = \"velocity\", velocity = [0.01, 0.0, 0.0] }\n"
                  "y_low = \"free_slip\"\n"),
      "test");
  const porefrac::scene::LatticeUnits u{s.fluid.dx, s.run.dt, s.fluid.density};
  EXPECT_EQ(std::get<lbm::Pressure>(s.fluid.faces[0]).density,
            lbm::density_at_pressure(u.pressure(2.0)));
  EXPECT_EQ(std::get<lbm::Velocity>(s.fluid.faces[1]).velocity[0], u.velocity(0.01));
  EXPECT_TRUE(std::holds_alternative<lbm::FreeSlip>(s.fluid.faces[2]));
  EXPECT_TRUE(std::holds_alternative<lbm::Wall>(s.fluid.faces[3]));
}

TEST(FluidScene, LatticesBeyondTheLimitsOrTheMemoryAreRefused) {
  // 2^32 + 32 cells along x must not wrap around to 32.
  EXPECT_NE(error_of(edit("size = [0.008, 0.008, 0.012]", "size = [2147483664.0, 0.008, 0.012]"))
                .find("cells along an axis, more than the limit"),
            std::string::npos);
  // 10^4 cells per axis fit the axis limit, but 10^12 cells fit no machine here.
  EXPECT_NE(error_of(edit("size = [0.008, 0.008, 0.012]", "size = [5.0, 5.0, 5.0]"))
                .find("GiB, more than the"),
            std::string::npos);
}

// Pressure conditions beyond the compressibility bound: here c_s^2 = (dx/dt)^2 / 3 gives
// rho c_s^2 = 1333 Pa, so 100 Pa is a density variation of 0.075 (> 0.05), 50 Pa of 0.0375.
TEST(FluidScene, PressuresBeyondTheCompressibilityBoundAreRefused) {
  const std::string outlet = "[fluid.boundaries]\nx_high = { type = \"pressure\", pressure = ";
  const auto with = [&](const std::string& p, const std::string& extra = "") {
    return edit("dx = 5.0e-4", "dx = 5.0e-4" + extra + "\n" + outlet + p + " }");
  };
  EXPECT_EQ(error_of(with("50.0")), "");
  EXPECT_NE(error_of(with("100.0"))
                .find("'fluid.lattice.max_density_variation': the pressure "
                      "conditions differ by 100"),
            std::string::npos);
  EXPECT_EQ(error_of(with("100.0", "\nmax_density_variation = 0.1")), "");
  EXPECT_NE(error_of(with("-100.0")).find("density variation of 0.075"), std::string::npos);
  EXPECT_NE(error_of(edit("viscosity = 1.0e-4", "viscosity = 1.0e-4\npressure_ramp = -1.0"))
                .find("'fluid.pressure_ramp': must be >= 0"),
            std::string::npos);
}

// The channel permeability is a property of the rock: gamma is derived so that the PSM
// permeability nu dx^2 / (2 B(gamma, tau)) equals it; below nu dx^2 / 2 (1.25e-8 m^2 here) no
// gamma < 1 gives it.
TEST(FluidScene, ChannelPermeabilityGivesTheGammaOfThatPermeability) {
  const auto s = load_fluid_scene(
      write_scene(edit("dx = 5.0e-4", "dx = 5.0e-4\nchannel_permeability = 1.0e-7")), "test");
  EXPECT_GT(s.fluid.channel_gamma, 0.0);
  EXPECT_LT(s.fluid.channel_gamma, 1.0);
  EXPECT_NEAR(
      lbm::psm_permeability(s.fluid.channel_gamma, lbm::SolidWeight{s.fluid.tau}, s.fluid.dx),
      1.0e-7, 1e-20);
  // With B = gamma (solid_weight = "fraction") the same permeability needs another gamma.
  const auto lin = load_fluid_scene(
      write_scene(edit("dx = 5.0e-4",
                       "dx = 5.0e-4\nchannel_permeability = 1.0e-7\nsolid_weight = \"fraction\"")),
      "test");
  EXPECT_NEAR(lin.fluid.channel_gamma, (lin.fluid.tau - 0.5) / 3.0 * 2.5e-7 / 2.0e-7, 1e-12);
  EXPECT_NEAR(lbm::psm_permeability(lin.fluid.channel_gamma, lbm::SolidWeight{lin.fluid.tau, true},
                                    lin.fluid.dx),
              1.0e-7, 1e-20);
  EXPECT_NE(error_of(edit("dx = 5.0e-4", "dx = 5.0e-4\nchannel_permeability = 1.0e-8"))
                .find("'fluid.lattice.channel_permeability': is below"),
            std::string::npos);
  EXPECT_NE(error_of(edit("dx = 5.0e-4",
                          "dx = 5.0e-4\nchannel_permeability = 1.0e-7\nchannel_gamma = 0.5"))
                .find("not both"),
            std::string::npos);
}

// A porous region may be given by its permeability, as the channels are: gamma is derived the
// same way, so a strip that should conduct like the rock's channels keeps doing so at another
// dx or tau.
TEST(FluidScene, PorousSolidPermeabilityGivesTheGammaOfThatPermeability) {
  const std::string box =
      "dx = 5.0e-4\n[[fluid.solids]]\nshape = \"box\"\nmin = [0.0, 0.0, 0.0]\n"
      "max = [0.008, 0.001, 0.012]\n";
  const auto s =
      load_fluid_scene(write_scene(edit("dx = 5.0e-4", box + "permeability = 1.0e-7")), "test");
  ASSERT_EQ(s.fluid.solids.size(), 1u);
  EXPECT_GT(s.fluid.solids[0].gamma, 0.0);
  EXPECT_LT(s.fluid.solids[0].gamma, 1.0);
  EXPECT_NEAR(
      lbm::psm_permeability(s.fluid.solids[0].gamma, lbm::SolidWeight{s.fluid.tau}, s.fluid.dx),
      1.0e-7, 1e-20);
  EXPECT_NE(error_of(edit("dx = 5.0e-4", box + "permeability = 1.0e-8"))
                .find("'fluid.solids[0].permeability': is below"),
            std::string::npos);
  EXPECT_NE(
      error_of(edit("dx = 5.0e-4", box + "permeability = 1.0e-7\ngamma = 0.5")).find("not both"),
      std::string::npos);
}

// A porous region of the channels' material: the strips beside a bonded sample take the
// channels' gamma however the scene sets it.
TEST(FluidScene, PorousSolidLikeTheChannelsTakesTheirGamma) {
  const std::string box =
      "[[fluid.solids]]\nshape = \"box\"\nmin = [0.0, 0.0, 0.0]\nmax = [0.008, 0.001, 0.012]\n";
  const auto by_gamma =
      load_fluid_scene(write_scene(edit("dx = 5.0e-4", "dx = 5.0e-4\nchannel_gamma = 0.6\n" + box +
                                                           "like_channels = true")),
                       "test");
  ASSERT_EQ(by_gamma.fluid.solids.size(), 1u);
  EXPECT_EQ(by_gamma.fluid.solids[0].gamma, 0.6);
  const auto by_permeability = load_fluid_scene(
      write_scene(edit("dx = 5.0e-4", "dx = 5.0e-4\nchannel_permeability = 1.0e-7\n" + box +
                                          "like_channels = true")),
      "test");
  EXPECT_EQ(by_permeability.fluid.solids[0].gamma, by_permeability.fluid.channel_gamma);
  EXPECT_NEAR(
      lbm::psm_permeability(by_permeability.fluid.solids[0].gamma,
                            lbm::SolidWeight{by_permeability.fluid.tau}, by_permeability.fluid.dx),
      1.0e-7, 1e-20);
  EXPECT_NE(error_of(edit("dx = 5.0e-4", "dx = 5.0e-4\n" + box + "like_channels = true"))
                .find("'fluid.solids[0].like_channels': the scene has no flow channels"),
            std::string::npos);
  EXPECT_NE(error_of(edit("dx = 5.0e-4", "dx = 5.0e-4\nchannel_gamma = 0.6\n" + box +
                                             "like_channels = true\ngamma = 0.5"))
                .find("give one of gamma, permeability and like_channels"),
            std::string::npos);
}
