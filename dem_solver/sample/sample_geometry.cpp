#include "sample/sample_geometry.hpp"

#include "scene/limits.hpp"

#include <algorithm>
#include <cmath>

#include "sample/boundary.hpp"

namespace porefrac::dem {
namespace {

using Eigen::Vector2d;
using scene::TableReader;

constexpr double kMaxMinAngle = 30.0;  // degrees; CGAL's mesher is only sure to end up to 20.7

Vector2d point(const TableReader& t, const std::string& key) {
  const auto v = t.vec2(key);
  return {v[0], v[1]};
}

double cross(const Vector2d& a, const Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool segments_meet(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

std::vector<Vector2d> read_outline(const TableReader& t, const scene::DomainSpec& domain) {
  std::vector<Vector2d> poly;
  if (!t.has("outline")) {
    const double lx = domain.size[0], ly = domain.size[1];
    return {{0.0, 0.0}, {lx, 0.0}, {lx, ly}, {0.0, ly}};
  }
  const std::size_t n = t.array_size("outline");
  if (n < 3) t.fail("outline", "needs at least 3 points");
  for (std::size_t i = 0; i < n; ++i) {
    const TableReader e = t.element("outline", i);
    poly.emplace_back(e.number("x"), e.number("y"));
    e.reject_unknown();
    if (poly.back().x() < 0.0 || poly.back().y() < 0.0 || poly.back().x() > domain.size[0] ||
        poly.back().y() > domain.size[1])
      t.fail("outline", "point " + std::to_string(i) + " lies outside the domain");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (poly[i] == poly[(i + 1) % n]) t.fail("outline", "two consecutive points coincide");
    for (std::size_t j = i + 2; j < n; ++j)
      if ((j + 1) % n != i && segments_meet(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n]))
        t.fail("outline", "the polygon intersects itself");
  }
  const double area = polygon_area(poly);
  if (std::abs(area) <= 0.0) t.fail("outline", "the polygon has no area");
  if (area < 0.0) std::reverse(poly.begin(), poly.end());
  return poly;
}

}  // namespace

SampleGeometry read_sample_geometry(const TableReader& t, const scene::DomainSpec& domain) {
  SampleGeometry g;
  g.outline = read_outline(t, domain);
  if (t.has("hole_centre") != t.has("hole_radius"))
    t.fail(t.has("hole_centre") ? "hole_radius" : "hole_centre",
           "hole_centre and hole_radius go together");
  if (t.has("hole_centre")) g.hole = SampleHole{point(t, "hole_centre"), t.positive("hole_radius")};
  if (t.has("crack")) {
    const TableReader c = t.table("crack");
    g.crack = std::array<Vector2d, 2>{point(c, "from"), point(c, "to")};
    c.reject_unknown();
  }

  if (t.has("elements") == t.has("element_size"))
    t.fail("elements", "give exactly one of elements and element_size");
  const double area = polygon_area(g.outline);
  if (t.has("elements")) {
    g.elements = t.integer("elements");
    if (g.elements < 2 || g.elements > kMaxParticles)
      t.fail("elements", "must be in 2.." + std::to_string(static_cast<long long>(kMaxParticles)));
  } else {
    g.element_size = t.positive("element_size");
    // An equilateral triangle of side element_size has area sqrt(3)/4 element_size^2.
    if (area / (0.433 * g.element_size * g.element_size) > kMaxParticles)
      t.fail("element_size", "too small: the sample would have more than 1e6 triangles");
  }
  if (t.has("boundary_spacing")) {
    g.boundary_spacing = t.positive("boundary_spacing");
    double perimeter = 0.0;
    for (std::size_t i = 0; i < g.outline.size(); ++i)
      perimeter += (g.outline[(i + 1) % g.outline.size()] - g.outline[i]).norm();
    if (perimeter / g.boundary_spacing > kMaxParticles)
      t.fail("boundary_spacing", "too small: the outline would have more than 1e6 segments");
  }
  g.min_angle_deg = t.number("min_angle", 20.7);
  if (!(g.min_angle_deg > 0.0 && g.min_angle_deg <= kMaxMinAngle))
    t.fail("min_angle", "must be in (0, 30] degrees");
  const std::int64_t seed = t.integer("mesh_seed", 0);
  if (seed < 0) t.fail("mesh_seed", "must be >= 0");
  g.mesh_seed = static_cast<std::uint64_t>(seed);
  g.z0 = t.number("z0", 0.0);
  g.thickness = t.has("thickness") ? t.positive("thickness") : domain.size[2];
  if (g.z0 < 0.0 || g.z0 + g.thickness > domain.size[2])
    t.fail("thickness", "the sample [z0, z0 + thickness] must lie inside the domain");

  // The hole and crack checks: the same code the mesher uses (any spacing will do).
  try {
    discretise_boundary(g, std::sqrt(std::abs(area)));
  } catch (const SampleError& e) {
    t.fail(e.key, e.what());
  }
  return g;
}

}  // namespace porefrac::dem
