#pragma once
// The solver side of the lock-step protocol, shared by every solver: hello, waiting for the
// coupler's step, DONE reports, FINISH acknowledgement and abort handling.
#include <chrono>
#include <string>
#include <vector>

#include "run/process_options.hpp"
#include "transport/endpoint.hpp"
#include "transport/heartbeat.hpp"

namespace porefrac::transport {

using process::RunAborted;

class SolverSession {
 public:
  // Starts this process's heartbeat; the session watches the coupler's.
  SolverSession(Endpoint& ep, std::string role, const Liveness& live);

  void hello(const std::string& executable, const std::vector<std::string>& effects);
  // The coupler's command for step n (RUN or FINISH); throws RunAborted on ABORT or silence.
  porefrac::step_t next_step(std::int64_t n);
  // Waits for a peer's message of step n, as long as the coupler beats and has not aborted.
  template <class T>
  T await(const std::string& channel, std::int64_t step) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      return ep_.await<T>(channel, step, peer_timeout_, [&] { return stop_waiting(t0); });
    } catch (const AwaitFailed& f) {
      throw RunAborted(describe(f));
    }
  }
  void done(std::int64_t step, std::int64_t checksum, std::int32_t n_failures = 0);
  // Reports a numerical blow-up to the coupler, then throws RunAborted with the detail.
  [[noreturn]] void blowup(std::int64_t step, const std::string& detail);
  // Reports a failure that is not the numerics' (an output that cannot be written) for the
  // step in progress, then throws RunAborted with it: the coupler names the cause.
  [[noreturn]] void fail(const std::string& what);
  // Acknowledges FINISH and stays to answer resends until the coupler releases the run.
  void finish(std::int64_t step, std::int64_t checksum);

  double compute_seconds() const;

 private:
  bool aborted() const { return ep_.has(channel::kAbort, channel::kOnce); }
  bool stop_waiting(std::chrono::steady_clock::time_point since);
  std::string describe(const AwaitFailed& f) const;
  porefrac::done_t make_done(std::int64_t step, std::int64_t checksum) const;
  [[noreturn]] void report(std::int64_t step, std::int8_t health, const std::string& detail);

  Endpoint& ep_;
  std::string role_;
  Liveness live_;
  double peer_timeout_;  // longest wait for one message: infinite without a stall timeout
  std::chrono::steady_clock::time_point start_;
  Heartbeat heartbeat_;
  std::string coupler_trouble_;  // why the coupler is taken for gone, once it is
  std::int64_t step_ = 0;        // the step released last
};

// FNV-1a over raw bytes, for DONE checksums.
std::int64_t checksum_bytes(const void* data, std::size_t n,
                            std::uint64_t h = 1469598103934665603u);

}  // namespace porefrac::transport
