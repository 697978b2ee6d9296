// The transport endpoint on a real LCM bus (run inside a private network namespace by ctest):
// run-id filtering, malformed and stale messages, the run's limits, fault injection and resend
// on timeout. Hostile traffic on every channel is in fuzz_test.cpp.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "transport/channels.hpp"
#include "transport/endpoint.hpp"
#include "transport/heartbeat.hpp"

using namespace porefrac;
using transport::Endpoint;

namespace {

const std::string kUrl = "udpm://239.255.76.67:7667?ttl=0";

transport::EndpointOptions opts(const std::string& name, std::int64_t run_id, double drop = 0.0) {
  transport::EndpointOptions o;
  o.url = kUrl;
  o.run_id = run_id;
  o.name = name;
  o.drop_fraction = drop;
  return o;
}

step_t step_msg(std::int64_t run_id, std::int64_t n) {
  step_t s{};
  s.run_id = run_id;
  s.step = n;
  s.time = 0.1 * n;
  s.command = step_t::RUN;
  return s;
}

void poll_for(Endpoint& ep, int ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < end) ep.poll(10);
}

}  // namespace

TEST(Endpoint, ForeignRunIdsAreIgnoredAndCounted) {
  Endpoint a(opts("a", 1)), b(opts("b", 2)), c(opts("c", 1));
  c.listen<step_t>("T_STEP");
  b.publish("T_STEP", step_msg(2, 0));
  a.publish("T_STEP", step_msg(1, 0));
  poll_for(c, 100);
  EXPECT_TRUE(c.has("T_STEP", 0));
  EXPECT_EQ(c.counters().foreign, 1);
  EXPECT_EQ(c.take<step_t>("T_STEP", 0)->run_id, 1);
}

TEST(Endpoint, MalformedMessagesAreRejectedNotFatal) {
  Endpoint rx(opts("rx", 5));
  rx.listen<kinematics_t>("T_KIN");
  lcm::LCM raw(kUrl);
  const char garbage[] = "definitely not a kinematics_t";
  raw.publish("T_KIN", garbage, sizeof garbage);
  kinematics_t k{};
  k.run_id = 5;
  k.step = 0;
  k.n = 1;
  k.id = {0};
  k.position = {{0.0, std::nan(""), 0.0}};
  k.velocity = k.omega = {{0.0, 0.0, 0.0}};
  k.orientation = {{1.0, 0.0, 0.0, 0.0}};
  k.n_broken = 0;
  raw.publish("T_KIN", &k);
  poll_for(rx, 100);
  EXPECT_EQ(rx.counters().malformed, 2);
  EXPECT_FALSE(rx.has("T_KIN", 0));
}

TEST(Endpoint, DuplicatesAndOldStepsAreStale) {
  Endpoint tx(opts("tx", 3)), rx(opts("rx", 3));
  rx.listen<step_t>("T_STEP");
  tx.publish("T_STEP", step_msg(3, 4));
  tx.publish("T_STEP", step_msg(3, 4));
  poll_for(rx, 100);
  ASSERT_TRUE(rx.take<step_t>("T_STEP", 4));
  tx.publish("T_STEP", step_msg(3, 4));
  tx.publish("T_STEP", step_msg(3, 2));
  poll_for(rx, 100);
  EXPECT_EQ(rx.counters().stale, 3);
  EXPECT_FALSE(rx.has("T_STEP", 2));
}

TEST(Endpoint, LostMessageIsRecoveredByResend) {
  Endpoint tx(opts("tx", 9));
  tx.publish("T_STEP", step_msg(9, 11));  // rx has no socket yet: this one is lost
  Endpoint rx(opts("rx", 9));
  rx.listen<step_t>("T_STEP");
  std::atomic<bool> stop = false;
  std::thread server([&] {
    while (!stop) tx.poll(10);  // answers resend requests
  });
  const step_t got = rx.await<step_t>("T_STEP", 11, 5.0);
  stop = true;
  server.join();
  EXPECT_EQ(got.step, 11);
  EXPECT_GE(rx.counters().resends, 1);
}

TEST(Endpoint, AwaitTimesOutWithTheChannelAndStep) {
  Endpoint rx(opts("rx", 10));
  rx.listen<step_t>("T_STEP");
  try {
    rx.await<step_t>("T_STEP", 3, 0.2);
    FAIL() << "expected a timeout";
  } catch (const transport::AwaitFailed& f) {
    EXPECT_TRUE(f.timed_out);
    EXPECT_EQ(f.channel, "T_STEP");
    EXPECT_EQ(f.step, 3);
  }
}

TEST(Endpoint, FaultInjectionDropsTheRequestedFraction) {
  Endpoint tx(opts("tx", 4)), rx(opts("rx", 4, 0.3));
  rx.listen<step_t>("T_STEP");
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    tx.publish("T_STEP", step_msg(4, i));
    if (i % 50 == 49) poll_for(rx, 20);
  }
  poll_for(rx, 100);
  const double fraction = static_cast<double>(rx.counters().dropped) / n;
  EXPECT_NEAR(fraction, 0.3, 0.08);  // binomial: 4 standard deviations
}

TEST(Endpoint, RunLimitsApplyToWhatIsReceivedAndPublished) {
  auto small = opts("small", 6);
  small.limits.max_particles = 1;
  Endpoint tx(opts("tx", 6)), rx(small);
  rx.listen<hydro_t>("T_HYDRO");
  hydro_t h{};
  h.run_id = 6;
  h.step = 0;
  h.n = 2;
  h.id = {0, 1};
  h.force = h.torque = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  tx.publish("T_HYDRO", h);  // within the default limits
  poll_for(rx, 100);
  EXPECT_EQ(rx.counters().malformed, 1);  // not within rx's
  EXPECT_FALSE(rx.has("T_HYDRO", 0));
  EXPECT_THROW(rx.publish("T_HYDRO", h), std::length_error);  // nobody like rx would take it
  h.n = 1;
  h.id = {0};
  h.force = h.torque = {{0.0, 0.0, 0.0}};
  EXPECT_NO_THROW(rx.publish("T_HYDRO", h));
}

TEST(BusUrl, UdpmUrlsAskForTheLargestSocketBufferTheKernelGrants) {
  const std::string file = ::testing::TempDir() + "rmem_max_" + std::to_string(getpid());
  { std::ofstream(file) << "1234567\n"; }
  const char* saved = std::getenv("LCM_DEFAULT_URL");
  const std::string keep = saved ? saved : "";
  unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(transport::bus_url("", file), "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=1234567");
  EXPECT_EQ(transport::bus_url("udpm://239.255.76.68:7668", file),
            "udpm://239.255.76.68:7668?recv_buf_size=1234567");
  setenv("LCM_DEFAULT_URL", "udpm://239.255.76.69:7669?ttl=1", 1);
  EXPECT_EQ(transport::bus_url("", file), "udpm://239.255.76.69:7669?ttl=1&recv_buf_size=1234567");
  // The user's own buffer size and other providers are left alone.
  EXPECT_EQ(transport::bus_url("udpm://239.255.76.68:7668?recv_buf_size=99", file),
            "udpm://239.255.76.68:7668?recv_buf_size=99");
  EXPECT_EQ(transport::bus_url("file:///tmp/x.lcmlog?mode=r", file), "file:///tmp/x.lcmlog?mode=r");
  if (saved)
    setenv("LCM_DEFAULT_URL", keep.c_str(), 1);
  else
    unsetenv("LCM_DEFAULT_URL");
  {
    std::ofstream(file) << "1000000000\n";  // capped at 64 MiB
  }
  EXPECT_EQ(transport::bus_url("udpm://239.255.76.68:7668", file),
            "udpm://239.255.76.68:7668?recv_buf_size=67108864");
  std::remove(file.c_str());  // unreadable: 4 MiB
  EXPECT_EQ(transport::bus_url("udpm://239.255.76.68:7668", file),
            "udpm://239.255.76.68:7668?recv_buf_size=4194304");
}

TEST(Heartbeat, PeersAreHeardUntilTheyLeaveAndOtherRunsAreNot) {
  using transport::Heartbeat;
  Heartbeat coupler(kUrl, 31, "coupler", {"solid", "fluid"});
  EXPECT_FALSE(coupler.silent_for("solid"));
  // Never heard: silent only once the start limit has passed.
  EXPECT_EQ(transport::peer_silence(coupler, "solid", 5.0, 1.0), "");
  EXPECT_NE(transport::peer_silence(coupler, "solid", 5.0, transport::kStartLimit + 1.0)
                .find("was never heard from: no heartbeat within 30 s"),
            std::string::npos);
  {
    Heartbeat solid(kUrl, 31, "solid", {"coupler"});
    Heartbeat other_run(kUrl, 32, "fluid", {"coupler"});
    // Two periods: the solid's beats arrive, the other run's are foreign.
    std::this_thread::sleep_for(std::chrono::duration<double>(3 * Heartbeat::kPeriod));
    ASSERT_TRUE(coupler.silent_for("solid"));
    EXPECT_LT(*coupler.silent_for("solid"), 2 * Heartbeat::kPeriod);
    EXPECT_TRUE(solid.silent_for("coupler"));
    EXPECT_FALSE(coupler.silent_for("fluid"));
    EXPECT_FALSE(coupler.left("solid"));
    EXPECT_EQ(transport::peer_silence(coupler, "solid", 5.0, 100.0), "");
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_TRUE(coupler.left("solid"));
  EXPECT_EQ(transport::peer_silence(coupler, "solid", 5.0, 0.0),
            "exited before the end of the run");
  EXPECT_EQ(coupler.rejected(), 0);
}

TEST(Heartbeat, ABeatOnAnotherRolesChannelIsRejected) {
  using transport::Heartbeat;
  Heartbeat coupler(kUrl, 33, "coupler", {"fluid"});
  lcm::LCM bus(kUrl);
  heartbeat_t forged{};
  forged.run_id = 33;
  forged.role = "solid";
  forged.seq = 1;
  forged.state = heartbeat_t::LEAVING;
  bus.publish(transport::channel::heartbeat("fluid"), &forged);
  forged.role = "fluid";
  forged.state = 7;
  bus.publish(transport::channel::heartbeat("fluid"), &forged);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(coupler.left("fluid"));
  EXPECT_FALSE(coupler.silent_for("fluid"));
  EXPECT_EQ(coupler.rejected(), 2);
}
