#pragma once
// The lattice Boltzmann model of a scene, independent of messaging: grid, boundaries, static
// solids, particle coverage and the update, in the precision the scene asks for.
#include <memory>
#include <string>
#include <vector>

#include "boundary.hpp"
#include "collide_stream.hpp"
#include "dormant.hpp"
#include "fields.hpp"
#include "flow_channels.hpp"
#include "run/state_file.hpp"
#include "scene/fluid_scene.hpp"

namespace porefrac::lbm {

struct InteriorFluid {
  double mass = 0.0;
  double inertia[3][3] = {};
};

class FluidModel {
 public:
  virtual ~FluidModel() = default;
  // Imprints the particles (lattice units) for the coming update.
  virtual void set_particles(const std::vector<ParticleMotion>& p) = 0;
  // Flow channels of the bonds (seed section 3.1.1), partly solid while their bond holds.
  virtual void set_channels(const porefrac::bonds_t& bonds, double gamma) = 0;
  // From now on the drag on the closed channels' virtual solid goes to the grains their bonds
  // join (half each); ids: the particles' ids in the order of set_particles. Throws
  // std::runtime_error when a channel's grain is not among them.
  virtual void set_channel_drag(const std::vector<int>& ids) = 0;
  // Sum over the closed channels' cells of their solid fraction (cells).
  virtual double channel_solid() const = 0;
  // Opens the channels of these bonds (broken during the last step); returns how many opened.
  virtual std::size_t open_channels(const std::vector<std::int32_t>& bonds) = 0;
  // Fills the ghost cells; fields, probes and the update read the state after this.
  virtual void apply_boundaries() = 0;
  // Fraction in [0, 1] of the pressure conditions' gauge pressure applied from now on.
  virtual void set_pressure_ramp(double fraction) = 0;
  // One update; per_particle gets the hydrodynamic load on each particle (lattice units).
  virtual StepResult advance(std::size_t n_particles, std::vector<LinkLoad>& per_particle) = 0;
  virtual FluidFields fields(const FieldWindow& w) const = 0;
  // Density and velocity (lattice units) at a point, trilinear between cell centres.
  virtual void sample(const double p[3], double& rho, double u[3]) const = 0;
  virtual std::string locate_blowup() const = 0;
  virtual std::size_t boundary_links() const = 0;
  virtual std::size_t partially_saturated_cells() const = 0;
  // Cells inside solids that the update leaves out (dormant.hpp).
  virtual std::size_t asleep_cells() const = 0;
  // The fluid inside each particle's imprint of the last set_particles (lattice units): its mass
  // (sum of the cells' solid fractions) and inertia tensor about the particle's centre.
  virtual void interior_fluid(std::vector<InteriorFluid>& out) const = 0;
  // Checkpoint: the populations. Channels, particles and the ramp are set again by the run.
  virtual void save(io::StateWriter& out) const = 0;
  virtual void load(io::StateReader& in) = 0;
};

struct ModelSetup {  // lattice units
  std::array<int, 3> cells{};
  UpdateOptions update;
  BoundarySetup boundaries;
  int sampling_depth = 2;
  scene::LatticeUnits units{1.0, 1.0, 1.0};
  bool single_precision = false;
  Dormancy dormancy;
  std::vector<std::pair<SignedDistance, double>> static_solids;  // distance, gamma
};

ModelSetup model_setup(const FluidScene& scene);
std::unique_ptr<FluidModel> make_model(const ModelSetup& setup);

}  // namespace porefrac::lbm
