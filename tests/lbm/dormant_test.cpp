// Cells inside static solids that sleep (dormant.hpp): which ones, by whole cache lines, and
// that the cells with fluid get the same bits as when every cell is updated.
#include <gtest/gtest.h>

#include <cstring>

#include "flow_helpers.hpp"

using namespace porefrac::lbm;
using namespace porefrac::lbm::test;

namespace {

// A 64 x 32 x 16 box, periodic in x and z, flow driven along x past a static block that fills
// cells 8..39 in x and 6..25 in y through the whole depth.
ModelSetup block_channel(SolidInteriors which) {
  ModelSetup s = driven_channel(64, 32, 16, 0.7, Bgk{}, 0.02, 32.0);
  s.dormancy.which = which;
  s.dormancy.wrap[0] = s.dormancy.wrap[2] = true;
  s.static_solids.emplace_back(
      [](const double x[3]) {
        return std::max(std::max(8.0 - x[0], x[0] - 40.0), std::max(6.0 - x[1], x[1] - 26.0));
      },
      1.0);
  return s;
}

FluidFields run(const ModelSetup& s, int steps, VectorRows rows = VectorRows::kBest) {
  limit_vector_rows(rows);
  auto m = make_model(s);
  std::vector<LinkLoad> loads;
  for (int n = 0; n < steps; ++n) {
    m->apply_boundaries();
    EXPECT_TRUE(m->advance(0, loads).healthy);
  }
  limit_vector_rows(VectorRows::kBest);
  m->apply_boundaries();
  return m->fields(whole(s));
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Cells that may sleep are 9..38 in x and 7..24 in y (their 14 neighbours in the block), every
// layer (z is periodic); of those, whole cache lines of 8 doubles sleep: x in 16..31.
constexpr std::size_t kAsleep = 16 * 18 * 16;

}  // namespace

TEST(Dormant, StaticBlockInteriorSleepsByWholeCacheLines) {
  auto m = make_model(block_channel(SolidInteriors::kSkipStatic));
  EXPECT_EQ(m->asleep_cells(), kAsleep);
  EXPECT_EQ(make_model(block_channel(SolidInteriors::kUpdate))->asleep_cells(), 0u);
}

TEST(Dormant, FluidGetsTheSameBitsAsWhenEveryCellIsUpdated) {
  const FluidFields all = run(block_channel(SolidInteriors::kUpdate), 300);
  const FluidFields skip = run(block_channel(SolidInteriors::kSkipStatic), 300);
  const FluidFields portable =
      run(block_channel(SolidInteriors::kSkipStatic), 300, VectorRows::kPortable);
  EXPECT_TRUE(same_bits(all.pressure, skip.pressure));
  EXPECT_TRUE(same_bits(all.velocity, skip.velocity));
  EXPECT_TRUE(same_bits(skip.pressure, portable.pressure));
  EXPECT_TRUE(same_bits(skip.velocity, portable.velocity));
  double peak = 0.0;  // the flow is not trivial: it goes round the block
  for (std::size_t i = 0; i < all.velocity.size(); i += 3) peak = std::max(peak, all.velocity[i]);
  EXPECT_GT(peak, 1e-3);
}

TEST(Dormant, AParticleInsideTheBlockWakesTheLinesAroundIt) {
  const ModelSetup s = block_channel(SolidInteriors::kSkipStatic);
  auto m = make_model(s);
  // A sphere of radius 0.3 at the centre of cell (20, 15, 8) covers that cell alone (8 of its
  // 64 sample points, the nearest 0.22 from the centre): the lines x 16..23 of the 9 rows its
  // 15 velocities reach wake.
  ParticleMotion p{{20.5, 15.5, 8.5}, {0, 0, 0}, {0, 0, 0}, 0.3};
  m->set_particles({p});
  EXPECT_EQ(m->asleep_cells(), kAsleep - 9 * 8);
  p.radius = 0.45;  // the same cell (the next cells' nearest points are 0.625 away), more of it
  m->set_particles({p});
  EXPECT_EQ(m->asleep_cells(), kAsleep - 9 * 8);
  p.radius = 0.2;  // no sample point: it keeps its cell at gamma 0, the lines fall asleep again
  m->set_particles({p});
  EXPECT_EQ(m->asleep_cells(), kAsleep);
}
