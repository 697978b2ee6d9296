// Hand-computed spheropolyhedron contacts: vertex-face, edge-edge and face-face, checking the
// number of contact points, their normals and overlaps, and the resulting force and torque.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/features.hpp"
#include "contact/linear_spring.hpp"
#include "dem_helpers.hpp"
#include "effects/particle_contact.hpp"

using namespace porefrac::dem;

namespace {

constexpr double kR = 0.002, kKn = 1e5, kDelta = 1e-4, kTol = 1e-12;

Polyhedron moved(Polyhedron p, const Eigen::Matrix3d& rot, const Vec3& shift) {
  for (auto& v : p.vertices) v = rot * v + shift;
  p.finish();
  return p;
}

// Apex-down tetrahedron with its apex at the origin.
Polyhedron tetrahedron() {
  Polyhedron p;
  // Skewed, so that the apex is not below the centre of mass (the torque is not trivial).
  p.vertices = {Vec3(0, 0, 0), Vec3(0.05, 0, 0.05), Vec3(0.06, 0.05, 0.05), Vec3(0.0, 0.04, 0.05)};
  p.faces = {{1, 2, 3}, {0, 2, 1}, {0, 3, 2}, {0, 1, 3}};
  p.finish();
  return p;
}

// One contact evaluation of bodies {first, second}; returns contact points and loads.
struct Result {
  std::vector<ContactPoint> points;
  Loads loads;
};
Result evaluate(const Bodies& b) {
  Result r;
  WorldShapes w;
  w.update(b);
  pair_contacts(b, w, 0, 1, r.points);
  ParticleContactEffect effect(LinearSpring{kKn, 0.0, 0.0, 0.0}, 0.01);
  r.loads.reset(2);
  effect.add(b, r.loads, {0.0, 1e-6});
  return r;
}

Polyhedron slab() {
  return make_box(Vec3(1.0, 1.0, 0.1));
}  // top face at z = 0.05
const Eigen::Matrix3d kId = Eigen::Matrix3d::Identity();

}  // namespace

TEST(DemPolyContact, VertexToFaceBothWays) {
  for (bool tetra_first : {true, false}) {
    Bodies b;
    const Polyhedron tet = moved(tetrahedron(), kId, Vec3(0.1, 0.2, 0.05 + 2 * kR - kDelta));
    const Polyhedron base = moved(slab(), kId, Vec3::Zero());
    b.add_spheropolyhedron(0, tetra_first ? tet : base, kR, 1000.0, Vec3::Zero(), Vec3::Zero());
    b.add_spheropolyhedron(1, tetra_first ? base : tet, kR, 1000.0, Vec3::Zero(), Vec3::Zero());
    const Result r = evaluate(b);
    ASSERT_EQ(r.points.size(), 1u);
    const double sign = tetra_first ? 1.0 : -1.0;  // the normal points from j to i
    EXPECT_NEAR((r.points[0].normal - Vec3(0, 0, sign)).norm(), 0.0, kTol);
    EXPECT_NEAR(r.points[0].overlap, kDelta, kTol);
    EXPECT_NEAR((r.points[0].point - Vec3(0.1, 0.2, 0.05 + kR - kDelta / 2)).norm(), 0.0, kTol);
    const int tet_index = tetra_first ? 0 : 1;
    const Vec3 f = r.loads.force[tet_index];
    EXPECT_NEAR((f - Vec3(0, 0, kKn * kDelta)).norm(), 0.0, 1e-9);
    const Vec3 torque = (r.points[0].point - b.x[tet_index]).cross(f);
    EXPECT_NEAR((r.loads.torque[tet_index] - torque).norm(), 0.0, 1e-10);
    EXPECT_GT(torque.norm(), 1e-4);  // off-centre apex: the torque is not trivially zero
  }
}

TEST(DemPolyContact, EdgeToEdgeCrossedBars) {
  const double w = 0.05, half_diag = w / std::sqrt(2.0);
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d ry = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitY()).toRotationMatrix();
  Bodies b;
  // Bar along x with an edge pointing down; bar along y with an edge pointing up.
  b.add_spheropolyhedron(
      0, moved(make_box(Vec3(0.4, w, w)), rx, Vec3(0, 0, 2 * half_diag + 2 * kR - kDelta)), kR,
      1000.0, Vec3::Zero(), Vec3::Zero());
  b.add_spheropolyhedron(1, moved(make_box(Vec3(w, 0.4, w)), ry, Vec3::Zero()), kR, 1000.0,
                         Vec3::Zero(), Vec3::Zero());
  const Result r = evaluate(b);
  ASSERT_EQ(r.points.size(), 1u);
  EXPECT_EQ(r.points[0].key >> (2 * kFeatureBits), kEdgeEdge);
  EXPECT_NEAR((r.points[0].normal - Vec3::UnitZ()).norm(), 0.0, kTol);
  EXPECT_NEAR(r.points[0].overlap, kDelta, 1e-11);
  EXPECT_NEAR((r.loads.force[0] - Vec3(0, 0, kKn * kDelta)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((r.loads.force[1] + r.loads.force[0]).norm(), 0.0, 1e-15);
  EXPECT_NEAR(r.loads.torque[0].norm(), 0.0, 1e-9);  // force through the centre
}

TEST(DemPolyContact, FaceToFacePrismOnSlab) {
  Bodies b;
  const Polyhedron prism = make_prism({Vec2(0, 0), Vec2(0.1, 0), Vec2(0, 0.08)}, 0.0, 0.03);
  b.add_spheropolyhedron(0, moved(prism, kId, Vec3(0.05, -0.1, 0.05 + 2 * kR - kDelta)), kR, 1000.0,
                         Vec3::Zero(), Vec3::Zero());
  b.add_spheropolyhedron(1, moved(slab(), kId, Vec3::Zero()), kR, 1000.0, Vec3::Zero(),
                         Vec3::Zero());
  const Result r = evaluate(b);
  // One vertex-face point per vertex of the bottom triangle.
  ASSERT_EQ(r.points.size(), 3u);
  for (const auto& c : r.points) {
    EXPECT_EQ(c.key >> (2 * kFeatureBits), kVertexFace);
    EXPECT_NEAR((c.normal - Vec3::UnitZ()).norm(), 0.0, kTol);
    EXPECT_NEAR(c.overlap, kDelta, kTol);
  }
  EXPECT_NEAR((r.loads.force[0] - Vec3(0, 0, 3 * kKn * kDelta)).norm(), 0.0, 1e-9);
  // The contact points' centroid lies under the centre of mass: no torque.
  EXPECT_NEAR(r.loads.torque[0].norm(), 0.0, 1e-10);
}

TEST(DemPolyContact, SphereOnPrismEdgeIsOneContact) {
  Bodies b;
  b.add_spheropolyhedron(0, make_prism({Vec2(0, 0), Vec2(0.1, 0), Vec2(0, 0.1)}, 0.0, 0.05), kR,
                         1000.0, Vec3::Zero(), Vec3::Zero());
  // Sphere beyond the edge x = 0.1 .. y = 0 (top-right vertical edge at (0.1, 0)), at 45 deg.
  const double r = 0.01, d = r + kR - kDelta;
  const Vec3 dir = Vec3(1, -1, 0).normalized();
  b.add_sphere(1, r, 1000.0, Vec3(0.1, 0, 0.025) + d * dir, Vec3::Zero(), Vec3::Zero());
  const Result res = evaluate(b);
  ASSERT_EQ(res.points.size(), 1u);
  EXPECT_NEAR((res.points[0].normal + dir).norm(), 0.0, 1e-9);  // from the sphere to the prism
  EXPECT_NEAR(res.points[0].overlap, kDelta, 1e-12);
  EXPECT_NEAR((res.loads.force[1] - kKn * kDelta * dir).norm(), 0.0, 1e-8);
}
