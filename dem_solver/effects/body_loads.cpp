#include "effects/body_loads.hpp"

#include <algorithm>
#include <cmath>

#include "model.hpp"

namespace porefrac::dem {

double effective_mass(const Bodies& b, std::size_t i) {
  const std::uint8_t fix = b.fixed[i];
  if (fix & kFixRotation) return b.mass[i];
  if (!(fix & kFixTilt) || b.is_sphere(i))
    return std::min(b.mass[i], b.inertia[i].minCoeff() / (b.bound[i] * b.bound[i]));
  // No tilt (as the integrator has it): the only rotation is about z, with in-plane lever arms.
  const Eigen::Matrix3d r = b.q[i].toRotationMatrix();
  double reach2 = 0.0;
  for (const Vec3& v : b.shapes[b.shape[i]].vertices)
    reach2 = std::max(reach2, (r * v).head<2>().squaredNorm());
  const double reach = std::sqrt(reach2) + b.radius[i];
  return std::min(b.mass[i], b.inertia_about_z(i) / (reach * reach));
}

double spring_critical_dt(const Bodies& b, const std::vector<double>& k, double zeta,
                          std::size_t& where) {
  double dt = kNoLimit;
  const double factor = 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta);
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (k[i] <= 0.0 || b.fixed[i] == kFixAll) continue;
    if (const double d = factor * std::sqrt(0.5 * effective_mass(b, i) / k[i]); d < dt) {
      dt = d;
      where = i;
    }
  }
  return dt;
}

Bodies widened(const Bodies& b) {
  Bodies w = b;
  for (std::size_t i = 0; i < w.size(); ++i) {
    w.bound[i] += kTouchSlack * w.radius[i];
    w.radius[i] *= 1.0 + kTouchSlack;
  }
  return w;
}

void GravityEffect::add(const Bodies& b, Loads& loads, const Substep&) {
  for (std::size_t i = 0; i < b.size(); ++i) loads.force[i] += b.mass[i] * g_;
}

void BuoyancyEffect::add(const Bodies& b, Loads& loads, const Substep&) {
  for (std::size_t i = 0; i < b.size(); ++i) loads.force[i] -= rho_f_ * b.volume[i] * g_;
}

void HydrodynamicEffect::add(const Bodies& b, Loads& loads, const Substep&) {
  for (std::size_t i = 0; i < b.size(); ++i) {
    loads.force[i] += hydro_.force[i];
    loads.torque[i] += hydro_.torque[i];
  }
}

void GlobalDampingEffect::add(const Bodies& b, Loads& loads, const Substep&) {
  for (std::size_t i = 0; i < b.size(); ++i) {
    loads.force[i] -= rate_ * b.mass[i] * b.v[i];
    loads.torque[i] -= rate_ * b.angular_momentum(i);
  }
}

EffectBuilder read_gravity(const scene::TableReader&, const scene::RunScene& run) {
  const Vec3 g(run.domain.gravity.data());
  return [g](Model&) { return std::make_unique<GravityEffect>(g); };
}

EffectBuilder read_buoyancy(const scene::TableReader&, const scene::RunScene& run) {
  const Vec3 g(run.domain.gravity.data());
  const double rho_f = run.fluid_properties->density;
  return [g, rho_f](Model&) { return std::make_unique<BuoyancyEffect>(g, rho_f); };
}

EffectBuilder read_hydrodynamics(const scene::TableReader&, const scene::RunScene&) {
  return [](Model& m) { return std::make_unique<HydrodynamicEffect>(m.hydro); };
}

EffectBuilder read_global_damping(const scene::TableReader& t, const scene::RunScene&) {
  const double rate = t.positive("damping");
  return [rate](Model&) { return std::make_unique<GlobalDampingEffect>(rate); };
}

}  // namespace porefrac::dem
