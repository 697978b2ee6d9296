// Lattice update speed against the machine's memory bandwidth, measured in the same run.
// Prints million lattice updates per second (MLUPS) for pure fluid and for a lattice with
// about 30 % partially saturated cells, at 1 and 2 threads, and the ratio of the bytes the
// kernel must move to what a STREAM-like triad achieves; and the rate of a whole step, with
// the boundary fill.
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
// convention, which does not count the write-allocate read of a). Measured again before every
// case, since a shared machine's bandwidth drifts.
class Triad {
 public:
  explicit Triad(int threads) : n_(std::size_t(1) << 25), a_(n_), b_(n_, 1.0), c_(n_, 2.0) {
    omp_set_num_threads(threads);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n_; ++i) a_[i] = 0.0;  // first touch by the threads that use it
  }
  double best_gbs() {  // best of 6
    double best = 1e300;
    for (int rep = 0; rep < 6; ++rep) {
      const auto t0 = Clock::now();
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n_; ++i) a_[i] = b_[i] + 3.0 * c_[i];
      best = std::min(best, seconds_since(t0));
    }
    return 3.0 * 8.0 * n_ / best / 1e9;
  }

 private:
  std::size_t n_;
  std::vector<double> a_, b_, c_;
};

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

struct Result {
  double mlups, mean, gbs, triad, ratio, step, covered;  // covered: fraction of cells
};

Result run_case(const Case& c, int nx, int ny, int nz, int steps, int threads, Triad& triad) {
  Result out{};
  out.triad = triad.best_gbs();
  omp_set_num_threads(threads);
  ModelSetup s;
  s.cells = {nx, ny, nz};
  s.update.collision = c.collision;
  s.update.tau = 0.8;
  s.single_precision = c.single;
  for (auto& f : s.boundaries.faces) f = Periodic{};
  auto m = make_model(s);
  const double cells = static_cast<double>(nx) * ny * nz;
  if (c.solids) {
    m->set_particles(sphere_array(nx, ny, nz));
    out.covered = m->partially_saturated_cells() / cells;
  }
  std::vector<LinkLoad> loads;
  const std::size_t n_particles = c.solids ? sphere_array(nx, ny, nz).size() : 0;
  for (int n = 0; n < 3; ++n) {  // warm-up: page in both grids
    m->apply_boundaries();
    m->advance(n_particles, loads);
  }
  double t_boundaries = 0.0, t_update = 0.0, best = 1e300;
  for (int n = 0; n < steps; ++n) {
    const auto t0 = Clock::now();
    m->apply_boundaries();
    const auto t1 = Clock::now();
    m->advance(n_particles, loads);
    const double t = seconds_since(t1);
    t_boundaries += std::chrono::duration<double>(t1 - t0).count();
    t_update += t;
    best = std::min(best, t);
  }
  out.mlups = cells / best / 1e6;
  out.mean = cells * steps / t_update / 1e6;
  out.step = cells * steps / (t_update + t_boundaries) / 1e6;
  // Two-grid pull: read 15 values, write 15; the fluid rows store non-temporally, so the
  // target is not read first (the PSM rows still read it: their traffic is undercounted).
  out.gbs = out.mlups * 1e6 * (c.single ? 4.0 : 8.0) * 15.0 * 2.0 / 1e9;
  out.ratio = out.gbs / out.triad;
  return out;
}

// The repetition with the median share of the triad, and the range of that share.
void print(const Case& c, int threads, std::vector<Result> r) {
  std::sort(r.begin(), r.end(), [](const Result& a, const Result& b) { return a.ratio < b.ratio; });
  const Result& m = r[r.size() / 2];
  std::printf("%-22s %7d %8.1f %8.1f %9.1f %7.1f %7.0f%% %5.0f-%.0f%% %8.1f %8.1f%%\n",
              c.name.c_str(), threads, m.mlups, m.mean, m.gbs, m.triad, 100.0 * m.ratio,
              100.0 * r.front().ratio, 100.0 * r.back().ratio, m.step, 100.0 * m.covered);
}

double median_mlups(std::vector<Result> r) {
  std::sort(r.begin(), r.end(), [](const Result& a, const Result& b) { return a.mlups < b.mlups; });
  return r[r.size() / 2].mlups;
}

}  // namespace

int main(int argc, char** argv) {
  int nx = 128, ny = 128, nz = 64, steps = 40, repeats = 3;
  if (argc >= 4) {
    nx = std::atoi(argv[1]);
    ny = std::atoi(argv[2]);
    nz = std::atoi(argv[3]);
  }
  if (argc >= 5) steps = std::atoi(argv[4]);
  if (argc >= 6) repeats = std::atoi(argv[5]);
  if (nx < 1 || ny < 1 || nz < 1 || steps < 1 || repeats < 1) {
    std::fprintf(stderr, "usage: lbm_bench [nx ny nz] [steps] [repeats]  (all positive)\n");
    return 2;
  }
  const std::vector<Case> cases = {{"bgk double", Bgk{}, false, false},
                                   {"trt double", Trt{}, false, false},
                                   {"bgk single", Bgk{}, true, false},
                                   {"bgk double, 30% psm", Bgk{}, false, true},
                                   {"trt double, 30% psm", Trt{}, false, true}};
  std::printf(
      "lattice %d x %d x %d, %d steps, %d repetitions, D3Q15; kernel traffic counted as 240 "
      "B/update (double) or 120 B (single): two grids, pull, non-temporal stores\n"
      "MLUPS: the update (collide_stream) in its best step, mean: over all steps; GB/s: MLUPS x "
      "traffic, against\nthe best of 6 STREAM-like triads (GB/s) run just before the case; each "
      "line is the repetition with\nthe median share of the triad, then the range of the share; "
      "step: mean MLUPS with the periodic faces' ghost fill\n\n",
      nx, ny, nz, steps, repeats);
  std::printf("%-22s %7s %8s %8s %9s %7s %8s %10s %8s %9s\n", "case", "threads", "MLUPS", "mean",
              "GB/s", "triad", "of triad", "range", "step", "PSM cells");
  for (int threads : {1, 2}) {
    Triad triad(threads);
    std::vector<std::vector<Result>> results(cases.size());
    for (int rep = 0; rep < repeats; ++rep)  // interleaved, so that drift spreads over all cases
      for (std::size_t c = 0; c < cases.size(); ++c)
        results[c].push_back(run_case(cases[c], nx, ny, nz, steps, threads, triad));
    for (std::size_t c = 0; c < cases.size(); ++c) print(cases[c], threads, results[c]);
    std::printf(
        "  BGK double with partially saturated cells: %.2f x the pure-fluid rate (medians)\n",
        median_mlups(results[3]) / median_mlups(results[0]));
  }
  return 0;
}
