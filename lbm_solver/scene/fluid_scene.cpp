#include "scene/fluid_scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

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
  struct Source {
    std::string key, what;
    const FaceCondition* condition;
  };
  std::vector<Source> sources;
  for (int f = 0; f < scene::kFaces; ++f)
    sources.push_back(
        {std::string("fluid.boundaries.") + scene::kFaceNames[f], "velocity", &s.fluid.faces[f]});
  for (const InletSpec& in : s.fluid.inlets)
    sources.push_back({"fluid.inlets", "a velocity inlet", &in.condition});
  for (const Source& src : sources) {
    const double mach = condition_speed(*src.condition) / scene::kLatticeSoundSpeed;
    if (mach > s.fluid.max_mach)
      s.fail(src.key, src.what + " gives lattice Mach " + std::to_string(mach) +
                          " above fluid.lattice.max_mach = " + std::to_string(s.fluid.max_mach) +
                          "; lower it or run.dt, or raise dx");
  }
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
