// Bonds between box faces: geometry from the shared face, break at the threshold strain in
// tension (tensile mode) and in shear (shear mode), forces of seed eq. (9).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bonds/bonds.hpp"
#include "dem_helpers.hpp"
#include "effects/body_loads.hpp"
#include "effects/cohesion.hpp"
#include "model.hpp"
#include "scene/solid_scene.hpp"

using namespace porefrac::dem;

namespace {

constexpr double kSide = 0.01, kR = 0.0005, kModulus = 1.75e6;

// A row of n boxes of outer side kSide along x, cores eroded by kR (dilated surfaces touch).
Bodies row_of_boxes(int n) {
  Bodies b;
  for (int k = 0; k < n; ++k) {
    Polyhedron p = make_box(Vec3::Constant(kSide - 2 * kR));
    for (auto& v : p.vertices) v += Vec3(k * kSide, 0, 0);
    p.finish();
    b.add_spheropolyhedron(k, p, kR, 5000.0, Vec3::Zero(), Vec3::Zero());
  }
  return b;
}

// Two bonded boxes (threshold 0.01), both kinematic; the second slides along y at speed u.
Bonds sheared_pair(test::Sim& s, double u) {
  s.b = row_of_boxes(2);
  Bonds bonds = find_bonds(s.b, -1.0);
  bonds.threshold = {0.01};
  s.b.fixed[0] = kFixAll;
  s.b.fixed[1] = kFixAll;
  s.b.v[1] = Vec3(0, u, 0);
  return bonds;
}

}  // namespace

TEST(DemBonds, GeometryFromSharedFace) {
  const Bodies b = row_of_boxes(3);
  const Bonds bonds = find_bonds(b, -1.0);
  ASSERT_EQ(bonds.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(bonds.a[k], static_cast<int>(k));
    EXPECT_EQ(bonds.b[k], static_cast<int>(k) + 1);
    EXPECT_NEAR(bonds.area[k], (kSide - 2 * kR) * (kSide - 2 * kR), 1e-15);
    EXPECT_NEAR(bonds.gap[k], 2 * kR, 1e-15);
    EXPECT_NEAR((bonds.normal0[k] - Vec3::UnitX()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((bonds.centre0[k] - Vec3((k + 0.5) * kSide, 0, 0)).norm(), 0.0, 1e-12);
    const BondState s = bond_state(b, bonds, k);
    EXPECT_NEAR(s.eps_n, 0.0, 1e-9);
    EXPECT_NEAR(s.eps_t, 0.0, 1e-9);
  }
}

TEST(DemBonds, ChainUnderSlowTensionBreaksWeakestBondAtItsThreshold) {
  test::Sim s;
  s.b = row_of_boxes(4);
  Bonds bonds = find_bonds(s.b, -1.0);
  ASSERT_EQ(bonds.size(), 3u);
  bonds.threshold = {0.01, 0.008, 0.01};
  const double u = 6e-4;  // m/s: the bond period is ~1 ms, the load takes ~30 ms
  s.b.fixed[0] = kFixAll;
  s.b.fixed[3] = kFixAll;
  s.b.v[3] = Vec3(u, 0, 0);
  s.effects.push_back(std::make_unique<GlobalDampingEffect>(500.0));
  s.effects.push_back(std::make_unique<CohesionEffect>(bonds, BondMaterial{kModulus, kModulus}));
  const double dt = 1e-6;
  double force_before = 0.0, strain_before = 0.0;
  while (bonds.events.empty() && s.t < 0.1) {
    const BondState st = bond_state(s.b, bonds, 1);
    s.step(dt);
    if (bonds.events.empty()) {
      force_before = -s.loads.force[3].x();
      strain_before = st.eps_n;
    }
  }
  ASSERT_EQ(bonds.events.size(), 1u);
  const BreakEvent& e = bonds.events[0];
  EXPECT_EQ(e.bond, 1);
  EXPECT_FALSE(e.shear);
  EXPECT_NEAR(e.eps_n / 0.008, 1.0, 0.01);
  EXPECT_LT(e.eps_t, 1e-3 * e.eps_n);
  EXPECT_NEAR((e.position - Vec3(1.5 * kSide, 0, 0)).norm(), 0.0, 1e-4);
  // Quasi-static: the end load equals M_n A eps_n of the (equally strained) chain.
  const double area = (kSide - 2 * kR) * (kSide - 2 * kR);
  EXPECT_NEAR(force_before / (kModulus * area * strain_before), 1.0, 0.02);
}

TEST(DemBonds, ShearedPairBreaksInShearMode) {
  test::Sim s;
  const double u = 1e-3;
  Bonds bonds = sheared_pair(s, u);
  s.effects.push_back(
      std::make_unique<CohesionEffect>(bonds, BondMaterial{kModulus, 0.5 * kModulus}));
  const double dt = 1e-6;
  Vec3 f_before = Vec3::Zero();
  while (bonds.events.empty() && s.t < 0.1) {
    s.step(dt);
    if (bonds.events.empty()) f_before = s.loads.force[0];
  }
  ASSERT_EQ(bonds.events.size(), 1u);
  const BreakEvent& e = bonds.events[0];
  EXPECT_TRUE(e.shear);
  EXPECT_NEAR(e.eps_t / 0.01, 1.0, 1e-3);
  EXPECT_LT(e.eps_n, 1e-6);
  // Break time: eps_t = u t / L0.
  EXPECT_NEAR(e.time, 0.01 * 2 * kR / u, 2 * dt);
  // Tangential force on a: M_t A eps_t along +y (pulled towards b's end).
  const double area = (kSide - 2 * kR) * (kSide - 2 * kR);
  EXPECT_NEAR(f_before.y() / (0.5 * kModulus * area * 0.01), 1.0, 2e-3);
  EXPECT_NEAR(f_before.x(), 0.0, 1e-9);
}

TEST(DemBonds, ReportsThePeakLoadOfAnUnbrokenBond) {
  test::Sim s;
  const double u = 1e-3;  // eps_t = u t / L0 reaches 0.6 eps_th at t = 6 us
  Bonds bonds = sheared_pair(s, u);
  auto cohesion = std::make_unique<CohesionEffect>(bonds, BondMaterial{kModulus, kModulus});
  const CohesionEffect& c = *cohesion;
  s.effects.push_back(std::move(cohesion));
  EXPECT_EQ(c.report(), "");  // no step yet: nothing to say
  const double dt = 1e-6, t_end = 0.6 * 0.01 * 2 * kR / u;
  while (s.t < t_end - 0.5 * dt) s.step(dt);
  ASSERT_TRUE(bonds.events.empty());
  const std::string line = c.report();
  const std::string key = "eps_th = ";
  const auto at = line.find(key);
  ASSERT_NE(at, std::string::npos) << line;
  // The last substep evaluated the bond at t_end - dt.
  const double expected = u * (t_end - dt) / (2 * kR) / 0.01;
  EXPECT_NEAR(std::stod(line.substr(at + key.size())) / expected, 1.0, 1e-3) << line;
  EXPECT_NE(line.find("bond 0"), std::string::npos) << line;
}

// The seed's sample has slivers at its two outlet corners (smallest angle 18.5 degrees): their
// sharp corners pull their cores back so far that the cores across two interior edges of each
// corner do not face each other, so those edges get no bond. The solid's log says so and
// names the elements.
TEST(Bonds, InteriorEdgesWithoutABondAreNamedInTheLog) {
  auto m = build_model(load_solid_scene(std::string(PF_SCENES) + "/hydrofrac.toml", "test"));
  std::string warning;
  for (const std::string& line : m->log)
    if (line.find("interior edges have no bond") != std::string::npos) warning = line;
  EXPECT_NE(warning.find("4 interior edges have no bond"), std::string::npos) << warning;
  EXPECT_NE(warning.find("488-489, 490-491, 488-501, 491-502"), std::string::npos) << warning;
}
