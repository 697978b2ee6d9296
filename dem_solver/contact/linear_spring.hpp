#pragma once
// Linear spring contact law of seed eq. (11): normal spring K_n with an optional dashpot set
// by the normal restitution coefficient, tangential spring K_t with history, Coulomb cap
// |F_t| <= mu |F_n|.
#include <algorithm>
#include <cmath>

#include "contact/contact_law.hpp"
#include "contact/law_keys.hpp"

namespace porefrac::dem {

class LinearSpring final : public ContactLaw {
 public:
  LinearSpring(double kn, double kt, double mu, double zeta) : kn(kn), kt(kt), mu(mu), zeta(zeta) {}
  // Damping ratio of a linear spring-dashpot whose rebound over impact speed is e.
  static double damping_for(double restitution);
  // Reads normal_stiffness (> 0), tangential_stiffness, friction (>= 0, default 0) and
  // restitution (in (0, 1], default 1) under the names `keys` gives them.
  static std::unique_ptr<ContactLaw> read(const scene::TableReader& t, const LawKeys& keys);

  std::string name() const override { return "linear_spring"; }
  std::unique_ptr<ContactLaw> clone() const override {
    return std::make_unique<LinearSpring>(*this);
  }
  Vec3 force(const ContactPoint& c, const Vec3& v_rel, double m, double dt,
             Vec3& xi) const override;
  double stiffness() const override { return std::max(kn, kt); }
  double damping_ratio() const override { return zeta; }

  double kn;    // N/m
  double kt;    // N/m (0: frictionless)
  double mu;    // friction coefficient
  double zeta;  // damping ratio of the normal dashpot

  // force() for the dashpot coefficient of the pair, dashpot(m) = 2 zeta sqrt(m K_n): inline,
  // for loops over the points of one pair.
  double dashpot(double m) const { return 2.0 * zeta * std::sqrt(m * kn); }
  Vec3 point_force(const ContactPoint& c, const Vec3& v_rel, double dashpot, double dt,
                   Vec3& xi) const {
    const Vec3& n = c.normal;
    const double vn = v_rel.dot(n);
    // No cut-off at zero force, so the rebound matches the analytic restitution.
    const double fn = kn * c.overlap - dashpot * vn;
    Vec3 force = fn * n;
    if (kt <= 0.0) return force;
    // Keep the spring in the current tangent plane (rotate it with the contact, same length).
    const double len = xi.norm();
    xi -= xi.dot(n) * n;
    if (const double l2 = xi.norm(); l2 > 0.0) xi *= len / l2;
    xi += (v_rel - vn * n) * dt;
    Vec3 ft = -kt * xi;
    const double cap = mu * std::abs(fn);
    // Well inside the cone the square root is not needed: |ft|^2 below cap^2 (1 - 1e-12) puts
    // the rounded |ft| below cap, so the test below would fail (the same bits, one square root
    // fewer on the usual path of a sticking contact).
    if (ft.squaredNorm() <= cap * cap * (1.0 - 1e-12)) return force + ft;
    if (const double f = ft.norm(); f > cap) {
      ft *= cap / f;
      xi = -ft / kt;
    }
    return force + ft;
  }
};

}  // namespace porefrac::dem
