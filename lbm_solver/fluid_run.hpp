#pragma once
// The fluid process: with a solid in the run, receives SHAPES once (which says whether the solid
// takes loads and sends bonds) and KINEMATICS every step, imprints the particles, advances the
// lattice one step and publishes the HYDRO loads.
#include "run/process_options.hpp"
#include "scene/fluid_scene.hpp"

namespace porefrac::lbm {

int run_fluid(const FluidScene& scene, const process::ProcessOptions& options);

}  // namespace porefrac::lbm
