// Rigid-body integration: free fall, torque-free tumbling and the symmetric top.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "dem_helpers.hpp"
#include "effects/body_loads.hpp"

using namespace porefrac::dem;

TEST(DemIntegrator, FreeFallVelocityExactPositionFirstOrder) {
  test::Sim s;
  s.b.add_sphere(0, 0.01, 1000.0, Vec3(0, 0, 1), Vec3::Zero(), Vec3::Zero());
  s.effects.push_back(std::make_unique<GravityEffect>(Vec3(0, 0, -9.81)));
  const double dt = 1e-3;
  const int n = 500;
  for (int i = 0; i < n; ++i) s.step(dt);
  const double t = n * dt;
  EXPECT_NEAR(s.b.v[0].z(), -9.81 * t, 1e-12);
  // Leapfrog with v at half steps: x_n = x0 - g dt^2 n(n+1)/2, an offset of g t dt / 2.
  EXPECT_NEAR(s.b.x[0].z(), 1.0 - 0.5 * 9.81 * t * t, 0.5 * 9.81 * t * dt * 1.001);
}

TEST(DemIntegrator, FixedAxisKeepsItsVelocity) {
  test::Sim s;
  s.b.add_sphere(0, 0.01, 1000.0, Vec3(0, 0, 1), Vec3(0.5, 0, 0), Vec3::Zero());
  s.b.fixed[0] = kFixX | kFixZ;
  s.effects.push_back(std::make_unique<GravityEffect>(Vec3(1, 2, -9.81)));
  for (int i = 0; i < 100; ++i) s.step(1e-3);
  EXPECT_DOUBLE_EQ(s.b.v[0].x(), 0.5);
  EXPECT_DOUBLE_EQ(s.b.v[0].z(), 0.0);
  EXPECT_NEAR(s.b.v[0].y(), 0.2, 1e-12);
}

namespace {
Bodies tumbling_box(const Vec3& size, const Vec3& omega) {
  Bodies b;
  Polyhedron p = make_box(size);
  b.add_spheropolyhedron(0, p, 0.0, 1000.0, Vec3::Zero(), omega);
  return b;
}
}  // namespace

TEST(DemIntegrator, TumblingBodyConservesAngularMomentum) {
  // Three distinct moments, spin near the unstable middle axis: strongly tumbling.
  test::Sim s;
  s.b = tumbling_box(Vec3(0.1, 0.2, 0.4), Vec3(0.3, 5.0, 0.2));
  const Vec3 L0 = s.b.angular_momentum(0);
  for (int i = 0; i < 20000; ++i) s.step(1e-3);
  std::printf("tumbling: relative angular momentum drift %.3g over 20000 steps\n",
              (s.b.angular_momentum(0) - L0).norm() / L0.norm());
  EXPECT_LT((s.b.angular_momentum(0) - L0).norm() / L0.norm(), 1e-10);
}

TEST(DemIntegrator, SymmetricTopPrecessesAtAnalyticRate) {
  // I1 = I2 != I3: the symmetry axis precesses about L at |L| / I1.
  test::Sim s;
  s.b = tumbling_box(Vec3(0.1, 0.1, 0.3), Vec3::Zero());
  const Vec3 inertia = s.b.inertia[0];
  // Principal axes: which one is the symmetry axis (the distinct moment)?
  int sym = 0;
  for (int a = 0; a < 3; ++a)
    if (std::abs(inertia[a] - inertia[(a + 1) % 3]) > 1e-9 * inertia[a] &&
        std::abs(inertia[a] - inertia[(a + 2) % 3]) > 1e-9 * inertia[a])
      sym = a;
  const double i1 = inertia[(sym + 1) % 3];
  Vec3 wb = Vec3::Zero();
  wb[sym] = 4.0;
  wb[(sym + 1) % 3] = 1.5;
  s.b.omega[0] = s.b.q[0] * wb;
  const Vec3 L = s.b.angular_momentum(0);
  const Vec3 l = L.normalized();
  const Vec3 e1 = l.unitOrthogonal(), e2 = l.cross(e1);
  const double dt = 2e-4;
  const int n = 20000;
  double angle = 0.0, last = 0.0;
  for (int i = 0; i <= n; ++i) {
    const Vec3 axis = s.b.q[0] * Vec3::Unit(sym);
    const double a = std::atan2(axis.dot(e2), axis.dot(e1));
    if (i > 0) angle += std::remainder(a - last, 2.0 * std::numbers::pi);
    last = a;
    if (i < n) s.step(dt);
  }
  const double rate = angle / (n * dt), expected = L.norm() / i1;
  std::printf("top: precession rate / analytic - 1 = %.3g\n", rate / expected - 1.0);
  EXPECT_NEAR(rate / expected, 1.0, 1e-4) << "rate " << rate << " expected " << expected;
}

// The seed's pseudo-2D grains: a planar body keeps z and spins about z only, at the rate the
// z torque and the moment about z give, whatever the torque's x and y parts.
TEST(DemIntegrator, PlanarBodySpinsAboutZOnly) {
  Bodies b = tumbling_box(Vec3(0.1, 0.2, 0.4), Vec3(0.5, -0.3, 1.0));
  b.fixed[0] = kFixZ | kFixTilt;
  b.v[0] = Vec3(0.0, 0.0, 0.0);
  const Vec3 x0 = b.x[0];
  const Eigen::Matrix3d r0 = b.q[0].toRotationMatrix();
  double izz = 0.0;
  for (int k = 0; k < 3; ++k) izz += b.inertia[0][k] * r0(2, k) * r0(2, k);
  Loads loads;
  const double dt = 1e-3, tz = 0.02;
  for (int n = 0; n < 1000; ++n) {
    loads.reset(1);
    loads.force[0] = Vec3(1.0, 2.0, 3.0);
    loads.torque[0] = Vec3(0.7, -0.4, tz);
    integrate(b, loads, dt);
  }
  EXPECT_EQ(b.omega[0].x(), 0.0);
  EXPECT_EQ(b.omega[0].y(), 0.0);
  EXPECT_NEAR(b.omega[0].z(), 1.0 + tz / izz * 1000 * dt, 1e-9 * std::abs(b.omega[0].z()));
  EXPECT_EQ(b.x[0].z(), x0.z());
  // The body's z axis stays the world's: rotation about z only.
  const Eigen::Matrix3d r = b.q[0].toRotationMatrix();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r(2, k), r0(2, k), 1e-12);
  EXPECT_GT(b.x[0].x(), x0.x());
}

namespace {
// The hydrofracturing sample's thinnest grain (element 66 of launch/scenes/hydrofrac.toml):
// a core 0.37 mm^2 in the plane, 4.8 mm thick, dilated by 1.2 mm, moving in the plane.
Bodies sliver_grain() {
  Bodies b;
  Polyhedron core =
      make_prism({Vec2(0.0, 0.0), Vec2(1.7e-3, 0.0), Vec2(0.4e-3, 0.44e-3)}, 0.0, 4.8e-3);
  core.finish();
  b.add_spheropolyhedron(0, core, 1.2e-3, 5000.0, Vec3::Zero(), Vec3::Zero());
  b.fixed[0] = kFixZ | kFixTilt;
  return b;
}

// Angle about z of body 0 from its start, for spins of less than half a turn.
double turned(const Bodies& b, const Quat& q0) {
  const Quat d = b.q[0] * q0.conjugate();
  return 2.0 * std::atan2(d.z(), d.w());
}
}  // namespace

// A planar grain turns only about z, so the interactions see I_zz over its in-plane reach
// squared: for the sliver, about twice the mass that I_min over the 3-D bounding radius gives.
TEST(DemIntegrator, PlanarGrainsEffectiveMassIsItsSpinAboutZ) {
  Bodies b = sliver_grain();
  const double planar = effective_mass(b, 0);
  const Eigen::Matrix3d r = b.q[0].toRotationMatrix();
  double izz = 0.0, reach = 0.0;
  for (int k = 0; k < 3; ++k) izz += b.inertia[0][k] * r(2, k) * r(2, k);
  for (const Vec3& v : b.shapes[0].vertices) reach = std::max(reach, (r * v).head<2>().norm());
  reach += b.radius[0];
  EXPECT_NEAR(planar, izz / (reach * reach), 1e-12 * planar);
  b.fixed[0] = 0;
  const double free = effective_mass(b, 0);
  std::printf("sliver: planar effective mass / free = %.3g\n", planar / free);
  EXPECT_GT(planar, 1.5 * free);
  b.fixed[0] = kFixRotation;
  EXPECT_EQ(effective_mass(b, 0), b.mass[0]);
}

// The planar estimate is not optimistic: a spring k at the in-plane reach, the stiffest lever
// a contact on the grain can have, turns it with omega^2 = k / m_eff, whose leapfrog limit
// 2 / omega is sqrt(2) x spring_critical_dt (which halves the mass for two moving bodies).
// Just below that limit the spin stays bounded, just above it grows.
TEST(DemIntegrator, PlanarGrainsRotationalLimitIsTheEstimates) {
  const double k = 2.1e5;
  auto amplitude = [k](double dt) {
    Bodies b = sliver_grain();
    const double stiffness =
        k * b.inertia_about_z(0) / effective_mass(b, 0);  // torque per radian: omega^2 = k / m_eff
    const Quat q0 = b.q[0];
    b.omega[0] = Vec3(0.0, 0.0, 1.0);
    Loads loads;
    double most = 0.0;
    for (int n = 0; n < 4000; ++n) {
      loads.reset(1);
      loads.torque[0] = Vec3(0.0, 0.0, -stiffness * turned(b, q0));
      integrate(b, loads, dt);
      most = std::max(most, std::abs(turned(b, q0)));
    }
    return most;
  };
  Bodies b = sliver_grain();
  std::size_t where = 0;
  const double estimate = spring_critical_dt(b, {k}, 0.0, where);
  const double limit = std::sqrt(2.0) * estimate;
  const double below = amplitude(0.98 * limit), above = amplitude(1.02 * limit);
  std::printf(
      "planar sliver: estimate %.3g s, spin amplitude at 0.98 / 1.02 x its limit: %.3g / "
      "%.3g rad\n",
      estimate, below, above);
  EXPECT_LT(below, 1e-3);
  EXPECT_GT(above, 100.0 * below);
}
