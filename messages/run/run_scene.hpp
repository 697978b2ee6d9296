#pragma once
// The part of a scene every process reads: [run], [domain], which solver tables are present,
// and the physical fluid (density, viscosity), which both solvers' physics needs. Each solver
// reads and validates its own table ([solid] in dem_solver/, [fluid] in lbm_solver/).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "run/toml_reader.hpp"

namespace porefrac::scene {

using Vec3 = std::array<double, 3>;

struct RunSpec {
  double dt = 0.0;                // coupled time step, s
  std::int64_t steps = 0;         // number of coupled steps
  std::int64_t output_every = 1;  // particle output interval, steps
  std::uint64_t seed = 1;
  double stall_timeout = 0.0;      // s one step may take before a solver counts as hung; 0: none
  double heartbeat_timeout = 5.0;  // s of heartbeat silence before a process counts as stopped
  // Checkpoints (checkpoint_interval): every so many simulated seconds, or every so many wall
  // seconds ("N min" in the scene); 0: none.
  double checkpoint_simulated = 0.0;
  double checkpoint_wall = 0.0;
  std::string solid_solver = "porefrac_dem";  // executable of the solid role
  std::string fluid_solver = "porefrac_lbm";  // executable of the fluid role
};

struct DomainSpec {
  Vec3 size{};     // box [0, size], m
  Vec3 gravity{};  // m/s^2
};

// The fluid as matter: all a fluid solver without a lattice needs, and what solid effects
// (buoyancy) read. Lattice numerics live in the fluid solver's own [fluid.lattice].
struct FluidProperties {
  double density = 0.0;    // kg/m^3
  double viscosity = 0.0;  // kinematic, m^2/s
};

// The roles of a run, in start order.
inline constexpr const char* kSolidRole = "solid";
inline constexpr const char* kFluidRole = "fluid";

struct RunScene {
  std::string file;
  RunSpec run;
  DomainSpec domain;
  bool has_solid = false;                           // a [solid] table: the run has a solid process
  bool has_fluid = false;                           // a [fluid] table: the run has a fluid process
  std::optional<FluidProperties> fluid_properties;  // present with [fluid]

  // Processes this scene needs, in start order: "solid", "fluid".
  std::vector<std::string> roles() const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
};

// Reads the shared part of an already parsed scene; throws SceneError naming file and key.
RunScene read_run_scene(const toml::table& root, const std::string& file);
// Parses the file and reads its shared part (what the coupler needs).
RunScene load_run_scene(const std::string& file);
// density and viscosity of a [fluid] table.
FluidProperties read_fluid_properties(const TableReader& fluid);

}  // namespace porefrac::scene
