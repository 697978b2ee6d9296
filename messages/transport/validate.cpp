#include "transport/validate.hpp"

#include <cmath>
#include <vector>

namespace porefrac::transport {
namespace {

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

std::string validate(const porefrac::hello_t& m) {
  if (m.role.empty()) return "empty role";
  return check_count(m.n_effects, m.effects.size(), "effects");
}

std::string validate(const porefrac::step_t& m) {
  if (!std::isfinite(m.time)) return "non-finite time";
  if (m.command < porefrac::step_t::RUN || m.command > porefrac::step_t::ABORT)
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
        check_count(m.n, m.normal.size(), "normal"), check_count(m.n, m.gap.size(), "gap")})
    if (!r.empty()) return r;
  if (!all_finite(m.area) || !all_finite(m.gap) || !all_finite<3>(m.centre) ||
      !all_finite<3>(m.normal))
    return "non-finite bond geometry";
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
  if (!std::isfinite(m.compute_s) || !std::isfinite(m.wait_s)) return "non-finite timing";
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
