#pragma once
// Flow in the open channel (a broken bond) between two fixed polyhedral grains imprinted by the
// partially saturated method, and the plane Poiseuille (cubic-law) flux per unit depth
// q = g w^3 / (12 nu) of a slot of width w driven by the acceleration g (lattice units). Used
// by the tests (tests/lbm/open_channel_test.cpp) and the accuracy sweep (channel_accuracy.cpp).
#include <cmath>

#include "lbm_model.hpp"

namespace porefrac::checks {

struct ChannelFlux {
  double q;             // volumetric flux per unit depth (z): sum_j (1 - B_j) u_x(j)
  double q_unweighted;  // sum of u_x over the cells of solid fraction < 1, for comparison
  double q_exact;       // g w^3 / (12 nu) for the geometric width
  double g, nu;
  double gamma_lo, gamma_hi;  // sampled solid fractions of the cells the faces cut
  int steps;                  // steps run to the steady state
  double w_eff() const { return std::cbrt(12.0 * nu * q / g); }
};

// Two fixed grains, cores only (radius 0): boxes much larger than the lattice, the lower one
// below y = y0, the upper one above y = y0 + w. The lattice is periodic in x (flow) and z, so
// the flow is plane Poiseuille; beyond the grains in y sit no-slip walls, which only the fully
// solid cells see. Runs until u changes by less than tol (relative) over 500 steps.
ChannelFlux open_channel_flux(const lbm::Collision& c, double tau, double y0, double w,
                              int depth = 2, double tol = 1e-11);

}  // namespace porefrac::checks
