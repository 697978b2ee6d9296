// Collisions against the analytic linear spring-dashpot: contact time pi sqrt(m*/k_n) and
// restitution; energy over many elastic collisions; stick and slip on an incline.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "contact/linear_spring.hpp"
#include "dem_helpers.hpp"
#include "effects/body_loads.hpp"
#include "effects/particle_contact.hpp"
#include "effects/wall_contact.hpp"

using namespace porefrac::dem;

namespace {

constexpr double kPi = std::numbers::pi;

// A sphere dropped at 0.5 m/s onto the floor: (contact time, rebound speed ratio).
std::pair<double, double> wall_bounce(double restitution) {
  const double r = 0.01, k = 1e4;
  test::Sim s;
  s.b.add_sphere(0, r, 1000.0, Vec3(0.5, 0.5, r + 1e-6), Vec3(0, 0, -0.5), Vec3::Zero());
  s.effects.push_back(std::make_unique<WallContactEffect>(
      box_walls(Vec3(1, 1, 1)), LinearSpring{k, 0.0, 0.0, LinearSpring::damping_for(restitution)}));
  const double dt = 1e-3 * std::sqrt(s.b.mass[0] / k);
  double t_contact = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    s.step(dt);
    if (s.b.x[0].z() < r) t_contact += dt;
    if (s.b.x[0].z() > r + 1e-6 && s.b.v[0].z() > 0) break;
  }
  return {t_contact, s.b.v[0].z() / 0.5};
}

// Two spheres (masses differ) meet head on: (contact time, restitution, reduced mass).
std::tuple<double, double, double> pair_bounce(double restitution) {
  const double k = 2e4;
  test::Sim s;
  s.b.add_sphere(0, 0.01, 1000.0, Vec3(0.0, 0, 0), Vec3(0.3, 0, 0), Vec3::Zero());
  s.b.add_sphere(1, 0.015, 2000.0, Vec3(0.0251, 0, 0), Vec3(-0.2, 0, 0), Vec3::Zero());
  s.effects.push_back(std::make_unique<ParticleContactEffect>(
      LinearSpring{k, 0.0, 0.0, LinearSpring::damping_for(restitution)}, 1e-3));
  const double m = s.b.mass[0] * s.b.mass[1] / (s.b.mass[0] + s.b.mass[1]);
  const double dt = 1e-3 * std::sqrt(m / k);
  double t_contact = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    s.step(dt);
    const double gap = (s.b.x[1] - s.b.x[0]).norm() - 0.025;
    if (gap < 0.0) t_contact += dt;
    if (gap > 1e-5 && s.b.v[1].x() > s.b.v[0].x()) break;
  }
  return {t_contact, (s.b.v[1].x() - s.b.v[0].x()) / 0.5, m};
}

}  // namespace

TEST(DemCollision, WallContactDurationAndRestitution) {
  Bodies b;
  b.add_sphere(0, 0.01, 1000.0, Vec3::Zero(), Vec3::Zero(), Vec3::Zero());
  const double k = 1e4, e = 0.5;
  const double zeta = LinearSpring::damping_for(e);
  const auto [t_elastic, e_elastic] = wall_bounce(1.0);
  EXPECT_NEAR(t_elastic / (kPi * std::sqrt(b.mass[0] / k)), 1.0, 0.005);
  EXPECT_NEAR(e_elastic, 1.0, 0.005);
  const auto [t_damped, e_damped] = wall_bounce(e);
  std::printf(
      "wall: contact time / analytic = %.6f (e = 1), %.6f (e = 0.5); restitution %.6f, "
      "%.6f / 0.5\n",
      t_elastic / (kPi * std::sqrt(b.mass[0] / k)),
      t_damped / (kPi * std::sqrt(b.mass[0] / k) / std::sqrt(1 - zeta * zeta)), e_elastic,
      e_damped);
  // Damped half period pi / (omega sqrt(1 - zeta^2)).
  EXPECT_NEAR(t_damped / (kPi * std::sqrt(b.mass[0] / k) / std::sqrt(1 - zeta * zeta)), 1.0, 0.005);
  EXPECT_NEAR(e_damped / e, 1.0, 0.01);
}

TEST(DemCollision, TwoSpheresContactDurationAndRestitution) {
  const auto [t1, e1, m] = pair_bounce(1.0);
  EXPECT_NEAR(t1 / (kPi * std::sqrt(m / 2e4)), 1.0, 0.005);
  EXPECT_NEAR(e1, 1.0, 0.005);
  const auto [t2, e2, m2] = pair_bounce(0.7);
  const double zeta = LinearSpring::damping_for(0.7);
  std::printf(
      "pair: contact time / analytic = %.6f (e = 1), %.6f (e = 0.7); restitution %.6f, "
      "%.6f / 0.7\n",
      t1 / (kPi * std::sqrt(m / 2e4)),
      t2 / (kPi * std::sqrt(m2 / 2e4) / std::sqrt(1 - zeta * zeta)), e1, e2);
  EXPECT_NEAR(t2 / (kPi * std::sqrt(m2 / 2e4) / std::sqrt(1 - zeta * zeta)), 1.0, 0.005);
  EXPECT_NEAR(e2 / 0.7, 1.0, 0.01);
}

TEST(DemCollision, ElasticGasConservesEnergyOverManyCollisions) {
  // 27 frictionless spheres in a closed box, no gravity, no damping.
  test::Sim s;
  const double r = 0.01, k = 1e4, L = 0.12;
  int id = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < 3; ++l) {
        const Vec3 v(std::sin(1.3 * id + 0.2), std::cos(2.1 * id), std::sin(0.7 * id + 1.0));
        s.b.add_sphere(id++, r, 1000.0, Vec3(0.02 + 0.04 * i, 0.02 + 0.04 * j, 0.02 + 0.04 * l), v,
                       Vec3::Zero());
      }
  const LinearSpring law{k, 0.0, 0.0, 0.0};
  auto* wall = new WallContactEffect(box_walls(Vec3::Constant(L)), law);
  s.effects.emplace_back(wall);
  auto* contact = new ParticleContactEffect(law, 0.002);
  s.effects.emplace_back(contact);
  auto kinetic = [&] {
    double e = 0.0;
    for (std::size_t i = 0; i < s.b.size(); ++i) e += 0.5 * s.b.mass[i] * s.b.v[i].squaredNorm();
    return e;
  };
  const double e0 = kinetic();
  const double dt = 0.02 * kPi * std::sqrt(0.5 * s.b.mass[0] / k);
  long collisions = 0;
  std::size_t last_points = 0;
  for (int i = 0; i < 60000; ++i) {
    s.step(dt);
    const std::size_t p = contact->active_points();
    if (p > last_points) collisions += static_cast<long>(p - last_points);
    last_points = p;
  }
  // End when nothing touches, so the energy is all kinetic.
  for (int i = 0; i < 100000 && contact->active_points() + wall->active_points() > 0; ++i)
    s.step(dt);
  std::printf("gas: %ld contact starts, kinetic energy ratio %.8f\n", collisions, kinetic() / e0);
  EXPECT_GT(collisions, 500);
  EXPECT_NEAR(kinetic() / e0, 1.0, 2e-3) << collisions << " particle collisions";
}

namespace {
// A flat block (spheropolyhedron) resting on the floor, gravity tilted by theta about y:
// returns the mean downslope acceleration over [t0, t1] and the final downslope drift.
std::pair<double, double> incline(double theta, double mu) {
  const double g = 9.81, r = 0.002;
  test::Sim s;
  Polyhedron core = make_box(Vec3(0.04, 0.04, 0.01));
  for (auto& v : core.vertices) v += Vec3(0.5, 0.5, 0.005 + r);
  s.b.add_spheropolyhedron(0, core, r, 2500.0, Vec3::Zero(), Vec3::Zero());
  const Vec3 grav(g * std::sin(theta), 0.0, -g * std::cos(theta));
  s.effects.push_back(std::make_unique<GravityEffect>(grav));
  const double kn = 1e5;
  s.effects.push_back(std::make_unique<WallContactEffect>(
      box_walls(Vec3(1, 1, 1)), LinearSpring{kn, 0.7 * kn, mu, LinearSpring::damping_for(0.3)}));
  const double dt = 0.02 * std::sqrt(s.b.mass[0] / kn);
  const double t0 = 0.05, t1 = 0.15;
  double v0 = 0.0, x_start = 0.0;
  for (double t = 0.0; t < t1; t += dt) {
    if (t < t0 && t + dt >= t0) {
      v0 = s.b.v[0].x();
      x_start = s.b.x[0].x();
    }
    s.step(dt);
  }
  return {(s.b.v[0].x() - v0) / (t1 - t0), s.b.x[0].x() - x_start};
}
}  // namespace

TEST(DemCollision, BlockOnInclineSticksBelowAndSlidesAboveFrictionAngle) {
  const double mu = 0.4, g = 9.81;
  const double stick = std::atan(mu) * 0.8, slide = std::atan(mu) * 1.25;
  const auto [a_stick, drift] = incline(stick, mu);
  EXPECT_LT(std::abs(drift), 1e-6);  // elastic creep of the springs only
  EXPECT_LT(std::abs(a_stick), 1e-3);
  const auto [a_slide, moved] = incline(slide, mu);
  const double expected = g * (std::sin(slide) - mu * std::cos(slide));
  std::printf("incline: stick drift %.3g m, slide acceleration / analytic = %.6f\n", drift,
              a_slide / expected);
  EXPECT_NEAR(a_slide / expected, 1.0, 0.01) << a_slide << " vs " << expected;
  EXPECT_GT(moved, 0.0);
}
