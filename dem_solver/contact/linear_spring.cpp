#include "contact/linear_spring.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace porefrac::dem {

double LinearSpring::damping_for(double restitution) {
  const double l = std::log(restitution);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

std::unique_ptr<ContactLaw> LinearSpring::read(const scene::TableReader& t, const LawKeys& k) {
  const double kn = t.positive(k.normal_stiffness);
  const double kt = t.number(k.tangential_stiffness, 0.0);
  if (kt < 0.0) t.fail(k.tangential_stiffness, "must be >= 0");
  const double mu = t.number(k.friction, 0.0);
  if (mu < 0.0) t.fail(k.friction, "must be >= 0");
  const double e = t.number(k.restitution, 1.0);
  if (e <= 0.0 || e > 1.0) t.fail(k.restitution, "must be in (0, 1]");
  return std::make_unique<LinearSpring>(kn, kt, mu, damping_for(e));
}

Vec3 LinearSpring::force(const ContactPoint& c, const Vec3& v_rel, double m, double dt,
                         Vec3& xi) const {
  const Vec3& n = c.normal;
  const double vn = v_rel.dot(n);
  // No cut-off at zero force, so the rebound matches the analytic restitution.
  const double fn = kn * c.overlap - 2.0 * zeta * std::sqrt(m * kn) * vn;
  Vec3 force = fn * n;
  if (kt <= 0.0) return force;
  // Keep the spring in the current tangent plane (rotate it with the contact, same length).
  const double len = xi.norm();
  xi -= xi.dot(n) * n;
  if (const double l2 = xi.norm(); l2 > 0.0) xi *= len / l2;
  xi += (v_rel - vn * n) * dt;
  Vec3 ft = -kt * xi;
  const double cap = mu * std::abs(fn);
  if (const double f = ft.norm(); f > cap) {
    ft *= cap / f;
    xi = -ft / kt;
  }
  return force + ft;
}

}  // namespace porefrac::dem
