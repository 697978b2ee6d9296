#pragma once
// One lattice update over the interior: pull streaming (boundaries already applied to the
// ghost cells), then the scene's collision operator, or the partially saturated collision of
// Noble & Torczynski (seed eqs. 12-14) in cells that solids cover. Forces on particles are minus
// the momentum the fluid gains there (see the erratum on eqs. 15-16 in the design notes).
#include <cstddef>
#include <vector>

#include "collision/registry.hpp"
#include "coverage.hpp"
#include "grid.hpp"
#include "psm_cell.hpp"

namespace porefrac::lbm {

struct LinkLoad {  // lattice units; force on the link's particle and torque about its centre
  double force[3], torque[3];
};

struct StepResult {
  bool healthy = true;  // density stayed in (kMinDensity, kMaxDensity), speed below kMaxSpeed
};

inline constexpr double kMinDensity = 0.5, kMaxDensity = 2.0, kMaxSpeed = 0.5;

struct UpdateOptions {
  Collision collision;  // default: the first operator of the registry (BGK)
  double tau = 0.8;
  double accel[3] = {0.0, 0.0, 0.0};
  bool weight_is_fraction = false;  // fluid.lattice.solid_weight = "fraction"
  SolidOperator solid_operator = SolidOperator::kBounceBackNonEquilibrium;
  SolidWeight solid_weight() const { return {tau, weight_is_fraction}; }
};

// Advances g by one step. loads gets one entry per moving coverage link, particle by particle
// (Coverage::load_of).
template <class T>
StepResult collide_stream(Grid<T>& g, const UpdateOptions& opt, const Coverage& cov,
                          const std::vector<ParticleMotion>& p, std::vector<LinkLoad>& loads);

// Rows run W cells at a time on AVX-512 or AVX2 where the processor has them (same bits as
// the portable loop; next is then written with non-temporal stores). Tests that compare the
// paths cap the instruction set: kPortable sends every row through the portable loop.
enum class VectorRows { kPortable = 0, kAvx2 = 1, kBest = 2 };
void limit_vector_rows(VectorRows limit);

// Sums link loads per particle in cell order: bit-identical for any thread count. Static
// solids (particle < 0) feel no force.
void sum_loads(const Coverage& cov, const std::vector<LinkLoad>& loads, std::size_t n_particles,
               std::vector<LinkLoad>& per_particle);

// out = (a + b) / 2 per particle. Fully covered PSM cells flip their fluid velocity about the
// particle's every step (u -> 2 v_p - u), so the raw load carries a period-2 oscillation of
// amplitude 2 rho_f V v_p that destabilises light particles; the two-step mean removes it.
void average_loads(const std::vector<LinkLoad>& a, const std::vector<LinkLoad>& b,
                   std::vector<LinkLoad>& out);

}  // namespace porefrac::lbm
