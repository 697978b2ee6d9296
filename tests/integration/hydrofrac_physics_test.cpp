// Physics of the reduced hydrofracturing scene (tests/scenes/hydrofrac_small.toml), on modified
// copies of it written into the test's out dir: with unbreakable bonds the sample responds
// linearly to the inlet pressure, and with uniform thresholds the first bond to break is
// where the stress concentrates, at the pre-crack's tip or on the hole's rim.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "run/h5_series.hpp"
#include "run_helpers.hpp"

using namespace porefrac::test;
using porefrac::io::read_doubles;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Replaces the one occurrence of `from` in text (fails the test if there is none).
void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "no '" << from << "' in the scene";
  ASSERT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' twice in the scene";
  text.replace(at, from.size(), to);
}

// The scene's solid and fluid keys these tests change, as hydrofrac_small.toml has them.
struct Edit {
  std::string duration = "2.0e-3", threshold = "0.002", pressure = "2.4e5";
  bool heterogeneous = true;
};

// Writes the edited scene as DIR.toml next to the run's out dir DIR; returns its path.
std::string edited_scene(const std::string& out, const Edit& e) {
  std::string text = slurp(root_path("tests/scenes/hydrofrac_small.toml"));
  replace(text, "duration = 2.0e-3", "duration = " + e.duration);
  replace(text, "threshold = 0.002 ", "threshold = " + e.threshold + " ");
  replace(text, "pressure = 2.4e5", "pressure = " + e.pressure);
  if (!e.heterogeneous) replace(text, "heterogeneity = 0.23\n", "");
  const std::string path = out + ".toml";
  std::ofstream(path) << text;
  return path;
}

// Displacements (x, y) of every grain over the run: the last row of particles.h5 minus the first.
std::vector<double> displacements(const std::string& out) {
  std::vector<hsize_t> dims;
  const auto p = read_doubles(out + "/particles.h5", "position", &dims);
  EXPECT_EQ(dims.size(), 3u);
  EXPECT_GE(dims[0], 2u);
  const std::size_t n = dims[1], last = (dims[0] - 1) * n * 3;
  std::vector<double> d;
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 2; ++a) d.push_back(p[last + 3 * i + a] - p[3 * i + a]);
  return d;
}

double largest(const std::vector<double>& d) {
  double m = 0.0;
  for (std::size_t i = 0; i < d.size(); i += 2) m = std::max(m, std::hypot(d[i], d[i + 1]));
  return m;
}

// The geometry of hydrofrac_small.toml's [solid.sample], m.
constexpr double kHoleX = 0.0, kHoleY = 0.032, kHoleR = 0.008;
constexpr double kTipX = 0.016, kTipY = 0.032;
constexpr double kSampleArea = 0.08 * 0.064 - 0.5 * M_PI * kHoleR * kHoleR;  // half disc cut

}  // namespace

// Unbreakable bonds: the solid is piecewise linear and positively homogeneous (tension-only bond
// springs, compression-only contact springs of grains that touch without overlap at the start,
// Coulomb friction, linear dashpots), and so is the fluid's load to first order in the
// pressure, so doubling the inlet pressure (with the same ramp, which scales the gauge pressure)
// doubles the displacement field. Not exactly: the lattice fluid is weakly compressible with
// the nonlinear u^2 terms of its equilibrium and the fluid's load on a grain depends on where
// the grains are (their cells' solid fractions change as they move), and which springs are in
// tension or contact may differ between the runs.
TEST(Hydrofrac, UnbreakableSampleDeformsLinearlyWithPressure) {
  const std::string lo = fresh_out_dir("hydrofrac_linear_60k"),
                    hi = fresh_out_dir("hydrofrac_linear_120k");
  Edit e;
  e.duration = "8.0e-4";
  e.threshold = "1e3";
  e.heterogeneous = false;
  e.pressure = "6.0e4";
  const std::string scene_lo = edited_scene(lo, e);
  e.pressure = "1.2e5";
  const std::string scene_hi = edited_scene(hi, e);
  const int p_lo = start_scene(scene_lo, lo, {"--threads", "1"});
  const int p_hi = start_scene(scene_hi, hi, {"--threads", "1"});
  const RunResult r_lo = wait_run(p_lo, lo), r_hi = wait_run(p_hi, hi);
  ASSERT_EQ(r_lo.status, 0) << r_lo.output;
  ASSERT_EQ(r_hi.status, 0) << r_hi.output;
  EXPECT_FALSE(std::filesystem::exists(hi + "/failures.h5") &&
               !read_doubles(hi + "/failures.h5", "bond").empty())
      << "an unbreakable bond broke";

  const auto d1 = displacements(lo), d2 = displacements(hi);
  ASSERT_EQ(d1.size(), d2.size());
  double s12 = 0.0, s11 = 0.0, r2 = 0.0;
  for (std::size_t i = 0; i < d1.size(); ++i) {
    s12 += d1[i] * d2[i];
    s11 += d1[i] * d1[i];
  }
  const double ls = s12 / s11, max_ratio = largest(d2) / largest(d1);
  for (std::size_t i = 0; i < d1.size(); ++i) r2 += (d2[i] - ls * d1[i]) * (d2[i] - ls * d1[i]);
  const double misfit = std::sqrt(r2 / (ls * ls * s11));  // relative rms of d2 - ls d1
  std::printf(
      "largest displacement %.4e m at 60 kPa, %.4e m at 120 kPa: ratio %.5f; least-squares "
      "ratio %.5f, relative misfit %.4e (runs %.1f s, %.1f s)\n",
      largest(d1), largest(d2), max_ratio, ls, misfit, r_lo.seconds, r_hi.seconds);
  // Measured (this build; the runs are deterministic): largest displacement ratio 1.973,
  // least-squares ratio 1.975, relative misfit 0.007. The response is linear only while the
  // grains move a small part of a cell: the channels' partly solid cells stay where the bonds
  // were made while the cores move, and B(gamma) is steep near the channels' gamma = 0.974, so
  // the conductance at a core's edge changes faster than linearly with its displacement. The
  // same pair over 4 ms (largest displacements 20 and 30 um, 0.025 and 0.04 cells) gives a
  // ratio of 1.50; 120 and 240 kPa over 1 ms give 1.79 (measured with the unconfined sample;
  // the walls that held the outline grains before kept them within a few um, and the ratio at
  // 1.98). So the pressures and the time are small enough that the largest displacement stays
  // below 0.02 cells. At 120 kPa the lattice density varies by dp / (rho c_s^2) = 1.6 % and the
  // inviscid inlet speed sqrt(2 dp / rho) has Mach 0.18 (fluid.log). The tolerances (5 % on the
  // ratios, 0.15 on the misfit) are 2 and 20 times the measured departures; a response
  // quadratic in the pressure (ratio 4) or one without the fluid's load (ratio 1, or no
  // displacement) fails them.
  ASSERT_GT(largest(d1), 0.0);
  EXPECT_NEAR(max_ratio, 2.0, 0.05 * 2.0);
  EXPECT_NEAR(ls, 2.0, 0.05 * 2.0);
  EXPECT_LT(misfit, 0.15);
}

// Uniform thresholds (no Weibull scatter): the first bond to break is the one most strained,
// which the injection strains most where the stress concentrates: at the tip of the
// pre-crack or on the rim of the hole. "Near" is within two element sizes, the element size
// being sqrt(sample area / elements).
TEST(Hydrofrac, UniformThresholdsBreakFirstAtTheCrackTipOrTheHole) {
  const std::string out = fresh_out_dir("hydrofrac_uniform");
  Edit e;
  e.heterogeneous = false;
  e.duration = "5.0e-4";  // the first bond breaks at 0.21 ms
  const RunResult r = run_scene(edited_scene(out, e), out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<hsize_t> dims;
  read_doubles(out + "/sample.h5", "triangles", &dims);
  const double h = std::sqrt(kSampleArea / static_cast<double>(dims[0]));

  const auto time = read_doubles(out + "/failures.h5", "time");
  const auto pos = read_doubles(out + "/failures.h5", "position");
  const auto bond = read_doubles(out + "/failures.h5", "bond");
  ASSERT_GT(time.size(), 0u) << "no bond broke";
  const std::size_t first = std::min_element(time.begin(), time.end()) - time.begin();
  const double x = pos[3 * first], y = pos[3 * first + 1];
  const double to_tip = std::hypot(x - kTipX, y - kTipY);
  const double from_rim = std::abs(std::hypot(x - kHoleX, y - kHoleY) - kHoleR);
  std::printf(
      "%zu bonds broke; the first at t = %.4e s, (%.4f, %.4f) m: %.4f m from the crack tip, "
      "%.4f m from the hole rim (element size %.4f m; run %.1f s)\n",
      time.size(), time[first], x, y, to_tip, from_rim, h, r.seconds);
  std::vector<std::size_t> order(time.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return time[a] < time[b]; });
  for (std::size_t i : order)
    std::printf("  bond %.0f at t = %.4e s, (%.4f, %.4f) m, r = %.4f m\n", bond[i], time[i],
                pos[3 * i], pos[3 * i + 1],
                std::hypot(pos[3 * i] - kHoleX, pos[3 * i + 1] - kHoleY));
  EXPECT_TRUE(to_tip < 2.0 * h || from_rim < 2.0 * h)
      << "first failure at (" << x << ", " << y << ")";
}
