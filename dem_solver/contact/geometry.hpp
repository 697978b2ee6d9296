#pragma once
// Closest-point queries between the features of convex cores: points, segments and convex
// planar polygons, all in world coordinates. Always inlined: the contact search calls them for
// every candidate feature pair.
#include <algorithm>

#include "shapes/polyhedron.hpp"

namespace porefrac::dem {

// Segments closer to parallel than this (|sin|^2 of their angle) are treated as parallel.
constexpr double kParallelSin2 = 1e-12;

[[gnu::always_inline]] inline Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return a + t * d;
}

// Closest points of segments [a0, a1] and [b0, b1]; for parallel segments the middle of the
// overlapping stretch, so the result does not depend on round-off.
[[gnu::always_inline]] inline void closest_between_segments(const Vec3& a0, const Vec3& a1,
                                                            const Vec3& b0, const Vec3& b1,
                                                            Vec3& pa, Vec3& pb) {
  const Vec3 d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  const double c = d1.dot(r), b = d1.dot(d2);
  const double denom = a * e - b * b;
  if (denom <= kParallelSin2 * a * e) {
    // Parallel: project b's ends on a, take the middle of the shared stretch (or the nearest ends).
    const double t0 = (b0 - a0).dot(d1) / a, t1 = (b1 - a0).dot(d1) / a;
    const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(1.0, std::max(t0, t1));
    const double t = lo <= hi ? 0.5 * (lo + hi) : (std::min(t0, t1) > 1.0 ? 1.0 : 0.0);
    pa = a0 + t * d1;
    pb = closest_on_segment(pa, b0, b1);
    pa = closest_on_segment(pb, a0, a1);
    return;
  }
  double s = std::clamp((b * f - c * e) / denom, 0.0, 1.0);
  double t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  pa = a0 + s * d1;
  pb = b0 + t * d2;
}

}  // namespace porefrac::dem
