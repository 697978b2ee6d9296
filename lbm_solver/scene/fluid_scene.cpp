#include "scene/fluid_scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "boundary/registry.hpp"
#include "run/faces.hpp"
#include "run/units.hpp"

namespace porefrac::lbm {

namespace {

// Speed of a velocity condition (lattice units; 0 for any other condition).
double condition_speed(const FaceCondition& c) {
  const auto* v = std::get_if<Velocity>(&c);
  return v ? std::sqrt(v->velocity[0] * v->velocity[0] + v->velocity[1] * v->velocity[1] +
                       v->velocity[2] * v->velocity[2])
           : 0.0;
}

// Velocity faces and inlets set the fluid's speed themselves: one above the Mach bound is
// refused naming its key (an impulsive inlet also sends pressure waves faster than that).
void check_inlet_mach(const FluidScene& s) {
  const double limit = s.fluid.max_mach * scene::kLatticeSoundSpeed;
  for (int f = 0; f < scene::kFaces; ++f)
    if (condition_speed(s.fluid.faces[f]) > limit)
      s.fail(std::string("fluid.boundaries.") + scene::kFaceNames[f],
             "velocity gives lattice Mach " +
                 std::to_string(condition_speed(s.fluid.faces[f]) / scene::kLatticeSoundSpeed) +
                 " above fluid.lattice.max_mach = " + std::to_string(s.fluid.max_mach) +
                 "; lower it or run.dt, or raise dx");
  for (const InletSpec& in : s.fluid.inlets)
    if (condition_speed(in.condition) > limit)
      s.fail("fluid.inlets",
             "a velocity inlet gives lattice Mach " +
                 std::to_string(condition_speed(in.condition) / scene::kLatticeSoundSpeed) +
                 " above fluid.lattice.max_mach = " + std::to_string(s.fluid.max_mach) +
                 "; lower it or run.dt, or raise dx");
}

}  // namespace

double FluidScene::expected_lattice_speed(double particle_speed) const {
  const double u = fluid.velocity_scale > 0.0 ? fluid.velocity_scale : particle_speed;
  double speed = u * run.dt / fluid.dx;
  for (const FaceCondition& c : fluid.faces) speed = std::max(speed, condition_speed(c));
  for (const InletSpec& in : fluid.inlets) speed = std::max(speed, condition_speed(in.condition));
  return speed;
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
  check_inlet_mach(s);
  check_mach(s, 0.0);
  return s;
}

}  // namespace porefrac::lbm
