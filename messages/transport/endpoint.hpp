#pragma once
// One process's view of the LCM bus: run-id filtering, validation, step-keyed mailboxes,
// fault injection and resend-on-timeout. Every porefrac process talks through one Endpoint.
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "transport/channels.hpp"
#include "transport/fault_injection.hpp"
#include "transport/validate.hpp"

namespace porefrac::transport {

struct Counters {
  std::int64_t foreign = 0;    // other run id
  std::int64_t stale = 0;      // step already consumed, or duplicate
  std::int64_t malformed = 0;  // failed to decode or validate
  std::int64_t dropped = 0;    // discarded by fault injection
  std::int64_t resends = 0;    // resend requests this endpoint sent
};

// The LCM URL an endpoint opens: url, or when empty $LCM_DEFAULT_URL, or LCM's default
// multicast group. A udpm URL without recv_buf_size gets one of rmem_max bytes (read from
// /proc/sys/net/core/rmem_max, at most 64 MiB): a large message (KINEMATICS of 10^4
// particles is 1.1 MB, sent in 64 kB fragments) must fit in the socket while its receiver
// computes, and the kernel's default (about 208 kB) loses fragments until they are resent.
std::string bus_url(const std::string& url,
                    const std::string& rmem_max_file = "/proc/sys/net/core/rmem_max");

struct EndpointOptions {
  std::string url;  // empty: LCM default (or $LCM_DEFAULT_URL); see bus_url
  std::int64_t run_id = 0;
  std::string name;  // role of this process, used as requester in resend requests
  double drop_fraction = 0.0;
  std::uint64_t drop_seed = 1;
  double first_resend_s = 0.005;  // doubles after each request, capped at max_resend_s
  double max_resend_s = 0.5;
  WireLimits limits = {};  // what a received datagram may hold (transport/limits.hpp)
};

// Thrown by await() when the give-up predicate fires or the timeout expires.
struct AwaitFailed {
  std::string channel;
  std::int64_t step;
  bool timed_out;
};

template <class T>
std::int64_t step_of(const T& m) {
  if constexpr (requires { m.step; })
    return m.step;
  else
    return channel::kOnce;
}

// Adds the lifetime of the object to a running total of seconds.
class ExchangeTimer {
 public:
  explicit ExchangeTimer(double& total) : total_(total), t0_(std::chrono::steady_clock::now()) {}
  ~ExchangeTimer() {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  ExchangeTimer(const ExchangeTimer&) = delete;
  ExchangeTimer& operator=(const ExchangeTimer&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point t0_;
};

class Endpoint {
 public:
  explicit Endpoint(const EndpointOptions& options);
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;

  // Publishes and keeps the message so that a resend request can be answered. Throws
  // std::length_error for a message that receivers would refuse (above a WireLimits limit).
  template <class T>
  void publish(const std::string& channel, const T& msg) {
    const ExchangeTimer timer(exchange_s_);
    std::vector<std::uint8_t> bytes(msg.getEncodedSize());
    if (msg.encode(bytes.data(), 0, static_cast<int>(bytes.size())) !=
        static_cast<int>(bytes.size()))
      throw std::length_error("cannot encode the message for " + channel);
    if (auto why = check_encoding<T>(bytes.data(), bytes.size(), options_.limits); !why.empty())
      throw std::length_error("refusing to publish on " + channel + ": " + why);
    Kept& k = kept_[channel];
    k.step = step_of(msg);
    k.bytes = std::move(bytes);
    lcm_.publish(channel, k.bytes.data(), static_cast<unsigned>(k.bytes.size()));
  }

  // Starts storing valid messages of type T from this run arriving on the channel.
  template <class T>
  void listen(const std::string& channel) {
    auto* sub = lcm_.subscribeFunction(channel, &Endpoint::on_raw<T>, this);
    sub->setQueueCapacity(kQueueCapacity);
  }

  // Removes and returns the stored message for the step, if it has arrived.
  template <class T>
  std::optional<T> take(const std::string& channel, std::int64_t step) {
    auto& box = boxes_[channel];
    auto it = box.messages.find(step);
    if (it == box.messages.end()) return std::nullopt;
    const ExchangeTimer timer(exchange_s_);
    T msg{};  // these bytes passed check_encoding() and decoded once already in receive()
    msg.decode(it->second.data(), 0, static_cast<int>(it->second.size()));
    box.messages.erase(box.messages.begin(), std::next(it));
    box.floor = step;
    return msg;
  }

  bool has(const std::string& channel, std::int64_t step) const;

  // Blocks (in select, not spinning) until the step's message arrives, asking for a resend
  // with exponential back-off. Throws AwaitFailed when give_up() returns true or after timeout_s.
  template <class T>
  T await(const std::string& channel, std::int64_t step, double timeout_s,
          const std::function<bool()>& give_up = {}) {
    wait_until_present(channel, step, timeout_s, give_up);
    return *take<T>(channel, step);
  }

  void request_resend(const std::string& channel, std::int64_t step);
  // Handles incoming messages for at most timeout_ms; returns early after the first batch.
  void poll(int timeout_ms);

  const Counters& counters() const { return counters_; }
  double wait_seconds() const { return wait_s_; }
  // Seconds spent encoding and publishing, and decoding what was taken (the checks and first
  // decode of arriving datagrams run while waiting, and count as waiting).
  double exchange_seconds() const { return exchange_s_; }
  std::int64_t run_id() const { return options_.run_id; }
  const std::string& url() const { return url_; }  // as opened (bus_url)

 private:
  static constexpr int kQueueCapacity = 4096;
  // Rejections logged in full; after that one line every kLogEvery (the counter has them all).
  static constexpr std::int64_t kLogFirst = 50, kLogEvery = 1000;
  struct Kept {
    std::int64_t step = 0;
    std::vector<std::uint8_t> bytes;
  };
  struct Mailbox {
    std::int64_t floor = std::numeric_limits<std::int64_t>::min();  // last consumed step
    std::map<std::int64_t, std::vector<std::uint8_t>> messages;
  };

  // Called by liblcm, from C code: nothing may unwind through it. An exception there skips
  // liblcm's clean-up, leaves lcm_handle() marked as running (the next call aborts on liblcm's
  // assertion `!lcm->in_handle`) and the datagram's ring-buffer slot unreleased.
  template <class T>
  static void on_raw(const lcm::ReceiveBuffer* rbuf, const std::string& channel,
                     Endpoint* self) noexcept {
    try {
      self->receive<T>(rbuf, channel);
    } catch (const std::exception& e) {
      self->reject_noexcept(channel, e.what());
    } catch (...) {
      self->reject_noexcept(channel, "unknown exception");
    }
  }

  // Every datagram is untrusted: its layout is checked against its size and the limits before
  // anything is decoded, then it is decoded, then its run id and contents are checked.
  template <class T>
  void receive(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    if (faults_.drop_next()) {
      ++counters_.dropped;
      return;
    }
    T msg{};
    if (auto why = decode_untrusted(msg, rbuf->data, rbuf->data_size, options_.limits);
        !why.empty()) {
      reject(channel, why);
      return;
    }
    if (msg.run_id != options_.run_id) {
      ++counters_.foreign;
      return;
    }
    if (auto why = validate(msg); !why.empty()) {
      reject(channel, why);
      return;
    }
    if constexpr (std::is_same_v<T, porefrac::resend_t>) {
      answer_resend(msg);
    } else {
      store(channel, step_of(msg), rbuf);
    }
  }

  void reject(const std::string& channel, const std::string& why);
  void reject_noexcept(const std::string& channel, const char* what) noexcept;
  void store(const std::string& channel, std::int64_t step, const lcm::ReceiveBuffer* rbuf);
  void answer_resend(const porefrac::resend_t& req);
  void wait_until_present(const std::string& channel, std::int64_t step, double timeout_s,
                          const std::function<bool()>& give_up);

  EndpointOptions options_;
  std::string url_;  // bus_url(options_.url)
  lcm::LCM lcm_;
  FaultInjector faults_;
  Counters counters_;
  double wait_s_ = 0.0, exchange_s_ = 0.0;
  std::map<std::string, Kept> kept_;
  std::map<std::string, Mailbox> boxes_;
};

}  // namespace porefrac::transport
