#include "scene/fluid_scene.hpp"

#include "run/units.hpp"

namespace porefrac::lbm {

double FluidScene::expected_lattice_speed(double particle_speed) const {
  const double u = fluid.velocity_scale > 0.0 ? fluid.velocity_scale : particle_speed;
  return u * run.dt / fluid.dx;
}

void check_mach(const FluidScene& s, double particle_speed) {
  const double mach = s.expected_lattice_speed(particle_speed) / scene::kLatticeSoundSpeed;
  if (mach > s.fluid.max_mach)
    s.fail("fluid.lattice.dx",
           "expected Mach number " + std::to_string(mach) + " exceeds fluid.lattice.max_mach = " +
               std::to_string(s.fluid.max_mach) + "; lower run.dt or raise dx (or viscosity)");
}

FluidScene load_fluid_scene(const std::string& file, const std::string& program) {
  const toml::table root = scene::parse_scene_file(file);
  FluidScene s;
  static_cast<scene::RunScene&>(s) = scene::read_run_scene(root, file);
  if (!s.has_fluid) s.fail(scene::kFluidRole, "missing (" + program + " needs it)");
  const scene::TableReader top(root, "", file);
  s.fluid = read_fluid(top.table(scene::kFluidRole), s.run, s.domain);
  check_mach(s, 0.0);
  return s;
}

}  // namespace porefrac::lbm
