// Integration tests: real coupler, DEM and LBM processes launched by launch/run.sh.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <thread>

#include "run/h5_series.hpp"
#include "run_helpers.hpp"

using namespace porefrac::test;
using porefrac::io::read_doubles;
namespace fs = std::filesystem;

namespace {

const std::string kSmall = root_path("tests/scenes/small_sphere.toml");
const std::string kLong = root_path("tests/scenes/long_sphere.toml");
const char* kParticleSets[] = {"time",  "position",    "velocity",
                               "omega", "orientation", "hydro_force"};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void expect_same_particles(const std::string& a, const std::string& b) {
  for (const char* set : kParticleSets) {
    const auto x = read_doubles(a + "/particles.h5", set);
    const auto y = read_doubles(b + "/particles.h5", set);
    ASSERT_EQ(x.size(), y.size()) << set;
    EXPECT_EQ(0, std::memcmp(x.data(), y.data(), x.size() * sizeof(double))) << set;
  }
}

}  // namespace

TEST(Run, SettlingSphereAcceleratesDownAndDragOpposesMotion) {
  const std::string out = fresh_out_dir("settling");
  const RunResult r = run_scene(kSmall, out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<hsize_t> dims;
  const auto v = read_doubles(out + "/particles.h5", "velocity", &dims);
  const auto f = read_doubles(out + "/particles.h5", "hydro_force");
  const auto x = read_doubles(out + "/particles.h5", "position");
  ASSERT_EQ(dims, (std::vector<hsize_t>{31, 1, 3}));  // t = 0 plus one row every 10 steps
  for (std::size_t t = 1; t < dims[0]; ++t) {
    EXPECT_LT(v[3 * t + 2], v[3 * (t - 1) + 2] + 1e-12) << "row " << t;  // speeding up
    EXPECT_GT(f[3 * t + 2], 0.0) << "row " << t;                         // drag points up
    EXPECT_NEAR(x[3 * t], 0.006, 1e-9);                                  // on the axis
  }
  // Net weight (rho_s - rho_f) V g; by t = 75 ms the drag has taken most of it.
  const double net_weight = 500.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(2.5e-3, 3) * 9.81;
  const double last_drag = f[3 * (dims[0] - 1) + 2];
  EXPECT_GT(last_drag, 0.8 * net_weight);
  EXPECT_LT(last_drag, 1.05 * net_weight);

  const std::string summary = slurp(out + "/summary.json");
  EXPECT_NE(summary.find("\"status\": \"ok\""), std::string::npos);
  EXPECT_NE(summary.find("\"steps_completed\": 300"), std::string::npos);
  EXPECT_NE(summary.find("\"hydrodynamics\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/failures.h5"));
  EXPECT_TRUE(fs::exists(out + "/particles.xdmf"));
}

TEST(Run, FluidXdmfMatchesTheHdf5Datasets) {
  const std::string out = fresh_out_dir("xdmf");
  ASSERT_EQ(run_scene(kSmall, out).status, 0);
  const std::string xdmf = slurp(out + "/fluid.xdmf");
  const std::regex item("Dimensions=\"([0-9 ]+)\"[^>]*Format=\"HDF\">([^:]+):/([a-z_]+)<");
  int checked = 0;
  for (auto it = std::sregex_iterator(xdmf.begin(), xdmf.end(), item); it != std::sregex_iterator();
       ++it) {
    std::vector<hsize_t> dims;
    read_doubles(out + "/" + (*it)[2].str(), (*it)[3].str(), &dims);
    std::ostringstream shape;
    for (std::size_t i = 0; i < dims.size(); ++i) shape << (i ? " " : "") << dims[i];
    EXPECT_EQ(shape.str(), (*it)[1].str()) << (*it)[2] << ":" << (*it)[3];
    ++checked;
  }
  EXPECT_EQ(checked, 3 * 4);  // t = 0, 25, 50 ms and the final state; 3 fields each
  std::vector<hsize_t> dims;
  const auto gamma = read_doubles(out + "/fluid_000000.h5", "solid_fraction", &dims);
  double volume = 0.0;
  for (double g : gamma) volume += g * std::pow(5e-4, 3);
  EXPECT_NEAR(volume / (4.0 / 3.0 * std::numbers::pi * std::pow(2.5e-3, 3)), 1.0, 0.01);
}

TEST(Run, LostDatagramsGiveIdenticalOutput) {
  const std::string clean = fresh_out_dir("drop_ref"), lossy = fresh_out_dir("drop_10");
  ASSERT_EQ(run_scene(kSmall, clean).status, 0);
  const RunResult r = run_scene(kSmall, lossy, {"--fault-drop", "0.1"});
  ASSERT_EQ(r.status, 0) << r.output;
  expect_same_particles(clean, lossy);
  EXPECT_EQ(slurp(clean + "/particles.h5"), slurp(lossy + "/particles.h5"));
  EXPECT_EQ(slurp(clean + "/fluid_000300.h5"), slurp(lossy + "/fluid_000300.h5"));
  EXPECT_TRUE(
      std::regex_search(slurp(lossy + "/summary.json"), std::regex("\"dropped\": [1-9][0-9]*")));
}

TEST(Run, OneAndTwoThreadsGiveIdenticalOutput) {
  const std::string one = fresh_out_dir("threads_1"), two = fresh_out_dir("threads_2");
  ASSERT_EQ(run_scene(kSmall, one, {"--threads", "1"}).status, 0);
  ASSERT_EQ(run_scene(kSmall, two, {"--threads", "2"}).status, 0);
  expect_same_particles(one, two);
  EXPECT_EQ(slurp(one + "/fluid_000300.h5"), slurp(two + "/fluid_000300.h5"));
}

TEST(Run, ConcurrentRunsDoNotHearEachOther) {
  const std::string alone = fresh_out_dir("alone"), a = fresh_out_dir("pair_a"),
                    b = fresh_out_dir("pair_b");
  ASSERT_EQ(run_scene(kSmall, alone).status, 0);
  const int pa = start_scene(kSmall, a), pb = start_scene(kSmall, b);
  const RunResult ra = wait_run(pa, a), rb = wait_run(pb, b);
  ASSERT_EQ(ra.status, 0) << ra.output;
  ASSERT_EQ(rb.status, 0) << rb.output;
  expect_same_particles(alone, a);
  expect_same_particles(alone, b);
  for (const auto& dir : {a, b})
    EXPECT_NE(slurp(dir + "/summary.json").find("\"foreign\": 0"), std::string::npos);
}

TEST(Run, KilledSolverStopsEverythingWithinTheBound) {
  const std::string out = fresh_out_dir("kill");
  const int run = start_scene(kLong, out);
  const int solid = solver_pid(out, "solid");
  const int fluid = solver_pid(out, "fluid");
  const int coupler = solver_pid(out, "coupler");
  ASSERT_GT(solid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(kill(solid, SIGKILL), 0);
  const RunResult r = wait_run(run, out);  // seconds: from the kill to the end of the run
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_LT(r.seconds, 10.0);
  EXPECT_TRUE(
      std::regex_search(r.output, std::regex("solid process .*died; last completed step [0-9]+")))
      << r.output;
  for (int pid : {fluid, coupler}) EXPECT_NE(kill(pid, 0), 0) << "process " << pid << " survived";
}

namespace {
// Starts the long scene, stops (SIGSTOP) one of its processes after 1.5 s and waits for the
// run's end; seconds are counted from the stop. A status of -1: the process was not found.
RunResult stop_one(const std::string& out, const std::string& role,
                   const std::vector<std::string>& args = {}) {
  const int run = start_scene(kLong, out, args);
  const int pid = solver_pid(out, role);
  if (pid <= 0) return RunResult{};
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  if (kill(pid, SIGSTOP) != 0) return RunResult{};
  const RunResult r = wait_run(run, out);
  kill(pid, SIGKILL);
  return r;
}
}  // namespace

TEST(Run, HungSolverIsDetectedAfterTheStallTimeout) {
  const RunResult r = stop_one(fresh_out_dir("hang"), "fluid", {"--stall-timeout", "2"});
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_LT(r.seconds, 2.0 + 5.0);  // the stall timeout plus shutdown
  EXPECT_TRUE(
      std::regex_search(r.output, std::regex("fluid process .*hung: no DONE for step [0-9]+")))
      << r.output;
}

// Without a stall timeout (the default) a stopped process is found by its heartbeat's silence.
TEST(Run, StoppedSolverIsFoundByItsSilentHeartbeat) {
  const RunResult r = stop_one(fresh_out_dir("stop_solver"), "fluid");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_LT(r.seconds, 5.0 + 5.0);  // the heartbeat timeout plus shutdown (margin for a busy CI)
  EXPECT_TRUE(std::regex_search(
      r.output, std::regex("fluid process .*fell silent: no heartbeat for 5 s .*step [0-9]+")))
      << r.output;
}

TEST(Run, StoppedCouplerIsFoundByTheSolversAndNamedInTheSummary) {
  const std::string out = fresh_out_dir("stop_coupler");
  const RunResult r = stop_one(out, "coupler");
  EXPECT_EQ(r.status, 1) << r.output;
  // The heartbeat timeout, run.sh's 2 s wait for the coupler's last word, shutdown, margin.
  EXPECT_LT(r.seconds, 5.0 + 2.0 + 5.0);
  const std::string summary = slurp(out + "/summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("stopped: the coupler fell silent: no heartbeat for 5 s"),
            std::string::npos)
      << summary;
}

TEST(Run, BadSceneExitsTwoAndWritesNothing) {
  const std::string out = fresh_out_dir("bad_scene");
  const std::string scene = fresh_out_dir("bad_scene_file") + ".toml";
  std::string text = slurp(kSmall);
  text.replace(text.find("density = 1500.0"), 16, "density = -3.0");
  std::ofstream(scene) << text;
  const RunResult r = run_scene(scene, out);
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_NE(r.output.find(scene + ": key 'solid.spheres[0].density': must be > 0"),
            std::string::npos)
      << r.output;
}

TEST(Run, NumericalBlowUpNamesStepAndCellAndKeepsOutput) {
  const std::string out = fresh_out_dir("blowup");
  const RunResult r = run_scene(root_path("tests/scenes/blowup.toml"), out);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(std::regex_search(
      r.output,
      std::regex("numerical blow-up at step [0-9]+: .* at cell \\([0-9]+, [0-9]+, [0-9]+\\)")))
      << r.output;
  EXPECT_TRUE(fs::exists(out + "/fluid_000000.h5"));
  EXPECT_NE(slurp(out + "/summary.json").find("\"status\": \"failed\""), std::string::npos);
}

TEST(Run, FluidOnlySceneWithInjectionHoleProbesAndCroppedFields) {
  const std::string out = fresh_out_dir("injection");
  const RunResult r = run_scene(root_path("tests/scenes/injection_hole.toml"), out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(out + "/solid.log"));  // only the processes the scene needs
  std::vector<hsize_t> dims;
  const auto p = read_doubles(out + "/probes.h5", "pressure", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{201, 2}));  // every step and the final state
  const double hole = p[2 * 200], outlet = p[2 * 200 + 1];
  // The hole holds 2 Pa at its ghost layer; half a cell inside, the flow spreading from the
  // hole has already taken part of it. The outlet holds 0.
  EXPECT_LT(hole, 2.0);
  EXPECT_GT(hole, 1.0);
  EXPECT_NEAR(outlet, 0.0, 0.3);
  const auto v = read_doubles(out + "/probes.h5", "velocity");
  EXPECT_GT(v[3 * 2 * 200], 0.0);  // fluid enters through the hole
  read_doubles(out + "/fluid_000000.h5", "pressure", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{2, 8, 12}));  // z cropped to half, stride 2
  const auto gamma = read_doubles(out + "/fluid_000000.h5", "solid_fraction");
  EXPECT_DOUBLE_EQ(gamma[5], 0.3);  // x = 5 (cells 10, 11): inside the porous slab
  EXPECT_EQ(slurp(out + "/fluid.log").find("density at probe"), std::string::npos);  // 2 Pa
}

// A velocity inlet into a closed box raises the density by about 1e-4 a step: past the scene's
// bound of 0.05 after about 500 steps, which --check cannot see. The fluid warns once.
TEST(Run, RateInletPastTheDensityBoundIsWarnedOnce) {
  const std::string out = fresh_out_dir("rate_inlet");
  const RunResult r = run_scene(root_path("tests/scenes/rate_inlet.toml"), out);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string log = slurp(out + "/fluid.log");
  const std::regex warning(
      "fluid: warning: at t = ([0-9.]+) s the density at probe 'hole' differs from the initial "
      "by ([0-9.]+) \\(fluid.lattice.max_density_variation = 0.05\\)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, warning)) << log;
  const double t = std::stod(m[1]), drho = std::stod(m[2]);
  EXPECT_GT(drho, 0.05);
  EXPECT_LT(drho, 0.06);  // the first probe past the bound (every 10 steps)
  EXPECT_GT(t, 0.08);     // ~1e-4 a step from 1
  EXPECT_LT(t, 0.15);
  const std::string rest = m.suffix();
  EXPECT_EQ(rest.find("density at probe"), std::string::npos);  // once
}

TEST(Run, SettlingSpheropolyhedronIsImprintedAndDragged) {
  const std::string out = fresh_out_dir("box");
  const RunResult r = run_scene(root_path("tests/scenes/settling_box.toml"), out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<hsize_t> dims;
  const auto v = read_doubles(out + "/particles.h5", "velocity", &dims);
  const auto f = read_doubles(out + "/particles.h5", "hydro_force");
  const std::size_t last = dims[0] - 1;
  EXPECT_LT(v[3 * last + 2], 0.0);  // sinking
  EXPECT_GT(f[3 * last + 2], 0.0);  // against the drag
  // The fluid sees the dilated cube: Steiner's volume s^3 + 6 s^2 R + 3 pi s R^2 + 4/3 pi R^3
  // with the core s = 4 mm - 2R.
  const double rr = 2.5e-4, s = 4e-3 - 2 * rr;
  const double exact = s * s * s + 6 * s * s * rr + 3 * std::numbers::pi * s * rr * rr +
                       4.0 / 3.0 * std::numbers::pi * rr * rr * rr;
  const auto gamma = read_doubles(out + "/fluid_000000.h5", "solid_fraction");
  double volume = 0.0;
  for (double g : gamma) volume += g * std::pow(5e-4, 3);
  EXPECT_NEAR(volume / exact, 1.0, 0.01);
}

// 10 164 spheres: KINEMATICS and HYDRO of 1.1 MB each cross the bus (LCM fragments) every step
// with the default settings.
TEST(Run, TenThousandSpheresCrossTheBusEveryStep) {
  const int n = 22, layers = 21;
  const double d = 2e-3;
  std::ostringstream scene;
  scene << "[run]\ndt = 2.5e-4\nduration = 7.5e-4\noutput_interval = 7.5e-4\nseed = 7\n"
        << "[domain]\nsize = [" << (n + 2) * d << ", " << (n + 2) * d << ", " << (layers + 4) * d
        << "]\ngravity = [0.0, 0.0, -9.81]\n"
        << "[fluid]\ndensity = 1000.0\nviscosity = 1.0e-3\n[fluid.lattice]\ndx = 1.0e-3\n"
        << "[solid]\neffects = [\"gravity\", \"buoyancy\", \"hydrodynamics\", \"wall_contact\"]\n"
        << "substeps = 4\nwall_stiffness = 50.0\nrestitution = 0.5\n";
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        scene << "[[solid.spheres]]\nradius = 0.7e-3\ndensity = 1500.0\nposition = ["
              << (1.5 + i) * d << ", " << (1.5 + j) * d << ", " << (1.5 + k) * d << "]\n";
  const std::string file = fresh_out_dir("many_spheres_scene") + ".toml";
  std::ofstream(file) << scene.str();
  const std::string out = fresh_out_dir("many_spheres");
  const RunResult r = run_scene(file, out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(slurp(out + "/summary.json").find("\"steps_completed\": 3"), std::string::npos);
  std::vector<hsize_t> dims;
  const auto f = read_doubles(out + "/particles.h5", "hydro_force", &dims);
  ASSERT_EQ(dims.size(), 3u);
  EXPECT_EQ(dims[1], static_cast<hsize_t>(n * n * layers));
  // Every sphere, settling from rest, got a load from the fluid in the last frame.
  std::size_t loaded = 0;
  for (hsize_t p = 0; p < dims[1]; ++p) loaded += f[3 * ((dims[0] - 1) * dims[1] + p) + 2] != 0.0;
  EXPECT_EQ(loaded, dims[1]);
}

namespace {
// Pid of a process whose command line holds every one of these words, or 0.
int process_with(const std::vector<std::string>& words) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = slurp(e.path().string() + "/cmdline");
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    bool all = true;
    for (const auto& w : words) all = all && cmd.find(w) != std::string::npos;
    if (all) return std::stoi(name);
  }
  return 0;
}
}  // namespace

TEST(Run, KilledRunShTakesItsMessageRecorderWithIt) {
  const std::string out = fresh_out_dir("kill_recording");
  const int run = start_scene(kLong, out, {"--record"});
  ASSERT_GT(solver_pid(out, "coupler"), 0);
  const std::vector<std::string> logger{"lcm-logger", out + "/messages.lcmlog"};
  int recorder = 0;
  for (int i = 0; i < 100 && !recorder; ++i) {
    recorder = process_with(logger);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_GT(recorder, 0);
  ASSERT_EQ(kill(run, SIGKILL), 0);
  wait_run(run, out);
  bool gone = false;
  for (int i = 0; i < 100 && !gone; ++i) {
    gone = kill(recorder, 0) != 0 || process_with(logger) == 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_TRUE(gone) << "lcm-logger " << recorder << " outlived run.sh";
}

TEST(Run, KilledCouplerIsNamedAndLeavesASummary) {
  const std::string out = fresh_out_dir("kill_coupler");
  const int run = start_scene(kLong, out);
  const int coupler = solver_pid(out, "coupler");
  const int solid = solver_pid(out, "solid");
  ASSERT_GT(coupler, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(kill(coupler, SIGKILL), 0);
  const RunResult r = wait_run(run, out);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_LT(r.seconds, 10.0);
  EXPECT_TRUE(std::regex_search(
      r.output, std::regex("coupler process died \\(signal KILL\\); last step reported: [0-9]+")))
      << r.output;
  const std::string summary = slurp(out + "/summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("coupler process died"), std::string::npos) << summary;
  EXPECT_NE(kill(solid, 0), 0) << "the solid survived";
}
