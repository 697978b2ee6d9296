#pragma once
// Liveness of the processes of a run. Every process keeps a Heartbeat: a thread with an LCM
// instance of its own that publishes PF_HEARTBEAT_<role> every kPeriod, whatever the main thread
// is doing, and records when each watched role was last heard. A process that is stopped
// (SIGSTOP), killed or cut off falls silent; one that exits on its own says LEAVING. So a step
// may take as long as it needs, and a peer that stops is still found within seconds.
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "porefrac/heartbeat_t.hpp"

namespace porefrac::transport {

struct Liveness {
  double stall_timeout = 0.0;      // s one step may take; 0: no limit (the heartbeat decides)
  double heartbeat_timeout = 5.0;  // s of silence after which a peer counts as stopped or gone
};

class Heartbeat {
 public:
  static constexpr double kPeriod = 0.25;  // s between beats

  // url as for an Endpoint (bus_url is applied); starts beating at once.
  Heartbeat(const std::string& url, std::int64_t run_id, std::string role,
            const std::vector<std::string>& watched);
  // Stops the thread and says LEAVING: the process is going on its own.
  ~Heartbeat();
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

  // Seconds since the role's last beat; nullopt when it has not been heard yet.
  std::optional<double> silent_for(const std::string& role) const;
  // Whether the role said LEAVING.
  bool left(const std::string& role) const;
  std::int64_t rejected() const { return rejected_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Seen {
    Clock::time_point last;
    bool heard = false;
    bool left = false;
  };
  void loop();
  void beat(std::int8_t state);
  // Called by liblcm from C: nothing may unwind through it (see Endpoint::on_raw).
  static void on_raw(const lcm::ReceiveBuffer* rbuf, const std::string& channel,
                     Heartbeat* self) noexcept;
  void receive(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

  std::int64_t run_id_;
  std::string role_;
  lcm::LCM lcm_;
  std::int64_t seq_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<std::int64_t> rejected_{0};
  mutable std::mutex mutex_;
  std::map<std::string, Seen> seen_;          // by role
  std::map<std::string, std::string> roles_;  // channel -> role
  std::thread thread_;
};

// How long a process may take from its start to its first heartbeat reaching a peer, by
// default (a solid reads and meshes its scene before it beats; a stall timeout above this
// extends it).
inline constexpr double kStartLimit = 30.0;

// What is wrong with a watched peer, as the end of a sentence ("fell silent: ...", "was never
// heard from: ...", "exited before the end of the run"); empty while it beats. waited_s: how
// long the caller has waited for it; a peer never heard counts as gone after start_limit_s.
std::string peer_silence(const Heartbeat& hb, const std::string& role, double heartbeat_timeout,
                         double waited_s, double start_limit_s = kStartLimit);

}  // namespace porefrac::transport
