#pragma once
// The [fluid] table: the physical fluid (density, viscosity, body force), boundaries, probes,
// static solids and field output; its [fluid.lattice] sub-table holds the numerics
// (resolution, collision operator, precision, imprinting, Mach limit). SI values as read;
// lattice values derived.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "boundary/registry.hpp"
#include "collision/registry.hpp"
#include "dormant.hpp"
#include "psm_cell.hpp"
#include "run/run_scene.hpp"
#include "run/toml_reader.hpp"

namespace porefrac::lbm {

using scene::Vec3;

struct InletSpec {          // a boundary on part of a face (the injection hole of seed fig. 6)
  int face = 0;             // 2 * axis + (0 low, 1 high)
  FaceCondition condition;  // derived: lattice units
  std::array<double, 2> min{}, max{};  // along the face's other two axes, increasing order, m
  std::array<int, 2> lo{}, hi{};       // derived: cell ranges [lo, hi)
};

struct ProbeSpec {
  std::string name;
  Vec3 position{};  // m
};

struct StaticSolidSpec {  // fixed solid or porous region, combined with the particles
  std::string shape;      // box or sphere
  Vec3 min{}, max{};      // box, m
  Vec3 centre{};          // sphere, m
  double radius = 0.0;    // sphere, m
  double gamma = 1.0;     // solid fraction inside, (0, 1]
};

struct FluidSpec {
  double density = 0.0;              // kg/m^3 (scene::FluidProperties)
  double viscosity = 0.0;            // kinematic, m^2/s (scene::FluidProperties)
  double dx = 0.0;                   // lattice spacing, m; this and below: [fluid.lattice]
  Collision collision;               // an operator of collision/registry.hpp, with its keys
  std::string precision = "double";  // double or single
  int sampling_depth = 2;            // boundary cells are sampled on a (2^depth)^3 sub-grid
  bool weight_is_fraction = false;   // solid_weight = "fraction": B = gamma, not B(gamma, tau)
  SolidOperator solid_operator = SolidOperator::kBounceBackNonEquilibrium;
  std::string particle_shape = "dilated";  // dilated or core (spheropolyhedra only)
  double velocity_scale = 0.0;  // expected largest speed, m/s (0: the solid's, from SHAPES)
  double max_mach = 0.3;
  bool average_force = true;               // publish the mean load of the last two steps
  bool interior_fluid_correction = false;  // add back the inertia of the fluid in the imprints
  SolidInteriors solid_interiors = SolidInteriors::kSkipStatic;  // static interiors asleep?
  double channel_gamma = 0.0;           // solid fraction of intact bonds' flow channels (0: none)
  double channel_permeability = 0.0;    // m^2; when given, channel_gamma is derived from it
  bool open_broken_channels = true;     // fracture-dependent conductivity (seed fig. 7a)
  bool channel_drag_to_grains = false;  // the channels' virtual solid loads the bonded grains
  double max_density_variation = 0.05;  // bound on dRho/rho from the pressure conditions
  // The rest: [fluid] itself.
  Vec3 body_force{};                // acceleration of the fluid, m/s^2 (pressure gradient / rho)
  double pressure_ramp = 0.0;       // s: pressure conditions rise linearly from 0 gauge
  std::int64_t output_every = 0;    // fluid field interval, steps (0: first and last)
  Vec3 output_min{}, output_max{};  // crop box, m (default: whole box)
  int output_stride = 1;
  std::array<FaceCondition, 6> faces;  // indexed by scene::Face; derived: lattice units
  std::vector<InletSpec> inlets;
  std::vector<ProbeSpec> probes;
  std::int64_t probe_every = 1;  // steps
  std::vector<StaticSolidSpec> solids;
  std::array<int, 3> cells{};  // derived: lattice size
  double tau = 0.0;            // derived: relaxation time
  SolidWeight solid_weight() const { return {tau, weight_is_fraction}; }
};

FluidSpec read_fluid(const scene::TableReader& t, const scene::RunSpec& run,
                     const scene::DomainSpec& domain);

// The gamma of a uniform partly solid region whose permeability is t's `key` (m^2) at f's dx
// and tau (its lattice and weighting already read); refused where no gamma < 1 gives it.
double gamma_for_permeability(const scene::TableReader& t, const std::string& key,
                              const FluidSpec& f);

}  // namespace porefrac::lbm
