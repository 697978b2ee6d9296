#include "polyhedron.hpp"

#include <algorithm>
#include <cmath>

namespace porefrac::lbm {
namespace {

Point sub(const Point& a, const Point& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const Point& a, const Point& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Point cross(const Point& a, const Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double segment_distance(const Point& p, const Point& a, const Point& b) {
  const Point ab = sub(b, a), ap = sub(p, a);
  const double t = std::clamp(dot(ap, ab) / dot(ab, ab), 0.0, 1.0);
  const Point d = {ap[0] - t * ab[0], ap[1] - t * ab[1], ap[2] - t * ab[2]};
  return std::sqrt(dot(d, d));
}

}  // namespace

ConvexPolyhedron::ConvexPolyhedron(std::vector<Point> vertices, std::vector<std::vector<int>> faces)
    : v_(std::move(vertices)), faces_(std::move(faces)) {
  for (const auto& f : faces_) {
    // Newell's method: robust normal of a planar loop.
    Point n{0, 0, 0};
    for (std::size_t i = 0; i < f.size(); ++i) {
      const Point& a = v_[f[i]];
      const Point& b = v_[f[(i + 1) % f.size()]];
      n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    const double len = std::sqrt(dot(n, n));
    for (double& c : n) c /= len;
    normal_.push_back(n);
    offset_.push_back(dot(n, v_[f[0]]));
  }
  for (const Point& p : v_) bound_ = std::max(bound_, std::sqrt(dot(p, p)));
  constexpr double kParallel = 1e-12;
  for (std::size_t f = 0; f < faces_.size() && prism_base_ < 0; ++f) {
    if (faces_[f].size() > 8) continue;
    int opposite = -1;
    bool sides = true;
    for (std::size_t g = 0; g < faces_.size(); ++g) {
      if (g == f) continue;
      const double c = dot(normal_[f], normal_[g]);
      if (c < -1.0 + kParallel && opposite < 0)
        opposite = static_cast<int>(g);
      else if (std::abs(c) > kParallel)
        sides = false;
    }
    if (opposite >= 0 && sides) {
      prism_base_ = static_cast<int>(f);
      prism_height_ = offset_[opposite] + offset_[f];
    }
  }
}

Point ConvexPolyhedron::prism_axis() const {
  const Point& n = normal_[prism_base_];
  return {-n[0], -n[1], -n[2]};
}

double ConvexPolyhedron::plane_distance(const Point& p) const {
  double d = -1e300;
  for (std::size_t f = 0; f < faces_.size(); ++f) d = std::max(d, dot(normal_[f], p) - offset_[f]);
  return d;
}

double ConvexPolyhedron::signed_distance(const Point& p) const {
  double inside = -1e300, outside = 1e300;
  bool out = false;
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const double s = dot(normal_[f], p) - offset_[f];
    inside = std::max(inside, s);
    if (s <= 0.0) continue;
    out = true;
    // Closest point on this (visible) face: its interior, or one of its edges.
    const Point proj = {p[0] - s * normal_[f][0], p[1] - s * normal_[f][1],
                        p[2] - s * normal_[f][2]};
    const auto& loop = faces_[f];
    bool within = true;
    double edge = 1e300;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Point& a = v_[loop[i]];
      const Point& b = v_[loop[(i + 1) % loop.size()]];
      if (dot(cross(sub(b, a), sub(proj, a)), normal_[f]) < 0.0) within = false;
      edge = std::min(edge, segment_distance(p, a, b));
    }
    outside = std::min(outside, within ? s : edge);
  }
  return out ? outside : inside;
}

ConvexPolyhedron box_polyhedron(double hx, double hy, double hz) {
  return ConvexPolyhedron(
      {{-hx, -hy, -hz},
       {hx, -hy, -hz},
       {hx, hy, -hz},
       {-hx, hy, -hz},
       {-hx, -hy, hz},
       {hx, -hy, hz},
       {hx, hy, hz},
       {-hx, hy, hz}},
      {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}});
}

}  // namespace porefrac::lbm
