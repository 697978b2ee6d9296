#pragma once
// A contact law: the force at one contact point from its overlap and the relative velocity,
// with a tangential spring kept between substeps. Laws are named in the scene and listed in
// contact/law_registry.cpp; adding one is one new file plus one row there.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "contact/features.hpp"

namespace porefrac::dem {

class ContactLaw {
 public:
  virtual ~ContactLaw() = default;
  virtual std::string name() const = 0;
  virtual std::unique_ptr<ContactLaw> clone() const = 0;
  // Force on i at contact c, for the velocity of i relative to j at the contact point and the
  // reduced mass m; advances the tangential spring xi over dt.
  virtual Vec3 force(const ContactPoint& c, const Vec3& v_rel, double m, double dt,
                     Vec3& xi) const = 0;
  // Stiffest spring of one contact point (N/m), for the stability estimate.
  virtual double stiffness() const = 0;
  // Damping ratio of its dashpot, for the stability estimate.
  virtual double damping_ratio() const = 0;
};

// Tangential spring of one contact point, kept while the point persists.
struct Spring {
  std::uint32_t key;
  Vec3 xi;  // accumulated tangential displacement, m
};

// Velocity of body i's material point at p.
inline Vec3 point_velocity(const Bodies& b, std::size_t i, const Vec3& p) {
  return b.v[i] + b.omega[i].cross(p - b.x[i]);
}

// Springs of the previous substep, sorted by key, matched to the new contact points: returns
// the stored displacement of `key` or zero for a new point.
Vec3 find_spring(const std::vector<Spring>& old, std::uint32_t key);

// Checkpoint of per-pair or per-body springs, field by field (no padding bytes in the file).
void save_springs(io::StateWriter& out, const std::vector<std::vector<Spring>>& springs);
void load_springs(io::StateReader& in, std::vector<std::vector<Spring>>& springs);

// The same for springs kept in emission order (ascending emission_rank) and points that come in
// that order: one merge pass over both.
class SpringMatcher {
 public:
  explicit SpringMatcher(const std::vector<Spring>& old) : old_(old) {}
  Vec3 next(std::uint32_t key) {
    const std::uint32_t rank = emission_rank(key);
    while (k_ < old_.size() && emission_rank(old_[k_].key) < rank) ++k_;
    return k_ < old_.size() && old_[k_].key == key ? old_[k_].xi : Vec3::Zero();
  }

 private:
  const std::vector<Spring>& old_;
  std::size_t k_ = 0;
};

}  // namespace porefrac::dem
