// Flow channels of bonds (seed section 3.1.1): partly solid while the bond holds, open after;
// cells take the exact volume fraction of the channel's pieces.
#include <gtest/gtest.h>

#include "cell_area.hpp"
#include "flow_channels.hpp"
#include "flow_helpers.hpp"

using namespace porefrac::lbm;
using namespace porefrac::lbm::test;

namespace {

// Two bonds; bond 0 (id 7) has two pieces that meet along x = 10.25 (lattice = SI here).
porefrac::bonds_t two_bonds() {
  porefrac::bonds_t b{};
  b.n = 2;
  b.id = {7, 8};
  b.particle_a = {0, 1};
  b.particle_b = {1, 2};
  b.face_a = {0, 0};
  b.face_b = {0, 0};
  b.area = {1.0, 1.0};
  b.centre = {{10.0, 5.0, 5.0}, {3.0, 3.0, 5.0}};
  b.normal = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  b.gap = {1.0, 1.0};
  b.intact = {1, 0};
  b.n_pieces = 3;
  b.piece_bond = {0, 0, 1};
  b.piece_xy = {{9.5, 2.0, 10.25, 2.0, 10.25, 8.0, 9.5, 8.0},
                {10.25, 2.0, 11.0, 2.0, 11.0, 8.0, 10.25, 8.0},
                {2.0, 2.0, 4.0, 2.0, 4.0, 4.0, 2.0, 4.0}};
  b.piece_z = {{0.0, 10.0}, {0.0, 10.0}, {0.0, 10.0}};
  return b;
}

}  // namespace

TEST(FlowChannels, SquareFractionIsExact) {
  const double tri[8] = {0.0, 0.0, 2.0, 0.0, 0.0, 2.0, 0.0, 2.0};  // a triangle (corner twice)
  EXPECT_DOUBLE_EQ(square_fraction(tri, 4, 0, 0), 1.0);
  EXPECT_DOUBLE_EQ(square_fraction(tri, 4, 1, 0), 0.5);
  EXPECT_DOUBLE_EQ(square_fraction(tri, 4, 1, 1), 0.0);
  const double slot[8] = {0.25, -1.0, 0.75, -1.0, 0.75, 3.0, 0.25, 3.0};
  EXPECT_DOUBLE_EQ(square_fraction(slot, 4, 0, 1), 0.5);
}

TEST(FlowChannels, ChannelIsPartlySolidUntilItsBondBreaks) {
  ModelSetup s = lattice_setup(20, 10, 10, 0.8);
  auto m = make_model(s);
  m->set_channels(two_bonds(), 0.6);
  // Bond 7 covers x in [9.5, 11] and y in [2, 8]: cells 9 (half), 10 (full, from both pieces)
  // in x, 6 rows in y, 10 layers; bond 8 never held, so its channel is open.
  EXPECT_EQ(m->partially_saturated_cells(), 2u * 6u * 10u);
  m->apply_boundaries();
  const FluidFields closed = m->fields(whole(s));
  EXPECT_DOUBLE_EQ(closed.solid_fraction[10 + 20 * (5 + 10 * 5)], 0.6);
  EXPECT_DOUBLE_EQ(closed.solid_fraction[9 + 20 * (5 + 10 * 5)], 0.3);
  EXPECT_DOUBLE_EQ(closed.solid_fraction[3 + 20 * (3 + 10 * 5)], 0.0);
  EXPECT_EQ(m->open_channels({3}), 0u);  // another bond
  EXPECT_EQ(m->open_channels({7}), 1u);
  EXPECT_EQ(m->partially_saturated_cells(), 0u);
}
