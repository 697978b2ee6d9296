#pragma once
// Particle-particle contact (seed eq. 11) between the closest features of every pair in the
// Verlet list. Pair forces are computed in parallel into per-pair slots and summed in pair
// order, so results do not depend on the number of threads.
#include "contact/contact_law.hpp"
#include "contact/neighbor_list.hpp"
#include "effects/effect.hpp"

namespace porefrac::dem {

class ParticleContactEffect final : public Effect {
 public:
  ParticleContactEffect(const ContactLaw& law, double skin);
  std::string name() const override { return "particle_contact"; }
  void add(const Bodies& b, Loads& loads, const Substep& step) override;
  void add_stiffness(const Bodies& b, std::vector<double>& k) const override;
  double damping_ratio() const override { return law_->damping_ratio(); }
  const NeighborList& neighbors() const { return list_; }
  std::size_t active_points() const;

 private:
  // Moves the springs of pairs that survive a rebuild of the list.
  void rebuild(const Bodies& b);
  std::unique_ptr<ContactLaw> law_;
  NeighborList list_;
  WorldShapes world_;
  std::vector<std::vector<Spring>> springs_;       // per pair, sorted by key
  std::vector<Vec3> force_, torque_i_, torque_j_;  // per pair: on i (j gets -force)
};

// Reader for effects/registry.cpp: [solid.contact] with the law (law, default linear_spring,
// with normal_stiffness, tangential_stiffness, friction, restitution) and the Verlet `skin`
// (m, default a tenth of the smallest bounding radius).
EffectBuilder read_particle_contact(const scene::TableReader& t, const scene::RunScene& run);

}  // namespace porefrac::dem
