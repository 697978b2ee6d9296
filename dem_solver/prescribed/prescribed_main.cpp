// porefrac_prescribed: a solid solver whose particles follow the scene's [solid.motion]
// (fixed, constant velocity, or oscillation in place and angle) instead of Newton's laws. It
// records the hydrodynamic loads the fluid reports, for drag and flow-past-body studies, and proves
// that the solid role can be replaced: it speaks messages/PROTOCOL.md and nothing else.
#include <cmath>
#include <iostream>
#include <numbers>

#include "effects/registry.hpp"
#include "messages_out.hpp"
#include "model.hpp"
#include "particle_writer.hpp"
#include "run/solver_main.hpp"
#include "transport/process_endpoint.hpp"
#include "transport/solver_session.hpp"

namespace {

using namespace porefrac;
using dem::Bodies;
using dem::SolidScene;
using dem::Vec3;
namespace ch = transport::channel;

struct Path {
  SolidScene scene;
  Bodies start;  // state at t = 0
  dem::MotionSpec motion;

  // Positions, velocities and orientations at time t.
  void place(double t, Bodies& b) const {
    const double w = 2.0 * std::numbers::pi * motion.frequency;
    const Vec3 amp(motion.amplitude.data()), turn(motion.angular_amplitude.data());
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (motion.kind == "fixed") {
        b.x[i] = start.x[i];
        b.v[i].setZero();
        b.omega[i].setZero();
      } else if (motion.kind == "velocity") {
        b.x[i] = start.x[i] + start.v[i] * t;
        const double angle = start.omega[i].norm() * t;
        b.q[i] = angle > 0.0
                     ? dem::Quat(Eigen::AngleAxisd(angle, start.omega[i].normalized())) * start.q[i]
                     : start.q[i];
      } else {  // oscillation
        b.x[i] = start.x[i] + amp * std::sin(w * t);
        b.v[i] = amp * (w * std::cos(w * t));
        b.omega[i] = turn * (w * std::cos(w * t));
        const double angle = turn.norm() * std::sin(w * t);
        b.q[i] = turn.norm() > 0.0
                     ? dem::Quat(Eigen::AngleAxisd(angle, turn.normalized())) * start.q[i]
                     : start.q[i];
      }
    }
  }
};

Path prepare(const std::string& file) {
  Path p;
  p.scene = dem::load_solid_scene(file, "porefrac_prescribed");
  const SolidScene& s = p.scene;
  if (s.solid.motion.kind.empty())
    throw scene::SceneError(s.file +
                            ": key 'solid.motion': missing (porefrac_prescribed "
                            "moves particles on a prescribed path)");
  std::vector<std::string> keys;
  (void)dem::add_scene_bodies(s, p.start, keys);
  p.motion = s.solid.motion;
  return p;
}

int run(const Path& path, const process::ProcessOptions& options) {
  const SolidScene& scene = path.scene;
  transport::Endpoint ep(transport::process_endpoint(options, "solid", scene.run.seed));
  transport::SolverSession session(ep, "solid", transport::liveness(options, scene.run));
  const bool coupled = scene.solid.effects.count(dem::kHydrodynamics) > 0;
  if (coupled) ep.listen<porefrac::hydro_t>(ch::kHydro);
  Bodies bodies = path.start;
  path.place(0.0, bodies);
  dem::HydroLoads hydro{std::vector<Vec3>(bodies.size(), Vec3::Zero()),
                        std::vector<Vec3>(bodies.size(), Vec3::Zero())};
  dem::ParticleWriter writer(options.out, bodies.size());
  writer.write(0.0, bodies, hydro);
  std::cout << "solid: " << bodies.size() << " particles on a prescribed path (" << path.motion.kind
            << ")\n";
  ep.publish(ch::kShapes,
             dem::make_shapes(ep.run_id(), bodies, coupled ? porefrac::shapes_t::LOADS : 0,
                              dem::expected_particle_speed(scene, scene.solid)));
  session.hello("porefrac_prescribed", {"prescribed_" + path.motion.kind});
  const double dt = scene.run.dt;
  for (std::int64_t n = 0;; ++n) {
    const porefrac::step_t cmd = session.next_step(n);
    if (cmd.command == porefrac::step_t::FINISH) {
      if (n % scene.run.output_every != 0) writer.write(cmd.time, bodies, hydro);
      writer.write_xdmf();
      session.finish(n, 0);
      return 0;
    }
    ep.publish(ch::kKinematics, dem::make_kinematics(ep.run_id(), n, bodies, {}));
    if (coupled) {
      const auto h = session.await<porefrac::hydro_t>(ch::kHydro, n);
      for (std::size_t i = 0; i < bodies.size(); ++i) {
        hydro.force[i] = Vec3(h.force[i].data());
        hydro.torque[i] = Vec3(h.torque[i].data());
      }
    }
    path.place(cmd.time + dt, bodies);
    if ((n + 1) % scene.run.output_every == 0) writer.write(cmd.time + dt, bodies, hydro);
    session.done(n,
                 transport::checksum_bytes(hydro.force.data(), hydro.force.size() * sizeof(Vec3)));
  }
}

}  // namespace

int main(int argc, char** argv) {
  return process::solver_main(argc, argv, "porefrac_prescribed", "solid", prepare, run);
}
