#include "model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "contact/features.hpp"
#include "contact/neighbor_list.hpp"

namespace porefrac::dem {
namespace {

// Default overlap tolerance, as a fraction of the smallest particle radius.
constexpr double kDefaultOverlapFraction = 0.01;

void check_inside(const SolidScene& s, const Model& m) {
  const Bodies& b = m.bodies;
  WorldShapes w;
  w.update(b);
  const auto& size = s.domain.size;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.is_sphere(i)) continue;  // checked with the scene
    const std::size_t nv = b.shapes[b.shape[i]].vertices.size();
    for (std::size_t k = 0; k < nv; ++k)
      for (int a = 0; a < 3; ++a) {
        const double p = w.vertices[w.vbegin[i] + k][a];
        if (p - b.radius[i] < 0.0 || p + b.radius[i] > size[a])
          scene_fail(s, m.keys[i], "particle does not lie inside the box [0, domain.size]");
      }
  }
}

void check_overlaps(const SolidScene& s, const Model& m) {
  const Bodies& b = m.bodies;
  double rmin = 1e300;
  for (double r : b.radius) rmin = std::min(rmin, r);
  const double tol = s.solid.max_initial_overlap >= 0.0 ? s.solid.max_initial_overlap
                                                        : kDefaultOverlapFraction * rmin;
  WorldShapes w;
  w.update(b);
  NeighborList list(0.0);
  list.build(b);
  std::vector<ContactPoint> points;
  for (const auto& [i, j] : list.pairs()) {
    points.clear();
    pair_contacts(b, w, i, j, points);
    for (const auto& c : points)
      if (c.overlap > tol) {
        std::ostringstream os;
        os << "overlaps " << m.keys[j] << " by " << c.overlap << " m (tolerance " << tol
           << " m, key solid.max_initial_overlap)";
        scene_fail(s, m.keys[i], os.str());
      }
  }
}

}  // namespace

void scene_fail(const SolidScene& s, const std::string& key, const std::string& what) {
  throw scene::SceneError(s.file + ": key '" + key + "': " + what);
}

std::unique_ptr<Model> build_model(const SolidScene& s) {
  auto m = std::make_unique<Model>();
  add_scene_bodies(s, m->bodies, m->keys);
  check_inside(s, *m);
  check_overlaps(s, *m);
  const auto& solid = s.solid;
  m->hydro.force.assign(m->bodies.size(), Vec3::Zero());
  m->hydro.torque.assign(m->bodies.size(), Vec3::Zero());
  for (const auto& build : solid.builders) m->effects.push_back(build(*m));
  m->substep = s.run.dt / solid.substeps;
  std::vector<double> k(m->bodies.size(), 0.0);
  double zeta = 0.0;
  for (const auto& e : m->effects) {
    e->add_stiffness(m->bodies, k);
    zeta = std::max(zeta, e->damping_ratio());
  }
  std::size_t where = 0;
  m->critical = spring_critical_dt(m->bodies, k, zeta, where);
  std::string stiffest =
      m->critical < kNoLimit ? "the springs on " + m->keys[where] : std::string("none");
  for (const auto& e : m->effects)
    if (const double c = e->critical_dt(m->bodies); c < m->critical) {
      m->critical = c;
      stiffest = e->name();
    }
  std::ostringstream os;
  os << "solid: " << m->bodies.size() << " particles, " << m->bonds.size() << " bonds, substep "
     << m->substep << " s (" << solid.substeps << " per coupled step), stability estimate "
     << m->critical << " s (" << stiffest << ")";
  m->log.insert(m->log.begin(), os.str());
  if (m->substep > m->critical) {
    std::ostringstream why;
    why << "substep " << m->substep << " s exceeds the stability estimate " << m->critical
        << " s of " << stiffest << "; raise solid.substeps to at least "
        << static_cast<long>(std::ceil(s.run.dt / m->critical));
    scene_fail(s, "solid.substeps", why.str());
  }
  return m;
}

}  // namespace porefrac::dem
