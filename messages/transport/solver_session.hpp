#pragma once
// The solver side of the lock-step protocol, shared by every solver: hello, waiting for the
// coupler's step, DONE reports, FINISH acknowledgement and abort handling.
#include <chrono>
#include <string>
#include <vector>

#include "run/process_options.hpp"
#include "transport/endpoint.hpp"

namespace porefrac::transport {

using process::RunAborted;

class SolverSession {
 public:
  SolverSession(Endpoint& ep, std::string role, double stall_timeout);

  void hello(const std::string& executable, const std::vector<std::string>& effects);
  // The coupler's command for step n (RUN or FINISH); throws RunAborted on ABORT or silence.
  porefrac::step_t next_step(std::int64_t n);
  // Waits for a peer's message of step n.
  template <class T>
  T await(const std::string& channel, std::int64_t step) {
    try {
      return ep_.await<T>(channel, step, peer_timeout_, [this] { return aborted(); });
    } catch (const AwaitFailed& f) {
      throw RunAborted(describe(f));
    }
  }
  void done(std::int64_t step, std::int64_t checksum, std::int32_t n_failures = 0);
  // Reports a numerical blow-up to the coupler, then throws RunAborted with the detail.
  [[noreturn]] void blowup(std::int64_t step, const std::string& detail);
  // Acknowledges FINISH and stays to answer resends until the coupler releases the run.
  void finish(std::int64_t step, std::int64_t checksum);

  double compute_seconds() const;

 private:
  bool aborted() const { return ep_.has(channel::kAbort, channel::kOnce); }
  std::string describe(const AwaitFailed& f) const;
  porefrac::done_t make_done(std::int64_t step, std::int64_t checksum) const;

  Endpoint& ep_;
  std::string role_;
  double peer_timeout_;
  std::chrono::steady_clock::time_point start_;
};

// FNV-1a over raw bytes, for DONE checksums.
std::int64_t checksum_bytes(const void* data, std::size_t n,
                            std::uint64_t h = 1469598103934665603u);

}  // namespace porefrac::transport
