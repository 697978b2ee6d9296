// The shared part of a scene ([run], [domain], the physical fluid, which tables exist): every
// bad input names the file and the key.
#include <gtest/gtest.h>

#include <regex>

#include "run/run_scene.hpp"
#include "support/scene_text.hpp"

using porefrac::scene::load_run_scene;
using namespace porefrac::testing;

namespace {

std::string error_of(const std::string& text) {
  return porefrac::testing::error_of(text, [](const std::string& p) { load_run_scene(p); });
}
std::string edit(const std::string& from, const std::string& to) {
  return porefrac::testing::edit(kGoodScene, from, to);
}

}  // namespace

TEST(RunScene, GoodSceneGivesStepsRolesAndTheFluidAsMatter) {
  const auto s = load_run_scene(write_scene(kGoodScene));
  EXPECT_EQ(s.run.steps, 40);
  EXPECT_EQ(s.run.output_every, 10);
  EXPECT_EQ(s.roles(), (std::vector<std::string>{"solid", "fluid"}));
  ASSERT_TRUE(s.fluid_properties);
  EXPECT_EQ(s.fluid_properties->density, 1000.0);
  EXPECT_EQ(s.fluid_properties->viscosity, 1.0e-4);
}

TEST(RunScene, SolverTablesAreNotReadHere) {
  // The coupler accepts keys only a solver knows; that solver's check refuses them.
  EXPECT_EQ(error_of(edit("dx = 5.0e-4", "dx = 5.0e-4\nnot_a_key = 3.0")), "");
}

TEST(RunScene, UnknownTopLevelTableIsNamed) {
  EXPECT_NE(error_of(kGoodScene + "[extra]\na = 1\n").find("'extra': unknown key"),
            std::string::npos);
}

TEST(RunScene, MissingAndMistypedSharedKeysAreNamed) {
  EXPECT_NE(error_of(edit("viscosity = 1.0e-4\n", "")).find("'fluid.viscosity': missing"),
            std::string::npos);
  EXPECT_NE(error_of(edit("density = 1000.0", "density = \"water\""))
                .find("'fluid.density': expected a number"),
            std::string::npos);
  EXPECT_NE(error_of(edit("size = [0.008, 0.008, 0.012]", "size = [0.008, 0.008]"))
                .find("'domain.size': expected an array of 3 numbers"),
            std::string::npos);
  EXPECT_NE(error_of(edit("dt = 2.5e-4", "dt = -1.0")).find("'run.dt': must be > 0"),
            std::string::npos);
}

TEST(RunScene, ASceneNeedsASolverTable) {
  std::string text = kGoodScene;
  text.erase(text.find("[fluid]"));
  EXPECT_NE(error_of(text).find("needs a [solid] or a [fluid] table"), std::string::npos);
}

TEST(RunScene, SyntaxErrorGivesTheLine) {
  const std::string msg = error_of("[run]\ndt = = 3\n");
  EXPECT_TRUE(std::regex_search(msg, std::regex(":2: "))) << msg;
}

TEST(RunScene, StepCountsBeyondTheLimitAreRefused) {
  // 1e300 s would overflow the int64 step count.
  EXPECT_NE(
      error_of(edit("duration = 0.01", "duration = 1e300"))
          .find("'run.duration': is 4e+303 time steps (run.dt), more than the limit of 1e+12"),
      std::string::npos);
  EXPECT_NE(error_of(edit("duration = 0.01", "duration = 1e300")).find("more than the limit"),
            std::string::npos);
}

TEST(RunScene, LivenessLimitsDefaultToHeartbeatsOnlyAndAreRangeChecked) {
  const auto s = load_run_scene(write_scene(kGoodScene));
  EXPECT_EQ(s.run.stall_timeout, 0.0);  // no limit on a step: the heartbeat finds a stopped peer
  EXPECT_EQ(s.run.heartbeat_timeout, 5.0);
  const auto set = [](const std::string& kv) { return edit("dt = 2.5e-4", "dt = 2.5e-4\n" + kv); };
  EXPECT_EQ(load_run_scene(write_scene(set("stall_timeout = 60.0"))).run.stall_timeout, 60.0);
  EXPECT_NE(error_of(set("stall_timeout = -1.0")).find("'run.stall_timeout': must be in [0, 1e6]"),
            std::string::npos);
  EXPECT_NE(error_of(set("heartbeat_timeout = 0.5"))
                .find("'run.heartbeat_timeout': must be in [1, 3600]"),
            std::string::npos);
}

TEST(RunScene, CheckpointIntervalIsSimulatedSecondsOrWallMinutes) {
  const auto set = [](const std::string& kv) { return edit("dt = 2.5e-4", "dt = 2.5e-4\n" + kv); };
  const auto none = load_run_scene(write_scene(kGoodScene)).run;
  EXPECT_EQ(none.checkpoint_simulated, 0.0);
  EXPECT_EQ(none.checkpoint_wall, 0.0);
  EXPECT_EQ(
      load_run_scene(write_scene(set("checkpoint_interval = 0.005"))).run.checkpoint_simulated,
      0.005);
  const auto wall = load_run_scene(write_scene(set("checkpoint_interval = \"30 min\""))).run;
  EXPECT_EQ(wall.checkpoint_wall, 1800.0);
  EXPECT_EQ(wall.checkpoint_simulated, 0.0);
  for (const char* bad : {"checkpoint_interval = -1.0", "checkpoint_interval = \"30\"",
                          "checkpoint_interval = \"30 s\"", "checkpoint_interval = \"min\"",
                          "checkpoint_interval = \"0 min\"", "checkpoint_interval = \"  \""})
    EXPECT_NE(error_of(set(bad)).find("'run.checkpoint_interval': must be"), std::string::npos)
        << bad;
}
