#include "clock.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>

namespace porefrac::coupler {
namespace ch = transport::channel;
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

LockStepClock::LockStepClock(const scene::RunScene& scene, const process::ProcessOptions& options)
    : scene_(scene),
      options_(options),
      live_(transport::liveness(options, scene.run)),
      ep_({options.lcm_url, options.run_id, "coupler", options.fault_drop, scene.run.seed * 2 + 3}),
      heartbeat_(ep_.url(), options.run_id, "coupler", scene.roles()),
      failures_(options.out + "/failures.h5") {
  for (const auto& role : scene_.roles()) {
    ep_.listen<porefrac::hello_t>(ch::hello(role));
    ep_.listen<porefrac::done_t>(ch::done(role));
  }
  ep_.listen<porefrac::failure_t>(ch::kFailure);
}

void LockStepClock::await_hellos() {
  // A solver may take long to set up (a large lattice, a mesh); the solid beats only once its
  // scene is read and meshed, within the start limit (or the stall timeout, when longer).
  const double t0 = now_s();
  for (const auto& role : scene_.roles()) {
    porefrac::hello_t h;
    std::string trouble;
    try {
      h = ep_.await<porefrac::hello_t>(
          ch::hello(role), ch::kOnce, std::numeric_limits<double>::infinity(), [&] {
            trouble =
                transport::peer_silence(heartbeat_, role, live_.heartbeat_timeout, now_s() - t0,
                                        std::max(transport::kStartLimit, live_.stall_timeout));
            return !trouble.empty();
          });
    } catch (const transport::AwaitFailed&) {
      throw PeerFailure(role + " process " + trouble + ", before it was ready for step 0");
    }
    peers_[role] = Peer{role, h.executable, h.host, h.pid};
    effects_[role] = h.effects;
    std::cout << "coupler: " << role << " ready (" << h.executable << ", pid " << h.pid << ")\n";
  }
}

void LockStepClock::release(std::int64_t n, std::int8_t command) {
  porefrac::step_t s;
  s.run_id = ep_.run_id();
  s.step = n;
  s.time = static_cast<double>(n) * scene_.run.dt;
  s.command = command;
  ep_.publish(ch::kStep, s);
}

std::string LockStepClock::stuck_peer(const std::vector<std::string>& pending) {
  // A solver that waits for its peer sleeps in select; the culprit is stopped or busy.
  for (const char* states : {"Tt", "RD"})
    for (const auto& role : pending)
      if (std::string(states).find(peer_state(peers_[role])) != std::string::npos) return role;
  return pending.front();
}

void LockStepClock::gather_done(std::int64_t n, double timeout_s) {
  std::vector<std::string> pending = scene_.roles();
  const double t0 = now_s();
  double backoff = 0.005, next_resend = backoff;
  while (true) {
    for (auto it = pending.begin(); it != pending.end();) {
      if (auto d = ep_.take<porefrac::done_t>(ch::done(*it), n)) {
        if (d->health != porefrac::done_t::OK) throw PeerFailure(d->detail);
        last_done_[*it] = *d;
        it = pending.erase(it);
      } else {
        ++it;
      }
    }
    if (pending.empty()) return;
    const double waited = now_s() - t0;
    for (const auto& role : pending) {
      const Peer& p = peers_[role];
      if (!peer_alive(p))
        throw PeerFailure(role + " process (" + p.executable + ", pid " + std::to_string(p.pid) +
                          ") died");
      check_heartbeat(role, n, waited);
    }
    if (timeout_s > 0 && waited > timeout_s) {
      const Peer& p = peers_[stuck_peer(pending)];
      char limit[32];
      std::snprintf(limit, sizeof limit, "%g", timeout_s);
      throw PeerFailure(p.role + " process (" + p.executable + ", pid " + std::to_string(p.pid) +
                        ") hung: no DONE for step " + std::to_string(n) + " within " + limit +
                        " s");
    }
    if (waited >= next_resend) {
      for (const auto& role : pending) ep_.request_resend(ch::done(role), n);
      backoff = std::min(2.0 * backoff, 0.5);
      next_resend = waited + backoff;
    }
    ep_.poll(std::max(1, static_cast<int>(std::min(0.1, next_resend - waited) * 1000.0)));
  }
}

void LockStepClock::check_heartbeat(const std::string& role, std::int64_t n,
                                    double waited_s) const {
  const std::string trouble =
      transport::peer_silence(heartbeat_, role, live_.heartbeat_timeout, waited_s);
  if (trouble.empty()) return;
  const Peer& p = peers_.at(role);
  throw PeerFailure(role + " process (" + p.executable + ", pid " + std::to_string(p.pid) + ") " +
                    trouble + ", waiting for its DONE of step " + std::to_string(n));
}

void LockStepClock::collect_failures(std::int64_t n) {
  auto it = last_done_.find("solid");
  if (it == last_done_.end() || it->second.n_failures == 0) return;
  const std::int32_t announced = it->second.n_failures;
  porefrac::failure_t f;
  const double t0 = now_s(), limit = live_.stall_timeout > 0
                                         ? live_.stall_timeout
                                         : std::numeric_limits<double>::infinity();
  try {
    f = ep_.await<porefrac::failure_t>(ch::kFailure, n, limit, [&] {
      check_heartbeat("solid", n, now_s() - t0);
      return false;
    });
  } catch (const transport::AwaitFailed&) {
    throw PeerFailure("solid process announced bond failures for step " + std::to_string(n) +
                      " but never sent them");
  }
  // Both messages are the solid's word: they must agree, or the log would miss events.
  if (f.n != announced)
    throw PeerFailure("solid process announced " + std::to_string(announced) +
                      " bond failures for step " + std::to_string(n) + " but sent " +
                      std::to_string(f.n));
  failures_.append(n, f);
}

void LockStepClock::report_progress(std::int64_t n, bool force) {
  const double wall = now_s() - wall_start_;
  if (!force && wall - last_progress_ < 1.0) return;
  last_progress_ = wall;
  const std::int64_t total = scene_.run.steps;
  const double rate = wall > 0 ? static_cast<double>(n - first_) / wall : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total - n) / rate : 0.0;
  std::printf("step %lld/%lld (%5.1f%%)  t = %.6g s  %.1f steps/s  ETA %.1f s\n",
              static_cast<long long>(n), static_cast<long long>(total), 100.0 * n / total,
              static_cast<double>(n) * scene_.run.dt, rate, eta);
  std::fflush(stdout);
}

void LockStepClock::checkpoint(std::int64_t n, CheckpointPlan& plan) {
  io::StateWriter w(io::state_path(io::checkpoint_folder(options_.out, n), "coupler"), "coupler", n,
                    options_.scene_id);
  failures_.save(w);
  w.commit();
  std::string missing;
  if (commit_checkpoint(options_.out, n, scene_.roles(), options_.scene, missing)) {
    std::cout << "coupler: checkpoint of step " << n << " in " << options_.out
              << "/checkpoint (launch/run.sh --resume " << options_.out << ")" << std::endl;
    return;
  }
  plan.disable();
  std::cout << "coupler: warning: the " << missing << " solver (" << peers_[missing].executable
            << ") wrote no checkpoint; no more are taken in this run" << std::endl;
}

std::int64_t LockStepClock::load_state() {
  io::StateReader r(options_.resume, "coupler", options_.scene_id);
  failures_.load(r);
  r.finish();
  std::cout << "coupler: resuming at step " << r.step() << " from " << options_.resume << std::endl;
  return r.step();
}

int LockStepClock::run() {
  wall_start_ = now_s();
  try {
    const std::int64_t first = options_.resume.empty() ? 0 : load_state();
    first_ = first;
    completed_ = first - 1;
    CheckpointPlan plan(scene_.run, first);
    await_hellos();
    wall_start_ = now_s();
    for (std::int64_t n = first; n < scene_.run.steps; ++n) {
      const bool save = plan.due(n);
      release(n, save ? porefrac::step_t::CHECKPOINT : porefrac::step_t::RUN);
      gather_done(n, live_.stall_timeout);
      if (save) checkpoint(n, plan);
      collect_failures(n);
      completed_ = n;
      report_progress(n + 1, n + 1 == scene_.run.steps);
    }
    release(scene_.run.steps, porefrac::step_t::FINISH);
    // The final output may take a while.
    gather_done(scene_.run.steps, live_.stall_timeout > 0 ? live_.stall_timeout + 30.0 : 0.0);
    release(scene_.run.steps + 1, porefrac::step_t::FINISH);
  } catch (const std::exception& e) {  // a peer failed, or this process cannot write its output
    porefrac::step_t abort;
    abort.run_id = ep_.run_id();
    abort.step = ch::kOnce;
    abort.time = 0.0;
    abort.command = porefrac::step_t::ABORT;
    ep_.publish(ch::kAbort, abort);
    const std::string msg =
        std::string(e.what()) + "; last completed step " + std::to_string(completed_);
    std::cerr << "coupler: error: " << msg << "\n";
    write_summary("failed", msg);
    return 1;
  }
  if (!write_summary("ok", "")) return 1;
  report_time_split();
  // A finished run needs no checkpoint.
  std::error_code ec;
  std::filesystem::remove_all(options_.out + "/checkpoint", ec);
  std::cout << "coupler: run complete, " << failures_.count() << " bond failures\n";
  return 0;
}

}  // namespace porefrac::coupler
