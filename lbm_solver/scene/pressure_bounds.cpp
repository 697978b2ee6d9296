#include "scene/pressure_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace porefrac::lbm {

PressureBounds pressure_bounds(const FluidSpec& f, const scene::RunSpec& run) {
  double lo = 1.0, hi = 1.0;  // lattice densities; the fluid starts at rest at 1
  auto add = [&](const FaceCondition& c) {
    if (const auto* p = std::get_if<Pressure>(&c)) {
      lo = std::min(lo, p->density);
      hi = std::max(hi, p->density);
    }
  };
  for (const auto& c : f.faces) add(c);
  for (const auto& in : f.inlets) add(in.condition);
  const scene::LatticeUnits u{f.dx, run.dt, f.density};
  PressureBounds b;
  b.density_variation = hi - lo;
  const double dp = b.density_variation * scene::kLatticeSoundSpeed * scene::kLatticeSoundSpeed;
  b.delta_p = u.to_si_pressure(dp);
  b.speed = u.to_si_velocity(std::sqrt(2.0 * dp));
  b.mach = std::sqrt(2.0 * dp) / scene::kLatticeSoundSpeed;
  return b;
}

}  // namespace porefrac::lbm
