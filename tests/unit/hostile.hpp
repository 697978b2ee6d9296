#pragma once
// Hostile datagrams for the fuzz tests: payloads that carry the right LCM fingerprint for their
// channel but are random, truncated, length-mutated or padded versions of plausible messages.
// Every one of them is malformed (message_test proves it for the mutations and truncations),
// so a receiver must count and drop it, never decode it into data.
//
// length_fields() finds the int32 counts and string lengths in an encoding from the message's
// own fields, independently of the transport's checks.
#include <climits>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "porefrac/bonds_t.hpp"
#include "porefrac/done_t.hpp"
#include "porefrac/failure_t.hpp"
#include "porefrac/heartbeat_t.hpp"
#include "porefrac/hello_t.hpp"
#include "porefrac/hydro_t.hpp"
#include "porefrac/kinematics_t.hpp"
#include "porefrac/resend_t.hpp"
#include "porefrac/shapes_t.hpp"
#include "porefrac/step_t.hpp"
#include "transport/channels.hpp"

namespace porefrac::hostile {

// Values written over a count or string length (each is skipped where it is the true value).
inline const std::vector<std::int32_t> kBadLengths = {
    -1, 0, INT32_MAX, 0x10000000, INT32_MIN, (1 << 20) + 1, 1 << 22, 65536};

template <class T>
std::vector<std::uint8_t> encode(const T& m) {
  std::vector<std::uint8_t> b(m.getEncodedSize());
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

inline void put_be(std::vector<std::uint8_t>& b, std::size_t at, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i, v >>= 8) b[at + i] = static_cast<std::uint8_t>(v);
}

inline std::int32_t get_i32(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | b[at + i];
  return static_cast<std::int32_t>(v);
}

// Offsets of the length fields, walked from the message's own fields.
class Fields {
 public:
  void fixed(std::size_t bytes) { pos_ += bytes; }
  void length() {
    at_.push_back(pos_);
    pos_ += 4;
  }
  void str(const std::string& s) {
    at_.push_back(pos_);
    pos_ += 4 + s.size() + 1;
  }
  std::vector<std::size_t> at_;
  std::size_t pos_ = 8;  // after the fingerprint
};

inline Fields fields(const heartbeat_t& m) {
  Fields f;
  f.fixed(8);
  f.str(m.role);
  f.fixed(4 + 8 + 1);
  return f;
}
inline Fields fields(const hello_t& m) {
  Fields f;
  f.fixed(8);
  f.str(m.role);
  f.str(m.executable);
  f.str(m.host);
  f.fixed(4);
  f.length();
  for (const auto& e : m.effects) f.str(e);
  return f;
}
inline Fields fields(const step_t&) {
  Fields f;
  f.fixed(25);
  return f;
}
inline Fields fields(const shapes_t& m) {
  Fields f;
  f.fixed(8);
  f.length();
  f.fixed(m.n * 21);
  f.length();
  f.fixed(m.total_vertices * 24);
  f.length();
  f.fixed(m.face_data_size * 4 + 9);
  return f;
}
inline Fields fields(const bonds_t& m) {
  Fields f;
  f.fixed(8);
  f.length();
  f.fixed(m.n * 85);
  f.length();
  f.fixed(m.n_pieces * 84);
  return f;
}
inline Fields fields(const kinematics_t& m) {
  Fields f;
  f.fixed(16);
  f.length();
  f.fixed(m.n * 108);
  f.length();
  f.fixed(m.n_broken * 4);
  return f;
}
inline Fields fields(const hydro_t& m) {
  Fields f;
  f.fixed(16);
  f.length();
  f.fixed(m.n * 52);
  return f;
}
inline Fields fields(const done_t& m) {
  Fields f;
  f.fixed(16);
  f.str(m.role);
  f.fixed(9);
  f.str(m.detail);
  f.fixed(4 + 16 + 40 + 8);
  return f;
}
inline Fields fields(const failure_t& m) {
  Fields f;
  f.fixed(16);
  f.length();
  f.fixed(m.n * 61);
  return f;
}
inline Fields fields(const resend_t& m) {
  Fields f;
  f.fixed(8);
  f.str(m.channel);
  f.fixed(8);
  f.str(m.requester);
  return f;
}

template <class T>
std::vector<std::size_t> length_fields(const T& m) {
  return fields(m).at_;
}
template <class T>
std::size_t walked_size(const T& m) {
  return fields(m).pos_;
}

// Plausible messages of a run: right run id, a step the run really has, every count > 0.
inline heartbeat_t sample_heartbeat(std::int64_t run_id, const std::string& role) {
  heartbeat_t h{};
  h.run_id = run_id;
  h.role = role;
  h.pid = 1;
  h.seq = 3;
  h.state = heartbeat_t::ALIVE;
  return h;
}
inline hello_t sample_hello(std::int64_t run_id) {
  hello_t h;
  h.run_id = run_id;
  h.role = "solid";
  h.executable = "hostile";
  h.host = "hostile-host";
  h.pid = 1;
  h.effects = {"gravity", "buoyancy"};
  h.n_effects = 2;
  return h;
}
inline step_t sample_step(std::int64_t run_id, std::int64_t step) {
  step_t s{};
  s.run_id = run_id;
  s.step = step;
  s.time = 1e-3 * static_cast<double>(step);
  s.command = step_t::RUN;
  return s;
}
inline shapes_t sample_shapes(std::int64_t run_id) {
  shapes_t s{};
  s.run_id = run_id;
  s.n = 2;
  s.id = {0, 1};
  s.kind = {shapes_t::SPHERE, shapes_t::SPHEROPOLYHEDRON};
  s.radius = {1e-3, 1e-4};
  s.n_vertices = {0, 4};
  s.n_faces = {0, 4};
  s.total_vertices = 4;
  s.vertices = {{0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}, {0, 0, 1e-3}};
  s.face_data = {3, 0, 2, 1, 3, 0, 1, 3, 3, 0, 3, 2, 3, 1, 2, 3};
  s.face_data_size = static_cast<std::int32_t>(s.face_data.size());
  s.exchange = shapes_t::LOADS | shapes_t::BONDS;
  s.speed_scale = 0.1;
  return s;
}
inline bonds_t sample_bonds(std::int64_t run_id) {
  bonds_t b{};
  b.run_id = run_id;
  b.n = 2;
  b.id = {0, 1};
  b.particle_a = {0, 1};
  b.particle_b = {1, 2};
  b.face_a = {0, 1};
  b.face_b = {1, 0};
  b.area = {1e-6, 2e-6};
  b.centre = {{0, 0, 0}, {1e-3, 0, 0}};
  b.normal = {{1, 0, 0}, {0, 1, 0}};
  b.gap = {0.0, 1e-6};
  b.intact = {1, 0};
  b.n_pieces = 1;
  b.piece_bond = {1};
  b.piece_xy = {{0, 0, 1e-3, 0, 1e-3, 1e-3, 0, 1e-3}};
  b.piece_z = {{0, 1e-3}};
  return b;
}
inline kinematics_t sample_kinematics(std::int64_t run_id, std::int64_t step) {
  kinematics_t k{};
  k.run_id = run_id;
  k.step = step;
  k.n = 2;
  k.id = {0, 1};
  k.position = {{1e-3, 2e-3, 3e-3}, {4e-3, 5e-3, 6e-3}};
  k.velocity = {{0.1, 0.2, 0.3}, {-0.1, -0.2, -0.3}};
  k.omega = {{0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}};
  k.orientation = {{1.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}};
  k.n_broken = 1;
  k.broken = {1};
  return k;
}
inline hydro_t sample_hydro(std::int64_t run_id, std::int64_t step) {
  hydro_t h{};
  h.run_id = run_id;
  h.step = step;
  h.n = 2;
  h.id = {0, 1};
  h.force = {{1e-4, -2e-4, 3e-4}, {0.0, 0.0, -1e-3}};
  h.torque = {{0.0, 1e-9, 0.0}, {1e-9, 0.0, 0.0}};
  return h;
}
inline failure_t sample_failure(std::int64_t run_id, std::int64_t step) {
  failure_t f{};
  f.run_id = run_id;
  f.step = step;
  f.n = 2;
  f.events.resize(2);
  for (int i = 0; i < 2; ++i) {
    auto& e = f.events[i];
    e.bond = i;
    e.particle_a = 0;
    e.particle_b = 1;
    e.time = 1e-3 * static_cast<double>(step);
    e.position[0] = e.position[1] = e.position[2] = 1e-3;
    e.eps_n = 0.01;
    e.eps_t = 0.02;
    e.mode = failure_event_t::TENSILE;
  }
  return f;
}
inline done_t sample_done(std::int64_t run_id, std::int64_t step, const std::string& role) {
  done_t d{};
  d.run_id = run_id;
  d.step = step;
  d.role = role;
  d.checksum = 12345;
  d.health = done_t::OK;
  d.detail = "hostile";
  return d;
}
inline resend_t sample_resend(std::int64_t run_id, std::int64_t step) {
  resend_t r{};
  r.run_id = run_id;
  r.channel = transport::channel::kKinematics;
  r.step = step;
  r.requester = "hostile";
  return r;
}

// The datagram of the robustness report that killed every process: a 28-byte PF_RESEND with
// the right fingerprint and run id, a channel string of length 0 and 8 more bytes.
inline std::vector<std::uint8_t> resend_with_empty_length(std::int64_t run_id) {
  std::vector<std::uint8_t> b(28, 0);
  put_be(b, 0, static_cast<std::uint64_t>(resend_t::getHash()), 8);
  put_be(b, 8, static_cast<std::uint64_t>(run_id), 8);
  return b;
}

// One hostile variant of `good` (whose length fields are `fields`): random bytes after the
// fingerprint, a truncation, one length field overwritten, or trailing bytes.
inline std::vector<std::uint8_t> mutate(std::mt19937_64& rng, std::vector<std::uint8_t> good,
                                        const std::vector<std::size_t>& fields,
                                        std::int64_t run_id) {
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  switch (pick(fields.empty() ? 3 : 4)) {
    case 0: {  // random bytes: fingerprint, a run id (right one half the time), then noise
      std::size_t len = pick(300);
      if (pick(10) == 0) len = pick(3000);
      if (16 + len == good.size()) ++len;  // never the size of a fixed-layout message
      std::vector<std::uint8_t> b(good.begin(), good.begin() + 8);
      b.resize(16 + len);
      put_be(b, 8, pick(2) ? static_cast<std::uint64_t>(run_id) : rng(), 8);
      for (std::size_t i = 16; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(rng());
      return b;
    }
    case 1:  // truncated
      good.resize(pick(good.size()));
      return good;
    case 2: {  // trailing bytes
      const std::size_t extra = 1 + pick(16);
      for (std::size_t i = 0; i < extra; ++i) good.push_back(static_cast<std::uint8_t>(rng()));
      return good;
    }
    default: {  // a count or string length set to a hostile value
      const std::size_t at = fields[pick(fields.size())];
      std::int32_t v = kBadLengths[pick(kBadLengths.size())];
      if (v == get_i32(good, at)) v = -1;
      put_be(good, at, static_cast<std::uint32_t>(v), 4);
      return good;
    }
  }
}

template <class T>
std::vector<std::uint8_t> mutate(std::mt19937_64& rng, const T& m) {
  return mutate(rng, encode(m), length_fields(m), m.run_id);
}

// Every channel of the protocol, each with a maker of hostile datagrams of its type. Steps are
// drawn from 0..max_step so that a datagram wrongly accepted would collide with real data.
struct Target {
  std::string channel;
  std::function<std::vector<std::uint8_t>(std::mt19937_64&)> make;
  const char* type;  // the channel's message type
};

inline std::vector<Target> every_channel(std::int64_t run_id, std::int64_t max_step) {
  namespace ch = transport::channel;
  auto step = [max_step](std::mt19937_64& rng) {
    return static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(max_step + 1));
  };
  std::vector<Target> t;
  for (const std::string role : {"solid", "fluid"}) {
    t.push_back({ch::hello(role),
                 [=](std::mt19937_64& rng) {
                   auto h = sample_hello(run_id);
                   h.role = role;
                   return mutate(rng, h);
                 },
                 "hello_t"});
    t.push_back(
        {ch::done(role),
         [=](std::mt19937_64& rng) { return mutate(rng, sample_done(run_id, step(rng), role)); },
         "done_t"});
  }
  for (const std::string role : {"coupler", "solid", "fluid"})
    t.push_back({ch::heartbeat(role),
                 [=](std::mt19937_64& rng) { return mutate(rng, sample_heartbeat(run_id, role)); },
                 "heartbeat_t"});
  t.push_back({ch::kShapes,
               [=](std::mt19937_64& rng) { return mutate(rng, sample_shapes(run_id)); },
               "shapes_t"});
  t.push_back({ch::kBonds, [=](std::mt19937_64& rng) { return mutate(rng, sample_bonds(run_id)); },
               "bonds_t"});
  t.push_back({ch::kStep,
               [=](std::mt19937_64& rng) { return mutate(rng, sample_step(run_id, step(rng))); },
               "step_t"});
  t.push_back({ch::kAbort,
               [=](std::mt19937_64& rng) {
                 auto s = sample_step(run_id, ch::kOnce);
                 s.command = step_t::ABORT;
                 return mutate(rng, s);
               },
               "step_t"});
  t.push_back(
      {ch::kKinematics,
       [=](std::mt19937_64& rng) { return mutate(rng, sample_kinematics(run_id, step(rng))); },
       "kinematics_t"});
  t.push_back({ch::kHydro,
               [=](std::mt19937_64& rng) { return mutate(rng, sample_hydro(run_id, step(rng))); },
               "hydro_t"});
  t.push_back({ch::kFailure,
               [=](std::mt19937_64& rng) { return mutate(rng, sample_failure(run_id, step(rng))); },
               "failure_t"});
  t.push_back({ch::kResend,
               [=](std::mt19937_64& rng) {
                 if (rng() % 8 == 0) return resend_with_empty_length(run_id);
                 return mutate(rng, sample_resend(run_id, step(rng)));
               },
               "resend_t"});
  return t;
}

}  // namespace porefrac::hostile
