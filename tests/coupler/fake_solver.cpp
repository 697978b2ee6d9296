#include "fake_solver.hpp"

#include <unistd.h>

#include <chrono>

#include "transport/solver_session.hpp"

namespace porefrac::test {
namespace ch = transport::channel;
namespace {

void sleep_ms(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

transport::EndpointOptions endpoint_options(const FakeSolverPlan& p) {
  transport::EndpointOptions o;
  o.url = kBusUrl;
  o.run_id = p.run_id;
  o.name = p.role;
  return o;
}

// Like SolverSession::hello, but announcing another process's pid.
void hello_as(transport::Endpoint& ep, const FakeSolverPlan& p) {
  porefrac::hello_t h;
  h.run_id = p.run_id;
  h.role = p.role;
  h.executable = "fake_" + p.role;
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  h.host = host;
  h.pid = p.hello_pid;
  h.n_effects = 1;
  h.effects = {"fake_effect_" + p.role};
  ep.publish(ch::hello(p.role), h);
}

// Waits until the coupler asks for DONE `step` of this role again.
struct DoneRequestWatch {
  const FakeSolverPlan& plan;
  std::int64_t step;
  bool asked = false;
  void on_resend(const lcm::ReceiveBuffer*, const std::string&, const resend_t* r) {
    asked |= r->run_id == plan.run_id && r->requester == "coupler" &&
             r->channel == ch::done(plan.role) && r->step == step;
  }
};

bool await_done_request(const FakeSolverPlan& p, std::int64_t step, double timeout_s) {
  lcm::LCM bus(kBusUrl);
  DoneRequestWatch watch{p, step};
  bus.subscribe(ch::kResend, &DoneRequestWatch::on_resend, &watch);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!watch.asked && std::chrono::steady_clock::now() < end) bus.handleTimeout(10);
  return watch.asked;
}

}  // namespace

std::string blowup_detail(const FakeSolverPlan& p) {
  return p.role + ": numerical blow-up at step " + std::to_string(p.blowup_step) +
         ": lattice speed = 0.59 above 0.5 at cell (1, 2, 3), x = (0.1, 0.2, 0.3) m";
}

std::int64_t fake_checksum(const std::string& role, std::int64_t step) {
  return (role == "solid" ? 1000003 : 2000003) * (step + 1);
}

FakeSolver::FakeSolver(FakeSolverPlan plan) : plan_(std::move(plan)), thread_([this] { run(); }) {}

FakeSolver::~FakeSolver() {
  if (thread_.joinable()) thread_.join();
}

FakeSolverResult FakeSolver::join() {
  if (thread_.joinable()) thread_.join();
  return result_;
}

void FakeSolver::run() {
  sleep_ms(plan_.start_delay_ms);
  transport::Endpoint ep(endpoint_options(plan_));
  transport::SolverSession session(ep, plan_.role, {plan_.stall_timeout, plan_.heartbeat_timeout});
  try {
    if (plan_.hello_pid > 0)
      hello_as(ep, plan_);
    else
      session.hello("fake_" + plan_.role, {"fake_effect_" + plan_.role});
    for (std::int64_t n = 0;; ++n) {
      const step_t s = session.next_step(n);
      result_.last_step = n;
      if (n == plan_.leave_step) return;
      if (s.command == step_t::FINISH) {
        session.finish(n, fake_checksum(plan_.role, n));
        result_.finished = true;
        return;
      }
      if (auto d = plan_.done_delay_ms.find(n); d != plan_.done_delay_ms.end()) sleep_ms(d->second);
      if (n == plan_.blowup_step) session.blowup(n, blowup_detail(plan_));
      while (n == plan_.hang_step && !ep.has(ch::kAbort, ch::kOnce)) ep.poll(20);
      if (n == plan_.hang_step) throw transport::RunAborted("run aborted by the coupler");
      failure_t f{};
      f.run_id = plan_.run_id;
      f.step = n;
      if (auto it = plan_.failures.find(n); it != plan_.failures.end()) f.events = it->second;
      f.n = static_cast<std::int32_t>(f.events.size());
      if (f.n > 0 && plan_.failures_after_done_ms < 0) ep.publish(ch::kFailure, f);
      if (n == plan_.withhold_done_step) result_.saw_resend = await_done_request(plan_, n, 5.0);
      session.done(n, fake_checksum(plan_.role, n),
                   f.n > 0 ? f.n + plan_.announce_extra_failures : 0);
      if (f.n > 0 && plan_.failures_after_done_ms >= 0) {
        sleep_ms(plan_.failures_after_done_ms);
        ep.publish(ch::kFailure, f);
      }
    }
  } catch (const transport::RunAborted& e) {
    result_.error = e.what();
  }
}

BusMonitor::BusMonitor(std::int64_t run_id) : run_id_(run_id), lcm_(kBusUrl) {
  lcm_.subscribe("PF_STEP|PF_ABORT", &BusMonitor::on_step, this);
  lcm_.subscribe("PF_DONE_.*", &BusMonitor::on_done, this);
  lcm_.subscribe("PF_HELLO_.*", &BusMonitor::on_hello, this);
  lcm_.subscribe(ch::kResend, &BusMonitor::on_resend, this);
  thread_ = std::thread([this] {
    while (!stop_) lcm_.handleTimeout(10);
  });
}

void BusMonitor::add(std::int64_t run_id, BusEvent e) {
  if (run_id != run_id_) return;
  std::lock_guard lock(mutex_);
  events_.push_back(std::move(e));
}

void BusMonitor::on_step(const lcm::ReceiveBuffer*, const std::string& c, const step_t* m) {
  add(m->run_id, {c, m->step, m->command, "", m->time});
}
void BusMonitor::on_done(const lcm::ReceiveBuffer*, const std::string& c, const done_t* m) {
  add(m->run_id, {c, m->step, -1, m->role});
}
void BusMonitor::on_hello(const lcm::ReceiveBuffer*, const std::string& c, const hello_t* m) {
  add(m->run_id, {c, ch::kOnce, -1, m->role});
}
void BusMonitor::on_resend(const lcm::ReceiveBuffer*, const std::string& c, const resend_t* m) {
  add(m->run_id, {c, m->step, -1, m->channel + " from " + m->requester});
}

BusMonitor::~BusMonitor() {
  stop_ = true;
  thread_.join();
}

std::vector<BusEvent> BusMonitor::events() const {
  std::lock_guard lock(mutex_);
  return events_;
}

}  // namespace porefrac::test
