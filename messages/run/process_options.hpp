#pragma once
// Command line shared by every porefrac process (documented in messages/PROTOCOL.md):
//   --scene FILE --out DIR --run-id N [--lcm-url URL] [--fault-drop P] [--threads N] [--check]
#include <cstdint>
#include <stdexcept>
#include <string>

namespace porefrac::process {

// Thrown when the run must end early; the process prints it and exits 1.
struct RunAborted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Most threads a solver may be given (more only thrashes, and thread creation fails).
inline constexpr int kMaxThreads = 256;

struct ProcessOptions {
  std::string scene;
  std::string out;
  std::int64_t run_id = 0;
  std::string lcm_url;
  double fault_drop = 0.0;
  int threads = 1;
  double stall_timeout = -1.0;  // s; < 0: use the scene's run.stall_timeout
  bool check_only = false;      // validate the scene and exit (0 or 2), write nothing
  std::string resume;           // checkpoint folder to continue from (empty: start at step 0)
  std::uint64_t scene_id = 0;   // hash of the scene file as it was loaded (for checkpoints)
};

// Parses argv; on a bad option prints one line and exits with status 2.
ProcessOptions parse_process_options(int argc, char** argv, const std::string& program);

// Ends this process when its parent (launch/run.sh) dies, so no orphan survives.
void die_with_parent();

}  // namespace porefrac::process
