// Swapping solvers as a user would: the real DEM against the analytic Stokes fluid, the real
// LBM against the prescribed-motion solid, and a recorded solid side replayed to a fresh LBM.
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "lbm_model.hpp"
#include "run/h5_series.hpp"
#include "run_helpers.hpp"
#include "scene/fluid_scene.hpp"
#include "scene/solid_scene.hpp"

using namespace porefrac::test;
using porefrac::io::read_doubles;
namespace fs = std::filesystem;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST(Swap, RealDemInStokesFluidReachesTheStokesTerminalVelocity) {
  const std::string out = fresh_out_dir("stokes");
  const RunResult r = run_scene(root_path("tests/scenes/stokes_settling.toml"), out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(slurp(out + "/summary.json").find("\"porefrac_stokes\""), std::string::npos);
  std::vector<hsize_t> dims;
  const auto v = read_doubles(out + "/particles.h5", "velocity", &dims);
  // u = 2/9 (rho_s - rho_f) g r^2 / mu; the run lasts 23 particle relaxation times m/(6 pi mu r).
  const double mu = 1000.0 * 1e-5, u = 2.0 / 9.0 * 1500.0 * 9.81 * 2e-4 * 2e-4 / mu;
  EXPECT_NEAR(v[3 * (dims[0] - 1) + 2] / -u, 1.0, 1e-6);
}

TEST(Swap, RealLbmWithPrescribedFixedSphereGivesTheLbmOnlyDrag) {
  const std::string scene_file = root_path("tests/scenes/fixed_sphere_duct.toml");
  const std::string out = fresh_out_dir("prescribed");
  const RunResult r = run_scene(scene_file, out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<hsize_t> dims;
  const auto f = read_doubles(out + "/particles.h5", "hydro_force", &dims);
  const double coupled = f[3 * (dims[0] - 1)];

  // The same flow with the fluid model alone: the sphere fixed at its place, the published load
  // being the mean of the last two steps.
  using namespace porefrac::lbm;
  const auto scene = load_fluid_scene(scene_file, "test");
  const ModelSetup setup = model_setup(scene);
  auto model = make_model(setup);
  const auto solid = porefrac::dem::load_solid_scene(scene_file, "test");
  const auto& s = solid.solid.spheres[0];
  ParticleMotion p{};
  for (int a = 0; a < 3; ++a) p.x[a] = setup.units.length(s.position[a]);
  p.radius = setup.units.length(s.radius);
  model->set_particles({p});
  std::vector<LinkLoad> now, before;
  for (std::int64_t n = 0; n < scene.run.steps; ++n) {
    before = now;
    model->apply_boundaries();
    model->advance(1, now);
  }
  const double alone = setup.units.to_si_force(0.5 * (now[0].force[0] + before[0].force[0]));
  EXPECT_GT(alone, 0.0);
  EXPECT_NEAR(coupled / alone, 1.0, 1e-12);
}

TEST(Swap, SceneSolverCanBeOverriddenAndIsChecked) {
  // The DEM computes motion itself, so it refuses a scene with prescribed motion.
  const std::string out = fresh_out_dir("override");
  const RunResult r =
      run_scene(root_path("tests/scenes/fixed_sphere_duct.toml"), out, {"--solid", "porefrac_dem"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("key 'solid.motion'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

namespace {
// launch/replay.sh REC --out OUT [EXTRA]; returns its status and leaves its output in
// OUT.replay.log.
int replay(const std::string& rec, const std::string& out, const std::string& extra = "") {
  const std::string cmd = "PF_BUILD=" + std::string(PF_BUILD) + " " +
                          root_path("launch/replay.sh") + " " + rec + " --out " + out + " " +
                          extra + " > " + out + ".replay.log 2>&1";
  return WEXITSTATUS(std::system(cmd.c_str()));
}
}  // namespace

// The replay is in lock step (STEP n+1 after the fluid's DONE n) and answers resends, so a fluid
// that loses a third of what it receives still computes the recorded run bit for bit.
TEST(Swap, ReplayedSolidSideGivesBitIdenticalFluidOutput) {
  const std::string rec = fresh_out_dir("recorded"), rep = fresh_out_dir("replayed"),
                    lossy = fresh_out_dir("replayed_lossy");
  const RunResult r = run_scene(root_path("tests/scenes/small_sphere.toml"), rec, {"--record"});
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(fs::exists(rec + "/messages.lcmlog"));
  ASSERT_EQ(replay(rec, rep), 0) << slurp(rep + ".replay.log");
  ASSERT_EQ(replay(rec, lossy, "--fault-drop 0.3"), 0) << slurp(lossy + ".replay.log");
  EXPECT_NE(slurp(rep + "/replay.log").find("replay: released steps 0 to 301; the fluid dropped 0"),
            std::string::npos)
      << slurp(rep + "/replay.log");
  EXPECT_EQ(slurp(lossy + "/replay.log").find("the fluid dropped 0 "), std::string::npos)
      << slurp(lossy + "/replay.log");
  for (const char* file : {"fluid_000000.h5", "fluid_000200.h5", "fluid_000300.h5"}) {
    EXPECT_EQ(slurp(rec + "/" + file), slurp(rep + "/" + file)) << file;
    EXPECT_EQ(slurp(rec + "/" + file), slurp(lossy + "/" + file)) << file;
  }
}

// A recording that began after the solid's SHAPES went out (a logger slow to subscribe) is
// refused, not replayed into a fluid that would wait for the shapes for ever.
TEST(Swap, RecordingThatMissedTheShapesIsRefused) {
  const std::string rec = fresh_out_dir("late_recording"), rep = fresh_out_dir("late_replay");
  const RunResult r = run_scene(root_path("tests/scenes/small_sphere.toml"), rec, {"--record"});
  ASSERT_EQ(r.status, 0) << r.output;
  {
    lcm::LogFile in(rec + "/messages.lcmlog", "r"), out(rec + "/late.lcmlog", "w");
    ASSERT_TRUE(in.good() && out.good());
    int shapes = 0;
    while (const lcm::LogEvent* ev = in.readNextEvent())
      if (ev->channel == "PF_SHAPES")
        ++shapes;
      else
        out.writeEvent(const_cast<lcm::LogEvent*>(ev));
    ASSERT_GT(shapes, 0);
  }
  fs::rename(rec + "/late.lcmlog", rec + "/messages.lcmlog");
  EXPECT_EQ(replay(rec, rep), 1);
  EXPECT_NE(slurp(rep + ".replay.log").find("but not its SHAPES before its first step"),
            std::string::npos)
      << slurp(rep + ".replay.log");
}

TEST(Swap, ReplayOfALogThatIsNotOneIsRefused) {
  const std::string rec = fresh_out_dir("not_a_log"), rep = fresh_out_dir("not_a_log_replay");
  fs::create_directories(rec);
  std::ofstream(rec + "/summary.json")
      << "{\n  \"scene\": \"" << root_path("tests/scenes/small_sphere.toml")
      << "\",\n  \"run_id\": 7,\n}\n";
  std::ofstream(rec + "/messages.lcmlog") << "not an LCM log\n";
  EXPECT_EQ(replay(rec, rep), 1);
  EXPECT_NE(slurp(rep + ".replay.log").find("replay stopped (status 2)"), std::string::npos)
      << slurp(rep + ".replay.log");
}

TEST(Swap, SolidRunawayIsReportedWithParticleAndStep) {
  const std::string out = fresh_out_dir("runaway");
  const RunResult r = run_scene(root_path("tests/scenes/runaway.toml"), out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("solid: particle 0 moves "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" times its radius per substep"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("at step "), std::string::npos) << r.output;
}
