// Flow in the open channel (a broken bond) between two fixed polyhedral grains imprinted by the
// partially saturated method, against the plane Poiseuille (cubic-law) flux per unit depth
// q = g w^3 / (12 nu) of a slot of width w driven by the acceleration g (lattice units);
// checks/channel_flux.hpp runs the channel and says what the flux sums.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "boundary.hpp"
#include "channel_flux.hpp"
#include "collide_stream.hpp"
#include "coverage.hpp"
#include "fields.hpp"

using namespace porefrac::lbm;

namespace {

using ChannelFlow = porefrac::checks::ChannelFlux;

ChannelFlow channel_flow(Collision c, double tau, double y0, double w, int depth = 2) {
  return porefrac::checks::open_channel_flux(c, tau, y0, w, depth);
}

}  // namespace

// Faces on cell faces: cells are fully fluid or fully solid (gamma exactly 0 or 1 for any
// sampling depth, no sample point lies on a face), and a fully solid PSM cell at rest returns
// every population reversed, which in a steady flow is half-way bounce-back at the face. The
// flux then differs from the cubic law only by the bounce-back slip and the midpoint sum of the
// parabola: relative error (8 Lambda - 1) / w^2 with Lambda = (tau - 1/2)^2 for BGK and 3/16
// for this TRT, i.e. -0.28 / w^2 (BGK, tau 0.8) and +0.5 / w^2 (TRT), below 1.4 % at w >= 6.
TEST(OpenChannel, CellAlignedGrainsCarryTheCubicLawFlux) {
  struct Case {
    Collision c;
    double tau, lambda;
    const char* name;
  };
  for (const Case& k :
       {Case{Bgk{}, 0.8, 0.09, "BGK"}, Case{Trt{3.0 / 16.0}, 0.55, 3.0 / 16.0, "TRT"}})
    for (int w : {6, 8, 12}) {
      const ChannelFlow r = channel_flow(k.c, k.tau, 2.0, w);
      const double err = r.q / r.q_exact - 1.0;
      std::printf("%s tau %.2f w %2d: q / q_cubic - 1 = %+.5f (predicted %+.5f)\n", k.name, k.tau,
                  w, err, (8.0 * k.lambda - 1.0) / (w * w));
      EXPECT_NEAR(r.q, r.q_unweighted, 1e-12 * r.q);  // no partial cells
      EXPECT_LT(std::abs(err), 0.03) << k.name << " w " << w;
      EXPECT_NEAR(err, (8.0 * k.lambda - 1.0) / (w * w), 1e-6) << k.name << " w " << w;
    }
}

// Faces off the cell faces, at y = 2.3 and 2.3 + w (w = 6): cells 2 and 8 are partly covered
// (gamma 0.3 and 0.7, exact for these upright prism cores). The cells fully covered (j <= 1, j >=
// 9) are exact walls at y = 2 and y = 9 with TRT 3/16, and the partial cells only add drag, so the
// flux lies between that of the 5 open cells and that of the 7 cells not fully covered: w - 1 <=
// w_eff <= w + 1, up to the midpoint-sum excess (1 + 0.5 / w^2)^(1/3) - 1 < 0.4 %. How solid a
// partial cell is for the flow is its drag relative to viscosity, not B alone: a uniform solid
// fraction gamma has the PSM permeability k = nu / (2 B) (porous_test.cpp), i.e. k = ((1 - gamma) +
// (tau - 1/2)) / (6 gamma), which grows with tau. Although B itself is smaller at small tau, the
// partial cells are less permeable there, so w_eff at the seed's tau = 0.55 (nu = 2e-3 m^2/s, dx =
// 4e-4 m, dt = 1.33e-6 s) is smaller than at tau = 0.8.
TEST(OpenChannel, EffectiveWidthOfOffsetGrains) {
  const double w = 6.0, y0 = 2.3;
  double w_eff[2];
  const double taus[2] = {0.55, 0.8};
  for (int t = 0; t < 2; ++t) {
    const ChannelFlow r = channel_flow(Trt{3.0 / 16.0}, taus[t], y0, w);
    w_eff[t] = r.w_eff();
    std::printf(
        "offset faces, TRT tau %.2f, w = %.0f: w_eff = %.4f (q / q_cubic = %.4f; unweighted sum "
        "of u over gamma < 1 cells gives w_eff %.4f)\n",
        taus[t], w, w_eff[t], r.q / r.q_exact, std::cbrt(12.0 * r.nu * r.q_unweighted / r.g));
    EXPECT_GT(w_eff[t], (w - 1.0) * 0.995) << "tau " << taus[t];
    EXPECT_LT(w_eff[t], (w + 1.0) * 1.004) << "tau " << taus[t];
  }
  EXPECT_LT(w_eff[0], w_eff[1]);
  // The seed's BGK at tau = 0.55 (what launch/scenes/hydrofrac.toml runs): its walls are not
  // half-way, so only the looser bound of the cells not fully covered holds.
  const ChannelFlow bgk = channel_flow(Bgk{}, 0.55, y0, w);
  std::printf("offset faces, BGK tau 0.55, w = %.0f: w_eff = %.4f (q / q_cubic = %.4f)\n", w,
              bgk.w_eff(), bgk.q / bgk.q_exact);
  EXPECT_GT(bgk.w_eff(), (w - 1.0) * 0.995);
  EXPECT_LT(bgk.w_eff(), (w + 1.0) * 1.004);
}

// The grains are bare upright prisms, whose cells get their exact volume fraction (the cut
// cells 2 and 8 hold 0.3 and 0.7 of solid), whatever the sampling depth; so the flow does not
// depend on it either.
TEST(OpenChannel, UprightPrismCoresHaveExactFractionsAtAnyDepth) {
  const double w = 6.0, y0 = 2.3, tau = 0.55;
  double w_eff[5];
  for (int d = 1; d <= 4; ++d) {
    const ChannelFlow r = channel_flow(Trt{3.0 / 16.0}, tau, y0, w, d);
    w_eff[d] = r.w_eff();
    std::printf("offset faces, TRT tau %.2f, sampling depth %d: gamma %.4f, %.4f, w_eff = %.4f\n",
                tau, d, r.gamma_lo, r.gamma_hi, w_eff[d]);
    EXPECT_NEAR(r.gamma_lo, 0.3, 1e-12) << "depth " << d;
    EXPECT_NEAR(r.gamma_hi, 0.7, 1e-12) << "depth " << d;
    EXPECT_EQ(w_eff[d], w_eff[1]) << "depth " << d;
  }
}

// The flux accounting of channel_flow, checked on the populations themselves: with y periodic
// too (grains filling the rest) no population is bounced back by a wall, so the mass crossing
// the plane between x columns in one step is the x-momentum of the post-collision populations
// of one column, summed over all its cells (fully solid ones included). Over two steps (fully
// covered cells flip their momentum every step) it equals sum_j (1 - B_j) rho_j u_x(j).
TEST(OpenChannel, WeightedCellVelocitySumIsThePopulationFluxAcrossAPlane) {
  const double tau = 0.8, y0 = 2.3, w = 6.0, nu = (tau - 0.5) / 3.0;
  const int nx = 2, ny = 11, nz = 1;
  Grid<double> g(nx, ny, nz);
  BoundarySetup b;
  for (auto& face : b.faces) face = Periodic{};
  const Boundaries faces(g, b);
  const ConvexPolyhedron core = box_polyhedron(20, 20, 20);
  const std::vector<ParticleMotion> grains{
      ParticleMotion{{1, y0 - 20, 0.5}, {0, 0, 0}, {0, 0, 0}, 0.0, {1, 0, 0, 0}, &core},
      ParticleMotion{{1, y0 + w + 20, 0.5}, {0, 0, 0}, {0, 0, 0}, 0.0, {1, 0, 0, 0}, &core}};
  Coverage cov;
  cover(g, {}, grains, 2, cov);
  UpdateOptions o;
  o.collision = Trt{3.0 / 16.0};
  o.tau = tau;
  o.accel[0] = 8.0 * nu * 0.01 / (w * w);
  const double u0[3] = {0, 0, 0};
  g.fill_equilibrium(1.0, u0);
  std::vector<LinkLoad> loads;
  auto crossing = [&] {  // post-collision x-momentum of column i = 0
    double s = 0.0;
    for (int j = 0; j < ny; ++j)
      for (int q = 0; q < kQ; ++q) s += kE[q][0] * g.at(q, g.index(0, j, 0));
    return s;
  };
  for (int n = 0; n < 5000; ++n) {
    faces.apply(g);
    collide_stream(g, o, cov, grains, loads);
  }
  const double phi0 = crossing();
  faces.apply(g);
  double weighted = 0.0;
  for (int j = 0; j < ny; ++j) {
    const std::size_t c = g.index(0, j, 0);
    const std::int32_t s = cov.slot[c];
    double gamma = 0.0;
    if (s >= 0)
      for (std::uint32_t l = cov.begin[s]; l < cov.begin[s + 1]; ++l) gamma += cov.links[l].gamma;
    double rho, u[3];
    cell_state(g, c, o.accel, rho, u);
    weighted += (1.0 - psm_weight(std::min(1.0, gamma), tau)) * rho * u[0];
  }
  collide_stream(g, o, cov, grains, loads);
  const double phi1 = crossing();
  std::printf("population flux across a plane %.10e, sum (1 - B) rho u %.10e\n",
              0.5 * (phi0 + phi1), weighted);
  EXPECT_NEAR(0.5 * (phi0 + phi1), weighted, 1e-9 * weighted);
}
