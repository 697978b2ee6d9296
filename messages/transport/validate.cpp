#include "transport/validate.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace porefrac::transport {
namespace {

// Walks an LCM encoding without decoding it. The first failure is kept and every later step
// is a no-op, so a walker reads like the message's definition; counts read as 0 once failed.
class Wire {
 public:
  Wire(const char* type, std::int64_t fingerprint, const void* data, std::size_t size,
       const WireLimits& limits)
      : type_(type), p_(static_cast<const std::uint8_t*>(data)), size_(size), limits_(limits) {
    if (size_ > static_cast<std::uint64_t>(limits_.max_message_bytes))
      fail(std::to_string(size_) + " bytes, above the limit of " +
           std::to_string(limits_.max_message_bytes));
    else if (size_ < 8)
      fail("shorter than its 8-byte fingerprint");
    else if (static_cast<std::int64_t>(be(8)) != fingerprint)
      fail("wrong fingerprint");
  }

  // Fixed-size fields (`bytes` of them together).
  void skip(std::size_t bytes, const char* what) {
    if (!why_.empty()) return;
    if (bytes > left())
      return fail(std::string("truncated in ") + what + " (" + std::to_string(bytes) +
                  " bytes needed, " + std::to_string(left()) + " left)");
    at_ += bytes;
  }

  // An int32 count in 0..max whose `element_bytes` per element (at least) fit in what is left.
  std::int32_t count(const char* what, std::int32_t max, std::size_t element_bytes) {
    if (!why_.empty()) return 0;
    if (left() < 4) {
      skip(4, what);
      return 0;
    }
    const auto n = static_cast<std::int32_t>(static_cast<std::uint32_t>(be(4)));
    if (n < 0 || n > max) {
      fail(std::string("count ") + what + " = " + std::to_string(n) + " outside 0.." +
           std::to_string(max));
      return 0;
    }
    const std::uint64_t needed = static_cast<std::uint64_t>(n) * element_bytes;
    if (needed > left()) {
      fail(std::string("count ") + what + " = " + std::to_string(n) + " needs " +
           std::to_string(needed) + " bytes, " + std::to_string(left()) + " left");
      return 0;
    }
    return n;
  }

  // An int32 length in 1..max_string_bytes (trailing NUL included), then that many bytes whose
  // only NUL is the last.
  void string(const char* what) {
    if (!why_.empty()) return;
    if (left() < 4) return skip(4, what);
    const auto len = static_cast<std::int32_t>(static_cast<std::uint32_t>(be(4)));
    if (len < 1 || len > limits_.max_string_bytes)
      return fail(std::string("string ") + what + " has length " + std::to_string(len) +
                  " outside 1.." + std::to_string(limits_.max_string_bytes));
    if (static_cast<std::size_t>(len) > left())
      return fail(std::string("string ") + what + " of length " + std::to_string(len) + " has " +
                  std::to_string(left()) + " bytes left");
    const auto* s = p_ + at_;
    if (s[len - 1] != 0) return fail(std::string("string ") + what + " does not end in NUL");
    if (std::memchr(s, 0, static_cast<std::size_t>(len - 1)))
      return fail(std::string("string ") + what + " holds a NUL before its end");
    at_ += static_cast<std::size_t>(len);
  }

  bool ok() const { return why_.empty(); }

  // The reason, or "" when the walk used every byte.
  std::string end() {
    if (why_.empty() && at_ != size_)
      fail(std::to_string(size_ - at_) + " bytes after the end of the message");
    return why_;
  }

 private:
  std::size_t left() const { return size_ - at_; }
  // Reads `bytes` big-endian bytes and moves past them; the caller checked that they exist.
  std::uint64_t be(std::size_t bytes) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < bytes; ++i) v = (v << 8) | p_[at_ + i];
    at_ += bytes;
    return v;
  }
  void fail(const std::string& why) {
    if (why_.empty()) why_ = std::string(type_) + ": " + why;
  }

  const char* type_;
  const std::uint8_t* p_;
  std::size_t size_;
  std::size_t at_ = 0;
  const WireLimits& limits_;
  std::string why_;
};

template <class T>
Wire wire(const void* data, std::size_t size, const WireLimits& limits) {
  return Wire(T::getTypeName(), T::getHash(), data, size, limits);
}

// Encoded sizes of the fixed-size pieces.
constexpr std::size_t kI8 = 1, kI32 = 4, kI64 = 8, kF64 = 8, kVec3 = 3 * kF64, kQuat = 4 * kF64;
constexpr std::size_t kEvent = 3 * kI32 + kF64 + kVec3 + 2 * kF64 + kI8;  // failure_event_t

template <std::size_t N>
bool all_finite(const std::vector<std::vector<double>>& rows) {
  for (const auto& r : rows) {
    if (r.size() != N) return false;
    for (double v : r)
      if (!std::isfinite(v)) return false;
  }
  return true;
}

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

std::string check_count(int n, std::size_t actual, const char* what) {
  if (n < 0) return std::string("negative count for ") + what;
  if (actual != static_cast<std::size_t>(n)) return std::string("size mismatch in ") + what;
  return "";
}

}  // namespace

template <>
std::string check_encoding<porefrac::hello_t>(const void* data, std::size_t size,
                                              const WireLimits& limits) {
  Wire w = wire<porefrac::hello_t>(data, size, limits);
  w.skip(kI64, "run_id");
  w.string("role");
  w.string("executable");
  w.string("host");
  w.skip(kI32, "pid");
  const std::int32_t n = w.count("n_effects", limits.max_effects, 4 + 1);  // length, NUL
  for (std::int32_t i = 0; i < n && w.ok(); ++i) w.string("effects");
  return w.end();
}

template <>
std::string check_encoding<porefrac::heartbeat_t>(const void* data, std::size_t size,
                                                  const WireLimits& limits) {
  Wire w = wire<porefrac::heartbeat_t>(data, size, limits);
  w.skip(kI64, "run_id");
  w.string("role");
  w.skip(kI32 + kI64 + kI8, "pid, seq, state");
  return w.end();
}

template <>
std::string check_encoding<porefrac::step_t>(const void* data, std::size_t size,
                                             const WireLimits& limits) {
  Wire w = wire<porefrac::step_t>(data, size, limits);
  w.skip(kI64 + kI64 + kF64 + kI8, "run_id, step, time, command");
  return w.end();
}

template <>
std::string check_encoding<porefrac::shapes_t>(const void* data, std::size_t size,
                                               const WireLimits& limits) {
  Wire w = wire<porefrac::shapes_t>(data, size, limits);
  w.skip(kI64, "run_id");
  const std::size_t n =
      w.count("n", limits.max_particles, kI32 + kI8 + kF64 + kI32 + kI32);  // id .. n_faces
  w.skip(n * kI32, "id");
  w.skip(n * kI8, "kind");
  w.skip(n * kF64, "radius");
  w.skip(n * kI32, "n_vertices");
  w.skip(n * kI32, "n_faces");
  const std::size_t nv = w.count("total_vertices", limits.max_vertices, kVec3);
  w.skip(nv * kVec3, "vertices");
  const std::size_t nf = w.count("face_data_size", limits.max_face_data, kI32);
  w.skip(nf * kI32, "face_data");
  w.skip(kI8 + kF64, "exchange, speed_scale");
  return w.end();
}

template <>
std::string check_encoding<porefrac::bonds_t>(const void* data, std::size_t size,
                                              const WireLimits& limits) {
  Wire w = wire<porefrac::bonds_t>(data, size, limits);
  w.skip(kI64, "run_id");
  const std::size_t n = w.count("n", limits.max_bonds, 5 * kI32 + kF64 + 2 * kVec3 + kF64 + kI8);
  w.skip(n * 5 * kI32, "id, particle_a, particle_b, face_a, face_b");
  w.skip(n * kF64, "area");
  w.skip(n * 2 * kVec3, "centre, normal");
  w.skip(n * kF64, "gap");
  w.skip(n * kI8, "intact");
  const std::size_t np = w.count("n_pieces", limits.max_channel_pieces, kI32 + 10 * kF64);
  w.skip(np * (kI32 + 10 * kF64), "piece_bond, piece_xy, piece_z");
  return w.end();
}

template <>
std::string check_encoding<porefrac::kinematics_t>(const void* data, std::size_t size,
                                                   const WireLimits& limits) {
  Wire w = wire<porefrac::kinematics_t>(data, size, limits);
  w.skip(kI64 + kI64, "run_id, step");
  const std::size_t n = w.count("n", limits.max_particles, kI32 + 3 * kVec3 + kQuat);
  w.skip(n * kI32, "id");
  w.skip(n * 3 * kVec3, "position, velocity, omega");
  w.skip(n * kQuat, "orientation");
  const std::size_t nb = w.count("n_broken", limits.max_bonds, kI32);
  w.skip(nb * kI32, "broken");
  return w.end();
}

template <>
std::string check_encoding<porefrac::hydro_t>(const void* data, std::size_t size,
                                              const WireLimits& limits) {
  Wire w = wire<porefrac::hydro_t>(data, size, limits);
  w.skip(kI64 + kI64, "run_id, step");
  const std::size_t n = w.count("n", limits.max_particles, kI32 + 2 * kVec3);
  w.skip(n * kI32, "id");
  w.skip(n * 2 * kVec3, "force, torque");
  return w.end();
}

template <>
std::string check_encoding<porefrac::done_t>(const void* data, std::size_t size,
                                             const WireLimits& limits) {
  Wire w = wire<porefrac::done_t>(data, size, limits);
  w.skip(kI64 + kI64, "run_id, step");
  w.string("role");
  w.skip(kI64 + kI8, "checksum, health");
  w.string("detail");
  w.skip(kI32 + 2 * kF64 + 5 * kI64 + kF64, "n_failures .. exchange_s");
  return w.end();
}

template <>
std::string check_encoding<porefrac::failure_t>(const void* data, std::size_t size,
                                                const WireLimits& limits) {
  Wire w = wire<porefrac::failure_t>(data, size, limits);
  w.skip(kI64 + kI64, "run_id, step");
  const std::size_t n = w.count("n", limits.max_bonds, kEvent);
  w.skip(n * kEvent, "events");
  return w.end();
}

template <>
std::string check_encoding<porefrac::resend_t>(const void* data, std::size_t size,
                                               const WireLimits& limits) {
  Wire w = wire<porefrac::resend_t>(data, size, limits);
  w.skip(kI64, "run_id");
  w.string("channel");
  w.skip(kI64, "step");
  w.string("requester");
  return w.end();
}

std::string validate(const porefrac::hello_t& m) {
  if (m.role.empty()) return "empty role";
  return check_count(m.n_effects, m.effects.size(), "effects");
}

std::string validate(const porefrac::heartbeat_t& m) {
  if (m.role.empty()) return "empty role";
  if (m.seq < 0) return "negative seq";
  if (m.state != porefrac::heartbeat_t::ALIVE && m.state != porefrac::heartbeat_t::LEAVING)
    return "unknown state";
  return "";
}

std::string validate(const porefrac::step_t& m) {
  if (!std::isfinite(m.time)) return "non-finite time";
  if (m.command < porefrac::step_t::RUN || m.command > porefrac::step_t::CHECKPOINT)
    return "unknown command";
  return "";
}

std::string validate(const porefrac::shapes_t& m) {
  for (auto r : {check_count(m.n, m.id.size(), "id"), check_count(m.n, m.kind.size(), "kind"),
                 check_count(m.n, m.radius.size(), "radius"),
                 check_count(m.n, m.n_vertices.size(), "n_vertices"),
                 check_count(m.n, m.n_faces.size(), "n_faces"),
                 check_count(m.total_vertices, m.vertices.size(), "vertices"),
                 check_count(m.face_data_size, m.face_data.size(), "face_data")})
    if (!r.empty()) return r;
  if (!all_finite(m.radius) || !all_finite<3>(m.vertices)) return "non-finite geometry";
  if (m.exchange & ~(porefrac::shapes_t::LOADS | porefrac::shapes_t::BONDS))
    return "unknown exchange flags";
  if (!std::isfinite(m.speed_scale) || m.speed_scale < 0.0) return "bad speed scale";
  long vertices = 0;
  for (int i = 0; i < m.n; ++i) {
    if (m.kind[i] == porefrac::shapes_t::SPHERE && m.radius[i] <= 0.0)
      return "non-positive sphere radius";
    if (m.radius[i] < 0.0 || m.n_vertices[i] < 0 || m.n_faces[i] < 0) return "negative size";
    vertices += m.n_vertices[i];
  }
  if (vertices != m.total_vertices) return "vertex counts do not add up";
  // Walk the faces: each is k >= 3 followed by k in-range local vertex indices.
  std::size_t at = 0;
  for (int i = 0; i < m.n; ++i)
    for (int f = 0; f < m.n_faces[i]; ++f) {
      if (at >= m.face_data.size()) return "face data too short";
      const int k = m.face_data[at++];
      if (k < 3 || at + k > m.face_data.size()) return "bad face size";
      for (int v = 0; v < k; ++v, ++at)
        if (m.face_data[at] < 0 || m.face_data[at] >= m.n_vertices[i]) return "bad face vertex";
    }
  if (at != m.face_data.size()) return "face data too long";
  return "";
}

std::string validate(const porefrac::bonds_t& m) {
  for (auto r :
       {check_count(m.n, m.id.size(), "id"), check_count(m.n, m.particle_a.size(), "particle_a"),
        check_count(m.n, m.particle_b.size(), "particle_b"),
        check_count(m.n, m.face_a.size(), "face_a"), check_count(m.n, m.face_b.size(), "face_b"),
        check_count(m.n, m.area.size(), "area"), check_count(m.n, m.centre.size(), "centre"),
        check_count(m.n, m.normal.size(), "normal"), check_count(m.n, m.gap.size(), "gap"),
        check_count(m.n, m.intact.size(), "intact"),
        check_count(m.n_pieces, m.piece_bond.size(), "piece_bond"),
        check_count(m.n_pieces, m.piece_xy.size(), "piece_xy"),
        check_count(m.n_pieces, m.piece_z.size(), "piece_z")})
    if (!r.empty()) return r;
  if (!all_finite(m.area) || !all_finite(m.gap) || !all_finite<3>(m.centre) ||
      !all_finite<3>(m.normal) || !all_finite<8>(m.piece_xy) || !all_finite<2>(m.piece_z))
    return "non-finite bond geometry";
  for (std::int8_t i : m.intact)
    if (i != 0 && i != 1) return "intact is neither 0 nor 1";
  for (int k = 0; k < m.n_pieces; ++k) {
    if (m.piece_bond[k] < 0 || m.piece_bond[k] >= m.n) return "piece_bond out of range";
    if (!(m.piece_z[k][0] <= m.piece_z[k][1])) return "piece_z is not z_low <= z_high";
  }
  return "";
}

std::string validate(const porefrac::kinematics_t& m) {
  for (auto r :
       {check_count(m.n, m.id.size(), "id"), check_count(m.n, m.position.size(), "position"),
        check_count(m.n, m.velocity.size(), "velocity"), check_count(m.n, m.omega.size(), "omega"),
        check_count(m.n, m.orientation.size(), "orientation")})
    if (!r.empty()) return r;
  if (!all_finite<3>(m.position) || !all_finite<3>(m.velocity) || !all_finite<3>(m.omega) ||
      !all_finite<4>(m.orientation))
    return "non-finite kinematics";
  return "";
}

std::string validate(const porefrac::hydro_t& m) {
  for (auto r : {check_count(m.n, m.id.size(), "id"), check_count(m.n, m.force.size(), "force"),
                 check_count(m.n, m.torque.size(), "torque")})
    if (!r.empty()) return r;
  if (!all_finite<3>(m.force) || !all_finite<3>(m.torque)) return "non-finite force or torque";
  return "";
}

std::string validate(const porefrac::done_t& m) {
  if (m.role.empty()) return "empty role";
  if (!std::isfinite(m.compute_s) || !std::isfinite(m.wait_s) || !std::isfinite(m.exchange_s))
    return "non-finite timing";
  if (m.n_failures < 0) return "negative failure count";
  return "";
}

std::string validate(const porefrac::failure_t& m) {
  if (auto r = check_count(m.n, m.events.size(), "events"); !r.empty()) return r;
  for (const auto& e : m.events) {
    if (!std::isfinite(e.time) || !std::isfinite(e.eps_n) || !std::isfinite(e.eps_t))
      return "non-finite event";
    for (double x : e.position)
      if (!std::isfinite(x)) return "non-finite event position";
  }
  return "";
}

std::string validate(const porefrac::resend_t& m) {
  if (m.channel.empty()) return "empty channel";
  return "";
}

}  // namespace porefrac::transport
