// Message round trips, the layout check of raw datagrams and validation of decoded messages.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <random>

#include "transport/validate.hpp"
#include "unit/hostile.hpp"

using namespace porefrac;

namespace {

kinematics_t two_particles() {
  kinematics_t k;
  k.run_id = 42;
  k.step = 17;
  k.n = 2;
  k.id = {0, 1};
  k.position = {{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}};
  k.velocity = {{0.1, 0.2, 0.3}, {-0.1, -0.2, -0.3}};
  k.omega = {{0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}};
  k.orientation = {{1.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}};
  k.n_broken = 1;
  k.broken = {3};
  return k;
}

template <class T>
T round_trip(const T& m) {
  std::vector<std::uint8_t> bytes(m.getEncodedSize());
  EXPECT_EQ(m.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  T back;
  EXPECT_EQ(back.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return back;
}

}  // namespace

TEST(Messages, KinematicsRoundTripIsExact) {
  const kinematics_t k = two_particles();
  const kinematics_t back = round_trip(k);
  EXPECT_EQ(back.run_id, 42);
  EXPECT_EQ(back.step, 17);
  EXPECT_EQ(back.position, k.position);
  EXPECT_EQ(back.orientation, k.orientation);
  EXPECT_EQ(transport::validate(back), "");
}

TEST(Messages, HydroDoneFailureRoundTrip) {
  hydro_t h;
  h.run_id = 1;
  h.step = 3;
  h.n = 1;
  h.id = {0};
  h.force = {{1e-4, -2e-4, 3e-4}};
  h.torque = {{0.0, 1e-9, 0.0}};
  EXPECT_EQ(round_trip(h).force, h.force);

  done_t d{};
  d.run_id = 1;
  d.step = 9;
  d.role = "fluid";
  d.checksum = -123456789;
  d.detail = "";
  const done_t db = round_trip(d);
  EXPECT_EQ(db.checksum, d.checksum);
  EXPECT_EQ(db.role, "fluid");

  failure_t f;
  f.run_id = 1;
  f.step = 2;
  f.n = 1;
  failure_event_t e{};
  e.bond = 7;
  e.eps_n = 0.01;
  e.eps_t = 0.02;
  e.mode = failure_event_t::SHEAR;
  f.events = {e};
  const failure_t fb = round_trip(f);
  ASSERT_EQ(fb.events.size(), 1u);
  EXPECT_EQ(fb.events[0].bond, 7);
  EXPECT_EQ(fb.events[0].mode, failure_event_t::SHEAR);
}

TEST(Messages, ShapesFaceDataIsChecked) {
  shapes_t s{};
  s.n = 1;
  s.id = {0};
  s.kind = {shapes_t::SPHEROPOLYHEDRON};
  s.radius = {1e-4};
  s.n_vertices = {4};
  s.n_faces = {4};
  s.total_vertices = 4;
  s.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  s.face_data = {3, 0, 2, 1, 3, 0, 1, 3, 3, 0, 3, 2, 3, 1, 2, 3};
  s.face_data_size = static_cast<int>(s.face_data.size());
  EXPECT_EQ(transport::validate(round_trip(s)), "");
  s.face_data[5] = 4;  // vertex index out of range
  EXPECT_EQ(transport::validate(s), "bad face vertex");
  s.face_data[5] = 1;
  s.face_data.pop_back();
  s.face_data_size -= 1;
  EXPECT_EQ(transport::validate(s), "bad face size");
}

TEST(Messages, TruncatedBytesFailToDecode) {
  const kinematics_t k = two_particles();
  std::vector<std::uint8_t> bytes(k.getEncodedSize());
  k.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  kinematics_t back;
  EXPECT_LT(back.decode(bytes.data(), 0, static_cast<int>(bytes.size()) - 5), 0);
  bytes[0] ^= 0xff;  // wrong type hash
  EXPECT_LT(back.decode(bytes.data(), 0, static_cast<int>(bytes.size())), 0);
}

TEST(Messages, ValidationRejectsNaNAndWrongSizes) {
  kinematics_t k = two_particles();
  k.velocity[1][2] = std::nan("");
  EXPECT_EQ(transport::validate(k), "non-finite kinematics");
  k = two_particles();
  k.id = {0};
  EXPECT_EQ(transport::validate(k), "size mismatch in id");
  hydro_t h;
  h.n = 1;
  h.id = {0};
  h.force = {{0.0, INFINITY, 0.0}};
  h.torque = {{0.0, 0.0, 0.0}};
  EXPECT_EQ(transport::validate(h), "non-finite force or torque");
  step_t s{};
  s.command = 9;
  EXPECT_EQ(transport::validate(s), "unknown command");
}

// ---- The raw encoding is checked before anything is decoded (transport::check_encoding). ----

namespace {

using transport::check_encoding;

// Every sample, its encoding accepted, and every truncation, trailing byte and hostile length
// in place of each of its counts and string lengths rejected, without decoding.
template <class T>
void expect_only_the_honest_encoding_passes(const T& m) {
  const auto good = hostile::encode(m);
  SCOPED_TRACE(T::getTypeName());
  ASSERT_EQ(hostile::walked_size(m), good.size());
  EXPECT_EQ(check_encoding<T>(good.data(), good.size()), "");
  for (std::size_t len = 0; len < good.size(); ++len)
    EXPECT_NE(check_encoding<T>(good.data(), len), "") << "truncated to " << len;
  auto longer = good;
  longer.push_back(0);
  EXPECT_NE(check_encoding<T>(longer.data(), longer.size()), "");
  std::vector<std::int32_t> values = hostile::kBadLengths;
  for (std::size_t at : hostile::length_fields(m)) {
    const std::int32_t original = hostile::get_i32(good, at);
    for (std::int32_t v : {original - 1, original + 1}) values.push_back(v);
    for (std::int32_t v : values) {
      if (v == original) continue;
      auto bad = good;
      hostile::put_be(bad, at, static_cast<std::uint32_t>(v), 4);
      EXPECT_NE(check_encoding<T>(bad.data(), bad.size()), "")
          << "length at byte " << at << " set to " << v;
    }
    values.resize(hostile::kBadLengths.size());
  }
}

}  // namespace

TEST(Messages, OnlyHonestEncodingsPassTheLayoutCheck) {
  expect_only_the_honest_encoding_passes(hostile::sample_hello(7));
  expect_only_the_honest_encoding_passes(hostile::sample_step(7, 3));
  expect_only_the_honest_encoding_passes(hostile::sample_shapes(7));
  expect_only_the_honest_encoding_passes(hostile::sample_bonds(7));
  expect_only_the_honest_encoding_passes(hostile::sample_kinematics(7, 3));
  expect_only_the_honest_encoding_passes(two_particles());
  expect_only_the_honest_encoding_passes(hostile::sample_hydro(7, 3));
  expect_only_the_honest_encoding_passes(hostile::sample_failure(7, 3));
  expect_only_the_honest_encoding_passes(hostile::sample_done(7, 3, "fluid"));
  expect_only_the_honest_encoding_passes(hostile::sample_resend(7, 3));
  // Empty arrays and empty strings are honest too.
  hello_t h = hostile::sample_hello(7);
  h.effects.clear();
  h.n_effects = 0;
  h.host = "";
  expect_only_the_honest_encoding_passes(h);
  failure_t f = hostile::sample_failure(7, 3);
  f.events.clear();
  f.n = 0;
  EXPECT_EQ(check_encoding<failure_t>(hostile::encode(f).data(), hostile::encode(f).size()), "");
}

TEST(Messages, TheReportedKillersAreRejectedBeforeDecoding) {
  const auto resend = hostile::resend_with_empty_length(7);
  EXPECT_EQ(check_encoding<resend_t>(resend.data(), resend.size()),
            "resend_t: string channel has length 0 outside 1..4096");
  // Counts of -1, INT32_MAX and 0x10000000 on HELLO, SHAPES, KINEMATICS, HYDRO and FAILURE.
  auto with_first_count = [](auto m, std::int32_t v) {
    auto b = hostile::encode(m);
    const auto fields = hostile::length_fields(m);
    // hello_t: n_effects is the fourth length field (after three strings).
    const std::size_t at = fields[std::is_same_v<decltype(m), hello_t> ? 3 : 0];
    hostile::put_be(b, at, static_cast<std::uint32_t>(v), 4);
    return check_encoding<decltype(m)>(b.data(), b.size());
  };
  for (std::int32_t v : {-1, INT32_MAX, 0x10000000}) {
    SCOPED_TRACE(v);
    const std::string n = std::to_string(v);
    EXPECT_EQ(with_first_count(hostile::sample_hello(7), v).find("count n_effects = " + n), 9u);
    EXPECT_EQ(with_first_count(hostile::sample_shapes(7), v).find("count n = " + n), 10u);
    EXPECT_EQ(with_first_count(hostile::sample_kinematics(7, 0), v).find("count n = " + n), 14u);
    EXPECT_EQ(with_first_count(hostile::sample_hydro(7, 0), v).find("count n = " + n), 9u);
    EXPECT_EQ(with_first_count(hostile::sample_failure(7, 0), v).find("count n = " + n), 11u);
  }
  // A count that is within the limit but needs more bytes than the datagram has.
  kinematics_t k = hostile::sample_kinematics(7, 0);
  auto b = hostile::encode(k);
  hostile::put_be(b, 24, 1000, 4);
  EXPECT_EQ(check_encoding<kinematics_t>(b.data(), b.size()),
            "kinematics_t: count n = 1000 needs 108000 bytes, " + std::to_string(b.size() - 28) +
                " left");
}

TEST(Messages, LayoutCheckEnforcesTheLimits) {
  const kinematics_t k = hostile::sample_kinematics(7, 0);
  const auto b = hostile::encode(k);
  transport::WireLimits one_particle;
  one_particle.max_particles = 1;
  EXPECT_EQ(check_encoding<kinematics_t>(b.data(), b.size(), one_particle),
            "kinematics_t: count n = 2 outside 0..1");
  transport::WireLimits small;
  small.max_message_bytes = static_cast<std::int64_t>(b.size()) - 1;
  EXPECT_EQ(check_encoding<kinematics_t>(b.data(), b.size(), small),
            "kinematics_t: " + std::to_string(b.size()) + " bytes, above the limit of " +
                std::to_string(b.size() - 1));
  // The default message limit is checked before anything is read.
  const std::size_t huge_size = (std::size_t{64} << 20) + 1;
  const std::unique_ptr<std::uint8_t[]> huge(new std::uint8_t[huge_size]);  // never touched
  EXPECT_NE(check_encoding<kinematics_t>(huge.get(), huge_size).find("above the limit"),
            std::string::npos);
  EXPECT_EQ(check_encoding<kinematics_t>(b.data(), 7),
            "kinematics_t: shorter than its 8-byte fingerprint");
  EXPECT_EQ(check_encoding<hydro_t>(b.data(), b.size()), "hydro_t: wrong fingerprint");
  // Strings end in their only NUL, and are at most max_string_bytes long.
  resend_t r = hostile::sample_resend(7, 0);
  auto rb = hostile::encode(r);
  rb[8 + 8 + 4 + 2] = 0;  // a NUL inside "PF_KINEMATICS"
  EXPECT_EQ(check_encoding<resend_t>(rb.data(), rb.size()),
            "resend_t: string channel holds a NUL before its end");
  rb = hostile::encode(r);
  rb[8 + 8 + 4 + r.channel.size()] = 'x';  // its NUL replaced
  EXPECT_EQ(check_encoding<resend_t>(rb.data(), rb.size()),
            "resend_t: string channel does not end in NUL");
  r.requester = std::string(4095, 'r');  // 4096 with its NUL: the longest string accepted
  rb = hostile::encode(r);
  EXPECT_EQ(check_encoding<resend_t>(rb.data(), rb.size()), "");
  r.requester += 'r';
  rb = hostile::encode(r);
  EXPECT_EQ(check_encoding<resend_t>(rb.data(), rb.size()),
            "resend_t: string requester has length 4097 outside 1..4096");
}

TEST(Messages, DecodeCheckedReportsInsteadOfThrowing) {
  // What the generated decoder does with a length it trusts, caught and reported.
  const auto resend = hostile::resend_with_empty_length(7);
  resend_t r;
  const std::string why = transport::decode_checked(r, resend.data(), resend.size());
  EXPECT_FALSE(why.empty());
  const auto good = hostile::encode(hostile::sample_resend(7, 0));
  EXPECT_EQ(transport::decode_checked(r, good.data(), good.size()), "");
  EXPECT_EQ(r.requester, "hostile");
}

TEST(Messages, EveryHostileDatagramOfTheFuzzTestsIsRejected) {
  const std::map<std::string, std::function<std::string(const std::vector<std::uint8_t>&)>> check =
      {
          {"hello_t", [](const auto& b) { return check_encoding<hello_t>(b.data(), b.size()); }},
          {"heartbeat_t",
           [](const auto& b) { return check_encoding<heartbeat_t>(b.data(), b.size()); }},
          {"step_t", [](const auto& b) { return check_encoding<step_t>(b.data(), b.size()); }},
          {"shapes_t", [](const auto& b) { return check_encoding<shapes_t>(b.data(), b.size()); }},
          {"bonds_t", [](const auto& b) { return check_encoding<bonds_t>(b.data(), b.size()); }},
          {"kinematics_t",
           [](const auto& b) { return check_encoding<kinematics_t>(b.data(), b.size()); }},
          {"hydro_t", [](const auto& b) { return check_encoding<hydro_t>(b.data(), b.size()); }},
          {"done_t", [](const auto& b) { return check_encoding<done_t>(b.data(), b.size()); }},
          {"failure_t",
           [](const auto& b) { return check_encoding<failure_t>(b.data(), b.size()); }},
          {"resend_t", [](const auto& b) { return check_encoding<resend_t>(b.data(), b.size()); }},
      };
  std::mt19937_64 rng(2024);
  for (const auto& target : hostile::every_channel(7, 50)) {
    SCOPED_TRACE(target.channel);
    int passed = 0;
    for (int i = 0; i < 5000; ++i)
      if (check.at(target.type)(target.make(rng)).empty()) ++passed;
    EXPECT_EQ(passed, 0);
  }
}
