// A hostile publisher for end-to-end fuzzing (tests/unit/hostile_run.sh): listens to the bus
// until a porefrac message gives away the run id, then floods every channel of the protocol
// with datagrams that carry the right fingerprint and (mostly) the right run id but are random,
// truncated or length-mutated (tests/unit/hostile.hpp), until SIGTERM or --seconds.
//   usage: pf_hostile_publisher [--url URL] [--seconds S] [--pause-us N] [--seed N]
// Prints what it sent; exit status 0 when it learned the run id and sent something, else 1.
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <thread>

#include "unit/hostile.hpp"

using namespace porefrac;

namespace {

std::atomic<bool> g_stop = false;
void on_signal(int) {
  g_stop = true;
}

// Learns the run id from the first datagram that has a porefrac fingerprint.
struct Sniffer {
  std::int64_t run_id = 0;
  bool known = false;
  void on_any(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (known || rbuf->data_size < 16) return;
    const auto* p = static_cast<const std::uint8_t*>(rbuf->data);
    auto be = [p](int at) {
      std::uint64_t v = 0;
      for (int i = 0; i < 8; ++i) v = (v << 8) | p[at + i];
      return static_cast<std::int64_t>(v);
    };
    const std::int64_t hash = be(0);
    for (std::int64_t h :
         {hello_t::getHash(), step_t::getHash(), shapes_t::getHash(), kinematics_t::getHash(),
          hydro_t::getHash(), done_t::getHash(), resend_t::getHash(), bonds_t::getHash(),
          failure_t::getHash(), heartbeat_t::getHash()})
      if (hash == h) {
        run_id = be(8);
        known = true;
      }
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string url = "udpm://239.255.76.67:7667?ttl=0";
  double seconds = 60.0;
  int pause_us = 200;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--url")
      url = v;
    else if (a == "--seconds")
      seconds = std::stod(v);
    else if (a == "--pause-us")
      pause_us = std::stoi(v);
    else if (a == "--seed")
      seed = std::stoull(v);
    else {
      std::cerr << "hostile: unknown option " << a << "\n";
      return 2;
    }
  }
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  lcm::LCM bus(url);
  if (!bus.good()) {
    std::cerr << "hostile: cannot open LCM at " << url << "\n";
    return 1;
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  Sniffer sniffer;
  auto* sub = bus.subscribe(".*", &Sniffer::on_any, &sniffer);
  while (!sniffer.known && !g_stop && elapsed() < seconds) bus.handleTimeout(10);
  bus.unsubscribe(sub);
  if (!sniffer.known) {
    std::cerr << "hostile: heard no porefrac message\n";
    return 1;
  }
  std::cerr << "hostile: run id " << sniffer.run_id << " after " << elapsed() << " s\n";
  const auto targets = hostile::every_channel(sniffer.run_id, 1000);
  std::mt19937_64 rng(seed);
  std::map<std::string, long> sent;
  long total = 0;
  while (!g_stop && elapsed() < seconds) {
    for (const auto& t : targets) {
      const auto b = t.make(rng);
      if (bus.publish(t.channel, b.data(), static_cast<unsigned>(b.size())) == 0) {
        ++sent[t.channel];
        ++total;
      }
    }
    std::this_thread::sleep_for(std::chrono::microseconds(pause_us));
  }
  std::cerr << "hostile: " << total << " datagrams in " << elapsed() << " s:";
  for (const auto& [channel, n] : sent) std::cerr << " " << channel << " " << n;
  std::cerr << "\n";
  return total > 0 ? 0 : 1;
}
