#pragma once
// Plays the solid side of a recorded run (the coupler's STEP and ABORT, the solid's SHAPES,
// BONDS and KINEMATICS from the messages.lcmlog of `launch/run.sh --record`) to a fluid process
// in lock step: STEP 0 after the fluid's HELLO, STEP n+1 after its DONE n. So the replay keeps
// pace with a fluid of any speed and answers its resend requests; a player at the recorded
// wall-clock pace loses whatever arrives before the fluid listens, and nobody resends it. It
// beats the coupler's heartbeat, which the fluid watches.
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace porefrac::coupler {

// A log that cannot be read, or an event in it that is not a valid message of its channel.
struct ReplayInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ReplayOptions {
  std::string log;
  std::int64_t run_id = 0;
  std::string lcm_url;  // empty: as every process (transport::bus_url)
  // Longest wait for one HELLO or DONE of the fluid; by default none: a fluid that stops beating
  // for 5 s (or never beats within 30 s) ends the replay.
  double timeout_s = std::numeric_limits<double>::infinity();
  double linger_s = 5.0;  // resends are answered this long after the last event
};

// Returns 0 when the whole log was played, 1 when the fluid reported a blow-up or did not
// answer within timeout_s (with a line on stderr). Throws ReplayInputError.
int replay_solid_side(const ReplayOptions& options);

}  // namespace porefrac::coupler
