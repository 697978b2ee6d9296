// Partially saturated media: permeability of a uniform solid fraction against the value the
// PSM formulation predicts, and the drag of a fixed sphere in a periodic array.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flow_helpers.hpp"

using namespace porefrac::lbm;
using namespace porefrac::lbm::test;

// A periodic box filled with static solid fraction gamma, driven by a body force a (force
// density F = rho a). In steady uniform flow with pre-collision momentum m, one update gives
//   m' = m + (1 - B) Delta_fluid + B sum_i Omega^s_i e_i,
// where the fluid collision conserves momentum except for the Guo source, so the (1 - B)
// part adds (1 - B) F, and sum_i Omega^s_i e_i = -2 m for a solid at rest. Steady m' = m gives
// m = (1 - B) F / (2B); the physical velocity u = (m + F/2) / rho = a / (2B). Darcy's law
// u = (k / nu) a then gives the PSM permeability k = nu / (2 B(gamma, tau)) (lattice units).
TEST(Porous, UniformSolidFractionPermeabilityMatchesPsmPrediction) {
  for (Collision c : {Collision{Bgk{}}, Collision{Trt{}}})
    for (double tau : {0.6, 1.0})
      for (double gamma : {0.1, 0.4, 0.9}) {
        ModelSetup s = lattice_setup(4, 4, 4, tau);
        s.update.collision = c;
        for (int a = 0; a < 3; ++a) periodic(s, a);
        s.update.accel[0] = 1e-6;
        s.static_solids.emplace_back([](const double*) { return -10.0; }, gamma);
        auto m = make_model(s);
        const FluidFields f = run_to_steady(*m, s, 20000, 1e-13, 100);
        const double b = psm_weight(gamma, tau), nu = (tau - 0.5) / 3.0;
        const double k_measured = nu * u_at(f, s, 1, 2, 3, 0) / s.update.accel[0];
        EXPECT_NEAR(k_measured / (nu / (2.0 * b)), 1.0, 1e-9)
            << "gamma " << gamma << " tau " << tau;
      }
}

// Stokes flow through a simple cubic array of fixed spheres of radius a (cells) in a periodic
// box of n cells. Reference: Zick & Homsy (1982), J. Fluid Mech. 115, 13-26, table 2, and
// Hasimoto's (1959) series, which agrees with it to 0.1 % at these concentrations:
// F = 6 pi mu a U K, K = 1 / (1 - 1.7601 c^(1/3) + c - 1.5593 c^2), c the solid volume
// fraction, U the superficial velocity. Returns F / F_reference.
double array_drag_ratio(int n, double a) {
  const double tau = 1.0, nu = (tau - 0.5) / 3.0, centre = n / 2.0;
  ModelSetup s = lattice_setup(n, n, n, tau);
  for (int ax = 0; ax < 3; ++ax) periodic(s, ax);
  s.update.accel[0] = 2e-6;
  s.sampling_depth = 3;
  auto m = make_model(s);
  m->set_particles({ParticleMotion{{centre, centre, centre}, {0, 0, 0}, {0, 0, 0}, a}});
  const FluidFields f = run_to_steady(*m, s, 20000, 1e-6, 200, 1);
  std::vector<LinkLoad> loads;
  m->apply_boundaries();
  m->advance(1, loads);
  double u_sum = 0.0;
  for (std::size_t c = 0; c < f.velocity.size() / 3; ++c) u_sum += f.velocity[3 * c];
  const double superficial = u_sum / (n * n * n);
  const double conc = 4.0 / 3.0 * std::numbers::pi * a * a * a / (n * n * n);
  const double k = 1.0 / (1.0 - 1.7601 * std::cbrt(conc) + conc - 1.5593 * conc * conc);
  EXPECT_GT(loads[0].force[0], 0.0);  // dragged along the flow
  return loads[0].force[0] / (6.0 * std::numbers::pi * nu * a * superficial * k);
}

// The partially saturated boundary acts slightly inside the nominal surface, so coarse spheres
// feel a little less drag; the error shrinks with resolution.
TEST(Porous, FixedSphereInPeriodicArrayFeelsZickHomsyDrag) {
  EXPECT_NEAR(array_drag_ratio(24, 4.5), 1.0, 0.07);  // c = 0.028, measured 0.944
}

TEST(Porous, LongFixedSphereDragAtFinerResolution) {
  EXPECT_NEAR(array_drag_ratio(32, 6.0), 1.0, 0.05);  // same c, finer sphere
}
