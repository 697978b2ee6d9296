#include "sample/grains.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace porefrac::dem {
namespace {

using Eigen::Vector2d;

double cross(const Vector2d& a, const Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// The point on both lines n_i . p = d_i.
Vector2d meet(const Vector2d& n0, double d0, const Vector2d& n1, double d1) {
  const double det = cross(n0, n1);
  return Vector2d(d0 * n1.y() - d1 * n0.y(), n0.x() * d1 - n1.x() * d0) / det;
}

}  // namespace

double quad_area(const std::array<Vector2d, 4>& q) {
  double s = 0.0;
  for (int i = 0; i < 4; ++i) s += cross(q[i], q[(i + 1) % 4]);
  return 0.5 * s;
}

std::vector<Grain> make_grains(const SampleMesh& m, double radius,
                               const std::optional<SampleHole>& hole) {
  auto on_rim = [&](int v) {
    return hole &&
           std::abs((m.vertices[v] - hole->centre).norm() - hole->radius) <= 1e-9 * hole->radius;
  };
  if (!(radius >= 0.0)) throw std::invalid_argument("make_grains: radius must be >= 0");
  std::vector<Grain> grains(m.triangles.size());
  for (std::size_t ti = 0; ti < m.triangles.size(); ++ti) {
    const auto& t = m.triangles[ti];
    const std::array<Vector2d, 3> v{m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
    // Edge k's line, inward normal n (left of v_k -> v_k+1 in a ccw triangle), offset d.
    std::array<Vector2d, 3> n;
    std::array<double, 3> d;
    for (int k = 0; k < 3; ++k) {
      const Vector2d e = v[(k + 1) % 3] - v[k];
      n[k] = Vector2d(-e.y(), e.x()) / e.norm();
      const SampleEdge& edge = m.edges[m.triangle_edges[ti][k]];
      const bool moved = edge.t1 >= 0 || (on_rim(edge.v0) && on_rim(edge.v1));
      d[k] = n[k].dot(v[k]) + (moved ? radius : 0.0);
    }
    Grain& g = grains[ti];
    for (int k = 0; k < 3; ++k) g.core[k] = meet(n[(k + 2) % 3], d[(k + 2) % 3], n[k], d[k]);
    // A valid core: ccw, positive area, every corner inside the triangle.
    const double area = 0.5 * cross(v[1] - v[0], v[2] - v[0]);
    const double core_area = 0.5 * cross(g.core[1] - g.core[0], g.core[2] - g.core[0]);
    bool ok = core_area > 1e-12 * area;
    for (int k = 0; k < 3 && ok; ++k)
      for (int j = 0; j < 3; ++j)
        // Inside every moved edge line too: when the triangle's inradius is below radius the
        // three lines still meet in a (wrongly placed) positive triangle.
        if (n[j].dot(g.core[k]) - d[j] < -1e-12 * std::sqrt(area)) ok = false;
    if (!ok)
      throw std::invalid_argument("triangle " + std::to_string(ti) + " near (" +
                                  std::to_string(v[0].x()) + ", " + std::to_string(v[0].y()) +
                                  ") m is too small for the dilation radius " +
                                  std::to_string(radius) + " m: its core degenerates");
    for (int k = 0; k < 3; ++k)
      g.pieces[k] = {v[k], v[(k + 1) % 3], g.core[(k + 1) % 3], g.core[k]};
  }
  return grains;
}

}  // namespace porefrac::dem
