#pragma once
// Stand-ins for the solid and fluid processes, run in threads of the test: each speaks the
// lock-step protocol through a real transport::SolverSession but computes nothing, and can be
// told to misbehave (be slow, withhold a DONE, announce bond failures, blow up, hang).
// BusMonitor records, in arrival order, what one run's processes say on the bus.
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "porefrac/done_t.hpp"
#include "porefrac/failure_t.hpp"
#include "porefrac/hello_t.hpp"
#include "porefrac/resend_t.hpp"
#include "porefrac/step_t.hpp"

namespace porefrac::test {

inline const std::string kBusUrl = "udpm://239.255.76.67:7667?ttl=0";

struct FakeSolverPlan {
  std::string role;
  std::int64_t run_id = 0;
  double stall_timeout = 2.0;
  double heartbeat_timeout = 5.0;
  std::int64_t leave_step = -1;               // return (exit 0) when released for this step
  int start_delay_ms = 0;                     // before HELLO
  std::map<std::int64_t, int> done_delay_ms;  // per step, before DONE (a slow solver)
  std::int64_t withhold_done_step = -1;       // DONE only once the coupler asks again
  std::int64_t blowup_step = -1;              // report BLOWUP instead of DONE
  std::int64_t hang_step = -1;                // never answer this step
  int hello_pid = 0;                          // pid announced in HELLO (0: this process)
  std::map<std::int64_t, std::vector<failure_event_t>> failures;  // per step
  int failures_after_done_ms = -1;  // >= 0: publish FAILURE that long after its DONE
  int announce_extra_failures = 0;  // DONE announces this many more events than FAILURE holds
};

std::string blowup_detail(const FakeSolverPlan& p);  // the detail a BLOWUP DONE carries
std::int64_t fake_checksum(const std::string& role, std::int64_t step);

struct FakeSolverResult {
  std::int64_t last_step = -1;  // last step it was released for
  bool finished = false;        // acknowledged FINISH
  bool saw_resend = false;      // the coupler asked again for the withheld DONE
  std::string error;            // RunAborted text, if the run ended early
};

class FakeSolver {
 public:
  explicit FakeSolver(FakeSolverPlan plan);
  ~FakeSolver();
  FakeSolverResult join();

 private:
  void run();
  FakeSolverPlan plan_;
  FakeSolverResult result_;
  std::thread thread_;
};

struct BusEvent {
  std::string channel;
  std::int64_t step = 0;
  int command = -1;    // STEP and ABORT only
  std::string detail;  // RESEND: the channel asked for; DONE: the role
  double time = 0.0;   // STEP only
};

class BusMonitor {
 public:
  explicit BusMonitor(std::int64_t run_id);
  ~BusMonitor();
  std::vector<BusEvent> events() const;

 private:
  void add(std::int64_t run_id, BusEvent e);
  void on_step(const lcm::ReceiveBuffer*, const std::string& c, const step_t* m);
  void on_done(const lcm::ReceiveBuffer*, const std::string& c, const done_t* m);
  void on_hello(const lcm::ReceiveBuffer*, const std::string& c, const hello_t* m);
  void on_resend(const lcm::ReceiveBuffer*, const std::string& c, const resend_t* m);

  std::int64_t run_id_;
  lcm::LCM lcm_;  // subscribed before the constructor returns: nothing early is missed
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::vector<BusEvent> events_;
  std::thread thread_;
};

}  // namespace porefrac::test
