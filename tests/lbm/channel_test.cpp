// Channel flows against analytic solutions: plane Poiseuille (body force and pressure driven),
// free-slip wall, velocity inlet, square duct (series solution), precision and threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "flow_helpers.hpp"

using namespace porefrac::lbm;
using namespace porefrac::lbm::test;

namespace {

// Plane Poiseuille between no-slip walls at y = 0 and y = H (half-way bounce-back), driven by
// a body force; periodic in x and z. Returns the relative L2 error of the profile.
double poiseuille_error(int h, Collision c, bool single = false, double tau = 0.8) {
  const double nu = (tau - 0.5) / 3.0, umax = 0.02;
  ModelSetup s = driven_channel(4, h, 4, tau, c, umax, h);
  s.single_precision = single;
  auto m = make_model(s);
  const FluidFields f = run_to_steady(*m, s, 200000, single ? 1e-6 : 1e-11);
  double num = 0.0, den = 0.0;
  for (int j = 0; j < h; ++j) {
    const double y = j + 0.5;
    const double exact = s.update.accel[0] / (2.0 * nu) * y * (h - y);
    const double e = u_at(f, s, 1, j, 1, 0) - exact;
    num += e * e;
    den += exact * exact;
  }
  return std::sqrt(num / den);
}

}  // namespace

TEST(Channel, BodyForcePoiseuilleConvergesAtSecondOrderWithBgk) {
  const std::vector<double> h{8, 12, 16, 24};
  std::vector<double> err;
  for (double n : h) err.push_back(poiseuille_error(static_cast<int>(n), Bgk{}));
  const double order = convergence_order(h, err);
  EXPECT_NEAR(order, 2.0, 0.15) << "errors " << err[0] << " " << err[3];
  EXPECT_LT(err.back(), 2e-3);
}

TEST(Channel, TrtWithMagicThreeSixteenthsIsExactForPoiseuille) {
  // With Lambda = 3/16 half-way bounce-back sits exactly at the wall for any tau.
  for (double tau : {0.6, 1.2}) EXPECT_LT(poiseuille_error(8, Trt{}, false, tau), 1e-8);
}

TEST(Channel, SinglePrecisionStaysCloseToDouble) {
  const double d = poiseuille_error(12, Bgk{}), f = poiseuille_error(12, Bgk{}, true);
  EXPECT_NEAR(f, d, 2e-4);
}

TEST(Channel, PressureDrivenPoiseuilleConvergesAtSecondOrder) {
  const std::vector<double> h{8, 12, 16};
  std::vector<double> err;
  for (double hd : h) {
    const int n = static_cast<int>(hd);
    // Pressure is held at the ghost-cell centres, so the driven length is nx + 1.
    const double tau = 0.8, nu = (tau - 0.5) / 3.0, umax = 1e-3, length = 2 * n + 1;
    ModelSetup s = lattice_setup(2 * n, n, 2, tau);
    s.update.collision = Trt{1.0 / 4.0};  // not the exact magic value
    periodic(s, 2);
    const double gradient = 8.0 * nu * umax / (n * n);  // -dp/dx, lattice
    s.boundaries.faces[0] = Pressure{1.0 + 3.0 * gradient * length};
    s.boundaries.faces[1] = Pressure{};
    auto m = make_model(s);
    const FluidFields f = run_to_steady(*m, s, 200000, 1e-11);
    double num = 0.0, den = 0.0;
    // Mid-channel section.
    for (int j = 0; j < n; ++j) {
      const double y = j + 0.5, exact = gradient / (2.0 * nu) * y * (n - y);
      const double e = u_at(f, s, n, j, 0, 0) - exact;
      num += e * e;
      den += exact * exact;
    }
    err.push_back(std::sqrt(num / den));
  }
  EXPECT_NEAR(convergence_order(h, err), 2.0, 0.3) << err[0] << " " << err[2];
  EXPECT_LT(err.back(), 2e-3);
}

TEST(Channel, FreeSlipWallGivesHalfChannelProfile) {
  const int h = 16;
  const double tau = 0.8, nu = (tau - 0.5) / 3.0;
  ModelSetup s = lattice_setup(2, h, 2, tau);
  s.update.collision = Trt{};
  periodic(s, 0);
  periodic(s, 2);
  s.boundaries.faces[3] = FreeSlip{};  // y = H: free slip; y = 0: no slip
  s.update.accel[0] = 1e-5;
  auto m = make_model(s);
  const FluidFields f = run_to_steady(*m, s, 200000, 1e-11);
  for (int j = 0; j < h; ++j) {
    const double y = j + 0.5, exact = s.update.accel[0] / nu * (h * y - 0.5 * y * y);
    EXPECT_NEAR(u_at(f, s, 0, j, 0, 0), exact, 1e-6 * exact + 1e-12) << "y = " << y;
  }
}

TEST(Channel, VelocityInletFluxLeavesThroughPressureOutlet) {
  const int h = 12, l = 36;
  ModelSetup s = lattice_setup(l, h, 2, 0.8);
  periodic(s, 2);
  s.boundaries.faces[0] = Velocity{{0.01, 0.0, 0.0}};
  s.boundaries.faces[1] = Pressure{};
  auto m = make_model(s);
  const FluidFields f = run_to_steady(*m, s, 100000, 1e-10);
  // Mass flux sum rho u through the first and the last cross-section.
  auto flux = [&](int i) {
    double q = 0.0;
    for (int j = 0; j < h; ++j) q += (1.0 + 3.0 * f.pressure[i + l * j]) * u_at(f, s, i, j, 0, 0);
    return q;
  };
  EXPECT_NEAR(flux(l - 1), flux(0), 1e-6 * flux(0));
  // The inlet imposes 0.01 on the face; the no-slip corners take a little of it.
  EXPECT_NEAR(flux(0) / (0.01 * h), 1.0, 0.03);
}

TEST(Channel, SquareDuctFlowRateMatchesSeriesSolution) {
  // White, Viscous Fluid Flow, eq. 3-48: duct -a<y<a, -b<z<b under gradient G,
  // Q = 4 b a^3 G / (3 mu) [1 - 192 a / (pi^5 b) sum_{i odd} tanh(i pi b / 2a) / i^5].
  const int n = 20;
  const double tau = 0.8, nu = (tau - 0.5) / 3.0, a = n / 2.0;
  ModelSetup s = lattice_setup(2, n, n, tau);
  periodic(s, 0);
  s.update.accel[0] = 1e-6;
  auto m = make_model(s);
  const FluidFields f = run_to_steady(*m, s, 200000, 1e-10);
  double q = 0.0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) q += u_at(f, s, 0, j, k, 0);
  double series = 0.0;
  for (int i = 1; i < 200; i += 2) series += std::tanh(i * std::numbers::pi / 2.0) / std::pow(i, 5);
  const double exact = 4.0 * a * a * a * a * s.update.accel[0] / (3.0 * nu) *
                       (1.0 - 192.0 / std::pow(std::numbers::pi, 5) * series);
  EXPECT_NEAR(q / exact, 1.0, 0.01);
}

TEST(Channel, OneAndTwoThreadsGiveIdenticalFields) {
  std::vector<FluidFields> results;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    ModelSetup s = lattice_setup(8, 10, 6, 0.7);
    periodic(s, 0);
    s.update.accel[0] = 1e-5;
    std::vector<ParticleMotion> p{
        ParticleMotion{{4.0, 5.0, 3.0}, {0.001, 0, 0}, {0, 0, 0.01}, 2.2}};
    auto m = make_model(s);
    m->set_particles(p);
    std::vector<LinkLoad> loads;
    for (int n = 0; n < 300; ++n) {
      m->apply_boundaries();
      m->advance(1, loads);
    }
    m->apply_boundaries();
    results.push_back(m->fields(whole(s)));
  }
  EXPECT_EQ(results[0].velocity, results[1].velocity);
  EXPECT_EQ(results[0].pressure, results[1].pressure);
}
