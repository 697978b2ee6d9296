#pragma once
// Macroscopic fields for output, probes and diagnostics, from the grid's current state
// (boundaries applied, before the next update).
#include <array>
#include <string>
#include <vector>

#include "coverage.hpp"
#include "grid.hpp"
#include "run/state_file.hpp"
#include "run/units.hpp"

namespace porefrac::lbm {

// A cropped, strided sub-grid of the interior cells: [lo, hi) with step stride.
struct FieldWindow {
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
  int stride = 1;
  std::array<int, 3> extent() const {
    std::array<int, 3> e{};
    for (int a = 0; a < 3; ++a) e[a] = (hi[a] - lo[a] + stride - 1) / stride;
    return e;
  }
};

struct FluidFields {                   // SI, (nz, ny, nx) row-major over the window, x fastest
  std::vector<double> pressure;        // gauge pressure relative to the initial density, Pa
  std::vector<double> velocity;        // m/s, 3 per cell
  std::vector<double> solid_fraction;  // summed over solids, capped at 1
};

// Density and velocity (lattice units, force shift included) of one interior cell.
template <class T>
void cell_state(const Grid<T>& g, std::size_t cell, const double accel[3], double& rho,
                double u[3]);

// Cells wholly covered by solids get the solids' velocity (gamma-weighted), not the scheme's.
template <class T>
FluidFields compute_fields(const Grid<T>& g, const Coverage& cov,
                           const std::vector<ParticleMotion>& particles, const double accel[3],
                           const scene::LatticeUnits& units, const FieldWindow& window);

// Writes DIR/fluid_NNNNNN.h5 and rewrites DIR/fluid.xdmf.
class FieldWriter {
 public:
  FieldWriter(std::string dir, const FieldWindow& window, double dx);
  void write(std::int64_t step, double time, const FluidFields& f);
  void save(io::StateWriter& out) const;  // the snapshots listed in fluid.xdmf so far
  void load(io::StateReader& in);

 private:
  std::string dir_;
  std::array<int, 3> cells_;
  std::array<double, 3> origin_;
  double spacing_;
  std::vector<std::pair<double, std::string>> written_;
};

// First interior cell (x fastest, then y, then z) whose density or speed is out of the stable
// band, described for the user; empty if all are in band.
template <class T>
std::string locate_blowup(const Grid<T>& g, double dx);

}  // namespace porefrac::lbm
