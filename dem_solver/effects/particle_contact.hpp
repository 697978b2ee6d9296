#pragma once
// Particle-particle contact (seed eq. 11) between the closest features of every pair in the
// Verlet list. Two lists are kept between substeps: the Verlet list of particle pairs (bounding
// spheres within a skin) and, for each pair of spheropolyhedra, its candidate feature pairs
// (those within a smaller margin, contact/features.hpp), remade when some core has moved by half
// that margin; a substep then runs only the exact closest-feature tests of the candidates. Pair
// forces are computed in parallel into per-pair slots and summed in pair order, so results do
// not depend on the number of threads.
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
  std::size_t active_points() const override;
  std::string deep_overlap(const Bodies& b) override;
  void save(io::StateWriter& out) const override;
  void load(io::StateReader& in, const Bodies& b) override;
  // How often the candidate feature pairs were found (for tests and diagnostics).
  long candidate_builds() const { return candidate_builds_; }
  double feature_margin() const { return margin_; }

 private:
  // Moves the springs of pairs that survive a rebuild of the list.
  void rebuild(const Bodies& b);
  // True when some core may have moved by more than half the margin since find_candidates.
  bool candidates_stale(const Bodies& b) const;
  void find_candidates(const Bodies& b);
  // The members a checkpoint holds besides the lists and springs, in one order for both ways.
  template <class Archive, class Self>
  static void members(Archive& a, Self& s);
  std::unique_ptr<ContactLaw> law_;
  NeighborList list_;
  WorldShapes world_;
  std::vector<std::vector<Spring>> springs_;  // per pair, in emission order
  // Candidate feature pairs per pair (spheropolyhedra), and the pairs that may touch (those
  // with candidates or a sphere), ascending; the bodies' state when the candidates were found.
  std::vector<std::vector<std::uint32_t>> candidates_;
  std::vector<int> active_;
  std::vector<Vec3> x_ref_;
  std::vector<Quat> q_ref_;
  double margin_ = -1.0;  // m; set from the bodies at the first substep
  double reach_ = 0.0;    // m; added to a bounding radius for displacement_bound
  long candidate_builds_ = 0;
  bool parallel_ = false;  // whether the pair loop holds enough work for threads
  // Per active pair: force on i (j gets -force), torques, whether it has contact points.
  std::vector<Vec3> force_, torque_i_, torque_j_;
  std::vector<char> touching_;
  std::vector<double> depth_;  // per touching active pair: its deepest overlap, m
  struct Deepest {
    int i = -1, j = -1;
    double depth = 0.0;  // overlap / the thinner shell radius, beyond 1 only
  } deepest_;            // since the last deep_overlap()
};

// Reader for effects/registry.cpp: [solid.contact] with the law (law, default linear_spring,
// with normal_stiffness, tangential_stiffness, friction, restitution) and the Verlet `skin`
// (m, default a tenth of the smallest bounding radius).
EffectBuilder read_particle_contact(const scene::TableReader& t, const scene::RunScene& run);

}  // namespace porefrac::dem
