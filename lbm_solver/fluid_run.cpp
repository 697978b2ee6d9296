#include "fluid_run.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "interior_inertia.hpp"
#include "lbm_model.hpp"
#include "particle_map.hpp"
#include "probes.hpp"
#include "psm_permeability.hpp"
#include "scene/pressure_bounds.hpp"
#include "transport/process_endpoint.hpp"
#include "transport/solver_session.hpp"

namespace porefrac::lbm {
namespace {

constexpr double kShortRampSteps = 50.0;  // a pressure ramp shorter than this is warned about

using transport::channel::kKinematics;

porefrac::hydro_t make_hydro(std::int64_t run_id, std::int64_t step, const std::vector<int>& ids,
                             const std::vector<LinkLoad>& loads, const scene::LatticeUnits& u) {
  porefrac::hydro_t h;
  h.run_id = run_id;
  h.step = step;
  h.n = static_cast<std::int32_t>(ids.size());
  h.id = ids;
  for (const LinkLoad& l : loads) {
    h.force.push_back(
        {u.to_si_force(l.force[0]), u.to_si_force(l.force[1]), u.to_si_force(l.force[2])});
    h.torque.push_back(
        {u.to_si_torque(l.torque[0]), u.to_si_torque(l.torque[1]), u.to_si_torque(l.torque[2])});
  }
  return h;
}

FieldWindow output_window(const FluidSpec& f) {
  FieldWindow w;
  for (int a = 0; a < 3; ++a) {
    w.lo[a] = static_cast<int>(std::floor(f.output_min[a] / f.dx + 1e-9));
    w.hi[a] = std::min(f.cells[a], static_cast<int>(std::ceil(f.output_max[a] / f.dx - 1e-9)));
  }
  w.stride = f.output_stride;
  return w;
}

void print_setup(const FluidScene& scene, const ModelSetup& s, double particle_speed, int threads) {
  const auto& f = scene.fluid;
  std::cout << "fluid: " << f.cells[0] << " x " << f.cells[1] << " x " << f.cells[2] << " cells, "
            << collision_name(f.collision) << " (" << f.precision << " precision), tau = " << f.tau
            << ", lattice viscosity = " << (f.tau - 0.5) / 3.0 << ", expected Mach = "
            << scene.expected_lattice_speed(particle_speed) / scene::kLatticeSoundSpeed
            << " (limit " << f.max_mach << "), threads = " << threads << "\n";
  std::cout << "fluid: " << describe(s.update.collision, s.update.tau) << "; covered cells: B = "
            << (s.update.weight_is_fraction ? "gamma (solid_weight = \"fraction\")"
                                            : "B(gamma, tau) of Noble & Torczynski")
            << ", solid operator " << kSolidOperatorNames[static_cast<int>(f.solid_operator)]
            << ", sampling depth " << s.sampling_depth << "\n";
  const PressureBounds p = pressure_bounds(f, scene.run);
  if (p.delta_p > 0.0)
    std::cout << "fluid: pressure conditions span " << p.delta_p
              << " Pa: lattice density variation " << p.density_variation << " (limit "
              << f.max_density_variation << "), inviscid speed bound " << p.speed << " m/s (Mach "
              << p.mach << ")"
              << (f.pressure_ramp > 0.0 ? ", ramped over " + std::to_string(f.pressure_ramp) + " s"
                                        : std::string())
              << "\n";
  // Measured on the reduced sample at 300 kPa (tests/scenes/hard/): the hole overshoots by
  // 1.34 x for a step, 1.48 x for a 10-step ramp, 1.15 x for a 94-step one.
  const double ramp_steps = f.pressure_ramp / scene.run.dt;
  if (p.delta_p > 0.0 && f.pressure_ramp > 0.0 && ramp_steps < kShortRampSteps)
    std::cout << "fluid: warning: fluid.pressure_ramp spans " << ramp_steps
              << " steps; ~100 are advised (a 10-step ramp overshot more than a step)\n";
}

// The matrix permeability is estimated as that of an isotropic network of straight channels:
// half the channel volume fraction times the channel permeability.
void print_channels(const FluidSpec& f, double channel_cells) {
  const double k = psm_permeability(f.channel_gamma, f.solid_weight(), f.dx);
  const double phi = channel_cells / (static_cast<double>(f.cells[0]) * f.cells[1] * f.cells[2]);
  std::cout << "fluid: flow channels of the bonds at solid fraction " << f.channel_gamma
            << " (channel permeability " << k << " m^2"
            << (f.channel_permeability > 0.0 ? ", from fluid.lattice.channel_permeability" : "")
            << "); broken bonds "
            << (f.open_broken_channels ? "open their channels" : "keep their channels") << "\n";
  std::cout << "fluid: channels fill " << phi << " of the box; matrix permeability about "
            << 0.5 * phi * k << " m^2 (isotropic-network estimate: half that fraction times the "
            << "channel permeability)\n";
}

// How many cells the first update leaves out (fluid.lattice.solid_interiors).
void report_asleep(const FluidModel& model, const FluidSpec& fluid) {
  if (model.asleep_cells() == 0) return;
  const double cells = static_cast<double>(fluid.cells[0]) * fluid.cells[1] * fluid.cells[2];
  std::cout << "fluid: " << model.asleep_cells() << " cells inside static solids ("
            << 100.0 * static_cast<double>(model.asleep_cells()) / cells
            << " %) are left out of the update (solid_interiors = \"update\" updates them)\n";
}

// The imprint of a particle is redone every step: a surface that moves half a cell or more in one
// step skips cells, and its lattice speed is far beyond the compressibility bound long before.
constexpr double kMostCellsPerStep = 0.5;

// Stops the run (as a blow-up, naming the particle) when a particle's surface moves half a cell
// per step; warns once when it passes the scene's Mach bound.
void check_particle_speed(const ParticleMap& particles, const porefrac::kinematics_t& kin,
                          std::int64_t n, const scene::LatticeUnits& units, const FluidSpec& f,
                          transport::SolverSession& session, bool& warned) {
  const auto fast = particles.fastest();
  const double mach = fast.cells_per_step * std::sqrt(3.0);
  const bool stop = fast.cells_per_step >= kMostCellsPerStep;
  if (!stop && (warned || mach <= f.max_mach)) return;  // the common case: nothing to say
  char what[160];
  std::snprintf(what, sizeof what,
                "particle %d moves %.3g cells per step at step %lld (surface speed %.3g m/s)",
                kin.id[fast.index], fast.cells_per_step, static_cast<long long>(n),
                units.to_si_velocity(fast.cells_per_step));
  if (stop)
    session.blowup(n, std::string("fluid: ") + what +
                          "; the imprint needs below 0.5: lower run.dt or raise fluid.lattice.dx");
  warned = true;
  std::cout << "fluid: warning: " << what << ", lattice Mach " << mach
            << " above fluid.lattice.max_mach = " << f.max_mach << "\n";
}

bool finite_load(const LinkLoad& l) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(l.force[a]) || !std::isfinite(l.torque[a])) return false;
  return true;
}

bool due(std::int64_t n, std::int64_t every) {
  return every > 0 && n % every == 0;
}

// What the step loop carries from one step to the next, besides the lattice.
struct LoopState {
  std::vector<LinkLoad> previous, published;  // raw loads of the last step; what was sent
  std::vector<double> last_motion;            // v and w of each particle at the last step
  std::vector<std::int32_t> opened_bonds;     // bonds whose channels were opened
  std::uint64_t opened = 0;                   // flow channels opened by broken bonds
  bool warned_fast = false;                   // a particle has passed the Mach bound
  template <class Archive, class Self>
  static void members(Archive& a, Self& s) {
    a.all(s.previous, s.published, s.last_motion, s.opened_bonds, s.opened, s.warned_fast);
  }
};

void save_state(const process::ProcessOptions& options, std::int64_t n, const FluidModel& model,
                const FieldWriter& writer, const ProbeWriter& probes, const LoopState& s) {
  io::StateWriter w(io::state_path(io::checkpoint_folder(options.out, n), "fluid"), "fluid", n,
                    options.scene_id);
  model.save(w);
  writer.save(w);
  probes.save(w);
  w.tag("fluid run");
  LoopState::members(w, s);
  w.commit();
}

// Continues from a checkpoint (the channels of the bonds set already): returns its step.
std::int64_t load_state(const process::ProcessOptions& options, FluidModel& model,
                        FieldWriter& writer, ProbeWriter& probes, std::size_t n_particles,
                        LoopState& s) {
  io::StateReader r(options.resume, "fluid", options.scene_id);
  model.load(r);
  writer.load(r);
  probes.load(r);
  r.tag("fluid run");
  LoopState::members(r, s);
  r.finish();
  for (std::size_t size : {s.previous.size(), s.published.size(), s.last_motion.size() / 6})
    if (size != 0 && size != n_particles) r.corrupt("its loads do not fit the scene's particles");
  if (!s.opened_bonds.empty()) model.open_channels(s.opened_bonds);
  std::cout << "fluid: resumed from " << options.resume << " at step " << r.step() << std::endl;
  return r.step();
}

}  // namespace

int run_fluid(const FluidScene& scene, const process::ProcessOptions& options) {
  const auto& fluid = scene.fluid;
  const ModelSetup setup = model_setup(scene);
  const scene::LatticeUnits& units = setup.units;
  omp_set_num_threads(options.threads);

  transport::Endpoint ep(transport::process_endpoint(options, "fluid", scene.run.seed));
  transport::SolverSession session(ep, "fluid", transport::liveness(options, scene.run));
  // What crosses between the solvers is the solid's to declare, in SHAPES.
  if (scene.has_solid) {
    ep.listen<porefrac::shapes_t>(transport::channel::kShapes);
    ep.listen<porefrac::bonds_t>(transport::channel::kBonds);
  }
  porefrac::shapes_t shapes{};
  if (scene.has_solid)
    shapes =
        session.await<porefrac::shapes_t>(transport::channel::kShapes, transport::channel::kOnce);
  try {
    check_mach(scene, shapes.speed_scale);
  } catch (const scene::SceneError& e) {
    throw process::RunAborted(e.what());
  }
  print_setup(scene, setup, shapes.speed_scale, options.threads);
  const bool coupled = (shapes.exchange & porefrac::shapes_t::LOADS) != 0;
  const bool channels =
      coupled && fluid.channel_gamma > 0.0 && (shapes.exchange & porefrac::shapes_t::BONDS) != 0;
  ParticleMap particles;
  if (coupled) {
    // KINEMATICS 0 follows STEP 0, which waits for this process's HELLO.
    ep.listen<porefrac::kinematics_t>(kKinematics);
    particles = ParticleMap(shapes, units, fluid.particle_shape == "core");
  }
  std::vector<std::string> effects{collision_name(fluid.collision)};
  if (fluid.body_force != scene::Vec3{}) effects.push_back("body_force");
  if (!fluid.inlets.empty()) effects.push_back("inlets");
  if (!fluid.solids.empty()) effects.push_back("static_solids");
  if (coupled) effects.push_back("psm_particles");
  if (channels) effects.push_back("flow_channels");
  if (channels && fluid.channel_drag_to_grains) effects.push_back("channel_drag_to_grains");
  if (coupled && fluid.interior_fluid_correction) effects.push_back("interior_fluid_correction");
  session.hello("porefrac_lbm", effects);

  const auto model = make_model(setup);
  if (channels) {
    model->set_channels(
        session.await<porefrac::bonds_t>(transport::channel::kBonds, transport::channel::kOnce),
        fluid.channel_gamma);
    print_channels(fluid, model->channel_solid() / fluid.channel_gamma);
    if (fluid.channel_drag_to_grains) {
      try {
        model->set_channel_drag(particles.ids());
      } catch (const std::runtime_error& e) {
        throw process::RunAborted(e.what());
      }
      std::cout << "fluid: the drag on the channels' virtual solid loads the bonded grains\n";
    }
  }
  for (std::size_t i = 0; i < fluid.solids.size(); ++i)
    if (fluid.solids[i].gamma < 1.0)
      std::cout << "fluid: porous solid " << i + 1 << " at solid fraction " << fluid.solids[i].gamma
                << " (permeability "
                << psm_permeability(fluid.solids[i].gamma, fluid.solid_weight(), fluid.dx)
                << " m^2)\n";
  std::cout << "fluid: " << model->boundary_links() << " boundary links\n";
  try {  // an output that cannot be written is reported to the coupler
    FieldWriter writer(options.out, output_window(fluid), fluid.dx);
    ProbeWriter probes(options.out, fluid.probes, units);
    std::vector<LinkLoad> raw;
    LoopState s;
    auto& [previous, published, last_motion, opened_bonds, opened, warned_fast] = s;
    bool warned_dense = false;  // once per process (not kept in checkpoints)
    const std::size_t n_particles = particles.ids().size();
    const std::int64_t first =
        options.resume.empty() ? 0 : load_state(options, *model, writer, probes, n_particles, s);
    // The ghost cells of step n + 1 depend only on the populations step n leaves (and the
    // ramp at (n + 1) dt, the coupler's time of that step): they are filled while the solid
    // computes its step n, and here only before the first step of this process.
    auto fill_ghosts = [&](std::int64_t step) {
      if (fluid.pressure_ramp > 0.0)
        model->set_pressure_ramp(
            std::min(1.0, static_cast<double>(step) * scene.run.dt / fluid.pressure_ramp));
      model->apply_boundaries();
    };
    for (std::int64_t n = first;; ++n) {
      const porefrac::step_t cmd = session.next_step(n);
      if (cmd.command == porefrac::step_t::CHECKPOINT)
        save_state(options, n, *model, writer, probes, s);
      if (n == first) fill_ghosts(n);
      if (cmd.command == porefrac::step_t::FINISH) {
        writer.write(n, cmd.time, model->fields(output_window(fluid)));
        probes.write(cmd.time, *model);
        if (channels) std::cout << "fluid: " << opened << " flow channels opened\n";
        session.finish(
            n, transport::checksum_bytes(published.data(), published.size() * sizeof(LinkLoad)));
        return 0;
      }
      if (coupled) {
        const auto kin = session.await<porefrac::kinematics_t>(kKinematics, n);
        try {
          particles.update(kin);
        } catch (const std::runtime_error& e) {
          throw process::RunAborted(e.what());
        }
        check_particle_speed(particles, kin, n, units, fluid, session, warned_fast);
        if (channels && fluid.open_broken_channels && kin.n_broken > 0) {
          opened += model->open_channels(kin.broken);
          opened_bonds.insert(opened_bonds.end(), kin.broken.begin(), kin.broken.end());
        }
        model->set_particles(particles.motion());
      }
      if (n == first) report_asleep(*model, fluid);
      if (n == 0 || due(n, fluid.output_every))
        writer.write(n, cmd.time, model->fields(output_window(fluid)));
      if (due(n, fluid.probe_every)) {
        std::string where;
        const double drho = probes.write(cmd.time, *model, &where);
        if (drho > fluid.max_density_variation && !warned_dense) {
          warned_dense = true;  // a velocity inlet can drive the pressure past what --check saw
          std::cout << "fluid: warning: at t = " << cmd.time << " s the density at probe '" << where
                    << "' differs from the initial by " << drho
                    << " (fluid.lattice.max_density_variation = " << fluid.max_density_variation
                    << "): the weakly compressible fluid is beyond its bound\n";
        }
      }
      if (!model->advance(n_particles, raw).healthy) {
        model->apply_boundaries();
        const std::string where = model->locate_blowup();
        session.blowup(n, "fluid: numerical blow-up at step " + std::to_string(n) + ": " +
                              (where.empty() ? "out-of-band state during the update" : where));
      }
      if (coupled && fluid.interior_fluid_correction)
        add_interior_inertia(*model, particles.motion(), last_motion, raw);
      average_loads(raw, n == 0 || !fluid.average_force ? raw : previous, published);
      // The solid would reject a non-finite HYDRO and wait for a valid one: report it here.
      for (std::size_t i = 0; i < published.size(); ++i)
        if (!finite_load(published[i]))
          session.blowup(n, "fluid: non-finite hydrodynamic load on particle " +
                                std::to_string(particles.ids()[i]) + " at step " +
                                std::to_string(n));
      previous.swap(raw);
      if (coupled)
        ep.publish(transport::channel::kHydro,
                   make_hydro(ep.run_id(), n, particles.ids(), published, units));
      session.done(
          n, transport::checksum_bytes(published.data(), published.size() * sizeof(LinkLoad)));
      const int threads = omp_get_max_threads();
      if (coupled) omp_set_num_threads(1);  // the solid, computing now, keeps a core
      fill_ghosts(n + 1);
      omp_set_num_threads(threads);
    }
  } catch (const process::RunAborted&) {
    throw;
  } catch (const std::exception& e) {  // an output that cannot be written
    session.fail(e.what());
  }
}

}  // namespace porefrac::lbm
