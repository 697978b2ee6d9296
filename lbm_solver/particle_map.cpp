#include "particle_map.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace porefrac::lbm {

ParticleMap::ParticleMap(const porefrac::shapes_t& s, const scene::LatticeUnits& u, bool core_only)
    : units_(u) {
  std::size_t vertex = 0, face = 0;
  for (int i = 0; i < s.n; ++i) {
    ids_.push_back(s.id[i]);
    ParticleMotion m{};
    m.radius = u.length(s.radius[i]);
    if (s.kind[i] == porefrac::shapes_t::SPHEROPOLYHEDRON) {
      std::vector<Point> v;
      for (int j = 0; j < s.n_vertices[i]; ++j, ++vertex)
        v.push_back({u.length(s.vertices[vertex][0]), u.length(s.vertices[vertex][1]),
                     u.length(s.vertices[vertex][2])});
      std::vector<std::vector<int>> faces;
      for (int j = 0; j < s.n_faces[i]; ++j) {
        const int k = s.face_data[face++];
        faces.emplace_back(s.face_data.begin() + face, s.face_data.begin() + face + k);
        face += k;
      }
      cores_.push_back(std::make_unique<ConvexPolyhedron>(std::move(v), std::move(faces)));
      m.core = cores_.back().get();
      if (core_only) m.radius = 0.0;
    }
    motion_.push_back(m);
  }
}

void ParticleMap::update(const porefrac::kinematics_t& k) {
  if (k.n != static_cast<std::int32_t>(ids_.size()) || k.id != ids_)
    throw std::runtime_error("KINEMATICS of step " + std::to_string(k.step) +
                             " does not list the particles of SHAPES");
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    ParticleMotion& m = motion_[i];
    for (int a = 0; a < 3; ++a) {
      m.x[a] = units_.length(k.position[i][a]);
      m.v[a] = units_.velocity(k.velocity[i][a]);
      m.w[a] = k.omega[i][a] * units_.dt;
    }
    for (int a = 0; a < 4; ++a) m.q[a] = k.orientation[i][a];
  }
}

ParticleMap::Fastest ParticleMap::fastest() const {
  Fastest f;
  for (std::size_t i = 0; i < motion_.size(); ++i) {
    const ParticleMotion& m = motion_[i];
    const double s =
        std::hypot(m.v[0], m.v[1], m.v[2]) + std::hypot(m.w[0], m.w[1], m.w[2]) * m.reach();
    if (s > f.cells_per_step) f = {i, s};
  }
  return f;
}

}  // namespace porefrac::lbm
