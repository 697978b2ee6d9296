#pragma once
// The [solid] table: particles, walls, contact and bond laws, and the solid-side effects.
// Geometry that needs the DEM (convexity, overlaps, stability) is checked by the solid process.
#include <set>
#include <string>
#include <vector>

#include "run/run_scene.hpp"
#include "run/toml_reader.hpp"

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

struct ContactSpec {
  double normal_stiffness = 0.0;      // K_n, N/m
  double tangential_stiffness = 0.0;  // K_t, N/m
  double friction = 0.0;              // mu
  double restitution = 1.0;
  double skin = -1.0;  // Verlet skin, m (< 0: a tenth of the smallest bounding radius)
};

struct BondSpec {
  double normal_modulus = 0.0;      // M_n, Pa
  double tangential_modulus = 0.0;  // M_t, Pa
  double threshold = 0.0;           // eps_th^0
  bool threshold_is_mean = true;    // else the Weibull scale
  double weibull_shape = 0.0;       // m; 0 (and no heterogeneity): every bond gets eps_th^0
  double heterogeneity = 0.0;       // h_s (eq. 19, erratum); the DEM turns it into m
  double max_gap = -1.0;            // m; < 0: R_a + R_b
};

// Prescribed motion, for the prescribed-motion solid solver (porefrac_prescribed).
struct MotionSpec {
  std::string kind;         // empty (the DEM computes the motion), fixed, velocity, oscillation
  scene::Vec3 amplitude{};  // oscillation: x = x0 + A sin(2 pi f t), m
  double frequency = 0.0;   // oscillation, Hz
};

struct SolidSpec {
  std::set<std::string> effects;  // see known_solid_effects()
  int substeps = 1;
  double wall_stiffness = 0.0;  // N/m, linear normal spring (seed eq. 11)
  double restitution = 1.0;     // normal restitution against walls (1: no damping)
  double wall_tangential_stiffness = 0.0;
  double wall_friction = 0.0;
  std::set<std::string> walls;        // box faces that are walls (scene::kFaceNames)
  double damping = 0.0;               // global damping rate, 1/s
  double max_initial_overlap = -1.0;  // m; < 0: 1 % of the smallest radius
  std::vector<SphereSpec> spheres;
  std::vector<PrismSpec> prisms;
  std::vector<BoxSpec> boxes;
  std::vector<PrismGridSpec> prism_grids;
  ContactSpec contact;
  BondSpec bonds;
  MotionSpec motion;
};

// Effect names the solid process's own code refers to.
inline constexpr const char* kHydrodynamics = "hydrodynamics";
inline constexpr const char* kCohesion = "cohesion";

inline const std::set<std::string>& known_solid_effects() {
  static const std::set<std::string> k{"gravity",       "buoyancy",         kHydrodynamics,
                                       "wall_contact",  "particle_contact", kCohesion,
                                       "global_damping"};
  return k;
}

// Largest particle speed to expect, m/s: the initial speeds and, with a fluid, each sphere's
// unbounded Stokes terminal speed (an upper estimate at small Re). For the fluid's Mach check.
double expected_particle_speed(const scene::RunScene& run, const SolidSpec& solid);

SolidSpec read_solid(const scene::TableReader& t, const scene::DomainSpec& domain, bool has_fluid);

}  // namespace porefrac::dem
