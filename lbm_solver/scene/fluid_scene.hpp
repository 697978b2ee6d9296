#pragma once
// The scene as the fluid process reads it: the shared part ([run], [domain], the physical
// fluid) and its own [fluid] table, validated once. See launch/scenes/README.md.
#include "run/run_scene.hpp"
#include "scene/fluid_spec.hpp"

namespace porefrac::lbm {

struct FluidScene : scene::RunScene {
  FluidSpec fluid;
  // Largest expected fluid speed in lattice units: fluid.lattice.velocity_scale when given,
  // else `particle_speed` (m/s, the solid's estimate from SHAPES), or the fastest velocity
  // face or inlet when that is faster.
  double expected_lattice_speed(double particle_speed = 0.0) const;
};

// Reads and validates; throws scene::SceneError naming the file and key (also when the
// scene has no [fluid] table: `program` needs one).
FluidScene load_fluid_scene(const std::string& file, const std::string& program);

// Throws scene::SceneError when the expected Mach number exceeds fluid.lattice.max_mach.
void check_mach(const FluidScene& s, double particle_speed);

}  // namespace porefrac::lbm
