#pragma once
// One physical effect on the particles. Effects are named in the scene's solid.effects and
// listed in effects/registry.cpp; adding one is one new file (the effect and the function that
// reads its keys) plus one row there. An effect may keep interaction state (contact springs,
// bonds) between substeps.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "body.hpp"
#include "run/run_scene.hpp"
#include "run/state_file.hpp"
#include "run/toml_reader.hpp"

namespace porefrac::dem {

constexpr double kNoLimit = 1e300;  // critical_dt of an effect that imposes no limit

struct Substep {
  double time;  // s, at the start of the substep
  double dt;    // s
};

// Hydrodynamic loads of the current coupled step, filled from the fluid's HYDRO message.
struct HydroLoads {
  std::vector<Vec3> force, torque;
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string name() const = 0;
  // Adds this effect's force and torque on every body to loads.
  virtual void add(const Bodies& bodies, Loads& loads, const Substep& step) = 0;
  // For the stability estimate: adds the spring stiffness (N/m) this effect can put on each
  // body: every spring already touching at the start (a face-to-face contact has several), and
  // at least one spring for effects that can make contact later.
  virtual void add_stiffness(const Bodies&, std::vector<double>& /*k*/) const {}
  virtual double damping_ratio() const { return 0.0; }
  // Any other limit on the substep (s); kNoLimit when it imposes none.
  virtual double critical_dt(const Bodies&) const { return kNoLimit; }
  // Contact points touching after the last substep; their number growing is what makes the
  // stability estimate worth redoing during the run.
  virtual std::size_t active_points() const { return 0; }
  // What is wrong, as a sentence, when a contact since the last call has overlapped by more
  // than the thinner shell radius (a sphere's radius, a spheropolyhedron's dilation radius:
  // past the rounded shell into a core, or a centre inside the other sphere or beyond a
  // wall); empty otherwise. Resets the record.
  virtual std::string deep_overlap(const Bodies&) { return {}; }
  // A line for the end-of-run log (empty: nothing to say).
  virtual std::string report() const { return {}; }
  // Checkpoint: everything the effect keeps between substeps. An effect that keeps nothing
  // (its forces follow from the bodies, the time and the scene) leaves these empty. load
  // checks what it reads against the bodies (CheckpointError when it does not fit them).
  virtual void save(io::StateWriter&) const {}
  virtual void load(io::StateReader&, const Bodies&) {}
};

struct Model;
// Makes an effect once the bodies exist (it may add to the model: bonds, say).
using EffectBuilder = std::function<std::unique_ptr<Effect>(Model&)>;
// Reads and validates an effect's keys in the [solid] table t at scene load (so --check sees
// them) and returns its builder.
using EffectReader = EffectBuilder (*)(const scene::TableReader& t, const scene::RunScene& run);

// Smallest mass an interaction sees on body i: the mass, or I_min / r^2 for an off-centre load
// at the bounding radius (rotational stiffness), whichever is smaller. A body that cannot turn
// has its mass; one that cannot tilt (kFixTilt, as a sample's in-plane grains) turns only about
// z, so I_zz over its in-plane reach squared.
double effective_mass(const Bodies& b, std::size_t i);

// Largest stable leapfrog substep for per-body stiffness k (Gershgorin bound, reduced mass of
// half the effective mass) and damping ratio zeta: 2 (sqrt(1 + zeta^2) - zeta) / omega_max.
// Sets `where` to the index of the limiting body.
double spring_critical_dt(const Bodies& b, const std::vector<double>& k, double zeta,
                          std::size_t& where);

// Relative slack on the radii within which particles count as touching at the start.
constexpr double kTouchSlack = 1e-6;
// A copy of b with radii (and bounds) widened by kTouchSlack.
Bodies widened(const Bodies& b);

}  // namespace porefrac::dem
