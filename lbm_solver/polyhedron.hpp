#pragma once
// Convex polyhedron for solid-fraction sampling: face planes and loops, and the signed
// distance from a point to its surface (negative inside). Distances are 1-Lipschitz, which
// lets whole cells be classified from their centre.
#include <array>
#include <vector>

namespace porefrac::lbm {

using Point = std::array<double, 3>;

class ConvexPolyhedron {
 public:
  // faces: vertex loops, counter-clockwise seen from outside.
  ConvexPolyhedron(std::vector<Point> vertices, std::vector<std::vector<int>> faces);
  double signed_distance(const Point& p) const;
  // The largest signed distance to a face plane: at most signed_distance(p), cheaply.
  double plane_distance(const Point& p) const;
  const std::vector<Point>& vertices() const { return v_; }
  // A right prism: one face (the base, at most 8 corners) whose opposite face is parallel and
  // every other face perpendicular to it. Then prism_base() >= 0 names the base face, axis()
  // is its inward normal and height() the distance to the opposite face.
  int prism_base() const { return prism_base_; }  // -1: not a prism
  const std::vector<int>& face(int f) const { return faces_[f]; }
  Point prism_axis() const;
  double prism_height() const { return prism_height_; }
  double bounding_radius() const { return bound_; }  // from the body origin

 private:
  std::vector<Point> v_;
  std::vector<std::vector<int>> faces_;
  std::vector<Point> normal_;
  std::vector<double> offset_;
  double bound_ = 0.0;
  int prism_base_ = -1;
  double prism_height_ = 0.0;
};

// An axis-aligned box of half-widths hx, hy, hz centred on the body origin (a right prism).
ConvexPolyhedron box_polyhedron(double hx, double hy, double hz);

}  // namespace porefrac::lbm
