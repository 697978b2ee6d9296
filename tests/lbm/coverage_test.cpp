// The per-step imprint of the particles: a particle keeps its cells while it covers no others
// (gamma 0 where it left), and the gammas rewritten in place are those a new merge gives.
#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "coverage.hpp"

using namespace porefrac::lbm;

namespace {

// Two upright boxes (exact prism coverage) at offset dx in x and dz in z.
std::vector<ParticleMotion> boxes(const ConvexPolyhedron& core, double dx, double dz = 0.0) {
  std::vector<ParticleMotion> p(2);
  const double at[2][3] = {{6.3, 7.1, 2.0}, {15.2, 14.6, 2.0}};
  for (int n = 0; n < 2; ++n) {
    for (int a = 0; a < 3; ++a) p[n].x[a] = at[n][a];
    p[n].x[0] += dx;
    p[n].x[2] += dz;
    p[n].radius = 0.0;
    p[n].core = &core;
  }
  return p;
}

// Covers p with a fresh Coverage and expects cov to hold the same links, slots and rows.
void expect_as_fresh(const Grid<double>& g, const std::vector<Link>& statics,
                     const std::vector<ParticleMotion>& p, const Coverage& cov) {
  Coverage fresh;
  cover(g, statics, p, 2, fresh);
  ASSERT_EQ(cov.links.size(), fresh.links.size());
  for (std::size_t l = 0; l < fresh.links.size(); ++l) {
    EXPECT_EQ(cov.links[l].cell, fresh.links[l].cell) << "link " << l;
    EXPECT_EQ(cov.links[l].particle, fresh.links[l].particle) << "link " << l;
    EXPECT_EQ(cov.links[l].gamma, fresh.links[l].gamma) << "link " << l;
  }
  EXPECT_EQ(cov.begin, fresh.begin);
  EXPECT_EQ(cov.slot, fresh.slot);
  EXPECT_EQ(cov.row_has_solid, fresh.row_has_solid);
  EXPECT_EQ(cov.position, fresh.position);
}

// The links of gamma > 0 (cell, particle, gamma, in order) and the cells that hold them.
struct Solid {
  std::vector<Link> links;
  std::vector<std::size_t> cells;
};
Solid solid_part(const Coverage& cov) {
  Solid s;
  for (const Link& l : cov.links)
    if (l.gamma > 0.0) {
      s.links.push_back(l);
      if (s.cells.empty() || s.cells.back() != l.cell) s.cells.push_back(l.cell);
    }
  return s;
}

// cov holds p's solid as a new imprint does, each cell's links in its slot, each particle's
// positions on its own links in cell order.
void expect_same_solid(const Grid<double>& g, const std::vector<Link>& statics,
                       const std::vector<ParticleMotion>& p, const Coverage& cov) {
  Coverage fresh;
  cover(g, statics, p, 2, fresh);
  const Solid a = solid_part(cov), b = solid_part(fresh);
  ASSERT_EQ(a.links.size(), b.links.size());
  for (std::size_t l = 0; l < a.links.size(); ++l) {
    EXPECT_EQ(a.links[l].cell, b.links[l].cell) << "link " << l;
    EXPECT_EQ(a.links[l].particle, b.links[l].particle) << "link " << l;
    EXPECT_EQ(a.links[l].gamma, b.links[l].gamma) << "link " << l;
  }
  for (const std::size_t c : a.cells) {
    ASSERT_GE(cov.slot[c], 0) << "cell " << c;
    EXPECT_EQ(cov.slot_cells[cov.slot[c]], c);
  }
  for (std::size_t pi = 0; pi < p.size(); ++pi) {
    std::size_t last = 0;
    for (const std::uint32_t at : cov.position[pi]) {
      EXPECT_EQ(cov.links[at].particle, static_cast<std::int32_t>(pi));
      EXPECT_GE(cov.links[at].cell, last);
      last = cov.links[at].cell;
      const std::int32_t s = cov.slot[cov.links[at].cell];
      EXPECT_TRUE(at >= cov.begin[s] && at < cov.begin[s + 1]);
    }
  }
}

std::vector<std::size_t> link_cells(const Coverage& cov) {
  std::vector<std::size_t> cells;
  for (const Link& l : cov.links) cells.push_back(l.cell);
  return cells;
}

double particle_gamma(const Coverage& cov) {
  double sum = 0.0;
  for (const Link& l : cov.links)
    if (l.particle >= 0) sum += l.gamma;
  return sum;
}

}  // namespace

TEST(Coverage, InPlaceUpdateMatchesANewMerge) {
  const Grid<double> g(24, 24, 4);
  const ConvexPolyhedron core = box_polyhedron(3.3, 2.7, 1.5);
  std::vector<Link> statics;  // a porous layer under the boxes' lower faces
  add_static_solid(
      g, [](const double x[3]) { return x[2] - 1.2; }, 0.5, 2, statics);
  sort_static_links(statics);
  Coverage cov;
  cover(g, statics, boxes(core, 0.0), 2, cov);
  expect_as_fresh(g, statics, boxes(core, 0.0), cov);
  const double before = particle_gamma(cov);
  const std::vector<std::size_t> cells = link_cells(cov);
  // Within the margin (coverage.hpp): the same cells, other gammas, in place, square by square
  // (by_columns); a move in z changes the end layers' heights, and every layer is redone.
  for (const auto& [dx, dz] : {std::pair{1e-3, 0.0}, std::pair{0.2 * kCoverMargin, 0.0},
                               std::pair{-0.9 * kCoverMargin, 0.0}, std::pair{0.0, 0.1}}) {
    const auto nudged = boxes(core, dx, dz);
    cover(g, statics, nudged, 2, cov);
    EXPECT_EQ(link_cells(cov), cells) << dx << " " << dz;
    EXPECT_EQ(cov.by_columns, (std::vector<std::uint8_t>{1, 1})) << dx << " " << dz;
    expect_same_solid(g, statics, nudged, cov);
  }
  EXPECT_NE(particle_gamma(cov), before);
  const auto moved = boxes(core, 0.6);  // beyond the margin: new cells, merged anew
  cover(g, statics, moved, 2, cov);
  EXPECT_NE(link_cells(cov), cells);
  expect_as_fresh(g, statics, moved, cov);
  // Other static links of the same count: the caller says so, and the merge is redone.
  for (Link& l : statics) l.gamma *= 0.5;
  cov.statics_changed = true;
  cover(g, statics, moved, 2, cov);
  expect_as_fresh(g, statics, moved, cov);
}
