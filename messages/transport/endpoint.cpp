#include "transport/endpoint.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace porefrac::transport {
namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

std::string bus_url(const std::string& url, const std::string& rmem_max_file) {
  constexpr long long kFallback = 4 << 20, kMost = 64 << 20;
  std::string u = url;
  if (u.empty()) {
    const char* env = std::getenv("LCM_DEFAULT_URL");
    u = env && *env ? env : "udpm://239.255.76.67:7667?ttl=0";
  }
  if (u.rfind("udpm://", 0) != 0 || u.find("recv_buf_size=") != std::string::npos) return u;
  long long bytes = 0;
  std::ifstream in(rmem_max_file);
  if (!(in >> bytes) || bytes <= 0) bytes = kFallback;
  bytes = std::min(bytes, kMost);
  return u + (u.find('?') == std::string::npos ? "?" : "&") +
         "recv_buf_size=" + std::to_string(bytes);
}

Endpoint::Endpoint(const EndpointOptions& options)
    : options_(options),
      url_(bus_url(options.url)),
      lcm_(url_),
      faults_(options.drop_fraction, options.drop_seed) {
  if (!lcm_.good())
    throw std::runtime_error("cannot open LCM (url '" + url_ +
                             "'); is there a multicast route on loopback?");
  listen<porefrac::resend_t>(channel::kResend);
}

bool Endpoint::has(const std::string& channel, std::int64_t step) const {
  auto it = boxes_.find(channel);
  return it != boxes_.end() && it->second.messages.count(step) > 0;
}

void Endpoint::reject(const std::string& channel, const std::string& why) {
  const std::int64_t n = ++counters_.malformed;
  if (n <= kLogFirst || n % kLogEvery == 0)
    std::cerr << "[" << options_.name << "] rejected message on " << channel << ": " << why
              << (n > kLogFirst ? " (" + std::to_string(n) + " rejected so far)" : "") << "\n";
}

void Endpoint::reject_noexcept(const std::string& channel, const char* what) noexcept {
  const std::int64_t before = counters_.malformed;
  try {
    reject(channel, std::string("handler failed: ") + what);
  } catch (...) {
    // Out of memory even for the log line: the counter alone records it.
    if (counters_.malformed == before) ++counters_.malformed;
  }
}

void Endpoint::store(const std::string& channel, std::int64_t step,
                     const lcm::ReceiveBuffer* rbuf) {
  Mailbox& box = boxes_[channel];
  if (step <= box.floor || box.messages.count(step)) {
    ++counters_.stale;
    return;
  }
  const auto* p = static_cast<const std::uint8_t*>(rbuf->data);
  box.messages.emplace(step, std::vector<std::uint8_t>(p, p + rbuf->data_size));
}

void Endpoint::answer_resend(const porefrac::resend_t& req) {
  auto it = kept_.find(req.channel);
  if (it == kept_.end() || it->second.step != req.step) return;
  const auto& bytes = it->second.bytes;
  lcm_.publish(req.channel, bytes.data(), static_cast<unsigned>(bytes.size()));
}

void Endpoint::request_resend(const std::string& channel, std::int64_t step) {
  porefrac::resend_t req;
  req.run_id = options_.run_id;
  req.channel = channel;
  req.step = step;
  req.requester = options_.name;
  lcm_.publish(channel::kResend, &req);
  ++counters_.resends;
}

void Endpoint::poll(int timeout_ms) {
  const auto t0 = Clock::now();
  if (lcm_.handleTimeout(timeout_ms) < 0) throw std::runtime_error("LCM receive failed");
  // Drain whatever else is already queued without blocking again.
  while (lcm_.handleTimeout(0) > 0) {
  }
  wait_s_ += seconds_since(t0);
}

void Endpoint::wait_until_present(const std::string& channel, std::int64_t step, double timeout_s,
                                  const std::function<bool()>& give_up) {
  const auto t0 = Clock::now();
  double backoff = options_.first_resend_s;
  double next_resend = backoff;
  while (!has(channel, step)) {
    if (give_up && give_up()) throw AwaitFailed{channel, step, false};
    const double waited = seconds_since(t0);
    if (waited > timeout_s) throw AwaitFailed{channel, step, true};
    if (waited >= next_resend) {
      request_resend(channel, step);
      backoff = std::min(2.0 * backoff, options_.max_resend_s);
      next_resend = waited + backoff;
    }
    const double until = std::min(next_resend, timeout_s) - waited;
    poll(std::max(1, static_cast<int>(until * 1000.0)));
  }
}

}  // namespace porefrac::transport
