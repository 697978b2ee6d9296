#include "transport/heartbeat.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "transport/channels.hpp"
#include "transport/endpoint.hpp"
#include "transport/validate.hpp"

namespace porefrac::transport {

Heartbeat::Heartbeat(const std::string& url, std::int64_t run_id, std::string role,
                     const std::vector<std::string>& watched)
    : run_id_(run_id), role_(std::move(role)), lcm_(bus_url(url)) {
  if (!lcm_.good()) throw std::runtime_error("cannot open LCM for the heartbeat");
  for (const auto& r : watched) {
    roles_[channel::heartbeat(r)] = r;
    seen_[r] = Seen{};
    lcm_.subscribeFunction(channel::heartbeat(r), &Heartbeat::on_raw, this);
  }
  beat(porefrac::heartbeat_t::ALIVE);
  thread_ = std::thread([this] { loop(); });
}

Heartbeat::~Heartbeat() {
  stop_ = true;
  thread_.join();
  beat(porefrac::heartbeat_t::LEAVING);
}

void Heartbeat::beat(std::int8_t state) {
  porefrac::heartbeat_t h;
  h.run_id = run_id_;
  h.role = role_;
  h.pid = static_cast<std::int32_t>(getpid());
  h.seq = seq_++;
  h.state = state;
  lcm_.publish(channel::heartbeat(role_), &h);
}

void Heartbeat::loop() {
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kPeriod));
  auto next = Clock::now() + period;
  while (!stop_) {
    const auto now = Clock::now();
    if (now >= next) {
      beat(porefrac::heartbeat_t::ALIVE);
      next = now + period;
    }
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(next - now).count();
    // A receive error must not turn this loop into a spin: beats go on, at their pace.
    if (lcm_.handleTimeout(static_cast<int>(std::clamp<long long>(ms, 1, 50))) < 0)
      std::this_thread::sleep_until(std::min(next, Clock::now() + std::chrono::milliseconds(50)));
  }
}

void Heartbeat::on_raw(const lcm::ReceiveBuffer* rbuf, const std::string& channel,
                       Heartbeat* self) noexcept {
  try {
    self->receive(rbuf, channel);
  } catch (...) {
    ++self->rejected_;
  }
}

// Untrusted like every datagram: layout, decoding, run id and contents are checked first.
void Heartbeat::receive(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  porefrac::heartbeat_t h{};
  std::string why = decode_untrusted(h, rbuf->data, rbuf->data_size);
  if (why.empty() && h.run_id != run_id_) return;
  if (why.empty()) why = validate(h);
  const auto it = roles_.find(channel);
  if (why.empty() && (it == roles_.end() || h.role != it->second)) why = "role not its channel's";
  if (!why.empty()) {
    if (++rejected_ <= 10)
      std::cerr << "[" << role_ << "] rejected message on " << channel << ": " << why << "\n";
    return;
  }
  std::lock_guard lock(mutex_);
  Seen& s = seen_[it->second];
  s.last = Clock::now();
  s.heard = true;
  if (h.state == porefrac::heartbeat_t::LEAVING) s.left = true;
}

std::optional<double> Heartbeat::silent_for(const std::string& role) const {
  std::lock_guard lock(mutex_);
  const auto it = seen_.find(role);
  if (it == seen_.end() || !it->second.heard) return std::nullopt;
  return std::chrono::duration<double>(Clock::now() - it->second.last).count();
}

bool Heartbeat::left(const std::string& role) const {
  std::lock_guard lock(mutex_);
  const auto it = seen_.find(role);
  return it != seen_.end() && it->second.left;
}

std::string peer_silence(const Heartbeat& hb, const std::string& role, double heartbeat_timeout,
                         double waited_s, double start_limit_s) {
  if (hb.left(role)) return "exited before the end of the run";
  const auto silent = hb.silent_for(role);
  const double limit = silent ? heartbeat_timeout : start_limit_s;
  if ((silent ? *silent : waited_s) <= limit) return "";
  char text[112];
  if (silent)
    std::snprintf(text, sizeof text, "fell silent: no heartbeat for %g s (stopped, or cut off)",
                  limit);
  else
    std::snprintf(text, sizeof text, "was never heard from: no heartbeat within %g s", limit);
  return text;
}

}  // namespace porefrac::transport
