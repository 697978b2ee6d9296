#pragma once
// The coupler's lock-step clock: waits for every solver's HELLO, releases step n, waits until
// each solver reports DONE n (asking for resends, watching for dead, silent or hung peers), logs
// the step's bond failures, and only then releases n+1.
#include <map>
#include <stdexcept>
#include <string>

#include "checkpoint.hpp"
#include "failure_log.hpp"
#include "liveness.hpp"
#include "run/process_options.hpp"
#include "run/run_scene.hpp"
#include "transport/endpoint.hpp"
#include "transport/heartbeat.hpp"
#include "transport/process_endpoint.hpp"

namespace porefrac::coupler {

// A peer died, hung or reported a blow-up; the run stops with status 1.
struct PeerFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class LockStepClock {
 public:
  LockStepClock(const scene::RunScene& scene, const process::ProcessOptions& options);
  // Runs the whole scene; returns the exit status and writes summary.json.
  int run();

 private:
  void await_hellos();
  void release(std::int64_t n, std::int8_t command);
  // timeout_s <= 0: no limit; the heartbeats find a peer that stopped.
  void gather_done(std::int64_t n, double timeout_s);
  // Throws PeerFailure when the role's heartbeat says it stopped or left.
  void check_heartbeat(const std::string& role, std::int64_t n, double waited_s) const;
  std::string stuck_peer(const std::vector<std::string>& pending);
  void collect_failures(std::int64_t n);
  void report_progress(std::int64_t n, bool force);
  // Prints, per step and solver, the time computing (and the part of it on messages) and
  // waiting.
  void report_time_split() const;
  // The coupler's part of the checkpoint of step n (the failures of steps before n), then the
  // commit; a solver that wrote no state turns checkpoints off with a warning.
  void checkpoint(std::int64_t n, CheckpointPlan& plan);
  std::int64_t load_state();  // continues from options_.resume: returns its step
  // Writes summary.json (whole, or not at all); false, with a line on stderr, when it cannot.
  bool write_summary(const std::string& status, const std::string& error) const;

  const scene::RunScene& scene_;
  process::ProcessOptions options_;
  transport::Liveness live_;
  transport::Endpoint ep_;
  transport::Heartbeat heartbeat_;
  FailureLog failures_;
  std::map<std::string, Peer> peers_;
  std::map<std::string, porefrac::done_t> last_done_;
  std::map<std::string, std::vector<std::string>> effects_;
  std::int64_t completed_ = -1;  // last step every solver reported DONE
  std::int64_t first_ = 0;       // the step this run started at (a resumed run: its checkpoint's)
  double wall_start_ = 0.0, last_progress_ = -1.0;
};

}  // namespace porefrac::coupler
