#pragma once
// What every process of a run derives the same way from its command line: its endpoint (one
// URL and run id for all, a fault-injection stream of its own per role, so lost messages
// differ between processes but repeat between runs) and its stall timeout.
#include <string>

#include "run/process_options.hpp"
#include "transport/endpoint.hpp"

namespace porefrac::transport {

// role: "solid", "fluid" or "coupler"; seed: the scene's run.seed.
EndpointOptions process_endpoint(const process::ProcessOptions& o, const std::string& role,
                                 std::uint64_t seed);

// --stall-timeout when given, else the scene's run.stall_timeout.
inline double stall_timeout(const process::ProcessOptions& o, double scene_timeout) {
  return o.stall_timeout > 0 ? o.stall_timeout : scene_timeout;
}

}  // namespace porefrac::transport
