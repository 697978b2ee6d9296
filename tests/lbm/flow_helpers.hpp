#pragma once
// Small driver for flow validations: a model in lattice units (dx = dt = rho = 1), run to a
// steady state.
#include <cmath>
#include <memory>

#include "lbm_model.hpp"

namespace porefrac::lbm::test {

inline ModelSetup lattice_setup(int nx, int ny, int nz, double tau) {
  ModelSetup s;
  s.cells = {nx, ny, nz};
  s.update.tau = tau;
  return s;
}

inline void periodic(ModelSetup& s, int axis) {
  s.boundaries.faces[2 * axis] = Periodic{};
  s.boundaries.faces[2 * axis + 1] = Periodic{};
}

// Periodic in x and z, driven along x by the body force that gives plane Poiseuille flow of
// peak speed umax across a width w (lattice units).
inline ModelSetup driven_channel(int nx, int ny, int nz, double tau, Collision c, double umax,
                                 double w) {
  ModelSetup s = lattice_setup(nx, ny, nz, tau);
  s.update.collision = c;
  periodic(s, 0);
  periodic(s, 2);
  const double nu = (tau - 0.5) / 3.0;
  s.update.accel[0] = 8.0 * nu * umax / (w * w);
  return s;
}

inline FieldWindow whole(const ModelSetup& s) {
  FieldWindow w;
  w.hi = s.cells;
  return w;
}

// Steps until the velocity field changes by less than tol (relative, max norm) over `check`
// steps, or max_steps; returns the final fields.
inline FluidFields run_to_steady(FluidModel& m, const ModelSetup& s, int max_steps,
                                 double tol = 1e-10, int check = 500, std::size_t n_particles = 0) {
  std::vector<LinkLoad> loads;
  FluidFields last;
  for (int n = 1; n <= max_steps; ++n) {
    m.apply_boundaries();
    m.advance(n_particles, loads);
    if (n % check == 0) {
      m.apply_boundaries();
      FluidFields now = m.fields(whole(s));
      if (!last.velocity.empty()) {
        double diff = 0.0, size = 1e-300;
        for (std::size_t i = 0; i < now.velocity.size(); ++i) {
          diff = std::max(diff, std::abs(now.velocity[i] - last.velocity[i]));
          size = std::max(size, std::abs(now.velocity[i]));
        }
        if (diff < tol * size) return now;
      }
      last = std::move(now);
    }
  }
  m.apply_boundaries();
  return m.fields(whole(s));
}

// Velocity component a of cell (i, j, k) in fields over the whole grid.
inline double u_at(const FluidFields& f, const ModelSetup& s, int i, int j, int k, int a) {
  return f.velocity[3 * (i + s.cells[0] * (j + static_cast<std::size_t>(s.cells[1]) * k)) + a];
}

// Least-squares slope of log(err) against log(n).
inline double convergence_order(const std::vector<double>& n, const std::vector<double>& err) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = std::log(n[i]), y = std::log(err[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return -(m * sxy - sx * sy) / (m * sxx - sx * sx);
}

}  // namespace porefrac::lbm::test
