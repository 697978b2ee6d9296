#pragma once
// Whether a peer process (known from its HELLO) is still alive. Only peers on this host can
// be checked; remote peers count as alive and are caught by their heartbeat instead.
#include <string>

namespace porefrac::coupler {

struct Peer {
  std::string role;
  std::string executable;
  std::string host;
  int pid = 0;
};

bool peer_alive(const Peer& p);
// Scheduler state from /proc (R running, S sleeping, T stopped, ...); '?' when unknown.
char peer_state(const Peer& p);
std::string this_host();

}  // namespace porefrac::coupler
