#pragma once
// What every process of a run derives the same way from its command line: its endpoint (one
// URL and run id for all, a fault-injection stream of its own per role, so lost messages
// differ between processes but repeat between runs) and its liveness limits.
#include <string>

#include "run/process_options.hpp"
#include "run/run_scene.hpp"
#include "transport/endpoint.hpp"
#include "transport/heartbeat.hpp"

namespace porefrac::transport {

// role: "solid", "fluid" or "coupler"; seed: the scene's run.seed.
EndpointOptions process_endpoint(const process::ProcessOptions& o, const std::string& role,
                                 std::uint64_t seed);

// --stall-timeout when given, else the scene's run.stall_timeout; the scene's heartbeat timeout.
inline Liveness liveness(const process::ProcessOptions& o, const scene::RunSpec& run) {
  return {o.stall_timeout > 0 ? o.stall_timeout : run.stall_timeout, run.heartbeat_timeout};
}

}  // namespace porefrac::transport
