#pragma once
// What the pressure boundary conditions imply before any step: the density variation they
// impose, dRho/rho = dp / (rho c_s^2), and the inviscid (Bernoulli) upper bound on the speed
// they can drive, sqrt(2 dp / rho). A lattice fluid is weakly compressible, so a large dp
// makes a density (and Mach) error the scene must refuse.
#include "scene/fluid_spec.hpp"

namespace porefrac::lbm {

struct PressureBounds {
  double delta_p = 0.0;            // largest pressure difference, initial state included, Pa
  double density_variation = 0.0;  // dRho / rho
  double speed = 0.0;              // Bernoulli bound, m/s
  double mach = 0.0;               // of that speed
};

PressureBounds pressure_bounds(const FluidSpec& f, const scene::RunSpec& run);

}  // namespace porefrac::lbm
