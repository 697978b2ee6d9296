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
  const ConvexPolyhedron core = box_polyhedron(hx, hy, hz);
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

namespace {
// Moves the particle at its velocity for `moving` steps, then holds it for `settling` more;
// returns its load, the mean of the last two steps.
LinkLoad move_and_stop(FluidModel& m, ParticleMotion p, int moving, int settling) {
  std::vector<LinkLoad> first, second, mean;
  for (int step = 0; step < moving + settling; ++step) {
    if (step == moving) p.v[0] = p.v[1] = p.v[2] = 0.0;
    m.set_particles({p});
    m.apply_boundaries();
    first.swap(second);
    m.advance(1, second);
    for (int a = 0; a < 3; ++a) p.x[a] += p.v[a];
  }
  average_loads(first, second, mean);
  return mean[0];
}
}  // namespace

// A grain spanning a pseudo-2D slab (the hydrofracturing scenes' grains fill the lattice's
// thickness) moves 0.02 cells through fluid at rest and stops. Nothing should then hold it:
// after the fluid settles its load is a small viscous remainder, with periodic faces across the
// slab and with no-slip walls there. A wall once held it: each covered cell next to a wall
// bounced its populations off a wall at rest, so the velocity term of the solid collision,
// 6 w_q rho e_q.v_s per step, piled up with every step the grain moved and pulled it back
// like a spring of (2/3) rho per cell (lattice units; about 10^4 N/m per cell at the seed's
// scale, stiffer than the bonds). Walls now move with the solids that cover their cells.
TEST(PressureLoad, GrainSpanningASlabIsNotHeldByItsFaces) {
  const int nx = 32, ny = 24, nz = 4;
  const ConvexPolyhedron core = box_polyhedron(5.15, 4.3, nz / 2.0);
  const double v = 1e-3;
  const int moving = 20, settling = 60;
  double load[2] = {0.0, 0.0};
  for (int walls = 0; walls < 2; ++walls) {
    ModelSetup s = lattice_setup(nx, ny, nz, 0.8);
    periodic(s, 0);
    periodic(s, 1);
    if (!walls) periodic(s, 2);
    auto m = make_model(s);
    const ParticleMotion p{{15.7, 12.2, nz / 2.0}, {v, 0, 0}, {0, 0, 0}, 0.0, {1, 0, 0, 0}, &core};
    load[walls] = move_and_stop(*m, p, moving, settling).force[0];
  }
  // What the spring pulled: (2/3) rho d in each covered cell of the two wall layers (measured
  // -1.92 against this -2.36 before the walls moved with the solids).
  const double covered = 2.0 * (2 * 5.15) * (2 * 4.3), pull = 2.0 / 3.0 * covered * moving * v;
  std::printf(
      "after moving %.3f cells: load %.3g with periodic faces, %.3g with walls "
      "(spring estimate -%.3g)\n",
      moving * v, load[0], load[1], pull);
  EXPECT_LT(std::abs(load[0]), 0.05 * pull);
  EXPECT_LT(std::abs(load[1]), 0.05 * pull);
}

// The walls slide with a solid that covers their cells, but do not follow it across: a wall
// that moved with a grain approaching it drew the grain in, faster each step (a free grain at
// the seed's outlet corner reached 4.6 m/s into its wall). A box core touching the y_low wall
// and pressed 0.02 cells towards it must be pushed back, not drawn in.
TEST(PressureLoad, GrainMovingIntoAWallIsPushedBack) {
  const int nx = 32, ny = 24, nz = 4;
  const ConvexPolyhedron core = box_polyhedron(5.15, 4.3, nz / 2.0);
  ModelSetup s = lattice_setup(nx, ny, nz, 0.8);
  periodic(s, 0);
  periodic(s, 2);
  auto m = make_model(s);
  const double v = -1e-3;
  const ParticleMotion p{{15.7, 4.3, nz / 2.0}, {0, v, 0}, {0, 0, 0}, 0.0, {1, 0, 0, 0}, &core};
  const double load = move_and_stop(*m, p, 20, 0).force[1];
  std::printf("pressed %.3f cells into the wall: load %.3g across it\n", -20 * v, load);
  EXPECT_GT(load, 0.0);
}

// A grain whose face touches a wall is held across it by the wall (the test above: its covered
// cells' fluid is a sealed film half a cell thick), so a sample that fills the box up to its
// walls is confined. Separated from the wall by a strip of the channels' partly solid fluid
// (here three cells at gamma 0.8, the seed's channel), the squeezed fluid drains through the
// strip: the load of a grain moved 0.05 cells towards the wall relaxes to a small part of what
// the wall holds it with.
TEST(PressureLoad, GrainBehindAChannelStripIsNotHeldByTheWall) {
  const int nx = 32, ny = 28, nz = 4;
  const ConvexPolyhedron core = box_polyhedron(5.15, 4.3, nz / 2.0);
  const double v = -2.5e-3;  // towards y_low
  const int moving = 20, settling = 2000;
  double load[2];
  for (int strip = 0; strip < 2; ++strip) {
    ModelSetup s = lattice_setup(nx, ny, nz, 0.55);
    periodic(s, 0);
    periodic(s, 2);
    const double gap = strip ? 3.0 : 0.0;
    if (strip) s.static_solids.push_back({[](const double p[3]) { return p[1] - 3.0; }, 0.8});
    auto m = make_model(s);
    const ParticleMotion p{
        {15.7, gap + 4.3, nz / 2.0}, {0, v, 0}, {0, 0, 0}, 0.0, {1, 0, 0, 0}, &core};
    load[strip] = move_and_stop(*m, p, moving, settling).force[1];
  }
  std::printf(
      "moved %.3f cells towards the wall and held %d steps: load %.4g touching the "
      "wall, %.4g behind a 3-cell strip at gamma 0.8\n",
      -moving * v, settling, load[0], load[1]);
  EXPECT_GT(load[0], 0.0);
  EXPECT_LT(std::abs(load[1]), 0.05 * load[0]);
}
