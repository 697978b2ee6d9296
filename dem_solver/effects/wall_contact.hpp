#pragma once
// Particles against planar walls (seed eq. 11): the contact law of contact/contact_law.hpp at
// every point where the sphere, or a core vertex, comes within R of a wall plane.
#include "contact/contact_law.hpp"
#include "effects/effect.hpp"

namespace porefrac::dem {

// The six walls of the box [0, size], normals pointing inward.
std::vector<Wall> box_walls(const Vec3& size);

class WallContactEffect final : public Effect {
 public:
  WallContactEffect(std::vector<Wall> walls, const ContactLaw& law);
  std::string name() const override { return "wall_contact"; }
  void add(const Bodies& b, Loads& loads, const Substep& step) override;
  void add_stiffness(const Bodies& b, std::vector<double>& k) const override;
  double damping_ratio() const override { return law_->damping_ratio(); }
  // Contact points of the last substep (for tests and diagnostics).
  std::size_t active_points() const override;
  std::string deep_overlap(const Bodies& b) override;
  void save(io::StateWriter& out) const override;
  void load(io::StateReader& in, const Bodies& b) override;

 private:
  std::vector<Wall> walls_;
  std::unique_ptr<ContactLaw> law_;
  WorldShapes world_;
  std::vector<std::vector<Spring>> springs_;  // per body, sorted by key
  std::vector<double> depth_;                 // per body: its deepest overlap so far, m
};

// Reader for effects/registry.cpp: the wall law (wall_law, default linear_spring, with
// wall_stiffness, wall_tangential_stiffness, wall_friction, restitution) and `walls`, the box
// faces that are walls (default all six).
EffectBuilder read_wall_contact(const scene::TableReader& t, const scene::RunScene& run);

}  // namespace porefrac::dem
