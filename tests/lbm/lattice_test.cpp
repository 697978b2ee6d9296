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
// A periodic box with a perturbed forced flow, n steps, vector rows on or off; nx = 21 is no
// multiple of a vector, so rows have a head and a tail that overlap the aligned part.
template <class T>
std::vector<T> forced_box(const Collision& c, bool vector_rows, int n) {
  allow_vector_rows(vector_rows);
  Grid<T> g(21, 6, 5);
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
  const Coverage cov;
  std::vector<LinkLoad> loads;
  for (int step = 0; step < n; ++step) {
    b.apply(g);
    EXPECT_TRUE(collide_stream(g, o, cov, {}, loads).healthy);
  }
  allow_vector_rows(true);
  std::vector<T> interior;
  for (int q = 0; q < kQ; ++q)
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) interior.push_back(g.at(q, g.index(i, j, k)));
  return interior;
}
}  // namespace

TEST(Lattice, VectorRowsGiveTheBitsOfThePortableLoop) {
  for (const Collision& c : {Collision{Bgk{}}, Collision{Trt{}}}) {
    const auto d0 = forced_box<double>(c, false, 12), d1 = forced_box<double>(c, true, 12);
    ASSERT_EQ(d0.size(), d1.size());
    EXPECT_EQ(std::memcmp(d0.data(), d1.data(), d0.size() * sizeof(double)), 0);
    const auto f0 = forced_box<float>(c, false, 12), f1 = forced_box<float>(c, true, 12);
    EXPECT_EQ(std::memcmp(f0.data(), f1.data(), f0.size() * sizeof(float)), 0);
  }
}
