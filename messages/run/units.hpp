#pragma once
// SI <-> lattice unit conversion, in one place (seed eq. 2). Lattice units: dx = dt = 1,
// fluid density 1, sound speed 1/sqrt(3).
#include <cmath>

namespace porefrac::scene {

inline constexpr double kLatticeSoundSpeed = 0.57735026918962576;  // 1/sqrt(3)
inline constexpr double kMinTau = 0.505;  // smallest relaxation time a scene may ask for

inline double relaxation_time(double viscosity, double dx, double dt) {
  return 0.5 + 3.0 * viscosity * dt / (dx * dx);
}

// Terminal speed of a sphere in unbounded Stokes flow, an upper estimate for small Re.
inline double stokes_terminal_speed(double radius, double density, double fluid_density,
                                    double viscosity, double gravity) {
  return 2.0 / 9.0 * std::abs(density - fluid_density) / (fluid_density * viscosity) * gravity *
         radius * radius;
}

struct LatticeUnits {
  double dx, dt, density;  // SI size of one lattice unit of length, time and density
  double length(double si) const { return si / dx; }
  double velocity(double si) const { return si * dt / dx; }
  double accel(double si) const { return si * dt * dt / dx; }
  double pressure(double si) const { return si * dt * dt / (density * dx * dx); }
  double to_si_velocity(double lu) const { return lu * dx / dt; }
  double to_si_force(double lu) const { return lu * density * dx * dx * dx * dx / (dt * dt); }
  double to_si_torque(double lu) const { return to_si_force(lu) * dx; }
  double to_si_pressure(double lu) const { return lu * density * dx * dx / (dt * dt); }
};

}  // namespace porefrac::scene
