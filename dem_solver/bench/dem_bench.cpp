// porefrac_dem_bench: DEM throughput in particle-steps per second, for bonded prism samples
// (the seed's rock: triangular prisms, contact + cohesion) and for sphere packs (contact), at
// 1 and 2 threads and several sizes (the cost should grow linearly with the particle count).
//   porefrac_dem_bench [steps]
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "model.hpp"
#include "solid_run.hpp"

using namespace porefrac;

namespace {

// Table 1 of the seed: K_n, K_t, mu, M_n, M_t, rho_s, h_t; a 2 mm cell.
constexpr double kKn = 2.1e5, kKt = 1.4e5, kMu = 0.4, kModulus = 1.75e6, kRho = 5000.0;
constexpr double kThickness = 4.8e-3, kCell = 2e-3, kRadius = 1e-4;
// Scenes are built with the largest substep count; the benchmark steps at half the estimate.
constexpr int kBuildSubsteps = 100000;
constexpr double kCoupledDt = 1e-3;

// [run], [domain] and the contact law of a box of nx x ny cells of height h; no walls.
std::string base(int n_side_x, int n_side_y, double height, const std::string& effects) {
  std::ostringstream os;
  os.precision(17);
  os << "[run]\ndt = " << kCoupledDt << "\nduration = " << kCoupledDt
     << "\noutput_interval = " << kCoupledDt << "\n[domain]\nsize = ["
     << n_side_x * kCell + 2 * kCell << ", " << n_side_y * kCell + 2 * kCell << ", " << height
     << "]\n[solid]\neffects = [" << effects << "]\nsubsteps = " << kBuildSubsteps
     << "\n[solid.contact]\nnormal_stiffness = " << kKn << "\ntangential_stiffness = " << kKt
     << "\nfriction = " << kMu << "\nrestitution = 0.5\n";
  return os.str();
}

dem::SolidScene prism_scene(int nx, int ny) {
  std::ostringstream os;
  os.precision(17);
  os << base(nx, ny, 2 * kThickness, "\"particle_contact\", \"cohesion\"")
     << "[solid.bonds]\nnormal_modulus = " << kModulus << "\ntangential_modulus = " << kModulus
     << "\nthreshold = 1.0\nthreshold_is = \"mean\"\n"  // unbreakable here
     << "[[solid.prism_grid]]\nradius = " << kRadius << "\ndensity = " << kRho << "\norigin = ["
     << kCell << ", " << kCell << ", " << 0.5 * kThickness << "]\ncell = [" << kCell << ", "
     << kCell << ", " << kThickness << "]\nnx = " << nx << "\nny = " << ny << "\n";
  return dem::solid_scene_from_text(os.str(), "bench");
}

dem::SolidScene sphere_scene(int nx, int ny, int nz) {
  std::ostringstream os;
  os.precision(17);
  os << base(nx, ny, (nz + 2) * kCell, "\"particle_contact\"");
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        os << "[[solid.spheres]]\nradius = " << 0.5 * kCell << "\ndensity = " << kRho
           << "\nposition = [" << (i + 1.5) * kCell << ", " << (j + 1.5) * kCell << ", "
           << (k + 1.5) * kCell << "]\nvelocity = [" << 0.01 * std::sin(i + 2.0 * j) << ", "
           << 0.01 * std::cos(3.0 * k + j) << ", 0.0]\n";
  return dem::solid_scene_from_text(os.str(), "bench");
}

// Gives every body a small deterministic velocity so that bonds and contacts work.
void stir(dem::Model& m) {
  for (std::size_t i = 0; i < m.bodies.size(); ++i)
    m.bodies.v[i] += dem::Vec3(1e-3 * std::sin(1.7 * i), 1e-3 * std::cos(2.3 * i), 0.0);
}

void measure(const char* what, const dem::SolidScene& s, int steps) {
  for (int threads : {1, 2}) {
    auto model = dem::build_model(s);
    stir(*model);
    omp_set_num_threads(threads);
    const double dt = 0.5 * model->critical;
    dem::advance(*model, 0.0, 2 * dt, 2);  // warm-up: neighbour list, springs
    const auto t0 = std::chrono::steady_clock::now();
    dem::advance(*model, 0.0, dt * steps, steps);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double n = static_cast<double>(model->bodies.size());
    std::printf(
        "%-16s %7.0f particles %6zu bonds  threads %d  %9.3g particle-steps/s  "
        "(%.2f us per particle-step, substep %.2g s)\n",
        what, n, model->bonds.size(), threads, n * steps / sec, 1e6 * sec / (n * steps), dt);
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 20;
  std::printf("porefrac_dem_bench: %d substeps per case, seed table 1 parameters\n", steps);
  // Bonded prisms: 2 nx ny particles.
  for (const auto& [nx, ny] : {std::pair{25, 20}, {50, 30}, {100, 50}, {150, 100}})
    measure("bonded prisms", prism_scene(nx, ny), steps);
  for (const auto& [nx, nz] : {std::pair{10, 10}, {15, 13}, {22, 21}, {32, 30}})
    measure("spheres", sphere_scene(nx, nx, nz), steps);
  return 0;
}
