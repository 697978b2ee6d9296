// summary.json: what ran, for how long, and where the time went.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "clock.hpp"
#include "run/write_error.hpp"

namespace porefrac::coupler {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

std::string string_list(const std::vector<std::string>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + quoted(v[i]);
  return out + "]";
}

}  // namespace

bool LockStepClock::write_summary(const std::string& status, const std::string& error) const {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count() -
      wall_start_;
  std::ostringstream j;
  j << std::setprecision(10) << "{\n"
    << "  \"status\": " << quoted(status) << ",\n"
    << "  \"error\": " << quoted(error) << ",\n"
    << "  \"scene\": " << quoted(scene_.file) << ",\n"
    << "  \"run_id\": " << ep_.run_id() << ",\n"
    << "  \"steps\": " << scene_.run.steps << ",\n"
    << "  \"steps_completed\": " << completed_ + 1 << ",\n"
    << "  \"dt\": " << scene_.run.dt << ",\n"
    << "  \"simulated_time\": " << (completed_ + 1) * scene_.run.dt << ",\n"
    << "  \"wall_time_s\": " << wall << ",\n"
    << "  \"bond_failures\": " << failures_.count() << ",\n"
    << "  \"tensile_failures\": " << failures_.tensile() << ",\n"
    << "  \"processes\": {\n"
    << "    \"coupler\": {\"wait_s\": " << ep_.wait_seconds()
    << ", \"resend_requests\": " << ep_.counters().resends
    << ", \"dropped\": " << ep_.counters().dropped << ", \"stale\": " << ep_.counters().stale
    << ", \"foreign\": " << ep_.counters().foreign
    << ", \"malformed\": " << ep_.counters().malformed << "}";
  for (const auto& [role, peer] : peers_) {
    j << ",\n    " << quoted(role) << ": {\"executable\": " << quoted(peer.executable)
      << ", \"effects\": " << string_list(effects_.at(role));
    if (auto it = last_done_.find(role); it != last_done_.end()) {
      const porefrac::done_t& d = it->second;
      j << ", \"compute_s\": " << d.compute_s << ", \"exchange_s\": " << d.exchange_s
        << ", \"wait_s\": " << d.wait_s << ", \"resend_requests\": " << d.resends
        << ", \"dropped\": " << d.dropped << ", \"stale\": " << d.stale
        << ", \"foreign\": " << d.foreign << ", \"malformed\": " << d.malformed
        << ", \"final_checksum\": " << d.checksum;
    }
    j << "}";
  }
  j << "\n  }\n}\n";
  const std::string path = options_.out + "/summary.json", tmp = path + ".part";
  errno = 0;
  std::ofstream out(tmp);
  out << j.str();
  out.close();
  if (!out || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const auto e = io::write_error(path);
    std::remove(tmp.c_str());
    std::cerr << "coupler: error: " << e.what() << "\n";
    return false;
  }
  return true;
}

void LockStepClock::report_time_split() const {
  const double steps = static_cast<double>(std::max<std::int64_t>(1, scene_.run.steps - first_));
  for (const auto& [role, d] : last_done_)
    std::printf(
        "coupler: %s, per step over the run (start-up included): %.3g ms computing "
        "(%.3g ms of it on messages), %.3g ms waiting\n",
        role.c_str(), 1e3 * d.compute_s / steps, 1e3 * d.exchange_s / steps,
        1e3 * d.wait_s / steps);
  std::fflush(stdout);
}

}  // namespace porefrac::coupler
