#pragma once
// Particles as the fluid sees them: shapes from SHAPES (once), motion from KINEMATICS (every
// step), both converted to lattice units.
#include <memory>
#include <vector>

#include "coverage.hpp"
#include "porefrac/kinematics_t.hpp"
#include "porefrac/shapes_t.hpp"
#include "run/units.hpp"

namespace porefrac::lbm {

class ParticleMap {
 public:
  ParticleMap() = default;
  // core_only: spheropolyhedra cover only their polyhedral core (flow channels between grains).
  ParticleMap(const porefrac::shapes_t& s, const scene::LatticeUnits& u, bool core_only);
  // Throws std::runtime_error when the message does not list the particles of SHAPES.
  void update(const porefrac::kinematics_t& k);
  const std::vector<ParticleMotion>& motion() const { return motion_; }
  // The particle whose surface moves fastest (|v| + |w| reach, cells per step), and that speed.
  struct Fastest {
    std::size_t index = 0;
    double cells_per_step = 0.0;
  };
  Fastest fastest() const;
  const std::vector<int>& ids() const { return ids_; }

 private:
  scene::LatticeUnits units_{1.0, 1.0, 1.0};
  std::vector<int> ids_;
  std::vector<std::unique_ptr<ConvexPolyhedron>> cores_;
  std::vector<ParticleMotion> motion_;
};

}  // namespace porefrac::lbm
