// Lattice update speed against the machine's memory bandwidth, measured in the same run.
// Prints million lattice updates per second (MLUPS) for pure fluid and for a lattice with
// about 30 % partially saturated cells, at 1 and 2 threads, and the ratio of the bytes the
// kernel must move to what a STREAM-like triad achieves; and the rate of a whole step, with
// the boundary fill.
//   usage: lbm_bench [nx ny nz] [steps] [repeats] [case]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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

enum class Solids { kNone, kSpheres, kGrains, kBlocks, kBlocksUpdated };

struct Case {
  std::string name;
  Collision collision;
  bool single;
  Solids solids;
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

// The hydrofracturing scene's mix (lbm_solver/flow_channels.hpp): square grains 10 cells wide
// through the whole depth, on a 16-cell pitch, their edges mid-cell, and the 6-cell gaps between
// them static flow channels of solid fraction 0.8. About 40 % of the cells are grain, 60 %
// channel, and the cells on a grain's edge hold both.
constexpr double kPitch = 16.0, kGrain = 10.0, kEdge = 6.3;

std::vector<ParticleMotion> grains(int nx, int ny, int nz, const ConvexPolyhedron& core) {
  std::vector<ParticleMotion> p;
  for (double y = kEdge + kGrain / 2; y < ny; y += kPitch)
    for (double x = kEdge + kGrain / 2; x < nx; x += kPitch) {
      ParticleMotion m{{x, y, nz / 2.0}, {0, 0, 0}, {0, 0, 0}, 0.0};
      m.core = &core;
      p.push_back(m);
    }
  return p;
}

SignedDistance channels() {  // negative outside the grains' squares
  return [](const double x[3]) {
    double d = -1e300;
    for (int a = 0; a < 2; ++a) {
      const double u = x[a] - kEdge - kPitch * std::floor((x[a] - kEdge) / kPitch);
      d = std::max(d, std::abs(u - kGrain / 2) - kGrain / 2);
    }
    return -d;
  };
}

// Static blocks 26 cells square through the whole depth on a 32-cell pitch (66 % of the cells),
// whose interiors sleep (dormant.hpp): the fluid cells and the blocks' rims are updated.
SignedDistance blocks() {
  return [](const double x[3]) {
    double d = -1e300;
    for (int a = 0; a < 2; ++a) {
      const double u = x[a] - 32.0 * std::floor(x[a] / 32.0);
      d = std::max(d, std::abs(u - 16.0) - 13.0);
    }
    return d;
  };
}

struct Result {
  double mlups, mean, gbs, triad, ratio, step, covered, asleep;  // fractions of the cells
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
  if (c.solids == Solids::kGrains) s.static_solids.emplace_back(channels(), 0.8);
  if (c.solids == Solids::kBlocks || c.solids == Solids::kBlocksUpdated)
    s.static_solids.emplace_back(blocks(), 1.0);
  if (c.solids == Solids::kBlocksUpdated) s.dormancy.which = SolidInteriors::kUpdate;
  auto m = make_model(s);
  const double cells = static_cast<double>(nx) * ny * nz;
  const ConvexPolyhedron core = box_polyhedron(kGrain / 2, kGrain / 2, nz / 2.0);
  const std::vector<ParticleMotion> p = c.solids == Solids::kSpheres ? sphere_array(nx, ny, nz)
                                        : c.solids == Solids::kGrains
                                            ? grains(nx, ny, nz, core)
                                            : std::vector<ParticleMotion>{};
  m->set_particles(p);
  out.covered = m->partially_saturated_cells() / cells;
  out.asleep = m->asleep_cells() / cells;
  std::vector<LinkLoad> loads;
  const std::size_t n_particles = p.size();
  for (int n = 0; n < 3; ++n) {  // warm-up: page in both grids
    m->apply_boundaries();
    m->advance(n_particles, loads);
  }
  double t_boundaries = 0.0, t_update = 0.0, best = 1e300;
  double t_cover = 0.0;
  for (int n = 0; n < steps; ++n) {
    const auto t0 = Clock::now();
    if (c.solids == Solids::kGrains) m->set_particles(p);  // imprinted every step, as they move
    const auto t1 = Clock::now();
    m->apply_boundaries();
    const auto t2 = Clock::now();
    m->advance(n_particles, loads);
    const double t = seconds_since(t2);
    t_cover += std::chrono::duration<double>(t1 - t0).count();
    t_boundaries += std::chrono::duration<double>(t2 - t1).count();
    t_update += t;
    best = std::min(best, t);
  }
  out.mlups = cells / best / 1e6;
  out.mean = cells * steps / t_update / 1e6;
  out.step = cells * steps / (t_update + t_boundaries + t_cover) / 1e6;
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
  const std::string only = argc >= 7 ? argv[6] : "";  // run the cases whose name has this
  if (nx < 1 || ny < 1 || nz < 1 || steps < 1 || repeats < 1) {
    std::fprintf(stderr,
                 "usage: lbm_bench [nx ny nz] [steps] [repeats] [case]  (numbers positive; case: "
                 "run only the cases whose name contains it)\n");
    return 2;
  }
  const std::vector<Case> cases = {
      {"bgk double", Bgk{}, false, Solids::kNone},
      {"trt double", Trt{}, false, Solids::kNone},
      {"bgk single", Bgk{}, true, Solids::kNone},
      {"bgk double, 30% psm", Bgk{}, false, Solids::kSpheres},
      {"trt double, 30% psm", Trt{}, false, Solids::kSpheres},
      {"bgk double, grains", Bgk{}, false, Solids::kGrains},
      {"bgk double, blocks", Bgk{}, false, Solids::kBlocks},
      {"bgk double, blocks all", Bgk{}, false, Solids::kBlocksUpdated}};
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
    auto chosen = [&](std::size_t c) { return cases[c].name.find(only) != std::string::npos; };
    for (int rep = 0; rep < repeats; ++rep)  // interleaved, so that drift spreads over all cases
      for (std::size_t c = 0; c < cases.size(); ++c)
        if (chosen(c)) results[c].push_back(run_case(cases[c], nx, ny, nz, steps, threads, triad));
    for (std::size_t c = 0; c < cases.size(); ++c)
      if (chosen(c)) print(cases[c], threads, results[c]);
    if (chosen(0) && chosen(3) && chosen(5))
      std::printf(
          "  BGK double with partially saturated cells: %.2f x the pure-fluid rate (medians); "
          "grains and channels: %.2f x\n",
          median_mlups(results[3]) / median_mlups(results[0]),
          median_mlups(results[5]) / median_mlups(results[0]));
    if (chosen(0) && chosen(6))
      std::printf(
          "  static blocks on %.0f %% of the cells, %.0f %% asleep: %.2f x the pure-fluid rate "
          "over all cells, %.2f x over the cells updated\n",
          100.0 * results[6][0].covered, 100.0 * results[6][0].asleep,
          median_mlups(results[6]) / median_mlups(results[0]),
          median_mlups(results[6]) * (1.0 - results[6][0].asleep) / median_mlups(results[0]));
  }
  return 0;
}
