// Hostile datagrams on a real LCM bus (run inside a private network namespace by ctest): a
// small fake run of three endpoints (coupler, solid, fluid) speaks the lock-step protocol while
// a hostile publisher sends, on every channel, datagrams with the right fingerprint and run id
// that are random, truncated or length-mutated (tests/unit/hostile.hpp). Nobody may die, every
// hostile datagram is counted as malformed, the data accepted is exactly what the honest
// senders sent, and the run's transcript is byte-identical to that of a clean run.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <thread>

#include "transport/endpoint.hpp"
#include "transport/solver_session.hpp"
#include "unit/hostile.hpp"

using namespace porefrac;
using transport::Endpoint;
namespace ch = transport::channel;

namespace {

const std::string kUrl = "udpm://239.255.76.67:7667?ttl=0";
constexpr std::int64_t kSteps = 200;     // RUN steps; STEP kSteps is FINISH
constexpr std::int64_t kBreakStep = 10;  // a bond breaks in this step
constexpr double kDt = 1e-3;
constexpr double kTimeout = 20.0;  // s, for any one message

transport::EndpointOptions opts(const std::string& name, std::int64_t run_id) {
  transport::EndpointOptions o;
  o.url = kUrl;
  o.run_id = run_id;
  o.name = name;
  return o;
}

using Key = std::pair<std::string, std::int64_t>;  // channel, step

// The messages one process sent or accepted, as bytes; `det` holds the deterministic part
// (DONE without its timings and counters) for the comparison with another run.
struct Log {
  std::map<Key, std::vector<std::uint8_t>> bytes, det;
  std::vector<std::string> twice;  // keys logged twice with different bytes
  template <class T>
  void add(const std::string& channel, const T& m) {
    const Key k{channel, transport::step_of(m)};
    auto b = hostile::encode(m);
    if (auto it = bytes.find(k); it != bytes.end() && it->second != b)
      twice.push_back(channel + " " + std::to_string(k.second));
    bytes[k] = b;
    if constexpr (std::is_same_v<T, done_t>) {
      done_t d = m;
      d.compute_s = d.wait_s = 0.0;
      d.foreign = d.stale = d.malformed = d.dropped = d.resends = 0;
      det[k] = hostile::encode(d);
    } else {
      det[k] = std::move(b);
    }
  }
};

struct Process {
  Log sent, accepted;
  transport::Counters counters;
  std::string error;
};

template <class T>
void send(Endpoint& ep, Process& p, const std::string& channel, const T& m) {
  p.sent.add(channel, m);
  ep.publish(channel, m);
}

template <class T>
T receive(Endpoint& ep, Process& p, const std::string& channel, std::int64_t step) {
  const T m = ep.await<T>(channel, step, kTimeout, [&] { return ep.has(ch::kAbort, ch::kOnce); });
  p.accepted.add(channel, m);
  return m;
}

hello_t hello(std::int64_t run_id, const std::string& role) {
  hello_t h;
  h.run_id = run_id;
  h.role = role;
  h.executable = "fake_" + role;
  h.host = "fuzz";
  h.pid = 1;
  h.effects = {role == "solid" ? "gravity" : "lattice"};
  h.n_effects = 1;
  return h;
}

done_t done(const Endpoint& ep, const std::string& role, std::int64_t step, std::int64_t checksum,
            std::int32_t n_failures = 0) {
  done_t d{};
  d.run_id = ep.run_id();
  d.step = step;
  d.role = role;
  d.checksum = checksum;
  d.health = done_t::OK;
  d.n_failures = n_failures;
  d.wait_s = ep.wait_seconds();
  const auto& c = ep.counters();
  d.foreign = c.foreign;
  d.stale = c.stale;
  d.malformed = c.malformed;
  d.dropped = c.dropped;
  d.resends = c.resends;
  return d;
}

template <class V>
std::int64_t checksum(const V& rows) {
  std::uint64_t h = 1469598103934665603u;
  for (const auto& r : rows)
    h = static_cast<std::uint64_t>(transport::checksum_bytes(r.data(), r.size() * sizeof r[0], h));
  return static_cast<std::int64_t>(h);
}

// After FINISH: DONE, then the release (STEP n+1) and the coupler's ABORT, both accepted.
void finish(Endpoint& ep, Process& p, const std::string& role, std::int64_t n, std::int64_t sum) {
  send(ep, p, ch::done(role), done(ep, role, n, sum));
  p.accepted.add(ch::kStep, ep.await<step_t>(ch::kStep, n + 1, kTimeout));
  p.accepted.add(ch::kAbort, ep.await<step_t>(ch::kAbort, ch::kOnce, kTimeout));
}

// Three spheres under gravity and the fake fluid's drag; bond 1 breaks in kBreakStep.
void solid(std::int64_t run_id, int compute_ms, Process& p) try {
  Endpoint ep(opts("solid", run_id));
  ep.listen<step_t>(ch::kStep);
  ep.listen<step_t>(ch::kAbort);
  ep.listen<hydro_t>(ch::kHydro);
  shapes_t shapes{};
  shapes.run_id = run_id;
  shapes.n = 3;
  shapes.id = {0, 1, 2};
  shapes.kind = {shapes_t::SPHERE, shapes_t::SPHERE, shapes_t::SPHERE};
  shapes.radius = {1e-3, 1.5e-3, 2e-3};
  shapes.n_vertices = shapes.n_faces = {0, 0, 0};
  shapes.exchange = shapes_t::LOADS | shapes_t::BONDS;
  shapes.speed_scale = 0.5;
  send(ep, p, ch::kShapes, shapes);
  bonds_t bonds = hostile::sample_bonds(run_id);
  send(ep, p, ch::kBonds, bonds);
  send(ep, p, ch::hello("solid"), hello(run_id, "solid"));
  std::vector<std::vector<double>> x = {{1e-2, 1e-2, 1e-2}, {2e-2, 1e-2, 1e-2}, {3e-2, 1e-2, 1e-2}};
  std::vector<std::vector<double>> v(3, std::vector<double>(3, 0.0));
  for (std::int64_t n = 0;; ++n) {
    const auto s = receive<step_t>(ep, p, ch::kStep, n);
    if (s.command == step_t::FINISH) {
      finish(ep, p, "solid", n, checksum(x));
      break;
    }
    kinematics_t k{};
    k.run_id = run_id;
    k.step = n;
    k.n = 3;
    k.id = shapes.id;
    k.position = x;
    k.velocity = v;
    k.omega = std::vector<std::vector<double>>(3, std::vector<double>(3, 0.0));
    k.orientation = std::vector<std::vector<double>>(3, {1.0, 0.0, 0.0, 0.0});
    if (n == kBreakStep + 1) k.broken = {1};
    k.n_broken = static_cast<std::int32_t>(k.broken.size());
    send(ep, p, ch::kKinematics, k);
    const auto h = receive<hydro_t>(ep, p, ch::kHydro, n);
    std::this_thread::sleep_for(std::chrono::milliseconds(compute_ms));
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 3; ++a) {
        const double g = a == 2 ? -9.81 : 0.0;
        v[i][a] += kDt * (g + h.force[i][a] / (1e-3 * (i + 1)));
        x[i][a] += kDt * v[i][a];
      }
    std::int32_t n_failures = 0;
    if (n == kBreakStep) {
      failure_t f = hostile::sample_failure(run_id, n);
      f.events.resize(1);
      f.n = 1;
      send(ep, p, ch::kFailure, f);
      n_failures = 1;
    }
    send(ep, p, ch::done("solid"), done(ep, "solid", n, checksum(x), n_failures));
  }
  p.counters = ep.counters();
} catch (const std::exception& e) {
  p.error = e.what();
} catch (const transport::AwaitFailed& f) {
  p.error = "gave up waiting for " + f.channel + " " + std::to_string(f.step);
}

// Drag on each particle from its velocity and position: the load depends on every byte of
// the kinematics it accepted.
void fluid(std::int64_t run_id, int compute_ms, Process& p) try {
  Endpoint ep(opts("fluid", run_id));
  ep.listen<step_t>(ch::kStep);
  ep.listen<step_t>(ch::kAbort);
  ep.listen<shapes_t>(ch::kShapes);
  ep.listen<bonds_t>(ch::kBonds);
  ep.listen<kinematics_t>(ch::kKinematics);
  const auto shapes = receive<shapes_t>(ep, p, ch::kShapes, ch::kOnce);
  receive<bonds_t>(ep, p, ch::kBonds, ch::kOnce);
  send(ep, p, ch::hello("fluid"), hello(run_id, "fluid"));
  std::int64_t sum = 0;
  for (std::int64_t n = 0;; ++n) {
    const auto s = receive<step_t>(ep, p, ch::kStep, n);
    if (s.command == step_t::FINISH) {
      finish(ep, p, "fluid", n, sum);
      break;
    }
    const auto k = receive<kinematics_t>(ep, p, ch::kKinematics, n);
    std::this_thread::sleep_for(std::chrono::milliseconds(compute_ms));
    hydro_t h{};
    h.run_id = run_id;
    h.step = n;
    h.n = k.n;
    h.id = k.id;
    h.force = h.torque = std::vector<std::vector<double>>(k.n, std::vector<double>(3, 0.0));
    for (int i = 0; i < k.n; ++i)
      for (int a = 0; a < 3; ++a) {
        h.force[i][a] = -6.0 * std::numbers::pi * 1e-3 * shapes.radius[i] * k.velocity[i][a] -
                        1e-4 * (k.position[i][a] - 2e-2) + 1e-6 * k.n_broken;
        h.torque[i][a] = 1e-9 * k.position[i][(a + 1) % 3];
      }
    send(ep, p, ch::kHydro, h);
    sum = checksum(h.force);
    send(ep, p, ch::done("fluid"), done(ep, "fluid", n, sum));
  }
  p.counters = ep.counters();
} catch (const std::exception& e) {
  p.error = e.what();
} catch (const transport::AwaitFailed& f) {
  p.error = "gave up waiting for " + f.channel + " " + std::to_string(f.step);
}

struct RunResult {
  Process coupler, solid, fluid;
  std::int64_t hostile_sent = 0;
  double seconds = 0.0;
};

// Sends hostile datagrams on every channel, round after round, until stopped.
class HostilePublisher {
 public:
  HostilePublisher(std::int64_t run_id, int pause_us)
      : targets_(hostile::every_channel(run_id, kSteps + 1)), pause_us_(pause_us) {
    thread_ = std::thread([this] { run(); });
  }
  std::int64_t stop() {
    stop_ = true;
    thread_.join();
    return sent_;
  }

 private:
  void run() {
    lcm::LCM raw(kUrl);
    std::mt19937_64 rng(20240611);
    while (!stop_) {
      for (const auto& t : targets_) {
        const auto b = t.make(rng);
        if (raw.publish(t.channel, b.data(), static_cast<unsigned>(b.size())) == 0) ++sent_;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(pause_us_));
    }
  }
  std::vector<hostile::Target> targets_;
  int pause_us_;
  std::atomic<bool> stop_ = false;
  std::int64_t sent_ = 0;
  std::thread thread_;
};

// One fake run, each solver taking compute_ms per step; with a hostile publisher when
// pause_us >= 0 (its pause between rounds).
RunResult fake_run(std::int64_t run_id, int compute_ms, int pause_us) {
  RunResult r;
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<HostilePublisher> hostile;
  if (pause_us >= 0) hostile.emplace(run_id, pause_us);
  Endpoint ep(opts("coupler", run_id));
  for (const std::string role : {"solid", "fluid"}) {
    ep.listen<hello_t>(ch::hello(role));
    ep.listen<done_t>(ch::done(role));
  }
  ep.listen<failure_t>(ch::kFailure);
  std::atomic<int> running = 2;
  std::thread solid_thread([&] {
    solid(run_id, compute_ms, r.solid);
    --running;
  });
  std::thread fluid_thread([&] {
    fluid(run_id, compute_ms, r.fluid);
    --running;
  });
  Process& p = r.coupler;
  try {
    receive<hello_t>(ep, p, ch::hello("solid"), ch::kOnce);
    receive<hello_t>(ep, p, ch::hello("fluid"), ch::kOnce);
    for (std::int64_t n = 0; n <= kSteps; ++n) {
      step_t s{};
      s.run_id = run_id;
      s.step = n;
      s.time = kDt * static_cast<double>(n);
      s.command = n < kSteps ? step_t::RUN : step_t::FINISH;
      send(ep, p, ch::kStep, s);
      const auto d = receive<done_t>(ep, p, ch::done("solid"), n);
      receive<done_t>(ep, p, ch::done("fluid"), n);
      if (d.n_failures > 0) receive<failure_t>(ep, p, ch::kFailure, n);
    }
    step_t release{};
    release.run_id = run_id;
    release.step = kSteps + 1;
    release.time = kDt * static_cast<double>(kSteps + 1);
    release.command = step_t::FINISH;
    send(ep, p, ch::kStep, release);
    step_t abort{};
    abort.run_id = run_id;
    abort.step = ch::kOnce;
    abort.command = step_t::ABORT;
    send(ep, p, ch::kAbort, abort);
  } catch (const transport::AwaitFailed& f) {
    p.error = "gave up waiting for " + f.channel + " " + std::to_string(f.step);
  } catch (const std::exception& e) {
    p.error = e.what();
  }
  // Answer resend requests until both solvers are through.
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (running > 0 && std::chrono::steady_clock::now() < end) ep.poll(10);
  solid_thread.join();
  fluid_thread.join();
  p.counters = ep.counters();
  if (hostile) r.hostile_sent = hostile->stop();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// Every message a process accepted is byte for byte the one its honest sender sent.
void expect_accepted_as_sent(const RunResult& r) {
  std::map<Key, std::vector<std::uint8_t>> sent;
  for (const Process* p : {&r.coupler, &r.solid, &r.fluid}) {
    EXPECT_TRUE(p->sent.twice.empty());
    sent.insert(p->sent.bytes.begin(), p->sent.bytes.end());
  }
  for (const Process* p : {&r.coupler, &r.solid, &r.fluid}) {
    EXPECT_TRUE(p->accepted.twice.empty());
    for (const auto& [key, bytes] : p->accepted.bytes) {
      auto it = sent.find(key);
      ASSERT_NE(it, sent.end()) << "accepted but never sent: " << key.first << " " << key.second;
      EXPECT_EQ(it->second, bytes) << key.first << " " << key.second;
    }
  }
}

std::size_t expected_accepted(const std::string& who) {
  const std::size_t steps = kSteps + 2;                   // RUN steps, FINISH, release
  if (who == "coupler") return 2 + 2 * (kSteps + 1) + 1;  // HELLOs, DONEs, one FAILURE
  if (who == "solid") return steps + kSteps + 1;          // STEPs, HYDROs, ABORT
  return 2 + steps + kSteps + 1;                          // SHAPES, BONDS, STEPs, KINEMATICS, ABORT
}

}  // namespace

// The datagrams of the robustness report, each of which used to kill the receiving process
// (basic_string::_M_replace, std::length_error or bad_alloc out of the LCM handler, then
// liblcm's assertion `!lcm->in_handle` on the next poll; or a 1 GB zero-fill per message).
TEST(EndpointFuzz, ReportedKillersAreCountedAndDropped) {
  const std::int64_t run_id = 77;
  Endpoint rx(opts("rx", run_id));
  rx.listen<hello_t>(ch::hello("solid"));
  rx.listen<shapes_t>(ch::kShapes);
  rx.listen<kinematics_t>(ch::kKinematics);
  rx.listen<hydro_t>(ch::kHydro);
  rx.listen<failure_t>(ch::kFailure);
  lcm::LCM raw(kUrl);
  int sent = 0;
  auto publish = [&](const std::string& channel, const std::vector<std::uint8_t>& b) {
    ASSERT_EQ(raw.publish(channel, b.data(), static_cast<unsigned>(b.size())), 0);
    ++sent;
  };
  const auto t0 = std::chrono::steady_clock::now();
  for (int round = 0; round < 3; ++round) {
    publish(ch::kResend, hostile::resend_with_empty_length(run_id));
    for (std::int32_t v : {-1, INT32_MAX, 0x10000000}) {
      auto with = [v](auto m, std::size_t field) {
        auto b = hostile::encode(m);
        hostile::put_be(b, hostile::length_fields(m)[field], static_cast<std::uint32_t>(v), 4);
        return b;
      };
      publish(ch::hello("solid"), with(hostile::sample_hello(run_id), 3));  // n_effects
      publish(ch::kShapes, with(hostile::sample_shapes(run_id), 0));
      publish(ch::kKinematics, with(hostile::sample_kinematics(run_id, 0), 0));
      publish(ch::kHydro, with(hostile::sample_hydro(run_id, 0), 0));
      publish(ch::kFailure, with(hostile::sample_failure(run_id, 0), 0));
    }
    // Polling again after each batch: a handler that threw would abort here in liblcm.
    for (int i = 0; i < 10; ++i) EXPECT_NO_THROW(rx.poll(10));
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(rx.counters().malformed, sent);
  EXPECT_LT(s, 2.0);
  // The endpoint still takes honest messages.
  Endpoint tx(opts("tx", run_id));
  tx.publish(ch::kHydro, hostile::sample_hydro(run_id, 4));
  ASSERT_NO_THROW(rx.await<hydro_t>(ch::kHydro, 4, 2.0));
  EXPECT_EQ(rx.counters().malformed, sent);
}

TEST(EndpointFuzz, HostileDatagramsOnEveryChannelChangeNothing) {
  const RunResult clean = fake_run(501, 0, -1);
  for (const Process* p : {&clean.coupler, &clean.solid, &clean.fluid}) {
    ASSERT_EQ(p->error, "");
    EXPECT_EQ(p->counters.malformed, 0);
  }
  const RunResult fuzzed = fake_run(501, 5, 100);
  std::cout << "clean run " << clean.seconds << " s; fuzzed run " << fuzzed.seconds << " s, "
            << fuzzed.hostile_sent << " hostile datagrams; malformed: coupler "
            << fuzzed.coupler.counters.malformed << ", solid " << fuzzed.solid.counters.malformed
            << ", fluid " << fuzzed.fluid.counters.malformed << "\n";
  EXPECT_GT(fuzzed.hostile_sent, 1000);
  const std::map<std::string, const Process*> procs = {
      {"coupler", &fuzzed.coupler}, {"solid", &fuzzed.solid}, {"fluid", &fuzzed.fluid}};
  // Channels each listens to, of the 12 the publisher floods (PF_RESEND: everybody).
  const std::map<std::string, int> listened = {{"coupler", 6}, {"solid", 4}, {"fluid", 6}};
  for (const auto& [who, p] : procs) {
    SCOPED_TRACE(who);
    EXPECT_EQ(p->error, "");  // nobody died or gave up
    // Nearly every hostile datagram was heard and counted (a few may be lost in the kernel).
    EXPECT_GT(p->counters.malformed, fuzzed.hostile_sent * listened.at(who) / 12 / 2);
    EXPECT_EQ(p->accepted.bytes.size(), expected_accepted(who));
  }
  expect_accepted_as_sent(clean);
  expect_accepted_as_sent(fuzzed);
  // The same run, byte for byte, as without the hostile publisher.
  EXPECT_EQ(clean.coupler.accepted.det, fuzzed.coupler.accepted.det);
  EXPECT_EQ(clean.solid.accepted.det, fuzzed.solid.accepted.det);
  EXPECT_EQ(clean.fluid.accepted.det, fuzzed.fluid.accepted.det);
  EXPECT_EQ(clean.solid.sent.det, fuzzed.solid.sent.det);
  EXPECT_EQ(clean.fluid.sent.det, fuzzed.fluid.sent.det);
}
