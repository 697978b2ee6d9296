#pragma once
// The [solid] table: particles, substeps and the effects (each effect reads its own keys,
// see effects/registry.hpp).
// Geometry that needs the DEM (convexity, overlaps, stability) is checked by the solid process.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "effects/effect.hpp"
#include "run/run_scene.hpp"
#include "run/toml_reader.hpp"
#include "sample/sample_geometry.hpp"

namespace porefrac::dem {

// Per-particle keys shared by every particle kind.
struct ParticleCommon {
  double radius = 0.0;   // sphere radius, or dilation radius R of a spheropolyhedron, m
  double density = 0.0;  // kg/m^3
  scene::Vec3 velocity{};
  scene::Vec3 omega{};
  std::set<std::string> fixed;  // any of x, y, z, rotation, all
};

struct SphereSpec : ParticleCommon {
  scene::Vec3 position{};
};

// Triangular prism: the tile with corners a, b, c (same z) extruded by thickness along +z.
// The core is the tile eroded by radius, so that the dilated surfaces of tiles fill the tile.
struct PrismSpec : ParticleCommon {
  scene::Vec3 a{}, b{}, c{};
  double thickness = 0.0;
};

// Box of outer size `size` (core eroded by radius), rotated by the rotation vector `rotation`.
struct BoxSpec : ParticleCommon {
  scene::Vec3 centre{}, size{}, rotation{};
};

// A rectangle of nx x ny cells, each split into two right-triangle prisms (diagonals alternate).
struct PrismGridSpec : ParticleCommon {
  scene::Vec3 origin{};
  scene::Vec3 cell{};  // dx, dy, thickness
  int nx = 0, ny = 0;
  bool fix_left_x = false;  // the seed's symmetric boundary: x fixed at the left edge
};

// A meshed rock sample (seed section 3.1): one bonded triangular prism per element, spanning
// the sample's full thickness, moving in the plane (z fixed, no tilt).
struct SampleSpec : ParticleCommon {
  SampleGeometry geometry;
  bool fix_left_x = false;  // the seed's symmetric boundary: x fixed where grains touch x = min
};

// Prescribed motion, for the prescribed-motion solid solver (porefrac_prescribed).
struct MotionSpec {
  std::string kind;         // empty (the DEM computes the motion), fixed, velocity, oscillation
  scene::Vec3 amplitude{};  // oscillation: x = x0 + A sin(2 pi f t), m
  // oscillation: rotated by |Theta| sin(2 pi f t) about the fixed axis Theta / |Theta|, rad
  scene::Vec3 angular_amplitude{};
  double frequency = 0.0;  // oscillation, Hz
};

struct SolidSpec {
  std::set<std::string> effects;  // names from effects/registry.cpp
  // The effects' builders, in the registry's (force-sum) order; each read its own keys.
  std::vector<EffectBuilder> builders;
  int substeps = 1;
  double max_initial_overlap = -1.0;  // m; < 0: 1 % of the smallest radius
  std::vector<SphereSpec> spheres;
  std::vector<PrismSpec> prisms;
  std::vector<BoxSpec> boxes;
  std::vector<PrismGridSpec> prism_grids;
  std::optional<SampleSpec> sample;
  MotionSpec motion;
};

// Largest particle speed to expect, m/s: the initial speeds and, with a fluid, each sphere's
// unbounded Stokes terminal speed (an upper estimate at small Re). For the fluid's Mach check.
double expected_particle_speed(const scene::RunScene& run, const SolidSpec& solid);

SolidSpec read_solid(const scene::TableReader& t, const scene::RunScene& run);

}  // namespace porefrac::dem
