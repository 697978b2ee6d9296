#pragma once
// Verlet list of particle pairs whose bounding spheres come within a skin, found with a cell
// grid in O(N). Rebuilt when some particle has moved more than half the skin since the last
// build (bounding spheres are centred at the centre of mass, so rotation never invalidates it).
#include <utility>
#include <vector>

#include "body.hpp"
#include "run/state_file.hpp"

namespace porefrac::dem {

class NeighborList {
 public:
  explicit NeighborList(double skin) : skin_(skin) {}
  // True when the list must be rebuilt before use.
  bool stale(const Bodies& b) const;
  void build(const Bodies& b);
  // Pairs (i < j), sorted, so that force sums follow a fixed order.
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
  long builds() const { return builds_; }
  double skin() const { return skin_; }
  void save(io::StateWriter& out) const { out.all(x0_, pairs_, builds_); }
  void load(io::StateReader& in) { in.all(x0_, pairs_, builds_); }

 private:
  double skin_;
  std::vector<Vec3> x0_;
  std::vector<std::pair<int, int>> pairs_;
  long builds_ = 0;
};

}  // namespace porefrac::dem
