// The load a pressure difference puts on a grain, the mechanism of hydrofracturing: a fixed
// upright prism core (imprinted exactly, its faces off the cell faces) seals a channel between a
// pressure inlet and a pressure outlet. The fluid comes to rest on either side, so momentum
// balance alone fixes the grain's load: F_x = (p_in - p_out) A, A the channel's cross-section.
// The channel is periodic across (y, z): with no-slip walls in y instead, the wall rows next to
// the grain's faces take part of the load (4.2 % here, 8 cells across), since half-way
// bounce-back there reflects the unequal diagonal populations on either side of the face.
#include <gtest/gtest.h>

#include <cstdio>

#include "collide_stream.hpp"
#include "flow_helpers.hpp"

using namespace porefrac::lbm;
using namespace porefrac::lbm::test;

TEST(PressureLoad, GrainSealingAChannelCarriesThePressureDifference) {
  const int nx = 24, ny = 8, nz = 2;
  // A box core of x-thickness 6.6 cells reaching beyond the channel in y and z.
  const double hx = 3.3, hy = 20.0, hz = 20.0;
  const ConvexPolyhedron core = box_core(hx, hy, hz);
  ASSERT_GE(core.prism_base(), 0);
  for (double tau : {0.55, 0.8}) {
    ModelSetup s = lattice_setup(nx, ny, nz, tau);
    periodic(s, 1);
    periodic(s, 2);
    const double rho_in = 1.003, rho_out = 1.0;
    s.boundaries.faces[0] = Pressure{rho_in};
    s.boundaries.faces[1] = Pressure{rho_out};
    auto m = make_model(s);
    m->set_particles(
        {ParticleMotion{{12.37, 4.0, 1.0}, {0, 0, 0}, {0, 0, 0}, 0.0, {1, 0, 0, 0}, &core}});
    run_to_steady(*m, s, 40000, 1e-9, 200, 1);
    // The load of cells wholly inside a grain alternates from step to step (the scheme turns
    // their u into -u); the mean of two steps is the load (fluid.lattice.average_force).
    std::vector<LinkLoad> first, second, loads;
    m->apply_boundaries();
    m->advance(1, first);
    m->apply_boundaries();
    m->advance(1, second);
    average_loads(first, second, loads);
    const double expected = (rho_in - rho_out) / 3.0 * ny * nz;  // p = rho c_s^2
    std::printf("tau %.2f: force %.8g, (p_in - p_out) A = %.8g (ratio %.6f); y %.2g\n", tau,
                loads[0].force[0], expected, loads[0].force[0] / expected, loads[0].force[1]);
    EXPECT_NEAR(loads[0].force[0] / expected, 1.0, 1e-9) << "tau " << tau;
    EXPECT_LT(std::abs(loads[0].force[1]), 1e-6 * expected);
  }
}
