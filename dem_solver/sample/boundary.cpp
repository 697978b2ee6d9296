#include "sample/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace porefrac::dem {
namespace {

using Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;
constexpr double kRelTol = 1e-9;  // of the outline's size: "on" a line or the rim

double cross(const Vector2d& a, const Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double outline_scale(const std::vector<Vector2d>& poly) {
  Vector2d lo = poly[0], hi = poly[0];
  for (const auto& p : poly) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

// Points from a to b (both included), split at the pins lying on ab, each part split evenly
// into pieces no longer than spacing.
void append_segment(std::vector<Vector2d>& out, const Vector2d& a, const Vector2d& b,
                    double spacing, const std::vector<Vector2d>& pins, double tol) {
  std::vector<double> ts{0.0, 1.0};
  const Vector2d d = b - a;
  for (const auto& p : pins) {
    const double t = (p - a).dot(d) / d.squaredNorm();
    if (t > kRelTol && t < 1.0 - kRelTol && segment_distance(p, a, b) < tol) ts.push_back(t);
  }
  std::sort(ts.begin(), ts.end());
  if (out.empty()) out.push_back(a);
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    const Vector2d p0 = a + ts[k] * d;
    const Vector2d p1 = ts[k + 1] == 1.0 ? b : Vector2d(a + ts[k + 1] * d);
    const int n = std::max(1, static_cast<int>(std::ceil((p1 - p0).norm() / spacing - 1e-9)));
    for (int i = 1; i < n; ++i) out.push_back(p0 + (static_cast<double>(i) / n) * (p1 - p0));
    out.push_back(p1);
  }
}

// The rim from angle a0 (point p0) counter-clockwise to a1 > a0 (point p1), split at pins on
// the rim, every chord no longer than spacing.
void append_arc(std::vector<Vector2d>& out, const SampleHole& h, double a0, double a1,
                const Vector2d& p0, const Vector2d& p1, double spacing,
                const std::vector<Vector2d>& pins, double tol) {
  std::vector<double> as{a0, a1};
  for (const auto& p : pins) {
    if (std::abs((p - h.centre).norm() - h.radius) > tol) continue;
    double a = std::atan2(p.y() - h.centre.y(), p.x() - h.centre.x());
    while (a < a0) a += 2.0 * kPi;
    if (a - a0 > 1e-9 && a1 - a > 1e-9) as.push_back(a);
  }
  std::sort(as.begin(), as.end());
  const double step =
      std::min(kPi / 3.0, 2.0 * std::asin(std::min(1.0, spacing / (2.0 * h.radius))));
  auto at = [&](double a) {
    return Vector2d(h.centre + h.radius * Vector2d(std::cos(a), std::sin(a)));
  };
  if (out.empty()) out.push_back(p0);
  for (std::size_t k = 0; k + 1 < as.size(); ++k) {
    const int n = std::max(1, static_cast<int>(std::ceil((as[k + 1] - as[k]) / step - 1e-9)));
    for (int i = 1; i < n; ++i) out.push_back(at(as[k] + (as[k + 1] - as[k]) * i / n));
    out.push_back(k + 2 == as.size() ? p1 : at(as[k + 1]));
  }
}

bool on_outline(const std::vector<Vector2d>& poly, const Vector2d& p, double tol) {
  for (std::size_t i = 0; i < poly.size(); ++i)
    if (segment_distance(p, poly[i], poly[(i + 1) % poly.size()]) < tol) return true;
  return false;
}

// Whether segments ab and cd cross at a point inside both (touching within tol is allowed).
bool crosses(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d,
             double tol) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  const double lab = (b - a).norm(), lcd = (d - c).norm();
  return ((d1 > tol * lab && d2 < -tol * lab) || (d1 < -tol * lab && d2 > tol * lab)) &&
         ((d3 > tol * lcd && d4 < -tol * lcd) || (d3 < -tol * lcd && d4 > tol * lcd));
}

struct Cut {
  double angle;
  Vector2d point;
};

void check_crack(const SampleGeometry& g, double tol) {
  const auto& [c0, c1] = *g.crack;
  if ((c1 - c0).norm() < 1e3 * tol) throw SampleError("crack", "the crack has zero length");
  for (const Vector2d& p : {c0, c1}) {
    if (!inside_polygon(g.outline, p) && !on_outline(g.outline, p, tol))
      throw SampleError("crack", "a crack end lies outside the outline");
    if (g.hole && (p - g.hole->centre).norm() < g.hole->radius - tol)
      throw SampleError("crack", "a crack end lies inside the hole");
  }
  for (std::size_t i = 0; i < g.outline.size(); ++i)
    if (crosses(c0, c1, g.outline[i], g.outline[(i + 1) % g.outline.size()], tol))
      throw SampleError("crack", "the crack crosses the outline");
  if (g.hole && segment_distance(g.hole->centre, c0, c1) < g.hole->radius - tol)
    throw SampleError("crack", "the crack passes through the hole");
  if (!inside_sample(g, 0.5 * (c0 + c1)))
    throw SampleError("crack", "the crack does not lie inside the sample");
}

}  // namespace

bool inside_polygon(const std::vector<Vector2d>& poly, const Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vector2d& a = poly[i];
    const Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

double polygon_area(const std::vector<Vector2d>& poly) {
  double s = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) s += cross(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * s;
}

double segment_distance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

bool inside_sample(const SampleGeometry& g, const Vector2d& p) {
  if (!inside_polygon(g.outline, p)) return false;
  return !g.hole || (p - g.hole->centre).norm() > g.hole->radius;
}

SampleBoundary discretise_boundary(const SampleGeometry& g, double spacing) {
  const std::vector<Vector2d>& poly = g.outline;
  const std::size_t n = poly.size();
  const double tol = kRelTol * outline_scale(poly);
  std::vector<Vector2d> pins;
  if (g.crack) {
    check_crack(g, tol);
    pins = {(*g.crack)[0], (*g.crack)[1]};
  }
  SampleBoundary out;
  auto closed_outline = [&] {
    std::vector<Vector2d> chain;
    for (std::size_t i = 0; i < n; ++i)
      append_segment(chain, poly[i], poly[(i + 1) % n], spacing, pins, tol);
    out.chains.push_back(chain);
  };
  if (!g.hole) {
    closed_outline();
  } else {
    const SampleHole& h = *g.hole;
    std::vector<Cut> cuts;
    for (std::size_t i = 0; i < n; ++i) {
      const Vector2d a = poly[i], b = poly[(i + 1) % n], d = b - a, f = a - h.centre;
      // |f + t d|^2 = r^2
      const double qa = d.squaredNorm(), qb = 2.0 * f.dot(d),
                   qc = f.squaredNorm() - h.radius * h.radius;
      const double disc = qb * qb - 4.0 * qa * qc;
      std::vector<double> ts{0.0};
      if (disc > 0.0) {
        if (std::abs(segment_distance(h.centre, a, b) - h.radius) < 1e3 * tol &&
            std::abs(std::sqrt(disc) / (2.0 * qa)) < 1e-6)
          throw SampleError("hole_radius", "the hole rim touches the outline tangentially");
        for (double t :
             {(-qb - std::sqrt(disc)) / (2.0 * qa), (-qb + std::sqrt(disc)) / (2.0 * qa)}) {
          if (t <= 0.0 || t >= 1.0) continue;
          if (t < 1e-7 || t > 1.0 - 1e-7)
            throw SampleError("hole_centre", "the hole rim passes through an outline corner");
          ts.push_back(t);
        }
      }
      ts.push_back(1.0);
      std::vector<Vector2d> pts;
      for (double t : ts) pts.push_back(t == 0.0 ? a : t == 1.0 ? b : Vector2d(a + t * d));
      for (std::size_t k = 1; k + 1 < pts.size(); ++k)
        cuts.push_back({std::atan2(pts[k].y() - h.centre.y(), pts[k].x() - h.centre.x()), pts[k]});
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        const bool in_hole = (0.5 * (pts[k] + pts[k + 1]) - h.centre).norm() <= h.radius;
        std::vector<Vector2d> chain;
        append_segment(chain, pts[k], pts[k + 1], spacing, pins, tol);
        (in_hole ? out.hidden : out.chains).push_back(chain);
      }
    }
    double gap = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i)
      gap = std::min(gap, segment_distance(h.centre, poly[i], poly[(i + 1) % n]));
    if (cuts.empty()) {
      if (std::all_of(poly.begin(), poly.end(),
                      [&](const Vector2d& p) { return (p - h.centre).norm() < h.radius; }))
        throw SampleError("hole_radius", "the hole covers the whole sample");
      if (!inside_polygon(poly, h.centre) || gap <= h.radius)
        throw SampleError("hole_centre", "the hole does not cut into the sample");
      closed_outline();
      // The whole rim, from a crack end on it if there is one.
      double a0 = 0.0;
      for (const auto& p : pins)
        if (std::abs((p - h.centre).norm() - h.radius) < tol)
          a0 = std::atan2(p.y() - h.centre.y(), p.x() - h.centre.x());
      const Vector2d p0 = h.centre + h.radius * Vector2d(std::cos(a0), std::sin(a0));
      std::vector<Vector2d> rim;
      append_arc(rim, h, a0, a0 + 2.0 * kPi, p0, p0, spacing, pins, tol);
      out.chains.push_back(rim);
    } else {
      if (out.chains.empty()) throw SampleError("hole_radius", "the hole covers the whole sample");
      std::sort(cuts.begin(), cuts.end(),
                [](const Cut& x, const Cut& y) { return x.angle < y.angle; });
      for (std::size_t k = 0; k < cuts.size(); ++k) {
        const Cut& c0 = cuts[k];
        const Cut& c1 = cuts[(k + 1) % cuts.size()];
        const double a1 = k + 1 < cuts.size() ? c1.angle : c1.angle + 2.0 * kPi;
        const double mid = 0.5 * (c0.angle + a1);
        if (!inside_polygon(poly, h.centre + h.radius * Vector2d(std::cos(mid), std::sin(mid))))
          continue;
        std::vector<Vector2d> arc;
        append_arc(arc, h, c0.angle, a1, c0.point, c1.point, spacing, pins, tol);
        out.chains.push_back(arc);
      }
    }
  }
  if (g.crack) {
    append_segment(out.crack, (*g.crack)[0], (*g.crack)[1], spacing, {}, tol);
  }
  for (const auto& c : out.chains)
    for (std::size_t k = 0; k + 1 < c.size(); ++k) out.perimeter += (c[k + 1] - c[k]).norm();
  return out;
}

}  // namespace porefrac::dem
