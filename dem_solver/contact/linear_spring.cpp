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
  return point_force(c, v_rel, dashpot(m), dt, xi);
}

}  // namespace porefrac::dem
