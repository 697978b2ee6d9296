// porefrac_stokes: a fluid solver without a lattice. Each sphere in a quiescent unbounded
// fluid feels the Stokes drag F = -6 pi mu r v and torque T = -8 pi mu r^3 omega; buoyancy is
// the solid's (effect buoyancy), as the protocol says. Useful for DEM-side studies, and as
// proof that the fluid role can be replaced: it speaks messages/PROTOCOL.md and nothing else.
#include <iostream>
#include <numbers>

#include "run/run_scene.hpp"
#include "run/solver_main.hpp"
#include "transport/process_endpoint.hpp"
#include "transport/solver_session.hpp"

namespace {

using namespace porefrac;
namespace ch = transport::channel;

porefrac::hydro_t stokes_loads(const porefrac::shapes_t& shapes, const porefrac::kinematics_t& k,
                               double mu) {
  if (k.n != shapes.n || k.id != shapes.id)
    throw process::RunAborted("KINEMATICS of step " + std::to_string(k.step) +
                              " does not list the particles of SHAPES");
  porefrac::hydro_t h;
  h.run_id = k.run_id;
  h.step = k.step;
  h.n = k.n;
  h.id = k.id;
  for (int i = 0; i < k.n; ++i) {
    const double r = shapes.radius[i];
    const double drag = 6.0 * std::numbers::pi * mu * r,
                 spin = 8.0 * std::numbers::pi * mu * r * r * r;
    h.force.push_back(
        {-drag * k.velocity[i][0], -drag * k.velocity[i][1], -drag * k.velocity[i][2]});
    h.torque.push_back({-spin * k.omega[i][0], -spin * k.omega[i][1], -spin * k.omega[i][2]});
  }
  return h;
}

// The physical fluid is all this solver reads of [fluid]; [fluid.lattice] belongs to lattice
// solvers and is passed over; any other key is something it does not model.
scene::RunScene load(const std::string& file) {
  const toml::table root = scene::parse_scene_file(file);
  scene::RunScene s = scene::read_run_scene(root, file);
  if (!s.has_fluid) s.fail(scene::kFluidRole, "missing (porefrac_stokes needs it)");
  if (!s.has_solid) s.fail(scene::kSolidRole, "missing (porefrac_stokes needs particles to drag)");
  const scene::TableReader fluid = scene::TableReader(root, "", file).table(scene::kFluidRole);
  scene::read_fluid_properties(fluid);
  fluid.skip("lattice");
  try {
    fluid.reject_unknown();
  } catch (const scene::SceneError& e) {
    throw scene::SceneError(std::string(e.what()) + " (porefrac_stokes does not model it)");
  }
  return s;
}

int run(const scene::RunScene& scene, const process::ProcessOptions& options) {
  const double mu = scene.fluid_properties->density * scene.fluid_properties->viscosity;
  transport::Endpoint ep(transport::process_endpoint(options, "fluid", scene.run.seed));
  transport::SolverSession session(ep, "fluid", transport::liveness(options, scene.run));
  ep.listen<porefrac::shapes_t>(ch::kShapes);
  ep.listen<porefrac::kinematics_t>(ch::kKinematics);
  const auto shapes = session.await<porefrac::shapes_t>(ch::kShapes, ch::kOnce);
  if (!(shapes.exchange & porefrac::shapes_t::LOADS))
    throw process::RunAborted(
        "the solid takes no hydrodynamic loads (SHAPES.exchange), "
        "so porefrac_stokes has nothing to compute");
  for (int i = 0; i < shapes.n; ++i)
    if (shapes.kind[i] != porefrac::shapes_t::SPHERE)
      throw process::RunAborted("porefrac_stokes handles spheres only; particle " +
                                std::to_string(shapes.id[i]) + " is not one");
  std::cout << "fluid: Stokes drag on " << shapes.n << " spheres, mu = " << mu << " Pa s\n";
  session.hello("porefrac_stokes", {"stokes_drag"});
  std::int64_t checksum = 0;
  for (std::int64_t n = 0;; ++n) {
    const porefrac::step_t cmd = session.next_step(n);
    if (cmd.command == porefrac::step_t::FINISH) {
      session.finish(n, checksum);
      return 0;
    }
    const auto h =
        stokes_loads(shapes, session.await<porefrac::kinematics_t>(ch::kKinematics, n), mu);
    ep.publish(ch::kHydro, h);
    for (const auto& f : h.force)
      checksum = transport::checksum_bytes(f.data(), 3 * sizeof(double), checksum);
    session.done(n, checksum);
  }
}

}  // namespace

int main(int argc, char** argv) {
  return process::solver_main(argc, argv, "porefrac_stokes", "fluid", load, run);
}
