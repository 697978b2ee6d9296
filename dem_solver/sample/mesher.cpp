// The only file that includes CGAL (it is slow to compile).
#include "sample/mesher.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "sample/boundary.hpp"

namespace porefrac::dem {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Mesher = CGAL::Delaunay_mesher_2<CDT, Criteria>;
using Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinAngleRad = 1e-3;  // a triangle sharper than this is refused
constexpr int kBisections = 40;

// Triangles as CGAL left them (before the deterministic renumbering).
struct RawMesh {
  std::vector<Vector2d> points;
  std::vector<std::array<int, 3>> triangles;  // ccw
  std::set<std::pair<int, int>> crack_edges;  // (min, max) point ids
};

std::string size_key(const SampleGeometry& g) {
  return g.elements ? "elements" : "element_size";
}

double estimated_triangles(double area, double size) {
  return area / (0.433 * size * size);
}

// Random points inside the sample, away from its boundary and from each other (mesh_seed).
std::vector<Vector2d> perturbation(const SampleGeometry& g, const SampleBoundary& b, double size,
                                   double area) {
  std::vector<Vector2d> out;
  if (g.mesh_seed == 0) return out;
  std::mt19937_64 rng(g.mesh_seed);
  // Own mapping to [0, 1): the same doubles with every standard library.
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  Vector2d lo = g.outline[0], hi = g.outline[0];
  for (const auto& p : g.outline) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const auto wanted =
      static_cast<std::size_t>(std::max(1.0, std::round(estimated_triangles(area, size) / 20.0)));
  const double margin = 0.5 * size;
  for (std::size_t tries = 0; out.size() < wanted && tries < 1000 * wanted; ++tries) {
    const Vector2d p(lo.x() + uniform() * (hi.x() - lo.x()),
                     lo.y() + uniform() * (hi.y() - lo.y()));
    if (!inside_sample(g, p)) continue;
    bool ok = true;
    auto near_chain = [&](const std::vector<Vector2d>& c) {
      for (std::size_t k = 0; ok && k + 1 < c.size(); ++k)
        if (segment_distance(p, c[k], c[k + 1]) < margin) ok = false;
    };
    for (const auto& c : b.chains) near_chain(c);
    near_chain(b.crack);
    for (const auto& q : out)
      if ((p - q).norm() < size) ok = false;
    if (ok) out.push_back(p);
  }
  return out;
}

Vector2d to_vector(const K::Point_2& p) {
  return {p.x(), p.y()};
}

// Every region enclosed by constraints (found by flooding across unconstrained edges) is in
// the domain unless it is a part of the hole, judged by the centroid of its largest face
// (all of a hole region lies inside the rim's chords). Outside the outline is reached from
// infinity, which the mesher takes out itself.
void mark_domain(CDT& cdt, const SampleGeometry& g) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->set_in_domain(true);
  if (!g.hole) return;
  std::unordered_set<const void*> seen;
  for (auto f0 = cdt.finite_faces_begin(); f0 != cdt.finite_faces_end(); ++f0) {
    if (!seen.insert(&*f0).second) continue;
    std::vector<CDT::Face_handle> faces{f0}, stack{f0};
    while (!stack.empty()) {
      CDT::Face_handle f = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        CDT::Face_handle n = f->neighbor(i);
        if (f->is_constrained(i) || cdt.is_infinite(n) || !seen.insert(&*n).second) continue;
        faces.push_back(n);
        stack.push_back(n);
      }
    }
    double largest = -1.0;
    Vector2d centroid;
    for (const auto& f : faces) {
      const Vector2d a = to_vector(f->vertex(0)->point()), b = to_vector(f->vertex(1)->point()),
                     c = to_vector(f->vertex(2)->point());
      const double area = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
      if (area > largest) {
        largest = area;
        centroid = (a + b + c) / 3.0;
      }
    }
    const bool in_hole = (centroid - g.hole->centre).norm() < g.hole->radius;
    for (const auto& f : faces) f->set_in_domain(!in_hole);
  }
}

RawMesh triangulate(const SampleGeometry& g, const SampleBoundary& b, double size, double area) {
  CDT cdt;
  auto to_point = [](const Vector2d& p) { return K::Point_2(p.x(), p.y()); };
  auto insert_chain = [&](const std::vector<Vector2d>& chain) {
    CDT::Vertex_handle prev;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      CDT::Vertex_handle v = cdt.insert(to_point(chain[k]));
      if (k > 0 && v != prev) cdt.insert_constraint(prev, v);
      prev = v;
    }
  };
  try {
    for (const auto& c : b.chains) insert_chain(c);
    for (const auto& c : b.hidden) insert_chain(c);
    insert_chain(b.crack);
  } catch (const std::exception&) {
    throw SampleError(g.crack ? "crack" : "outline",
                      "the boundary segments intersect each other (the crack crosses the rim?)");
  }
  for (const auto& p : perturbation(g, b, size, area)) cdt.insert(to_point(p));

  mark_domain(cdt, g);
  const double s = std::sin(g.min_angle_deg * kPi / 180.0);
  Mesher mesher(cdt, Criteria(s * s, size));
  mesher.init(true);  // the domain is marked; faces reachable from infinity are taken out
  const double max_vertices =
      std::min(4e6, 1e5 + 40.0 * estimated_triangles(area, size) + 4.0 * cdt.number_of_vertices());
  while (mesher.step_by_step_refine_mesh())
    if (cdt.number_of_vertices() > max_vertices)
      throw SampleError("min_angle", "the mesher does not converge; lower min_angle");

  RawMesh raw;
  std::unordered_map<const void*, int> id;
  auto vertex = [&](CDT::Vertex_handle v) {
    auto [it, fresh] = id.try_emplace(&*v, static_cast<int>(raw.points.size()));
    if (fresh) raw.points.emplace_back(v->point().x(), v->point().y());
    return it->second;
  };
  const double tol = 1e-9 * std::sqrt(area);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    raw.triangles.push_back({vertex(f->vertex(0)), vertex(f->vertex(1)), vertex(f->vertex(2))});
    if (!g.crack) continue;
    for (int i = 0; i < 3; ++i) {
      if (!f->is_constrained(i)) continue;
      const int a = vertex(f->vertex(CDT::cw(i))), c = vertex(f->vertex(CDT::ccw(i)));
      const auto& [c0, c1] = *g.crack;
      if (segment_distance(raw.points[a], c0, c1) < tol &&
          segment_distance(raw.points[c], c0, c1) < tol)
        raw.crack_edges.insert({std::min(a, c), std::max(a, c)});
    }
  }
  return raw;
}

double angle_at(const Vector2d& p, const Vector2d& q, const Vector2d& r) {
  const Vector2d u = q - p, v = r - p;
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Renumbers deterministically, builds the edges and checks quality and connectedness.
SampleMesh finish(const SampleGeometry& g, const RawMesh& raw) {
  if (raw.triangles.empty()) throw SampleError(size_key(g), "the mesh has no triangles");
  // Vertices sorted by (x, y): CGAL's storage order plays no part in the result.
  std::vector<int> used(raw.points.size(), 0);
  for (const auto& t : raw.triangles)
    for (int v : t) used[v] = 1;
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(raw.points.size()); ++i)
    if (used[i]) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto &p = raw.points[a], &q = raw.points[b];
    return p.x() != q.x() ? p.x() < q.x() : p.y() < q.y();
  });
  std::vector<int> renum(raw.points.size(), -1);
  SampleMesh m;
  for (int i : order) {
    renum[i] = static_cast<int>(m.vertices.size());
    m.vertices.push_back(raw.points[i]);
  }
  for (auto t : raw.triangles) {
    for (int& v : t) v = renum[v];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    m.triangles.push_back(t);
  }
  std::sort(m.triangles.begin(), m.triangles.end());

  std::map<std::pair<int, int>, int> edge_of;
  m.triangle_edges.resize(m.triangles.size());
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) edge_of.emplace(std::minmax(t[k], t[(k + 1) % 3]), 0);
  for (auto& [key, e] : edge_of) {
    e = static_cast<int>(m.edges.size());
    m.edges.push_back({key.first, key.second, -1, -1, false});
  }
  std::set<std::pair<int, int>> crack;
  for (const auto& [a, b] : raw.crack_edges) crack.insert(std::minmax(renum[a], renum[b]));
  m.min_angle_deg = 180.0;
  m.max_edge = 0.0;
  m.min_edge = std::numeric_limits<double>::infinity();
  std::vector<int> parent(m.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (int ti = 0; ti < static_cast<int>(m.triangles.size()); ++ti) {
    const auto& t = m.triangles[ti];
    const Vector2d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    const double sharpest = std::min({angle_at(a, b, c), angle_at(b, c, a), angle_at(c, a, b)});
    if (!(area2 > 0.0) || sharpest < kMinAngleRad)
      throw SampleError(size_key(g), "the mesher made a degenerate triangle near (" +
                                         std::to_string(a.x()) + ", " + std::to_string(a.y()) +
                                         ") m; change the boundary_spacing or element size");
    m.min_angle_deg = std::min(m.min_angle_deg, sharpest * 180.0 / kPi);
    for (int k = 0; k < 3; ++k) {
      const auto key = std::minmax(t[k], t[(k + 1) % 3]);
      const int e = edge_of.at(key);
      m.triangle_edges[ti][k] = e;
      SampleEdge& se = m.edges[e];
      if (se.t0 < 0) {
        se.t0 = ti;
      } else {
        se.t1 = ti;
        parent[find_root(parent, ti)] = find_root(parent, se.t0);
      }
      se.precracked = crack.count(key) > 0;
      const double len = (m.vertices[key.second] - m.vertices[key.first]).norm();
      m.max_edge = std::max(m.max_edge, len);
      m.min_edge = std::min(m.min_edge, len);
    }
  }
  int pieces = 0;
  for (int i = 0; i < static_cast<int>(parent.size()); ++i) pieces += find_root(parent, i) == i;
  if (pieces > 1)
    throw SampleError(g.hole ? "hole_radius" : "outline",
                      "the sample falls apart into " + std::to_string(pieces) + " pieces");
  return m;
}

struct Attempt {
  RawMesh raw;
  double size, spacing;
};

Attempt attempt(const SampleGeometry& g, double size, double area) {
  const double spacing = g.boundary_spacing > 0.0 ? g.boundary_spacing : size;
  const SampleBoundary b = discretise_boundary(g, spacing);
  return {triangulate(g, b, size, area), size, spacing};
}

}  // namespace

int SampleMesh::interior_edges() const {
  return static_cast<int>(
      std::count_if(edges.begin(), edges.end(), [](const SampleEdge& e) { return e.t1 >= 0; }));
}
int SampleMesh::boundary_edges() const {
  return static_cast<int>(edges.size()) - interior_edges();
}

SampleMesh mesh_sample(const SampleGeometry& g) {
  const double area = std::abs(polygon_area(g.outline));
  Attempt best;
  if (g.elements == 0) {
    best = attempt(g, g.element_size, area);
  } else {
    // Bisection on log(size bound) for the triangle count; deterministic, keeps the closest.
    const double target = static_cast<double>(g.elements);
    const double s0 = std::sqrt(area / (0.433 * target));
    auto count = [&](const Attempt& a) { return static_cast<double>(a.raw.triangles.size()); };
    double hi = 4.0 * s0, lo = 0.5 * s0;
    Attempt a_hi = attempt(g, hi, area);
    // Too many even without a size bound (only the boundary and the angle bound grade it)?
    if (count(a_hi) > target) a_hi = attempt(g, hi = 1e3 * s0, area);
    if (count(a_hi) > target)
      throw SampleError(g.boundary_spacing > 0.0 ? "boundary_spacing" : "elements",
                        "even an element size of " + std::to_string(hi) + " m gives " +
                            std::to_string(a_hi.raw.triangles.size()) +
                            " triangles: the boundary is too finely split for this many");
    Attempt a_lo = attempt(g, lo, area);
    for (int i = 0; i < 4 && count(a_lo) < target; ++i) a_lo = attempt(g, lo *= 0.5, area);
    best = std::abs(count(a_hi) - target) <= std::abs(count(a_lo) - target) ? a_hi : a_lo;
    for (int i = 0; i < kBisections && count(best) != target; ++i) {
      const double mid = std::sqrt(lo * hi);
      Attempt a = attempt(g, mid, area);
      if (std::abs(count(a) - target) < std::abs(count(best) - target)) best = a;
      (count(a) > target ? lo : hi) = mid;
    }
  }
  SampleMesh m = finish(g, best.raw);
  m.size_bound = best.size;
  m.boundary_spacing = best.spacing;
  return m;
}

SampleMesh mesh_sample(const SampleGeometry& g, const scene::TableReader& t) {
  try {
    return mesh_sample(g);
  } catch (const SampleError& e) {
    t.fail(e.key, e.what());
  }
}

}  // namespace porefrac::dem
