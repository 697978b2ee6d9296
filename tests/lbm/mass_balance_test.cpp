// Mass balance of an injection, measured exactly on the populations: a pressure inlet on part
// of the x_low face, a pressure outlet at a lower pressure on x_high, walls on y, z periodic
// and a porous static block in the middle of the channel.
//
// The accounting. Grid::f holds the post-collision populations of the interior cells; the
// interior mass is M = sum_cells sum_q f_q (Grid::mass). An update pulls: interior cell x gets
// the population f_q(x - e_q) before it collides. So, with the ghost cells filled by
// Boundaries::apply,
//  - what enters in one step is the ghost populations that the interior pulls, f_q(g) for
//    every ghost cell g with g + e_q an interior cell (one per ghost link);
//  - what leaves is the post-collision populations f_q(x) of interior cells x with x + e_q a
//    ghost cell: nobody pulls them, they are dropped;
//  - every other population moves from one interior cell to another.
// Every collision in the box conserves mass: BGK by construction, and the partially saturated
// cells too, since their solid term b ((f_-q - f^eq_-q) - (f_q - f^eq_q)) sums to zero over q.
// Hence M(n+1) = M(n) + in(n) - out(n), exactly up to the round-off of the sums.
// Walls and periodic faces bring in precisely what they took out (bounce-back returns the
// population of the same link, a periodic ghost copies the one leaving the opposite side), so
// their share of in - out is zero up to summation order; only the pressure faces change the
// mass. The test splits the balance by face: x_low (the inlet region and the walls around
// it), x_high (the outlet) and the rest (y walls, z periodic).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "boundary.hpp"
#include "collide_stream.hpp"
#include "coverage.hpp"

using namespace porefrac::lbm;

namespace {

enum Side { kXLow = 0, kXHigh = 1, kOther = 2 };

struct Flux {
  double in[3] = {0, 0, 0}, out[3] = {0, 0, 0};
};

template <class T>
Side side_of(const Grid<T>& g, int i) {
  return i < 0 ? kXLow : i >= g.nx ? kXHigh : kOther;
}

// in: ghost populations the interior pulls; out: post-collision populations of interior cells
// that point into ghost cells. Both read on f after Boundaries::apply, before collide_stream.
template <class T>
Flux boundary_flux(const Grid<T>& g) {
  Flux f;
  for (int k = -1; k <= g.nz; ++k)
    for (int j = -1; j <= g.ny; ++j)
      for (int i = -1; i <= g.nx; ++i) {
        const bool inside = g.interior(i, j, k);
        const std::size_t c = g.index(i, j, k);
        for (int q = 1; q < kQ; ++q) {
          const int x = i + kE[q][0], y = j + kE[q][1], z = k + kE[q][2];
          if (!inside && g.interior(x, y, z))
            f.in[side_of(g, i)] += g.at(q, c);  // ghost (i, j, k) sends into the box
          else if (inside && !g.interior(x, y, z))
            f.out[side_of(g, x)] += g.at(q, c);  // dropped: its target is a ghost
        }
      }
  return f;
}

}  // namespace

TEST(MassBalance, InjectedMinusDischargedIsTheChangeOfMassEveryStep) {
  const int nx = 24, ny = 12, nz = 3;
  Grid<double> g(nx, ny, nz);
  BoundarySetup b;  // walls by default
  b.faces[4] = b.faces[5] = Periodic{};
  b.faces[1] = Pressure{1.0};  // outlet at the initial density (0 gauge)
  // Inlet on y in [4, 8), all z, of the x_low face: 1 % above the outlet's density.
  b.regions.push_back(FaceRegion{0, {4, 0}, {8, nz}, Pressure{1.01}});
  const Boundaries faces(g, b);

  // A porous block (gamma = 0.5) across the middle: x in [10, 14), y in [2.5, 9.5), all z, its
  // y faces halfway through cells so that it has partial cells too.
  const SignedDistance block = [](const double p[3]) {
    return std::max(
        {std::abs(p[0] - 12.0) - 2.0, std::abs(p[1] - 6.0) - 3.5, std::abs(p[2] - 1.5) - 10.0});
  };
  std::vector<Link> static_links;
  add_static_solid(g, block, 0.5, 2, static_links);
  sort_static_links(static_links);
  ASSERT_FALSE(static_links.empty());
  Coverage cov;
  cover(g, static_links, {}, 2, cov);

  UpdateOptions o;
  o.tau = 0.8;
  const double u0[3] = {0, 0, 0};
  g.fill_equilibrium(1.0, u0);
  std::vector<LinkLoad> loads;

  const double m0 = g.mass();
  double m = m0, worst = 0.0, worst_other = 0.0;
  Flux total;
  const int steps = 400;
  for (int n = 0; n < steps; ++n) {
    faces.apply(g);
    const Flux f = boundary_flux(g);
    ASSERT_TRUE(collide_stream(g, o, cov, {}, loads).healthy) << "step " << n;
    const double m1 = g.mass();
    double net = 0.0;
    for (int s = 0; s < 3; ++s) {
      net += f.in[s] - f.out[s];
      total.in[s] += f.in[s];
      total.out[s] += f.out[s];
    }
    const double residual = (m1 - m) - net;
    worst = std::max(worst, std::abs(residual) / m1);
    worst_other = std::max(worst_other, std::abs(f.in[kOther] - f.out[kOther]) / m1);
    EXPECT_LT(std::abs(residual), 1e-12 * m1) << "step " << n;
    m = m1;
  }
  const double injected = total.in[kXLow] - total.out[kXLow];
  const double discharged = total.out[kXHigh] - total.in[kXHigh];
  std::printf(
      "%d steps: mass %.12f -> %.12f; net injected through x_low %.6e, discharged through "
      "x_high %.6e, walls and periodic faces %.3e; largest |residual| / mass per step %.3e, "
      "largest |in - out| / mass of the walls and periodic faces %.3e\n",
      steps, m0, m, injected, discharged, total.in[kOther] - total.out[kOther], worst, worst_other);
  EXPECT_GT(injected, 0.0);       // fluid flows in at the inlet ...
  EXPECT_GT(discharged, 0.0);     // ... and out at the outlet, once the wave got there
  EXPECT_GT(m - m0, 0.0);         // the box fills: the inlet's pressure is higher
  EXPECT_LT(worst_other, 1e-14);  // walls and periodic faces neither add nor remove
  EXPECT_NEAR(m - m0, injected - discharged, 1e-12 * m);
}
