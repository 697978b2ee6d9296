#include "contact/features.hpp"

#include "contact/geometry.hpp"
#include "parallel.hpp"

namespace porefrac::dem {
namespace {

// Feature pairs are skipped when their boxes are farther apart than (1 + this) (R_i + R_j): the
// box tests only cull, they never decide a contact, and the margin keeps round-off in the exact
// closest-point tests from making a culled pair one that would have touched.
constexpr double kCullSlack = 1e-6;

// Views of one body's world-frame core.
struct CoreView {
  const Polyhedron& shape;
  const Vec3* v;    // world vertices
  const Vec3* n;    // world face normals
  const Box* fbox;  // world face boxes
  const Box* ebox;  // world edge boxes
  const Box& box;   // world box of the core
};

CoreView view(const Bodies& b, const WorldShapes& w, std::size_t i) {
  // data() + offset: the feature boxes may be empty (WorldShapes::update without them).
  return {b.shapes[b.shape[i]],
          w.vertices.data() + w.vbegin[i],
          w.normals.data() + w.fbegin[i],
          w.face_box.data() + w.fbegin[i],
          w.edge_box.data() + w.ebegin[i],
          w.box[i]};
}

// True when p lies within d of box c (per axis: a cheap superset of the ball test).
bool near_box(const Vec3& p, const Box& c, double d) {
  return p.x() >= c.lo.x() - d && p.x() <= c.hi.x() + d && p.y() >= c.lo.y() - d &&
         p.y() <= c.hi.y() + d && p.z() >= c.lo.z() - d && p.z() <= c.hi.z() + d;
}

// True when boxes a and c come within d of each other along every axis.
bool boxes_near(const Box& a, const Box& c, double d) {
  return a.lo.x() <= c.hi.x() + d && c.lo.x() <= a.hi.x() + d && a.lo.y() <= c.hi.y() + d &&
         c.lo.y() <= a.hi.y() + d && a.lo.z() <= c.hi.z() + d && c.lo.z() <= a.hi.z() + d;
}

Box segment_box(const Vec3& a, const Vec3& c) {
  return {a.cwiseMin(c), a.cwiseMax(c)};
}

// Closest point of a convex polygon face (local indices) to p.
Vec3 closest_on_face(const CoreView& c, std::size_t f, const Vec3& p) {
  const auto& face = c.shape.faces[f];
  const Vec3& n = c.n[f];
  const Vec3 q = p - (p - c.v[face[0]]).dot(n) * n;
  const std::size_t k = face.size();
  bool inside = true;
  for (std::size_t e = 0; e < k && inside; ++e) {
    const Vec3& a = c.v[face[e]];
    inside = (c.v[face[e + 1 == k ? 0 : e + 1]] - a).cross(q - a).dot(n) >= 0.0;
  }
  if (inside) return q;
  Vec3 best = c.v[face[0]];
  double best_d2 = 1e300;
  for (std::size_t e = 0; e < k; ++e) {
    const Vec3 s = closest_on_segment(p, c.v[face[e]], c.v[face[e + 1 == k ? 0 : e + 1]]);
    if (const double d2 = (s - p).squaredNorm(); d2 < best_d2) {
      best_d2 = d2;
      best = s;
    }
  }
  return best;
}

// Adds the point for cores closest at pi (on i) and pj (on j), if within the radii.
[[gnu::always_inline]] inline void emit(std::uint32_t key, const Vec3& pi, const Vec3& pj,
                                        double ri, double rj, std::vector<ContactPoint>& out) {
  const Vec3 d = pi - pj;
  const double dist2 = d.squaredNorm(), rsum = ri + rj;
  if (dist2 >= rsum * rsum || dist2 == 0.0) return;
  const double dist = std::sqrt(dist2);
  const Vec3 n = d / dist;
  out.push_back({key, 0.5 * (pi + pj) + 0.5 * (rj - ri) * n, n, rsum - dist});
}

// Closest point of the core c to p (outside), or the nearest face when p is inside.
// Returns the signed distance; point and outward normal are set.
double closest_on_core(const CoreView& c, const Vec3& p, Vec3& point, Vec3& normal) {
  point = p;
  const std::size_t nf = c.shape.faces.size();
  double best_s = -1e300;
  std::size_t best_f = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    const double s = (p - c.v[c.shape.faces[f][0]]).dot(c.n[f]);
    if (s > best_s) {
      best_s = s;
      best_f = f;
    }
  }
  if (best_s <= 0.0) {  // inside the core: leave through the nearest face plane
    normal = c.n[best_f];
    point = p - best_s * normal;
    return best_s;
  }
  double best_d2 = 1e300;
  for (std::size_t f = 0; f < nf; ++f) {
    if ((p - c.v[c.shape.faces[f][0]]).dot(c.n[f]) <= 0.0) continue;
    const Vec3 q = closest_on_face(c, f, p);
    if (const double d2 = (q - p).squaredNorm(); d2 < best_d2) {
      best_d2 = d2;
      point = q;
    }
  }
  const double d = std::sqrt(best_d2);
  normal = (p - point) / d;
  return d;
}

void sphere_poly(const Bodies& b, const WorldShapes& w, std::size_t s, std::size_t p, bool s_is_i,
                 std::vector<ContactPoint>& out) {
  const double rsum = b.radius[s] + b.radius[p];
  if (!near_box(b.x[s], w.box[p], rsum * (1.0 + kCullSlack))) return;
  Vec3 point, normal;
  const double d = closest_on_core(view(b, w, p), b.x[s], point, normal);
  if (d >= rsum) return;
  const double overlap = rsum - d;
  const Vec3 mid = point + normal * (b.radius[p] - 0.5 * overlap);
  out.push_back({feature_key(kSpherePoly, 0, 0), mid, s_is_i ? normal : Vec3(-normal), overlap});
}

// Candidate vertex-face pairs: vertices of core a against faces of core c within `grow` of the
// contact range (plane distance in (-grow, r_sum + grow), distance below r_sum + grow); `kind`
// says which of i, j owns the vertices. In emission order.
void vertex_face_candidates(const CoreView& a, const CoreView& c, double rsum, double grow,
                            std::uint32_t kind, std::vector<std::uint32_t>& out) {
  const double reach = rsum + grow;
  for (std::size_t k = 0; k < a.shape.vertices.size(); ++k) {
    const Vec3& p = a.v[k];
    if (!near_box(p, c.box, reach)) continue;
    for (std::size_t f = 0; f < c.shape.faces.size(); ++f) {
      const double s = (p - c.v[c.shape.faces[f][0]]).dot(c.n[f]);
      if (s <= -grow || s >= reach || !near_box(p, c.fbox[f], reach)) continue;
      if ((closest_on_face(c, f, p) - p).squaredNorm() >= reach * reach) continue;
      out.push_back(kind == kVertexFace ? feature_key(kind, k, f) : feature_key(kind, f, k));
    }
  }
}

// Edges of core c whose boxes come within reach of box `other`, in edge order.
void near_edges(const CoreView& c, const Box& other, double reach, std::vector<int>& out) {
  out.clear();
  for (std::size_t e = 0; e < c.shape.edges.size(); ++e)
    if (boxes_near(c.ebox[e], other, reach)) out.push_back(static_cast<int>(e));
}

}  // namespace

void poly_candidates(const Bodies& b, const WorldShapes& w, std::size_t i, std::size_t j,
                     double margin, std::vector<std::uint32_t>& keys) {
  keys.clear();
  const double rsum = b.radius[i] + b.radius[j];
  const double grow = margin + kCullSlack * (rsum + margin), reach = rsum + grow;
  if (!boxes_near(w.box[i], w.box[j], reach)) return;
  const CoreView ci = view(b, w, i), cj = view(b, w, j);
  vertex_face_candidates(ci, cj, rsum, grow, kVertexFace, keys);
  vertex_face_candidates(cj, ci, rsum, grow, kFaceVertex, keys);
  thread_local std::vector<int> ei, ej;
  near_edges(ci, cj.box, reach, ei);
  if (ei.empty()) return;
  near_edges(cj, ci.box, reach, ej);
  for (const int a : ei)
    for (const int c : ej) {
      if (!boxes_near(ci.ebox[a], cj.ebox[c], reach)) continue;
      const auto& ea = ci.shape.edges[a];
      const auto& ec = cj.shape.edges[c];
      Vec3 pa, pc;
      closest_between_segments(ci.v[ea[0]], ci.v[ea[1]], cj.v[ec[0]], cj.v[ec[1]], pa, pc);
      if ((pa - pc).squaredNorm() < reach * reach) keys.push_back(feature_key(kEdgeEdge, a, c));
    }
}

void poly_contacts(const Bodies& b, const WorldShapes& w, std::size_t i, std::size_t j,
                   const std::uint32_t* keys, std::size_t n, std::vector<ContactPoint>& out) {
  constexpr std::uint32_t mask = (1u << kFeatureBits) - 1;
  const CoreView ci = view(b, w, i), cj = view(b, w, j);
  const double ri = b.radius[i], rj = b.radius[j], rsum = ri + rj;
  // Vertex of `a` against face f of `c`, only from the outer side of the face plane.
  auto vertex_face = [rsum](const CoreView& a, std::uint32_t k, const CoreView& c, std::uint32_t f,
                            Vec3& q) {
    const Vec3& p = a.v[k];
    const double s = (p - c.v[c.shape.faces[f][0]]).dot(c.n[f]);
    if (s <= 0.0 || s >= rsum) return false;
    q = closest_on_face(c, f, p);
    return true;
  };
  for (std::size_t m = 0; m < n; ++m) {
    const std::uint32_t key = keys[m], x = key >> kFeatureBits & mask, y = key & mask;
    Vec3 pi, pj;
    switch (key >> (2 * kFeatureBits)) {
      case kVertexFace:  // vertex x of i, face y of j
        if (vertex_face(ci, x, cj, y, pj)) emit(key, ci.v[x], pj, ri, rj, out);
        break;
      case kFaceVertex:  // face x of i, vertex y of j
        if (vertex_face(cj, y, ci, x, pi)) emit(key, pi, cj.v[y], ri, rj, out);
        break;
      default: {  // edge x of i, edge y of j
        const auto& ea = ci.shape.edges[x];
        const auto& ec = cj.shape.edges[y];
        closest_between_segments(ci.v[ea[0]], ci.v[ea[1]], cj.v[ec[0]], cj.v[ec[1]], pi, pj);
        emit(key, pi, pj, ri, rj, out);
      }
    }
  }
}

void WorldShapes::update(const Bodies& b, bool feature_boxes) {
  const std::size_t n = b.size();
  vbegin.resize(n);
  fbegin.resize(n);
  ebegin.resize(n);
  box.resize(n);
  std::size_t nv = 0, nf = 0, ne = 0;
  long cores = 0;
  for (std::size_t i = 0; i < n; ++i) {
    vbegin[i] = nv;
    fbegin[i] = nf;
    ebegin[i] = ne;
    if (b.shape[i] >= 0) {
      const Polyhedron& s = b.shapes[b.shape[i]];
      nv += s.vertices.size();
      nf += s.faces.size();
      ne += s.edges.size();
      ++cores;
    }
  }
  vertices.resize(nv);
  normals.resize(nf);
  if (feature_boxes) {
    face_box.resize(nf);
    edge_box.resize(ne);
  }
  const long nl = static_cast<long>(n);
#pragma omp parallel for schedule(static) if (worth_parallel(cores, kCoreUpdateNs))
  for (long i = 0; i < nl; ++i) {
    if (b.shape[i] < 0) {
      box[i] = {b.x[i], b.x[i]};
      continue;
    }
    const Polyhedron& s = b.shapes[b.shape[i]];
    const Eigen::Matrix3d rot = b.q[i].toRotationMatrix();
    Vec3* v = &vertices[vbegin[i]];
    for (std::size_t k = 0; k < s.vertices.size(); ++k) v[k] = b.x[i] + rot * s.vertices[k];
    for (std::size_t f = 0; f < s.faces.size(); ++f) normals[fbegin[i] + f] = rot * s.normals[f];
    Box core{v[0], v[0]};
    for (std::size_t k = 1; k < s.vertices.size(); ++k) {
      core.lo = core.lo.cwiseMin(v[k]);
      core.hi = core.hi.cwiseMax(v[k]);
    }
    box[i] = core;
    if (!feature_boxes) continue;
    for (std::size_t f = 0; f < s.faces.size(); ++f) {
      Box fb{v[s.faces[f][0]], v[s.faces[f][0]]};
      for (int k : s.faces[f]) {
        fb.lo = fb.lo.cwiseMin(v[k]);
        fb.hi = fb.hi.cwiseMax(v[k]);
      }
      face_box[fbegin[i] + f] = fb;
    }
    for (std::size_t e = 0; e < s.edges.size(); ++e)
      edge_box[ebegin[i] + e] = segment_box(v[s.edges[e][0]], v[s.edges[e][1]]);
  }
}

void pair_contacts(const Bodies& b, const WorldShapes& w, std::size_t i, std::size_t j,
                   std::vector<ContactPoint>& out) {
  const bool si = b.is_sphere(i), sj = b.is_sphere(j);
  if (si && sj) {
    emit(feature_key(kSphereSphere, 0, 0), b.x[i], b.x[j], b.radius[i], b.radius[j], out);
  } else if (si) {
    sphere_poly(b, w, i, j, true, out);
  } else if (sj) {
    sphere_poly(b, w, j, i, false, out);
  } else {
    thread_local std::vector<std::uint32_t> keys;
    poly_candidates(b, w, i, j, 0.0, keys);
    poly_contacts(b, w, i, j, keys.data(), keys.size(), out);
  }
}

void wall_contacts(const Bodies& b, const WorldShapes& w, std::size_t i, const Wall& wall, int k,
                   std::vector<ContactPoint>& out) {
  const double r = b.radius[i];
  auto one = [&](const Vec3& p, std::uint32_t vertex) {
    const double overlap = r - (p - wall.point).dot(wall.normal);
    if (overlap > 0.0)
      out.push_back({static_cast<std::uint32_t>(k) << kFeatureBits | vertex,
                     p - wall.normal * (r - 0.5 * overlap), wall.normal, overlap});
  };
  if (b.is_sphere(i)) {
    one(b.x[i], 0);
    return;
  }
  if ((b.x[i] - wall.point).dot(wall.normal) >= b.bound[i]) return;
  const std::size_t nv = b.shapes[b.shape[i]].vertices.size();
  for (std::size_t v = 0; v < nv; ++v)
    one(w.vertices[w.vbegin[i] + v], static_cast<std::uint32_t>(v));
}

}  // namespace porefrac::dem
