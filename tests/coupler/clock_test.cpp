// LockStepClock against fake solvers on a real LCM bus (run in a private network namespace by
// ctest): start-up, step order, resends, failure logging, blow-ups, hung and dead peers, and
// summary.json.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <optional>

#include "clock.hpp"
#include "fake_solver.hpp"
#include "h5_read.hpp"
#include "temp_dir.hpp"

using namespace porefrac;
using test::BusEvent;
using test::FakeSolverPlan;

namespace {

constexpr double kDt = 2.5e-4;

scene::RunScene tiny_scene(std::int64_t steps, bool fluid = true) {
  scene::RunScene s;
  s.file = "tiny.toml";
  s.run.dt = kDt;
  s.run.steps = steps;
  s.run.seed = 7;
  s.has_solid = true;
  s.has_fluid = fluid;
  return s;
}

struct Outcome {
  int status = -1;
  std::string summary;  // summary.json text
  std::vector<BusEvent> bus;
  std::map<std::string, test::FakeSolverResult> solvers;
};

// Runs the clock in this thread against one fake solver per plan; every plan gets run_id.
Outcome run_clock(const scene::RunScene& scene, const std::string& out, std::int64_t run_id,
                  std::vector<FakeSolverPlan> plans, double stall_timeout = 2.0) {
  test::BusMonitor monitor(run_id);
  std::vector<std::unique_ptr<test::FakeSolver>> solvers;
  for (auto& p : plans) {
    p.run_id = run_id;
    p.stall_timeout = stall_timeout;
    solvers.push_back(std::make_unique<test::FakeSolver>(p));
  }
  process::ProcessOptions options;
  options.out = out;
  options.run_id = run_id;
  options.lcm_url = test::kBusUrl;
  options.stall_timeout = stall_timeout;
  Outcome o;
  {
    coupler::LockStepClock clock(scene, options);  // closes failures.h5 when it goes
    o.status = clock.run();
  }
  for (std::size_t i = 0; i < plans.size(); ++i) o.solvers[plans[i].role] = solvers[i]->join();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // last datagrams reach the monitor
  o.bus = monitor.events();
  std::ifstream in(out + "/summary.json");
  o.summary.assign(std::istreambuf_iterator<char>(in), {});
  return o;
}

FakeSolverPlan plan(const std::string& role) {
  FakeSolverPlan p;
  p.role = role;
  return p;
}

// The text of a string or number field of summary.json, searched from `from` on.
std::string field(const std::string& json, const std::string& key, const std::string& from = "") {
  const auto base = from.empty() ? 0 : json.find("\"" + from + "\": {");
  const auto at = json.find("\"" + key + "\": ", base == std::string::npos ? json.size() : base);
  if (at == std::string::npos) return "<missing " + key + ">";
  auto v = at + key.size() + 4;
  if (json[v] == '"') {
    std::string s;
    for (++v; v < json.size() && json[v] != '"'; ++v) s += json[v] == '\\' ? json[++v] : json[v];
    return s;
  }
  return json.substr(v, json.find_first_of(",}\n", v) - v);
}

bool valid_json(const std::string& path) {
  return std::system(
             ("/usr/bin/python3 -c 'import json, sys; json.load(open(sys.argv[1]))' " + path)
                 .c_str()) == 0;
}

// Index of the first event on the channel for the step, if any. Loopback multicast queues a
// datagram on every socket when it is sent, so the monitor's order is causal order: a STEP the
// clock sent in answer to a DONE is always queued after that DONE.
std::optional<std::size_t> first(const std::vector<BusEvent>& bus, const std::string& channel,
                                 std::int64_t step) {
  for (std::size_t i = 0; i < bus.size(); ++i)
    if (bus[i].channel == channel && bus[i].step == step) return i;
  return std::nullopt;
}

failure_event_t event(int bond, int a, int b, double time, std::int8_t mode) {
  failure_event_t e{};
  e.bond = bond;
  e.particle_a = a;
  e.particle_b = b;
  e.time = time;
  e.position[0] = 1e-3 * bond;
  e.position[1] = 2e-3 * a;
  e.position[2] = 3e-3 * b;
  e.eps_n = 1.0 / (bond + 3);
  e.eps_t = -1.0 / (bond + 7);
  e.mode = mode;
  return e;
}

}  // namespace

TEST(LockStepClock, WaitsForEveryHelloBeforeStepZero) {
  test::TempDir dir;
  auto fluid = plan("fluid");
  fluid.start_delay_ms = 400;  // the solid is ready long before the fluid
  const auto o = run_clock(tiny_scene(3), dir.str(), 201, {plan("solid"), fluid});
  ASSERT_EQ(o.status, 0) << o.summary;
  const auto step0 = first(o.bus, "PF_STEP", 0);
  const auto hello_s = first(o.bus, "PF_HELLO_solid", -1);
  const auto hello_f = first(o.bus, "PF_HELLO_fluid", -1);
  ASSERT_TRUE(step0 && hello_s && hello_f);
  EXPECT_LT(*hello_s, *step0);
  EXPECT_LT(*hello_f, *step0);
}

TEST(LockStepClock, ReleasesStepsInOrderOnlyAfterBothDones) {
  test::TempDir dir;
  const std::int64_t n = 8;
  // Each solver is the slow one on alternate steps, so a clock that waits for only one role
  // (or for only the first DONE) releases a step early.
  auto solid = plan("solid"), fluid = plan("fluid");
  for (std::int64_t k = 0; k <= n; ++k) (k % 2 ? fluid : solid).done_delay_ms[k] = 30;
  const auto o = run_clock(tiny_scene(n), dir.str(), 202, {solid, fluid});
  ASSERT_EQ(o.status, 0) << o.summary;
  std::vector<std::int64_t> released;  // steps in order of first appearance
  for (const auto& e : o.bus)
    if (e.channel == "PF_STEP" &&
        std::find(released.begin(), released.end(), e.step) == released.end()) {
      released.push_back(e.step);
      EXPECT_EQ(e.command, e.step < n ? step_t::RUN : step_t::FINISH) << "step " << e.step;
      EXPECT_EQ(e.time, static_cast<double>(e.step) * kDt);
    }
  std::vector<std::int64_t> expected(n + 2);
  for (std::int64_t k = 0; k < n + 2; ++k) expected[k] = k;
  EXPECT_EQ(released, expected);
  for (std::int64_t k = 1; k <= n + 1; ++k)
    for (const char* role : {"PF_DONE_solid", "PF_DONE_fluid"}) {
      const auto done = first(o.bus, role, k - 1), step = first(o.bus, "PF_STEP", k);
      ASSERT_TRUE(done && step) << role << " " << k;
      EXPECT_LT(*done, *step) << "STEP " << k << " released before " << role << " " << k - 1;
    }
  for (const auto& [role, r] : o.solvers) {
    EXPECT_TRUE(r.finished) << role;
    EXPECT_EQ(r.last_step, n) << role;
  }
}

TEST(LockStepClock, AsksAgainForAMissingDoneAndCompletes) {
  test::TempDir dir;
  auto solid = plan("solid");
  solid.withhold_done_step = 3;  // as if the first DONE 3 were lost
  const auto o = run_clock(tiny_scene(6), dir.str(), 203, {solid, plan("fluid")});
  EXPECT_EQ(o.status, 0) << o.summary;
  EXPECT_TRUE(o.solvers.at("solid").saw_resend);
  EXPECT_TRUE(o.solvers.at("solid").finished);
  EXPECT_EQ(field(o.summary, "steps_completed"), "6");
  EXPECT_GE(std::stoll(field(o.summary, "resend_requests", "coupler")), 1);
}

TEST(LockStepClock, LogsTheFailuresAnnouncedInDone) {
  test::TempDir dir;
  auto solid = plan("solid");
  solid.failures[1] = {event(4, 0, 1, 1.5 * kDt, failure_event_t::TENSILE),
                       event(9, 2, 3, 1.75 * kDt, failure_event_t::SHEAR)};
  solid.failures[4] = {event(11, 5, 6, 4.5 * kDt, failure_event_t::TENSILE)};
  solid.failures_after_done_ms = 40;  // FAILURE arrives after its DONE: the clock must wait
  const auto o = run_clock(tiny_scene(6), dir.str(), 204, {solid, plan("fluid")});
  ASSERT_EQ(o.status, 0) << o.summary;
  EXPECT_EQ(field(o.summary, "bond_failures"), "3");
  EXPECT_EQ(field(o.summary, "tensile_failures"), "2");
  const std::string h5 = dir.file("failures.h5");
  const std::vector<failure_event_t> want = {solid.failures[1][0], solid.failures[1][1],
                                             solid.failures[4][0]};
  EXPECT_EQ(test::h5_int64s(h5, "step"), (std::vector<std::int64_t>{1, 1, 4}));
  const auto bond = test::h5_int64s(h5, "bond"), mode = test::h5_int64s(h5, "mode");
  const auto a = test::h5_int64s(h5, "particle_a"), b = test::h5_int64s(h5, "particle_b");
  const auto time = test::h5_doubles(h5, "time"), pos = test::h5_doubles(h5, "position");
  const auto eps_n = test::h5_doubles(h5, "eps_n"), eps_t = test::h5_doubles(h5, "eps_t");
  ASSERT_EQ(bond.size(), want.size());
  ASSERT_EQ(pos.size(), 3 * want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(bond[i], want[i].bond);
    EXPECT_EQ(a[i], want[i].particle_a);
    EXPECT_EQ(b[i], want[i].particle_b);
    EXPECT_EQ(mode[i], want[i].mode);
    EXPECT_EQ(time[i], want[i].time);
    EXPECT_EQ(eps_n[i], want[i].eps_n);
    EXPECT_EQ(eps_t[i], want[i].eps_t);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(pos[3 * i + k], want[i].position[k]);
  }
}

TEST(LockStepClock, FailureCountDisagreeingWithDoneEndsTheRun) {
  test::TempDir dir;
  auto solid = plan("solid");
  solid.failures[2] = {event(4, 0, 1, 2.5 * kDt, failure_event_t::TENSILE)};
  solid.announce_extra_failures = 1;
  const auto o = run_clock(tiny_scene(6), dir.str(), 299, {solid, plan("fluid")});
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.summary.find("announced 2 bond failures for step 2 but sent 1"), std::string::npos)
      << o.summary;
}

TEST(LockStepClock, BlowupEndsTheRunAsAFailureWithItsDetail) {
  test::TempDir dir;
  auto fluid = plan("fluid");
  fluid.blowup_step = 3;
  const auto o = run_clock(tiny_scene(8), dir.str(), 205, {plan("solid"), fluid});
  EXPECT_EQ(o.status, 1);
  EXPECT_TRUE(valid_json(dir.file("summary.json"))) << o.summary;
  EXPECT_EQ(field(o.summary, "status"), "failed");
  EXPECT_EQ(field(o.summary, "error"), blowup_detail(fluid) + "; last completed step 2");
  EXPECT_EQ(field(o.summary, "steps_completed"), "3");
  EXPECT_TRUE(first(o.bus, "PF_ABORT", -1)) << "solvers were told to stop";
  EXPECT_FALSE(first(o.bus, "PF_STEP", 4)) << "no step after the blow-up";
  EXPECT_EQ(o.solvers.at("solid").error, "run aborted by the coupler");
}

TEST(LockStepClock, HungSolverIsReportedAfterTheStallTimeout) {
  test::TempDir dir;
  auto fluid = plan("fluid");
  fluid.hang_step = 2;
  const auto t0 = std::chrono::steady_clock::now();
  const auto o = run_clock(tiny_scene(5), dir.str(), 206, {plan("solid"), fluid}, 0.5);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(o.status, 1);
  EXPECT_EQ(field(o.summary, "error"), "fluid process (fake_fluid, pid " +
                                           std::to_string(getpid()) +
                                           ") hung: no DONE for step 2 within 0.5 s"
                                           "; last completed step 1");
  EXPECT_GE(s, 0.5);
  EXPECT_LT(s, 3.0);
}

TEST(LockStepClock, WithoutAStallTimeoutALongStepIsWaitedFor) {
  test::TempDir dir;
  auto fluid = plan("fluid");
  fluid.done_delay_ms[1] = 1500;  // a long step: both processes keep beating meanwhile
  const auto o = run_clock(tiny_scene(3), dir.str(), 210, {plan("solid"), fluid}, 0.0);
  EXPECT_EQ(o.status, 0) << o.summary;
  EXPECT_TRUE(o.solvers.at("fluid").finished);
}

TEST(LockStepClock, SolverThatLeavesEarlyIsNamedAtOnce) {
  test::TempDir dir;
  auto solid = plan("solid");
  solid.leave_step = 2;  // returns as if done: its heartbeat says LEAVING
  const auto t0 = std::chrono::steady_clock::now();
  const auto o = run_clock(tiny_scene(6), dir.str(), 211, {solid, plan("fluid")}, 0.0);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(o.status, 1);
  EXPECT_EQ(field(o.summary, "error"),
            "solid process (fake_solid, pid " + std::to_string(getpid()) +
                ") exited before the end of the run, waiting for its DONE of step 2"
                "; last completed step 1");
  EXPECT_LT(s, 2.0);
}

TEST(LockStepClock, DeadSolverIsReported) {
  test::TempDir dir;
  const pid_t child = fork();  // a process that has exited by the time the run starts
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  auto solid = plan("solid");
  solid.hello_pid = child;
  const auto o = run_clock(tiny_scene(4), dir.str(), 207, {solid, plan("fluid")});
  EXPECT_EQ(o.status, 1);
  EXPECT_EQ(field(o.summary, "error"), "solid process (fake_solid, pid " + std::to_string(child) +
                                           ") died; last completed step -1");
}

TEST(LockStepClock, CleanRunWritesAnOkSummary) {
  test::TempDir dir;
  const auto o = run_clock(tiny_scene(5), dir.str(), 208, {plan("solid"), plan("fluid")});
  ASSERT_EQ(o.status, 0);
  EXPECT_TRUE(valid_json(dir.file("summary.json"))) << o.summary;
  EXPECT_EQ(field(o.summary, "status"), "ok");
  EXPECT_EQ(field(o.summary, "error"), "");
  EXPECT_EQ(field(o.summary, "scene"), "tiny.toml");
  EXPECT_EQ(field(o.summary, "run_id"), "208");
  EXPECT_EQ(field(o.summary, "steps"), "5");
  EXPECT_EQ(field(o.summary, "steps_completed"), "5");
  EXPECT_EQ(std::stod(field(o.summary, "dt")), kDt);
  EXPECT_DOUBLE_EQ(std::stod(field(o.summary, "simulated_time")), 5 * kDt);
  EXPECT_EQ(field(o.summary, "bond_failures"), "0");
  for (const char* role : {"solid", "fluid"}) {
    EXPECT_EQ(field(o.summary, "executable", role), std::string("fake_") + role);
    EXPECT_EQ(field(o.summary, "final_checksum", role),
              std::to_string(test::fake_checksum(role, 5)));  // the FINISH acknowledgement
  }
  EXPECT_NE(o.summary.find("\"effects\": [\"fake_effect_fluid\"]"), std::string::npos);
  EXPECT_EQ(test::h5_dims(dir.file("failures.h5"), "bond"), std::vector<hsize_t>{0});
}

TEST(LockStepClock, SolidOnlySceneRunsWithoutAFluid) {
  test::TempDir dir;
  const auto o = run_clock(tiny_scene(4, false), dir.str(), 209, {plan("solid")});
  ASSERT_EQ(o.status, 0) << o.summary;
  EXPECT_EQ(field(o.summary, "steps_completed"), "4");
  EXPECT_EQ(o.summary.find("\"fluid\""), std::string::npos);
  for (const auto& e : o.bus)
    EXPECT_EQ(e.detail.find("PF_HELLO_fluid"), std::string::npos) << "waited for a fluid";
}
