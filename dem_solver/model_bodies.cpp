// Particles from the scene's [solid] tables.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model.hpp"

namespace porefrac::dem {
namespace {

using dem::ParticleCommon;

std::uint8_t fixed_mask(const std::set<std::string>& fixed) {
  std::uint8_t m = 0;
  if (fixed.count("x")) m |= kFixX;
  if (fixed.count("y")) m |= kFixY;
  if (fixed.count("z")) m |= kFixZ;
  if (fixed.count("rotation")) m |= kFixRotation;
  if (fixed.count("all")) m |= kFixAll;
  if (fixed.count("planar")) m |= kFixZ | kFixTilt;
  return m;
}

Vec3 vec(const scene::Vec3& v) {
  return Vec3(v[0], v[1], v[2]);
}

// Adds a spheropolyhedron whose core has the given world vertices and faces.
void add_core(const SolidScene& s, Bodies& b, std::vector<std::string>& keys,
              const std::string& key, Polyhedron core, const ParticleCommon& p,
              std::uint8_t extra_fix) {
  try {
    core.finish();
  } catch (const std::invalid_argument& e) {
    scene_fail(s, key, std::string("bad polyhedron: ") + e.what());
  }
  b.add_spheropolyhedron(static_cast<int>(b.size()), core, p.radius, p.density, vec(p.velocity),
                         vec(p.omega));
  b.fixed.back() = fixed_mask(p.fixed) | extra_fix;
  keys.push_back(key);
}

// The core of a prism tile: the triangle eroded by R in the plane and in thickness.
Polyhedron prism_core(const SolidScene& s, const std::string& key, std::vector<Vec2> tri, double z0,
                      double thickness, double r) {
  const Vec2 e0 = tri[1] - tri[0], e1 = tri[2] - tri[0];
  if (e0.x() * e1.y() - e0.y() * e1.x() < 0.0) std::swap(tri[1], tri[2]);
  if (thickness <= 2.0 * r) scene_fail(s, key, "thickness must exceed twice the radius");
  try {
    const auto core = erode_polygon(tri, r);
    Polyhedron p = make_prism({core[0], core[1], core[2]}, z0 + r, z0 + thickness - r);
    return p;
  } catch (const std::invalid_argument& e) {
    scene_fail(s, key, std::string("bad prism: ") + e.what());
  }
}

// One planar prism per triangle: the grain's core over the sample's full thickness (the slab's
// z faces are the fluid's walls, so no fluid layer runs above or below a grain).
SampleModel add_sample(const SolidScene& s, const SampleSpec& sp, Bodies& b,
                       std::vector<std::string>& keys) {
  const std::string key = "solid.sample";
  SampleModel out;
  out.geometry = sp.geometry;
  out.radius = sp.radius;
  try {
    out.mesh = mesh_sample(sp.geometry);
  } catch (const SampleError& e) {
    scene_fail(s, key + "." + e.key, e.what());
  }
  try {
    out.grains = make_grains(out.mesh, sp.radius, sp.geometry.hole);
  } catch (const std::invalid_argument& e) {
    scene_fail(s, key + ".radius", e.what());
  }
  double xmin = 1e300;
  for (const auto& v : out.mesh.vertices) xmin = std::min(xmin, v.x());
  const double z0 = sp.geometry.z0, z1 = z0 + sp.geometry.thickness;
  for (std::size_t t = 0; t < out.mesh.triangles.size(); ++t) {
    const auto& tri = out.mesh.triangles[t];
    bool on_left = false;
    for (int v : tri) on_left |= out.mesh.vertices[v].x() <= xmin + 1e-12 * (1.0 + std::abs(xmin));
    out.body.push_back(static_cast<int>(b.size()));
    const auto& c = out.grains[t].core;
    add_core(s, b, keys, key + " (element " + std::to_string(t) + ")",
             make_prism({c[0], c[1], c[2]}, z0, z1), sp,
             kFixZ | kFixTilt | (sp.fix_left_x && on_left ? kFixX : 0));
  }
  return out;
}

}  // namespace

std::optional<SampleModel> add_scene_bodies(const SolidScene& s, Bodies& b,
                                            std::vector<std::string>& keys) {
  const auto& solid = s.solid;
  for (std::size_t k = 0; k < solid.spheres.size(); ++k) {
    const auto& sp = solid.spheres[k];
    b.add_sphere(static_cast<int>(b.size()), sp.radius, sp.density, vec(sp.position),
                 vec(sp.velocity), vec(sp.omega));
    b.fixed.back() = fixed_mask(sp.fixed);
    keys.push_back("solid.spheres[" + std::to_string(k) + "]");
  }
  for (std::size_t k = 0; k < solid.prisms.size(); ++k) {
    const auto& p = solid.prisms[k];
    const std::string key = "solid.prisms[" + std::to_string(k) + "]";
    const std::vector<Vec2> tri{{p.a[0], p.a[1]}, {p.b[0], p.b[1]}, {p.c[0], p.c[1]}};
    add_core(s, b, keys, key, prism_core(s, key, tri, p.a[2], p.thickness, p.radius), p, 0);
  }
  for (std::size_t k = 0; k < solid.boxes.size(); ++k) {
    const auto& bx = solid.boxes[k];
    const std::string key = "solid.boxes[" + std::to_string(k) + "]";
    const Vec3 core_size = vec(bx.size) - Vec3::Constant(2.0 * bx.radius);
    if (core_size.minCoeff() <= 0.0) scene_fail(s, key, "size must exceed twice the radius");
    Polyhedron core = make_box(core_size);
    const Vec3 rv = vec(bx.rotation);
    const Eigen::Matrix3d rot =
        rv.norm() > 0.0 ? Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix()
                        : Eigen::Matrix3d::Identity();
    for (auto& v : core.vertices) v = vec(bx.centre) + rot * v;
    add_core(s, b, keys, key, core, bx, 0);
  }
  for (std::size_t k = 0; k < solid.prism_grids.size(); ++k) {
    const auto& g = solid.prism_grids[k];
    const std::string key = "solid.prism_grid[" + std::to_string(k) + "]";
    for (int iy = 0; iy < g.ny; ++iy)
      for (int ix = 0; ix < g.nx; ++ix) {
        const double x0 = g.origin[0] + ix * g.cell[0], y0 = g.origin[1] + iy * g.cell[1];
        const Vec2 c00(x0, y0), c10(x0 + g.cell[0], y0), c01(x0, y0 + g.cell[1]),
            c11(x0 + g.cell[0], y0 + g.cell[1]);
        // Alternating diagonals keep the tiling free of a preferred direction.
        const bool up = (ix + iy) % 2 == 0;
        const std::vector<std::vector<Vec2>> tris =
            up ? std::vector<std::vector<Vec2>>{{c00, c10, c11}, {c00, c11, c01}}
               : std::vector<std::vector<Vec2>>{{c00, c10, c01}, {c10, c11, c01}};
        for (std::size_t t = 0; t < 2; ++t) {
          const bool on_left = ix == 0 && (up ? t == 1 : t == 0);
          add_core(s, b, keys, key, prism_core(s, key, tris[t], g.origin[2], g.cell[2], g.radius),
                   g, g.fix_left_x && on_left ? kFixX : 0);
        }
      }
  }
  if (solid.sample) return add_sample(s, *solid.sample, b, keys);
  return std::nullopt;
}

}  // namespace porefrac::dem
