// Lattice update speed against the machine's memory bandwidth, measured in the same run.
// Prints million lattice updates per second (MLUPS) for pure fluid and for a lattice with
// about 30 % partially saturated cells, at 1 and 2 threads, and the ratio of the bytes the
// kernel must move to what a STREAM-like triad achieves.
//   usage: lbm_bench [nx ny nz] [steps]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "lbm_model.hpp"

namespace {

using namespace porefrac::lbm;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// a = b + s c over arrays far larger than the caches; 3 x 8 bytes per element (STREAM's
// convention, which does not count the write-allocate read of a).
double triad_gbs(int threads) {
  omp_set_num_threads(threads);
  const std::size_t n = std::size_t(1) << 26;
  std::vector<double> a(n), b(n, 1.0), c(n, 2.0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) a[i] = 0.0;  // first touch by the threads that use it
  double best = 1e300;
  for (int rep = 0; rep < 6; ++rep) {
    const auto t0 = Clock::now();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
    best = std::min(best, seconds_since(t0));
  }
  return 3.0 * 8.0 * n / best / 1e9;
}

struct Case {
  std::string name;
  Collision collision;
  bool single;
  bool solids;
};

// A cubic array of fixed spheres that makes about 30 % of the cells partially saturated.
std::vector<ParticleMotion> sphere_array(int nx, int ny, int nz) {
  std::vector<ParticleMotion> p;
  const int spacing = 16;
  for (int k = spacing / 2; k < nz; k += spacing)
    for (int j = spacing / 2; j < ny; j += spacing)
      for (int i = spacing / 2; i < nx; i += spacing)
        p.push_back(ParticleMotion{{i + 0.0, j + 0.0, k + 0.0}, {0, 0, 0}, {0, 0, 0}, 6.4});
  return p;
}

void run_case(const Case& c, int nx, int ny, int nz, int steps, int threads, double triad) {
  omp_set_num_threads(threads);
  ModelSetup s;
  s.cells = {nx, ny, nz};
  s.update.collision = c.collision;
  s.update.tau = 0.8;
  s.single_precision = c.single;
  for (auto& f : s.boundaries.faces) f = Periodic{};
  auto m = make_model(s);
  std::size_t covered = 0;
  if (c.solids) {
    const auto p = sphere_array(nx, ny, nz);
    m->set_particles(p);
    covered = m->partially_saturated_cells();
  }
  std::vector<LinkLoad> loads;
  const std::size_t n_particles = c.solids ? sphere_array(nx, ny, nz).size() : 0;
  for (int n = 0; n < 3; ++n) {  // warm-up: page in both grids
    m->apply_boundaries();
    m->advance(n_particles, loads);
  }
  const auto t0 = Clock::now();
  for (int n = 0; n < steps; ++n) {
    m->apply_boundaries();
    m->advance(n_particles, loads);
  }
  const double t = seconds_since(t0);
  const double cells = static_cast<double>(nx) * ny * nz;
  const double mlups = cells * steps / t / 1e6;
  // Two-grid pull: read 15 values, write 15; the fluid rows store non-temporally, so the
  // target is not read first (the PSM rows still read it: their traffic is undercounted).
  const double bytes = (c.single ? 4.0 : 8.0) * 15.0 * 2.0;
  const double gbs = mlups * 1e6 * bytes / 1e9;
  std::printf("%-22s %7d %9.1f %13.1f %10.0f%% %9.1f%%\n", c.name.c_str(), threads, mlups, gbs,
              100.0 * gbs / triad, 100.0 * covered / cells);
}

}  // namespace

int main(int argc, char** argv) {
  int nx = 128, ny = 128, nz = 64, steps = 40;
  if (argc >= 4) {
    nx = std::atoi(argv[1]);
    ny = std::atoi(argv[2]);
    nz = std::atoi(argv[3]);
  }
  if (argc >= 5) steps = std::atoi(argv[4]);
  const Case cases[] = {{"bgk double", Bgk{}, false, false},
                        {"trt double", Trt{}, false, false},
                        {"bgk single", Bgk{}, true, false},
                        {"bgk double, 30% psm", Bgk{}, false, true},
                        {"trt double, 30% psm", Trt{}, false, true}};
  std::printf(
      "lattice %d x %d x %d, %d steps, D3Q15; kernel traffic counted as 240 B/update "
      "(double) or 120 B (single): two grids, pull, non-temporal stores\n",
      nx, ny, nz, steps);
  for (int threads : {1, 2}) {
    const double triad = triad_gbs(threads);
    std::printf("\nSTREAM-like triad, %d thread(s): %.1f GB/s\n", threads, triad);
    std::printf("%-22s %7s %9s %13s %11s %10s\n", "case", "threads", "MLUPS", "kernel GB/s",
                "of triad", "PSM cells");
    for (const Case& c : cases) run_case(c, nx, ny, nz, steps, threads, triad);
  }
  return 0;
}
