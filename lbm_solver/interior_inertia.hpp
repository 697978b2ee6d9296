#pragma once
// The inertia of the fluid inside the particles (fluid.lattice.interior_fluid_correction).
#include <vector>

#include "lbm_model.hpp"

namespace porefrac::lbm {

// In cells wholly inside a particle the scheme moves the fluid with the particle, and the load
// it reports includes the rate of change of that fluid's momentum: the particle would carry the
// fluid of its own volume as extra inertia (twice the potential-flow added mass of a sphere).
// Adds it back: the interior fluid's mass times the change of velocity over the step, its
// inertia tensor times the change of angular velocity. last: velocity and angular velocity of
// each particle at the step before (lattice units; the fluid starts at rest).
void add_interior_inertia(const FluidModel& model, const std::vector<ParticleMotion>& now,
                          std::vector<double>& last, std::vector<LinkLoad>& raw);

}  // namespace porefrac::lbm
