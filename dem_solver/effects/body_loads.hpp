#pragma once
// Loads that act on each body alone: gravity, buoyancy, the fluid's loads, global damping.
#include "effects/effect.hpp"

namespace porefrac::dem {

class GravityEffect final : public Effect {
 public:
  explicit GravityEffect(const Vec3& g) : g_(g) {}
  std::string name() const override { return "gravity"; }
  void add(const Bodies& b, Loads& loads, const Substep&) override;

 private:
  Vec3 g_;
};

// The fluid solver carries no hydrostatic gradient, so the solid side adds the buoyancy.
class BuoyancyEffect final : public Effect {
 public:
  BuoyancyEffect(const Vec3& g, double fluid_density) : g_(g), rho_f_(fluid_density) {}
  std::string name() const override { return "buoyancy"; }
  void add(const Bodies& b, Loads& loads, const Substep&) override;

 private:
  Vec3 g_;
  double rho_f_;
};

// Force and torque from the LBM, constant over the substeps of a coupled step.
class HydrodynamicEffect final : public Effect {
 public:
  explicit HydrodynamicEffect(const HydroLoads& hydro) : hydro_(hydro) {}
  std::string name() const override { return "hydrodynamics"; }
  void add(const Bodies& b, Loads& loads, const Substep&) override;

 private:
  const HydroLoads& hydro_;
};

// Viscous global damping at a rate gamma (1/s): F -= gamma m v, T -= gamma I omega; used to
// relax samples towards equilibrium.
class GlobalDampingEffect final : public Effect {
 public:
  explicit GlobalDampingEffect(double rate) : rate_(rate) {}
  std::string name() const override { return "global_damping"; }
  void add(const Bodies& b, Loads& loads, const Substep&) override;
  double critical_dt(const Bodies&) const override { return 2.0 / rate_; }

 private:
  double rate_;
};

// Readers for effects/registry.cpp. gravity and buoyancy use domain.gravity (buoyancy also
// the fluid's density); global_damping reads `damping` (1/s, > 0).
EffectBuilder read_gravity(const scene::TableReader& t, const scene::RunScene& run);
EffectBuilder read_buoyancy(const scene::TableReader& t, const scene::RunScene& run);
EffectBuilder read_hydrodynamics(const scene::TableReader& t, const scene::RunScene& run);
EffectBuilder read_global_damping(const scene::TableReader& t, const scene::RunScene& run);

}  // namespace porefrac::dem
