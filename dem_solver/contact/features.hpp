#pragma once
// Contact points between two particles, or a particle and a wall, from their closest
// features (Galindo-Torres et al. 2012): every feature pair closer than the sum of the
// dilation radii gives one contact point with its own spring.
//   sphere-sphere: one point; sphere-spheropolyhedron: one point, closest point of the core;
//   spheropolyhedron pairs: vertex-face (both ways; only vertices on the outer side of the face
//   plane) and edge-edge; particle-wall: the sphere, or each core vertex, against the plane.
// A face-to-face contact therefore carries one point per vertex of the smaller face (plus the
// edge pairs that come within range), as in Galindo-Torres' formulation.
#include <cstdint>
#include <vector>

#include "body.hpp"
#include "run/state_file.hpp"

namespace porefrac::dem {

// Feature key kinds (top bits of ContactPoint::key), so springs persist per feature pair.
enum FeatureKind : std::uint32_t {
  kVertexFace = 0,  // vertex of i, face of j
  kFaceVertex = 1,  // face of i, vertex of j
  kEdgeEdge = 2,
  kSpherePoly = 3,
  kSphereSphere = 4,
};
constexpr int kFeatureBits = 14;  // vertices, edges or faces per core: at most 2^14
inline std::uint32_t feature_key(std::uint32_t kind, std::uint32_t a, std::uint32_t b) {
  return kind << (2 * kFeatureBits) | a << kFeatureBits | b;
}

// Rank of a key in the order pair_contacts emits the points of one pair: vertex-face by vertex
// then face, face-vertex by vertex then face, edge-edge by edge of i then edge of j. Springs kept
// in this order are matched to the next substep's points in one merge pass.
inline std::uint32_t emission_rank(std::uint32_t key) {
  constexpr std::uint32_t mask = (1u << kFeatureBits) - 1;
  if (key >> (2 * kFeatureBits) != kFaceVertex) return key;
  return kFaceVertex << (2 * kFeatureBits) | (key & mask) << kFeatureBits |
         (key >> kFeatureBits & mask);
}

struct ContactPoint {
  std::uint32_t key;
  Vec3 point;   // middle of the overlap, world
  Vec3 normal;  // unit, from j (or the wall) towards i
  double overlap;
};

// Axis-aligned box, world frame.
struct Box {
  Vec3 lo, hi;
};

// Cores of all bodies in world coordinates for the current substep, with bounding boxes that
// let the contact search skip feature pairs that cannot touch (computed once per substep).
struct WorldShapes {
  // Per body, into vertices, normals and face_box, edge_box (spheropolyhedra only).
  std::vector<std::size_t> vbegin, fbegin, ebegin;
  std::vector<Vec3> vertices, normals;
  std::vector<Box> box;       // per body: its core (a sphere: its centre)
  std::vector<Box> face_box;  // per face, indexed like normals
  std::vector<Box> edge_box;  // per edge
  // feature_boxes = false leaves face_box and edge_box as they were (only poly_candidates
  // reads them).
  void update(const Bodies& b, bool feature_boxes = true);
  // Checkpoint: every member, so that what a substep leaves as it was stays so.
  void save(io::StateWriter& out) const { members(out, *this); }
  void load(io::StateReader& in) { members(in, *this); }
  template <class Archive, class Self>
  static void members(Archive& a, Self& s) {
    a.all(s.vbegin, s.fbegin, s.ebegin, s.vertices, s.normals, s.box, s.face_box, s.edge_box);
  }
};

struct Wall {
  Vec3 point;
  Vec3 normal;  // unit, into the domain
};

// Appends the contact points of bodies i and j to out.
void pair_contacts(const Bodies& b, const WorldShapes& w, std::size_t i, std::size_t j,
                   std::vector<ContactPoint>& out);
// The search for two spheropolyhedra in two stages, so that the first can be kept for several
// substeps. poly_candidates lists the feature pairs (keys, in emission order) that come within
// R_i + R_j + margin: vertex-face pairs also within margin of the outer side of the face plane,
// and edge-edge pairs. poly_contacts appends the contact points of such a list: the points
// pair_contacts finds, bit for bit, as long as the relative motion of the two bodies since the
// list was made has moved no point by more than margin (see displacement_bound). margin = 0
// gives the current contacts.
void poly_candidates(const Bodies& b, const WorldShapes& w, std::size_t i, std::size_t j,
                     double margin, std::vector<std::uint32_t>& keys);
void poly_contacts(const Bodies& b, const WorldShapes& w, std::size_t i, std::size_t j,
                   const std::uint32_t* keys, std::size_t n, std::vector<ContactPoint>& out);

// Bound on how far the points of body i within `reach` of its centre (the core plus the range
// of a contact) have moved since the body was at (x0, q0): translation plus the chord of the
// rotation, |R - R0| <= 2 |sin(angle / 2)|. The feature pairs of bodies i and j can change only
// after bound_i + bound_j exceeds the margin of their candidate list.
inline double displacement_bound(const Bodies& b, std::size_t i, const Vec3& x0, const Quat& q0,
                                 double reach) {
  return (b.x[i] - x0).norm() + 2.0 * (b.q[i] * q0.conjugate()).vec().norm() * reach;
}

// Appends the contact points of body i against wall number k.
void wall_contacts(const Bodies& b, const WorldShapes& w, std::size_t i, const Wall& wall, int k,
                   std::vector<ContactPoint>& out);

}  // namespace porefrac::dem
