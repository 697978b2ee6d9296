#include "transport/solver_session.hpp"

#include <unistd.h>

#include <limits>

namespace porefrac::transport {

SolverSession::SolverSession(Endpoint& ep, std::string role, const Liveness& live)
    : ep_(ep),
      role_(std::move(role)),
      live_(live),
      // The coupler may wait a whole stall timeout on the slower solver before the next step.
      peer_timeout_(live.stall_timeout > 0 ? 3.0 * live.stall_timeout + 5.0
                                           : std::numeric_limits<double>::infinity()),
      start_(std::chrono::steady_clock::now()),
      heartbeat_(ep.url(), ep.run_id(), role_, {"coupler"}) {
  ep_.listen<porefrac::step_t>(channel::kStep);
  ep_.listen<porefrac::step_t>(channel::kAbort);
}

void SolverSession::hello(const std::string& executable, const std::vector<std::string>& effects) {
  porefrac::hello_t h;
  h.run_id = ep_.run_id();
  h.role = role_;
  h.executable = executable;
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  h.host = host;
  h.pid = static_cast<std::int32_t>(getpid());
  h.n_effects = static_cast<std::int32_t>(effects.size());
  h.effects = effects;
  ep_.publish(channel::hello(role_), h);
}

bool SolverSession::stop_waiting(std::chrono::steady_clock::time_point since) {
  if (aborted()) return true;
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  coupler_trouble_ = peer_silence(heartbeat_, "coupler", live_.heartbeat_timeout, waited);
  return !coupler_trouble_.empty();
}

std::string SolverSession::describe(const AwaitFailed& f) const {
  if (!f.timed_out && !coupler_trouble_.empty())
    return "the coupler " + coupler_trouble_ + ", waiting for " + f.channel + " of step " +
           std::to_string(f.step);
  if (!f.timed_out) return "run aborted by the coupler";
  return "no message on " + f.channel + " for step " + std::to_string(f.step) + " within " +
         std::to_string(static_cast<int>(peer_timeout_)) + " s";
}

porefrac::step_t SolverSession::next_step(std::int64_t n) {
  auto s = await<porefrac::step_t>(channel::kStep, n);
  step_ = n;
  if (s.command == porefrac::step_t::ABORT) throw RunAborted("run aborted by the coupler");
  return s;
}

porefrac::done_t SolverSession::make_done(std::int64_t step, std::int64_t checksum) const {
  porefrac::done_t d;
  d.run_id = ep_.run_id();
  d.step = step;
  d.role = role_;
  d.checksum = checksum;
  d.health = porefrac::done_t::OK;
  d.n_failures = 0;
  d.compute_s = compute_seconds();
  d.wait_s = ep_.wait_seconds();
  d.exchange_s = ep_.exchange_seconds();
  const Counters& c = ep_.counters();
  d.foreign = c.foreign;
  d.stale = c.stale;
  d.malformed = c.malformed;
  d.dropped = c.dropped;
  d.resends = c.resends;
  return d;
}

void SolverSession::done(std::int64_t step, std::int64_t checksum, std::int32_t n_failures) {
  porefrac::done_t d = make_done(step, checksum);
  d.n_failures = n_failures;
  ep_.publish(channel::done(role_), d);
}

void SolverSession::blowup(std::int64_t step, const std::string& detail) {
  report(step, porefrac::done_t::BLOWUP, detail);
}

void SolverSession::fail(const std::string& what) {
  report(step_, porefrac::done_t::FAILED,
         role_ + ": " + what + " at step " + std::to_string(step_));
}

void SolverSession::report(std::int64_t step, std::int8_t health, const std::string& detail) {
  porefrac::done_t d = make_done(step, 0);
  d.health = health;
  d.detail = detail;
  ep_.publish(channel::done(role_), d);
  // Stay long enough to answer a resend of the report, then stop.
  const auto t0 = std::chrono::steady_clock::now();
  while (!aborted() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2))
    ep_.poll(50);
  throw RunAborted(detail);
}

void SolverSession::finish(std::int64_t step, std::int64_t checksum) {
  done(step, checksum);
  // The release is STEP step+1; if it is lost we leave after a grace period anyway.
  const auto t0 = std::chrono::steady_clock::now();
  while (!ep_.has(channel::kStep, step + 1) && !aborted() &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(3))
    ep_.poll(50);
}

double SolverSession::compute_seconds() const {
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return total - ep_.wait_seconds();
}

std::int64_t checksum_bytes(const void* data, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211u;
  return static_cast<std::int64_t>(h);
}

}  // namespace porefrac::transport
