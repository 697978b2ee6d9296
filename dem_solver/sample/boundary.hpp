#pragma once
// The sample's boundary as straight constraint segments: the outline with the hole cut out,
// the kept part of the hole rim and the crack, each split into pieces no longer than a spacing.
// No CGAL here: the scene reader checks geometry with it, the mesher inserts it.
#include <Eigen/Core>
#include <vector>

#include "sample/sample_geometry.hpp"

namespace porefrac::dem {

struct SampleBoundary {
  // Closed or open chains of points; consecutive points are one constraint segment.
  std::vector<std::vector<Eigen::Vector2d>> chains;
  std::vector<Eigen::Vector2d> crack;  // the crack's chain (empty: none)
  // Outline pieces inside the hole: constraints too, so that CGAL's convex hull is always
  // constrained (refining next to an unconstrained hull edge can run away), but not boundary.
  std::vector<std::vector<Eigen::Vector2d>> hidden;
  double perimeter = 0.0;  // outline plus rim, m
};

// Throws SampleError (key hole_centre, hole_radius, crack, outline) for a hole outside the
// sample, one covering it, a crack that leaves it, and so on.
SampleBoundary discretise_boundary(const SampleGeometry& g, double spacing);

// Whether p lies inside the polygon (even-odd rule; points on it count either way).
bool inside_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p);
double polygon_area(const std::vector<Eigen::Vector2d>& poly);  // signed, ccw > 0
// Distance from p to segment ab.
double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b);
// Whether p is strictly inside the sample: inside the outline, outside the hole.
bool inside_sample(const SampleGeometry& g, const Eigen::Vector2d& p);

}  // namespace porefrac::dem
