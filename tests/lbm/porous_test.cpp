// Partially saturated media: permeability of a uniform solid fraction against the value the
// PSM formulation predicts, and the permeability of a periodic array of fixed spheres against
// Zick & Homsy's table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "flow_helpers.hpp"

using namespace porefrac::lbm;
using namespace porefrac::lbm::test;

// A periodic box filled with static solid fraction gamma, driven by a body force a (force
// density F = rho a). In steady uniform flow with pre-collision momentum m, one update gives
//   m' = m + (1 - B) Delta_fluid + B sum_i Omega^s_i e_i,
// where the fluid collision conserves momentum except for the Guo source, so the (1 - B)
// part adds (1 - B) F, and sum_i Omega^s_i e_i = -2 m for a solid at rest. Steady m' = m gives
// m = (1 - B) F / (2B); the physical velocity u = (m + F/2) / rho = a / (2B). Darcy's law
// u = (k / nu) a then gives the PSM permeability k = nu / (2 B(gamma, tau)) (lattice units).
// With solid_weight = "fraction" (B = gamma) the same holds with B = gamma.
TEST(Porous, UniformSolidFractionPermeabilityMatchesPsmPrediction) {
  for (bool fraction : {false, true})
    for (Collision c : {Collision{Bgk{}}, Collision{Trt{}}})
      for (double tau : {0.6, 1.0})
        for (double gamma : {0.1, 0.4, 0.9}) {
          ModelSetup s = lattice_setup(4, 4, 4, tau);
          s.update.collision = c;
          s.update.weight_is_fraction = fraction;
          for (int a = 0; a < 3; ++a) periodic(s, a);
          s.update.accel[0] = 1e-6;
          s.static_solids.emplace_back([](const double*) { return -10.0; }, gamma);
          auto m = make_model(s);
          const FluidFields f = run_to_steady(*m, s, 20000, 1e-13, 100);
          const double b = SolidWeight{tau, fraction}(gamma), nu = (tau - 0.5) / 3.0;
          const double k_measured = nu * u_at(f, s, 1, 2, 3, 0) / s.update.accel[0];
          EXPECT_NEAR(k_measured / (nu / (2.0 * b)), 1.0, 1e-9)
              << "gamma " << gamma << " tau " << tau << " fraction " << fraction;
        }
}

namespace {

// Zick & Homsy's simple cubic K by solid fraction, from tests/data (source in the file).
std::map<double, double> zick_homsy() {
  std::ifstream in(PF_TEST_DATA "/zick_homsy_1982_simple_cubic.csv");
  std::map<double, double> k;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'c') continue;
    std::istringstream row(line);
    double c = 0.0, value = 0.0;
    char comma = 0;
    if (row >> c >> comma >> value) k[c] = value;
  }
  return k;
}

// Permeability of the periodic array of fixed spheres at solid fraction c, as Zick & Homsy's
// K = G L^3 / (6 pi mu a U): G the driving force per fluid volume (the body force rho g,
// which in a periodic box stands for the mean pressure gradient), U the superficial velocity,
// measured as the mean velocity over the box face, which the sphere does not reach. The
// sphere's radius is the largest of at most a_max cells that fits the box for c. Returns
// K / K_ZH.
double array_permeability_ratio(double c, double tau, Collision collision, double k_zh,
                                double a_max = 8.0) {
  const double f = std::cbrt(3.0 * c / (4.0 * std::numbers::pi));
  const int n = static_cast<int>(std::floor(a_max / f));
  const double a = n * f, nu = (tau - 0.5) / 3.0;
  ModelSetup s = lattice_setup(n, n, n, tau);
  for (int ax = 0; ax < 3; ++ax) periodic(s, ax);
  s.update.collision = collision;
  s.update.accel[0] = 1e-4 * 6.0 * std::numbers::pi * nu * a * k_zh / (n * n * n);  // U ~ 1e-4
  s.sampling_depth = 3;
  auto m = make_model(s);
  const double centre = n / 2.0;  // off the lattice's symmetry planes
  m->set_particles(
      {ParticleMotion{{centre + 0.13, centre + 0.07, centre + 0.03}, {0, 0, 0}, {0, 0, 0}, a}});
  const FluidFields fl = run_to_steady(*m, s, 400000, 1e-7, 200, 1);
  double u_sum = 0.0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) u_sum += u_at(fl, s, 0, j, k, 0);
  const double u = u_sum / (n * n);
  return s.update.accel[0] * n * n * n / (6.0 * std::numbers::pi * nu * a * u) / k_zh;
}

}  // namespace

// A coarse sphere (a = 4.5 cells, c = 0.027) at tau = 1: measured -0.8 % with TRT (magic 0.11)
// and -3.1 % with BGK, whose partly covered cells act slightly inside the nominal surface.
TEST(Porous, FixedSphereArrayPermeabilityMatchesZickHomsy) {
  const auto table = zick_homsy();
  const double k = table.at(0.027);
  EXPECT_NEAR(array_permeability_ratio(0.027, 1.0, Trt{0.11}, k, 4.6), 1.0, 0.02);
  EXPECT_NEAR(array_permeability_ratio(0.027, 1.0, Bgk{}, k, 4.6), 1.0, 0.04);
}

// TRT with magic parameter 0.11 keeps the array's permeability within 2 % of Zick & Homsy from
// tau = 0.55 to 1.5 at a = 7.8-7.9 cells (measured: +1.0 .. +1.7 % at tau = 0.55, -1.8 ..
// +0.2 % at 1.5, over c = 0.064-0.343); BGK runs from -19 % at tau = 1.5 to +9 % at 0.55 at
// c = 0.343, and TRT with the default 3/16 stays 1-4 % low.
TEST(Porous, LongSphereArrayPermeabilityMatchesZickHomsyAcrossTau) {
  const auto table = zick_homsy();
  ASSERT_EQ(table.size(), 7u);
  for (double c : {0.064, 0.125, 0.216, 0.343})
    for (double tau : {0.55, 1.0, 1.5})
      EXPECT_NEAR(array_permeability_ratio(c, tau, Trt{0.11}, table.at(c)), 1.0, 0.02)
          << "c " << c << " tau " << tau;
}

// Convergence with the sphere's radius (TRT magic 0.11, tau = 1): the error is
// e(a) = E + A/a + B/a^2, first order at large a (A > 0: the partly covered cells put the
// surface a fixed fraction of a cell outside the nominal one) with a second-order term of the
// other sign that cancels it near a = 8. The limit E fitted through a = 7.8, 10.9 and 15.8
// cells is this code's own (Richardson) estimate; the same fit through the three finest radii
// (10.9, 15.8 and 21.7) is a second one, and their difference its uncertainty. Zick & Homsy's
// value must lie within 0.5 % of the first (measured +0.02 % at c = 0.125 and 0.343; A = 0.24
// and 0.58 cells), and the two estimates within 0.5 % of each other.
TEST(Porous, LongSphereArrayPermeabilityConvergesToZickHomsy) {
  const auto table = zick_homsy();
  // E and A of e = E + A x + B x^2 in x = 1/a through three points (Newton's divided
  // differences): E = p(0), A = p'(0).
  auto fit = [](const double* a, const double* e) {
    const double x[3] = {1.0 / a[0], 1.0 / a[1], 1.0 / a[2]};
    const double d01 = (e[1] - e[0]) / (x[1] - x[0]), d12 = (e[2] - e[1]) / (x[2] - x[1]);
    const double d012 = (d12 - d01) / (x[2] - x[0]);
    return std::pair{e[0] - d01 * x[0] + d012 * x[0] * x[1], d01 - d012 * (x[0] + x[1])};
  };
  for (double c : {0.125, 0.343}) {
    std::vector<double> a_cells, err;
    for (double a_max : {8.0, 11.0, 16.0, 22.0}) {
      const double f = std::cbrt(3.0 * c / (4.0 * std::numbers::pi));
      a_cells.push_back(std::floor(a_max / f) * f);
      err.push_back(array_permeability_ratio(c, 1.0, Trt{0.11}, table.at(c), a_max) - 1.0);
    }
    const auto [limit, first_order] = fit(a_cells.data(), err.data());
    const auto [fine_limit, fine_first_order] = fit(a_cells.data() + 1, err.data() + 1);
    std::printf(
        "c %.3f: K / K_ZH - 1 = %+.4f %+.4f %+.4f %+.4f at a = %.2f %.2f %.2f %.2f; "
        "limit %+.4f (finest three: %+.4f), A = %.3f (%.3f) cells\n",
        c, err[0], err[1], err[2], err[3], a_cells[0], a_cells[1], a_cells[2], a_cells[3], limit,
        fine_limit, first_order, fine_first_order);
    RecordProperty("limit_c" + std::to_string(c), std::to_string(limit));
    EXPECT_NEAR(limit, 0.0, 0.005) << "c " << c;
    EXPECT_NEAR(fine_limit, limit, 0.005) << "c " << c;
    EXPECT_GT(first_order, 0.0) << "c " << c;
  }
}
