#pragma once
// Grains of a meshed sample: each triangle's core (interior edges moved inward by the dilation
// radius) and the three pieces between the triangle and its core, from which the flow
// channels are made (the channel of an interior edge is the two pieces on either side of it).
#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "sample/mesher.hpp"

namespace porefrac::dem {

struct Grain {
  // The triangle with each interior and hole-rim edge moved inward by radius (outline edges
  // stay, so grains reach the sample's outer boundary and no fluid runs along the walls; the
  // rim moves so that grains on a concave rim keep 2 radius apart); counter-clockwise.
  std::array<Eigen::Vector2d, 3> core;
  // pieces[k] = (v_k, v_k+1, core_k+1, core_k), ccw: the quad between triangle edge k and core
  // edge k (zero area for an edge that is not moved). Core plus pieces tile the triangle.
  std::array<std::array<Eigen::Vector2d, 4>, 3> pieces;
};

// Throws std::invalid_argument naming the triangle when a core degenerates (the triangle is
// too small for radius).
std::vector<Grain> make_grains(const SampleMesh& m, double radius,
                               const std::optional<SampleHole>& hole = std::nullopt);

double quad_area(const std::array<Eigen::Vector2d, 4>& q);  // signed, ccw > 0

}  // namespace porefrac::dem
