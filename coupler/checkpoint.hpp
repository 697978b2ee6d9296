#pragma once
// Checkpoints as the coupler runs them: which steps get one (run.checkpoint_interval, in
// simulated or wall time), and the commit. Each process writes its state for step n into
// OUT/checkpoint/step_<n>/ at the start of step n (the solvers on STEP n with CHECKPOINT, the
// coupler once both have answered DONE n); then OUT/checkpoint/latest is replaced, as a whole,
// by a file naming n and the scene, and older checkpoints are removed. A kill at any moment
// leaves `latest` naming a complete checkpoint.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "run/run_scene.hpp"

namespace porefrac::coupler {

class CheckpointPlan {
 public:
  // first: the step the run starts at (a resumed run takes no checkpoint at its first step).
  CheckpointPlan(const scene::RunSpec& run, std::int64_t first);
  // Whether step n (< run.steps) gets a checkpoint; call once per step, in order.
  bool due(std::int64_t n);
  void disable() { every_steps_ = 0, wall_s_ = 0.0; }

 private:
  std::int64_t every_steps_ = 0;  // simulated interval in steps; 0: none
  double wall_s_ = 0.0;           // wall interval, s; 0: none
  using Clock = std::chrono::steady_clock;
  std::int64_t first_;
  Clock::time_point last_wall_;
};

// Commits the checkpoint of step n when every role's state file is there: returns false, and
// removes the folder, when one is missing (a solver that cannot checkpoint). Throws
// std::runtime_error when `latest` cannot be written.
bool commit_checkpoint(const std::string& out, std::int64_t n,
                       const std::vector<std::string>& roles, const std::string& scene_file,
                       std::string& missing);

}  // namespace porefrac::coupler
