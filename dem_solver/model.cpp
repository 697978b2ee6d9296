#include "model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bonds/weibull.hpp"
#include "contact/neighbor_list.hpp"
#include "effects/body_loads.hpp"
#include "effects/cohesion.hpp"
#include "effects/particle_contact.hpp"
#include "effects/wall_contact.hpp"

namespace porefrac::dem {
namespace {

// Default tolerances, as fractions of the smallest particle radius.
constexpr double kDefaultOverlapFraction = 0.01;
constexpr double kDefaultSkinFraction = 0.1;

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

void assign_thresholds(const SolidScene& s, Model& m) {
  const auto& spec = s.solid.bonds;
  Bonds& bonds = m.bonds;
  double shape = spec.weibull_shape;
  if (spec.heterogeneity > 0.0) {
    try {
      shape = weibull_shape_for_cv(spec.heterogeneity);
    } catch (const std::invalid_argument&) {
      scene_fail(s, "solid.bonds.heterogeneity", "no Weibull shape in [0.05, 1e4] has this h_s");
    }
  }
  std::ostringstream os;
  if (shape > 0.0) {
    const double scale =
        spec.threshold_is_mean ? spec.threshold / std::tgamma(1.0 + 1.0 / shape) : spec.threshold;
    bonds.threshold = weibull_samples(bonds.size(), scale, shape, s.run.seed);
    os << "solid: bond thresholds Weibull m = " << shape << " (h_s = " << weibull_cv(shape)
       << "), scale " << scale << ", expected mean " << weibull_mean(scale, shape);
  } else {
    bonds.threshold.assign(bonds.size(), spec.threshold);
    os << "solid: bond thresholds uniform " << spec.threshold;
  }
  double mean = 0.0, var = 0.0;
  for (double t : bonds.threshold) mean += t;
  mean /= std::max<std::size_t>(1, bonds.size());
  for (double t : bonds.threshold) var += (t - mean) * (t - mean);
  var /= std::max<std::size_t>(1, bonds.size() > 1 ? bonds.size() - 1 : 1);
  os << "; realized mean " << mean << ", coefficient of variation "
     << (mean > 0.0 ? std::sqrt(var) / mean : 0.0) << " over " << bonds.size() << " bonds";
  m.log.push_back(os.str());
}

std::vector<Wall> scene_walls(const SolidSpec& solid, const Vec3& size) {
  const std::vector<Wall> all = box_walls(size);
  const char* names[] = {"x-", "x+", "y-", "y+", "z-", "z+"};
  std::vector<Wall> out;
  for (int k = 0; k < 6; ++k)
    if (solid.walls.count(names[k])) out.push_back(all[k]);
  return out;
}

void make_effects(const SolidScene& s, Model& m) {
  const auto& solid = s.solid;
  const Vec3 g(s.domain.gravity.data());
  auto& out = m.effects;
  // Fixed order so that force sums are the same whatever order the scene lists them in.
  if (solid.effects.count("gravity")) out.push_back(std::make_unique<GravityEffect>(g));
  if (solid.effects.count("buoyancy"))
    out.push_back(std::make_unique<BuoyancyEffect>(g, s.fluid_properties->density));
  if (solid.effects.count("hydrodynamics"))
    out.push_back(std::make_unique<HydrodynamicEffect>(m.hydro));
  if (solid.effects.count("global_damping"))
    out.push_back(std::make_unique<GlobalDampingEffect>(solid.damping));
  if (solid.effects.count("wall_contact")) {
    const ContactLaw law{solid.wall_stiffness, solid.wall_tangential_stiffness, solid.wall_friction,
                         ContactLaw::damping_ratio(solid.restitution)};
    out.push_back(
        std::make_unique<WallContactEffect>(scene_walls(solid, Vec3(s.domain.size.data())), law));
  }
  if (solid.effects.count("particle_contact")) {
    const auto& c = solid.contact;
    const ContactLaw law{c.normal_stiffness, c.tangential_stiffness, c.friction,
                         ContactLaw::damping_ratio(c.restitution)};
    double bmin = 1e300;
    for (double r : m.bodies.bound) bmin = std::min(bmin, r);
    const double skin = c.skin > 0.0 ? c.skin : kDefaultSkinFraction * bmin;
    out.push_back(std::make_unique<ParticleContactEffect>(law, skin));
  }
  if (solid.effects.count("cohesion"))
    out.push_back(std::make_unique<CohesionEffect>(
        m.bonds, BondMaterial{solid.bonds.normal_modulus, solid.bonds.tangential_modulus}));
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
  if (solid.effects.count("cohesion")) {
    m->bonds = find_bonds(m->bodies, solid.bonds.max_gap);
    assign_thresholds(s, *m);
  }
  m->hydro.force.assign(m->bodies.size(), Vec3::Zero());
  m->hydro.torque.assign(m->bodies.size(), Vec3::Zero());
  make_effects(s, *m);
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
