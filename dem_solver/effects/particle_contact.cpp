#include "effects/particle_contact.hpp"
#include "parallel.hpp"

#include <algorithm>

#include "contact/law_registry.hpp"
#include "model.hpp"

namespace porefrac::dem {

ParticleContactEffect::ParticleContactEffect(const ContactLaw& law, double skin)
    : law_(law.clone()), list_(skin) {}

void ParticleContactEffect::rebuild(const Bodies& b) {
  const auto old_pairs = list_.pairs();
  auto old_springs = std::move(springs_);
  list_.build(b);
  const auto& pairs = list_.pairs();
  springs_.assign(pairs.size(), {});
  // Both lists are sorted: merge.
  std::size_t k = 0;
  for (std::size_t p = 0; p < pairs.size() && k < old_pairs.size(); ++p) {
    while (k < old_pairs.size() && old_pairs[k] < pairs[p]) ++k;
    if (k < old_pairs.size() && old_pairs[k] == pairs[p]) springs_[p] = std::move(old_springs[k]);
  }
}

void ParticleContactEffect::add(const Bodies& b, Loads& loads, const Substep& step) {
  world_.update(b);
  if (list_.stale(b)) rebuild(b);
  const auto& pairs = list_.pairs();
  const long np = static_cast<long>(pairs.size());
  force_.assign(pairs.size(), Vec3::Zero());
  torque_i_.assign(pairs.size(), Vec3::Zero());
  torque_j_.assign(pairs.size(), Vec3::Zero());
#pragma omp parallel for schedule(dynamic, 64) if (n_items_parallel(np))
  for (long p = 0; p < np; ++p) {
    const auto [i, j] = pairs[p];
    thread_local std::vector<ContactPoint> points;
    points.clear();
    pair_contacts(b, world_, i, j, points);
    if (points.empty() && springs_[p].empty()) continue;
    const double inv = b.inverse_mass(i) + b.inverse_mass(j);
    const double m = inv > 0.0 ? 1.0 / inv : 0.0;
    std::vector<Spring> next;
    next.reserve(points.size());
    for (const auto& c : points) {
      Vec3 xi = find_spring(springs_[p], c.key);
      const Vec3 v_rel = point_velocity(b, i, c.point) - point_velocity(b, j, c.point);
      const Vec3 f = law_->force(c, v_rel, m, step.dt, xi);
      force_[p] += f;
      torque_i_[p] += (c.point - b.x[i]).cross(f);
      torque_j_[p] -= (c.point - b.x[j]).cross(f);
      next.push_back({c.key, xi});
    }
    std::sort(next.begin(), next.end(),
              [](const Spring& a, const Spring& c) { return a.key < c.key; });
    springs_[p] = std::move(next);
  }
  for (long p = 0; p < np; ++p) {
    const auto [i, j] = pairs[p];
    loads.force[i] += force_[p];
    loads.force[j] -= force_[p];
    loads.torque[i] += torque_i_[p];
    loads.torque[j] += torque_j_[p];
  }
}

void ParticleContactEffect::add_stiffness(const Bodies& b, std::vector<double>& k) const {
  const Bodies touch = widened(b);
  WorldShapes w;
  w.update(touch);
  NeighborList list(0.0);
  list.build(touch);
  const double spring = law_->stiffness();
  std::vector<double> touching(b.size(), 0.0);
  std::vector<ContactPoint> points;
  for (const auto& [i, j] : list.pairs()) {
    points.clear();
    pair_contacts(touch, w, i, j, points);
    touching[i] += spring * static_cast<double>(points.size());
    touching[j] += spring * static_cast<double>(points.size());
  }
  for (std::size_t i = 0; i < b.size(); ++i) k[i] += std::max(spring, touching[i]);
}

std::size_t ParticleContactEffect::active_points() const {
  std::size_t n = 0;
  for (const auto& s : springs_) n += s.size();
  return n;
}

EffectBuilder read_particle_contact(const scene::TableReader& solid, const scene::RunScene&) {
  // A tenth of the smallest bounding radius: rebuilds stay rare, lists stay short.
  constexpr double kDefaultSkinFraction = 0.1;
  const scene::TableReader c = solid.table("contact");
  std::shared_ptr<const ContactLaw> law = read_contact_law(c, kParticleLawKeys);
  const double skin = c.has("skin") ? c.positive("skin") : -1.0;
  c.reject_unknown();
  return [law, skin](Model& m) {
    double bmin = 1e300;
    for (double r : m.bodies.bound) bmin = std::min(bmin, r);
    return std::make_unique<ParticleContactEffect>(*law,
                                                   skin > 0.0 ? skin : kDefaultSkinFraction * bmin);
  };
}

}  // namespace porefrac::dem
