// D3Q15 lattice: the velocity set of seed eq. (3), weights of eq. (5), opposites, and the
// moments of the equilibrium (eq. 4) that make the scheme recover Navier-Stokes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "boundary.hpp"
#include "collide_stream.hpp"
#include "lattice.hpp"

using namespace porefrac::lbm;

TEST(Lattice, VelocitiesMatchSeedEquation3) {
  const int ex[] = {0, 1, 0, -1, 0, 0, 0, 1, 1, 1, 1, -1, -1, -1, -1};
  const int ey[] = {0, 0, 0, 0, 0, -1, 1, -1, -1, 1, 1, -1, -1, 1, 1};
  const int ez[] = {0, 0, 1, 0, -1, 0, 0, 1, -1, -1, 1, 1, -1, -1, 1};
  for (int q = 0; q < kQ; ++q) {
    EXPECT_EQ(kE[q][0], ex[q]) << q;
    EXPECT_EQ(kE[q][1], ey[q]) << q;
    EXPECT_EQ(kE[q][2], ez[q]) << q;
  }
}

TEST(Lattice, WeightsMatchSeedEquation5AndSumToOne) {
  double sum = 0.0;
  for (int q = 0; q < kQ; ++q) {
    const int len2 = kE[q][0] * kE[q][0] + kE[q][1] * kE[q][1] + kE[q][2] * kE[q][2];
    const double expected = len2 == 0 ? 2.0 / 9.0 : len2 == 1 ? 1.0 / 9.0 : 1.0 / 72.0;
    EXPECT_DOUBLE_EQ(kW[q], expected) << q;
    sum += kW[q];
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
}

TEST(Lattice, OppositesAreInvolutionsPointingBack) {
  const int expected[] = {0, 3, 4, 1, 2, 6, 5, 13, 14, 11, 12, 9, 10, 7, 8};
  for (int q = 0; q < kQ; ++q) {
    EXPECT_EQ(kOpp[q], expected[q]);
    EXPECT_EQ(kOpp[kOpp[q]], q);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(kE[kOpp[q]][a], -kE[q][a]);
  }
}

TEST(Lattice, EquilibriumMomentsUpToSecondOrder) {
  const double rho = 1.07, u[3] = {0.03, -0.02, 0.05};
  double m0 = 0.0, m1[3] = {0, 0, 0}, m2[3][3] = {};
  for (int q = 0; q < kQ; ++q) {
    const double f = equilibrium(q, rho, u[0], u[1], u[2]);
    m0 += f;
    for (int a = 0; a < 3; ++a) {
      m1[a] += f * kE[q][a];
      for (int b = 0; b < 3; ++b) m2[a][b] += f * kE[q][a] * kE[q][b];
    }
  }
  EXPECT_NEAR(m0, rho, 1e-14);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(m1[a], rho * u[a], 1e-14);
    for (int b = 0; b < 3; ++b)
      EXPECT_NEAR(m2[a][b], rho * ((a == b ? 1.0 / 3.0 : 0.0) + u[a] * u[b]), 1e-14) << a << b;
  }
}

namespace {
// Two overlapping moving, spinning spheres and a static slab with gamma 0.8 over z < 1.7:
// cells covered once, twice, partly and fully.
std::vector<ParticleMotion> spheres() {
  return {ParticleMotion{{6.3, 3.1, 4.2}, {0.01, -0.004, 0.002}, {0.001, 0.002, -0.003}, 3.4},
          ParticleMotion{{10.2, 3.6, 4.9}, {-0.006, 0.003, 0.0}, {0.0, -0.002, 0.001}, 2.7}};
}

struct Box {
  std::vector<double> populations;  // interior, as double
  std::vector<LinkLoad> loads;
  std::vector<LinkLoad> per_particle;  // the loads summed per sphere
};

// A periodic box with a perturbed forced flow, n steps, vector rows on or off; nx = 21 is no
// multiple of a vector, so every row ends in cells that the vector loop leaves to the
// cell-by-cell code. With solids, the spheres and the slab are imprinted; with kept, first
// spheres 0.6 larger, so that the imprint keeps their cells and the cells the spheres do not
// reach hold links of gamma 0 (coverage.hpp).
template <class T>
Box forced_box(const Collision& c, VectorRows rows, int n, bool solids = false,
               SolidOperator op = SolidOperator::kBounceBackNonEquilibrium, bool kept = false) {
  limit_vector_rows(rows);
  Grid<T> g(21, 7, 9);
  for (int q = 0; q < kQ; ++q)
    for (std::size_t cell = 0; cell < g.cells; ++cell)
      g.at(q, cell) *= static_cast<T>(1.0 + 0.01 * std::sin(0.37 * cell + q));
  BoundarySetup s;
  for (auto& f : s.faces) f = Periodic{};
  const Boundaries b(g, s);
  UpdateOptions o;
  o.collision = c;
  o.tau = 0.7;
  o.accel[0] = 1e-5;
  o.accel[2] = -3e-6;
  o.solid_operator = op;
  Coverage cov;
  const std::vector<ParticleMotion> p = solids ? spheres() : std::vector<ParticleMotion>{};
  if (solids) {
    std::vector<Link> slab;
    add_static_solid(
        g, [](const double x[3]) { return x[2] - 1.7; }, 0.8, 2, slab);
    sort_static_links(slab);
    if (kept) {
      std::vector<ParticleMotion> larger = p;
      for (ParticleMotion& m : larger) m.radius += 0.6;
      cover(g, slab, larger, 2, cov);
    }
    cover(g, slab, p, 2, cov);
  }
  Box out;
  for (int step = 0; step < n; ++step) {
    b.apply(g);
    EXPECT_TRUE(collide_stream(g, o, cov, p, out.loads).healthy);
  }
  limit_vector_rows(VectorRows::kBest);
  sum_loads(cov, out.loads, p.size(), out.per_particle);
  for (int q = 0; q < kQ; ++q)
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) out.populations.push_back(g.at(q, g.index(i, j, k)));
  return out;
}

// AVX2 and the best instruction set of the machine against the portable loop (where the
// machine lacks one, its rows are the portable loop's and the comparison is trivially equal).
template <class T>
void expect_same_bits(const Collision& c, bool solids,
                      SolidOperator op = SolidOperator::kBounceBackNonEquilibrium,
                      bool kept = false) {
  const Box a = forced_box<T>(c, VectorRows::kPortable, 12, solids, op, kept);
  for (const VectorRows rows : {VectorRows::kAvx2, VectorRows::kBest}) {
    const Box b = forced_box<T>(c, rows, 12, solids, op, kept);
    ASSERT_EQ(a.populations.size(), b.populations.size());
    EXPECT_EQ(std::memcmp(a.populations.data(), b.populations.data(),
                          a.populations.size() * sizeof(double)),
              0)
        << static_cast<int>(rows);
    ASSERT_EQ(a.loads.size(), b.loads.size());
    EXPECT_EQ(std::memcmp(a.loads.data(), b.loads.data(), a.loads.size() * sizeof(LinkLoad)), 0)
        << static_cast<int>(rows);
  }
}
}  // namespace

TEST(Lattice, VectorRowsGiveTheBitsOfThePortableLoop) {
  for (const Collision& c : {Collision{Bgk{}}, Collision{Trt{}}}) {
    expect_same_bits<double>(c, false);
    expect_same_bits<float>(c, false);
  }
}

TEST(Lattice, VectorRowsWithSolidsGiveTheBitsOfThePortableLoop) {
  const Box fluid = forced_box<double>(Bgk{}, VectorRows::kBest, 1, false),
            solid = forced_box<double>(Bgk{}, VectorRows::kBest, 1, true);
  ASSERT_GT(solid.loads.size(), 100u);  // the solids cover cells
  EXPECT_NE(std::memcmp(fluid.populations.data(), solid.populations.data(),
                        fluid.populations.size() * sizeof(double)),
            0);
  for (const Collision& c : {Collision{Bgk{}}, Collision{Trt{}}})
    for (const SolidOperator op :
         {SolidOperator::kBounceBackNonEquilibrium, SolidOperator::kNobleTorczynski,
          SolidOperator::kSuperposition}) {
      expect_same_bits<double>(c, true, op);
      expect_same_bits<float>(c, true, op);
      expect_same_bits<double>(c, true, op, true);
      expect_same_bits<float>(c, true, op, true);
    }
  // The three solid operators are different schemes.
  const Box bbne = forced_box<double>(Bgk{}, VectorRows::kBest, 4, true),
            nt = forced_box<double>(Bgk{}, VectorRows::kBest, 4, true,
                                    SolidOperator::kNobleTorczynski),
            sup = forced_box<double>(Bgk{}, VectorRows::kBest, 4, true,
                                     SolidOperator::kSuperposition);
  EXPECT_NE(bbne.populations, nt.populations);
  EXPECT_NE(bbne.populations, sup.populations);
  EXPECT_NE(nt.populations, sup.populations);
}

// Links of gamma 0, which the imprint keeps on cells a particle has left, hold nothing: the
// same populations and the same summed loads as without them, to the bit.
TEST(Lattice, LinksOfGammaZeroChangeNoBit) {
  for (const SolidOperator op : {SolidOperator::kBounceBackNonEquilibrium,
                                 SolidOperator::kNobleTorczynski, SolidOperator::kSuperposition})
    for (const VectorRows rows : {VectorRows::kPortable, VectorRows::kBest}) {
      const Box exact = forced_box<double>(Bgk{}, rows, 6, true, op),
                kept = forced_box<double>(Bgk{}, rows, 6, true, op, true);
      ASSERT_GT(kept.loads.size(), exact.loads.size());  // there are links of gamma 0
      EXPECT_EQ(std::memcmp(exact.populations.data(), kept.populations.data(),
                            exact.populations.size() * sizeof(double)),
                0);
      ASSERT_EQ(exact.per_particle.size(), 2u);
      ASSERT_EQ(kept.per_particle.size(), 2u);
      EXPECT_EQ(
          std::memcmp(exact.per_particle.data(), kept.per_particle.data(), 2 * sizeof(LinkLoad)),
          0);
    }
}
