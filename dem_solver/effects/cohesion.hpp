#pragma once
// Cohesive bonds (seed eq. 9): F_n = M_n A eps_n n, F_t = M_t A eps_t t, applied at the two
// bond ends. A bond breaks when (|eps_n| + |eps_t|) / eps_th > 1 (eq. 10); the break is
// recorded as an event (shear when eps_t > eps_n, else tensile) and the bond carries no more
// load. Bond forces are computed in parallel per bond and summed in bond order.
#include "bonds/bonds.hpp"
#include "effects/effect.hpp"

namespace porefrac::dem {

struct BondMaterial {
  double normal_modulus = 0.0;      // M_n, Pa
  double tangential_modulus = 0.0;  // M_t, Pa
};

class CohesionEffect final : public Effect {
 public:
  CohesionEffect(Bonds& bonds, const BondMaterial& material);
  std::string name() const override { return "cohesion"; }
  void add(const Bodies& b, Loads& loads, const Substep& step) override;
  void add_stiffness(const Bodies& b, std::vector<double>& k) const override;
  // The highest load ratio (|eps_n| + |eps_t|) / eps_th an intact bond reached, where and when:
  // how far a run that broke nothing was from breaking.
  std::string report() const override;
  void save(io::StateWriter& out) const override;
  void load(io::StateReader& in, const Bodies& b) override;

 private:
  Bonds& bonds_;
  BondMaterial mat_;
  std::vector<Vec3> force_;  // per bond, on a
  std::vector<BondState> state_;
  std::vector<char> breaks_;
  double peak_ratio_ = 0.0;
  std::int32_t peak_bond_ = -1;
  double peak_time_ = 0.0;
};

// Reader for effects/registry.cpp: [solid.bonds] (moduli, threshold and its meaning, Weibull
// shape or heterogeneity, max_gap). Its builder finds the bonds and draws their thresholds.
EffectBuilder read_cohesion(const scene::TableReader& t, const scene::RunScene& run);

}  // namespace porefrac::dem
