#include "solid_run.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "effects/registry.hpp"
#include "integrator.hpp"
#include "messages_out.hpp"
#include "particle_writer.hpp"
#include "transport/process_endpoint.hpp"
#include "transport/solver_session.hpp"

namespace porefrac::dem {
namespace {

using transport::channel::kHydro;
using transport::channel::kKinematics;

void read_hydro(const porefrac::hydro_t& h, const Bodies& b, HydroLoads& out) {
  if (h.n != static_cast<std::int32_t>(b.size()))
    throw process::RunAborted("HYDRO message has " + std::to_string(h.n) + " particles, expected " +
                              std::to_string(b.size()));
  for (std::size_t i = 0; i < b.size(); ++i) {
    out.force[i] = Vec3(h.force[i].data());
    out.torque[i] = Vec3(h.torque[i].data());
  }
}

std::int64_t state_checksum(const Bodies& b) {
  std::int64_t h = transport::checksum_bytes(b.x.data(), b.size() * sizeof(Vec3));
  h = transport::checksum_bytes(b.q.data(), b.size() * sizeof(Quat), static_cast<std::uint64_t>(h));
  return transport::checksum_bytes(b.v.data(), b.size() * sizeof(Vec3),
                                   static_cast<std::uint64_t>(h));
}

// Returns an empty string when every body is finite, near the box and slow enough for its
// substep h, else what is wrong. A surface that travels more than the particle's radius (the
// dilation radius of a spheropolyhedron) in one substep can pass through a contact unseen; ten
// box diagonals from the centre is far beyond anything physical: a runaway, not a path.
std::string find_blowup(const Bodies& b, const scene::Vec3& box, double h, std::int64_t n) {
  const std::string at = " at step " + std::to_string(n);
  const Vec3 size(box.data()), centre = 0.5 * size;
  const double far = 10.0 * size.norm();
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (!b.x[i].allFinite() || !b.v[i].allFinite() || !b.omega[i].allFinite())
      return "solid: non-finite state of particle " + std::to_string(b.id[i]) + at;
    const double speed = b.v[i].norm() + b.omega[i].norm() * b.bound[i];
    if (b.radius[i] > 0.0 && speed * h > b.radius[i]) {
      char what[200];
      std::snprintf(what, sizeof what,
                    "solid: particle %d moves %.3g times its radius per substep%s (surface speed "
                    "%.3g m/s): contacts would be missed; raise solid.substeps or lower run.dt",
                    b.id[i], speed * h / b.radius[i], at.c_str(), speed);
      return what;
    }
    if ((b.x[i] - centre).norm() > far)
      return "solid: particle " + std::to_string(b.id[i]) + " ran away to x = (" +
             std::to_string(b.x[i][0]) + ", " + std::to_string(b.x[i][1]) + ", " +
             std::to_string(b.x[i][2]) + ") m" + at;
  }
  return "";
}

// The solver's part of a checkpoint at the start of step n; returns once it is on disk whole.
void save_state(const std::string& out, std::int64_t n, std::uint64_t scene_id, const Model& model,
                const ParticleWriter& writer, const std::vector<std::int32_t>& broken,
                long total_breaks) {
  io::StateWriter w(io::state_path(io::checkpoint_folder(out, n), "solid"), "solid", n, scene_id);
  model.save(w);
  w.tag("particle output");
  writer.save(w);
  w.tag("solid run");
  w.all(broken, total_breaks);
  w.commit();
}

// Continues from a checkpoint: returns its step.
std::int64_t load_state(const process::ProcessOptions& options, Model& model,
                        ParticleWriter& writer, std::vector<std::int32_t>& broken,
                        long& total_breaks) {
  io::StateReader r(options.resume, "solid", options.scene_id);
  model.load(r);
  r.tag("particle output");
  writer.load(r);
  r.tag("solid run");
  r.all(broken, total_breaks);
  r.finish();
  std::cout << "solid: resumed from " << options.resume << " at step " << r.step() << std::endl;
  return r.step();
}

}  // namespace

void advance(Model& model, double t, double dt, int substeps) {
  const double h = dt / substeps;
  Loads loads;
  for (int s = 0; s < substeps; ++s) {
    loads.reset(model.bodies.size());
    const Substep step{t + s * h, h};
    for (const auto& e : model.effects) e->add(model.bodies, loads, step);
    integrate(model.bodies, loads, h);
  }
}

int run_solid(const SolidScene& scene, Model& model, const process::ProcessOptions& options) {
  const auto& solid = scene.solid;
  omp_set_num_threads(std::max(1, options.threads));
  Bodies& bodies = model.bodies;
  std::vector<std::string> names;
  for (const auto& e : model.effects) names.push_back(e->name());
  for (const auto& line : model.log) std::cout << line << "\n";
  std::cout << std::flush;

  transport::Endpoint ep(transport::process_endpoint(options, "solid", scene.run.seed));
  transport::SolverSession session(ep, "solid", transport::liveness(options, scene.run));
  const bool coupled = solid.effects.count(kHydrodynamics) > 0;
  const bool bonded = solid.effects.count(kCohesion) > 0;
  if (coupled) ep.listen<porefrac::hydro_t>(kHydro);
  if (model.sample) {
    const SampleModel& sm = *model.sample;
    write_sample_file(options.out + "/sample.h5", sm.geometry, sm.mesh, sm.grains, sm.radius,
                      sm.body, sm.edges);
  }
  ParticleWriter writer(options.out, bodies.size());
  if (options.resume.empty()) writer.write(0.0, bodies, model.hydro);

  const std::int8_t exchange =
      (coupled ? porefrac::shapes_t::LOADS : 0) | (bonded ? porefrac::shapes_t::BONDS : 0);
  ep.publish(transport::channel::kShapes,
             make_shapes(ep.run_id(), bodies, exchange, expected_particle_speed(scene, solid)));
  if (bonded) ep.publish(transport::channel::kBonds, make_bonds(ep.run_id(), bodies, model.bonds));
  session.hello("porefrac_dem", names);
  const double dt = scene.run.dt;
  std::vector<std::int32_t> broken;  // bonds broken during the previous step
  long total_breaks = 0;
  try {
    // SHAPES and BONDS above describe the scene at t = 0, as in the run that saved.
    const std::int64_t first =
        options.resume.empty() ? 0 : load_state(options, model, writer, broken, total_breaks);
    for (std::int64_t n = first;; ++n) {
      const porefrac::step_t cmd = session.next_step(n);
      if (cmd.command == porefrac::step_t::CHECKPOINT)
        save_state(options.out, n, options.scene_id, model, writer, broken, total_breaks);
      if (cmd.command == porefrac::step_t::FINISH) {
        if (n % scene.run.output_every != 0) writer.write(cmd.time, bodies, model.hydro);
        writer.write_xdmf();
        std::cout << "solid: " << total_breaks << " bonds broke\n";
        for (const auto& e : model.effects)
          if (const std::string line = e->report(); !line.empty()) std::cout << line << "\n";
        session.finish(n, state_checksum(bodies));
        return 0;
      }
      ep.publish(kKinematics, make_kinematics(ep.run_id(), n, bodies, broken));
      if (coupled) read_hydro(session.await<porefrac::hydro_t>(kHydro, n), bodies, model.hydro);
      advance(model, cmd.time, dt, solid.substeps);
      if (const std::string w = model.recheck_stability(n); !w.empty()) std::cout << w << std::endl;
      for (const auto& e : model.effects)
        if (const std::string deep = e->deep_overlap(bodies); !deep.empty())
          session.blowup(n, "solid: at step " + std::to_string(n) + ", " + deep);
      if (auto where = find_blowup(bodies, scene.domain.size, dt / solid.substeps, n);
          !where.empty())
        session.blowup(n, where);
      if ((n + 1) % scene.run.output_every == 0) writer.write(cmd.time + dt, bodies, model.hydro);
      broken.clear();
      const auto events = std::move(model.bonds.events);
      model.bonds.events.clear();
      for (const auto& e : events) broken.push_back(e.bond);
      total_breaks += static_cast<long>(events.size());
      if (!events.empty())
        ep.publish(transport::channel::kFailure, make_failures(ep.run_id(), n, events));
      session.done(n, state_checksum(bodies), static_cast<std::int32_t>(events.size()));
    }
  } catch (const process::RunAborted&) {
    throw;
  } catch (const std::exception& e) {  // an output that cannot be written
    session.fail(e.what());
  }
}

}  // namespace porefrac::dem
