#include "transport/process_endpoint.hpp"

#include <stdexcept>

namespace porefrac::transport {

EndpointOptions process_endpoint(const process::ProcessOptions& o, const std::string& role,
                                 std::uint64_t seed) {
  std::uint64_t stream = 0;
  if (role == "solid") stream = 1;
  if (role == "fluid") stream = 2;
  if (role == "coupler") stream = 3;
  if (stream == 0) throw std::invalid_argument("process_endpoint: unknown role " + role);
  return {o.lcm_url, o.run_id, role, o.fault_drop, seed * 2 + stream};
}

}  // namespace porefrac::transport
