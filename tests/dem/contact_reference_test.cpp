// The particle contact effect (bounding-box culling, Verlet list, per-pair candidate feature
// lists kept over substeps) against a straightforward computation: every vertex-face and
// edge-edge pair of every pair of bodies whose bounding spheres overlap, no culling and no
// lists, with its own tangential springs. Both run side by side over hundreds of substeps of
// bonded prism samples (stirred, and the bonded_prism_bar sample struck by its ball), with
// small skins that force the lists to be remade often. Forces and torques must agree to 1e-12
// of the largest one; the summation order is the same, so in practice they agree bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <tuple>

#include "contact/geometry.hpp"
#include "contact/linear_spring.hpp"
#include "effects/particle_contact.hpp"
#include "integrator.hpp"
#include "model.hpp"

using namespace porefrac::dem;

namespace {

constexpr double kTolerance = 1e-12;  // of the largest force (torque) in the sample

// ---- The straightforward computation ------------------------------------------------------

struct RefCore {
  const Polyhedron* shape = nullptr;
  std::vector<Vec3> v, n;  // world vertices and face normals
};

RefCore ref_core(const Bodies& b, std::size_t i) {
  RefCore c;
  c.shape = &b.shapes[b.shape[i]];
  const Eigen::Matrix3d rot = b.q[i].toRotationMatrix();
  for (const Vec3& v : c.shape->vertices) c.v.push_back(b.x[i] + rot * v);
  for (const Vec3& n : c.shape->normals) c.n.push_back(rot * n);
  return c;
}

// Closest point of face f to p: the projection when it falls inside, else the nearest edge point.
Vec3 ref_closest_on_face(const RefCore& c, std::size_t f, const Vec3& p) {
  const auto& face = c.shape->faces[f];
  const std::size_t k = face.size();
  const Vec3 q = p - (p - c.v[face[0]]).dot(c.n[f]) * c.n[f];
  bool inside = true;
  for (std::size_t e = 0; e < k && inside; ++e)
    inside = (c.v[face[(e + 1) % k]] - c.v[face[e]]).cross(q - c.v[face[e]]).dot(c.n[f]) >= 0.0;
  if (inside) return q;
  Vec3 best = c.v[face[0]];
  double best_d2 = 1e300;
  for (std::size_t e = 0; e < k; ++e) {
    const Vec3 s = closest_on_segment(p, c.v[face[e]], c.v[face[(e + 1) % k]]);
    if ((s - p).squaredNorm() < best_d2) {
      best_d2 = (s - p).squaredNorm();
      best = s;
    }
  }
  return best;
}

void ref_emit(std::uint32_t key, const Vec3& pi, const Vec3& pj, double ri, double rj,
              std::vector<ContactPoint>& out) {
  const Vec3 d = pi - pj;
  const double dist2 = d.squaredNorm(), rsum = ri + rj;
  if (dist2 >= rsum * rsum || dist2 == 0.0) return;
  const double dist = std::sqrt(dist2);
  const Vec3 n = d / dist;
  out.push_back({key, 0.5 * (pi + pj) + 0.5 * (rj - ri) * n, n, rsum - dist});
}

// Every contact point of bodies i < j (cores: world cores of all bodies), in the order of
// contact/features.hpp.
std::vector<ContactPoint> ref_points(const Bodies& b, const std::vector<RefCore>& cores,
                                     std::size_t i, std::size_t j) {
  std::vector<ContactPoint> out;
  const double ri = b.radius[i], rj = b.radius[j], rsum = ri + rj;
  if (b.is_sphere(i) && b.is_sphere(j)) {
    ref_emit(feature_key(kSphereSphere, 0, 0), b.x[i], b.x[j], ri, rj, out);
    return out;
  }
  if (b.is_sphere(i) || b.is_sphere(j)) {
    const std::size_t s = b.is_sphere(i) ? i : j, p = b.is_sphere(i) ? j : i;
    const RefCore& c = cores[p];
    const Vec3& x = b.x[s];
    double best_s = -1e300;
    std::size_t best_f = 0;
    for (std::size_t f = 0; f < c.n.size(); ++f)
      if (const double h = (x - c.v[c.shape->faces[f][0]]).dot(c.n[f]); h > best_s) {
        best_s = h;
        best_f = f;
      }
    Vec3 point = x, normal;
    double d;
    if (best_s <= 0.0) {  // centre inside the core
      normal = c.n[best_f];
      point = x - best_s * normal;
      d = best_s;
    } else {
      double best_d2 = 1e300;
      for (std::size_t f = 0; f < c.n.size(); ++f) {
        if ((x - c.v[c.shape->faces[f][0]]).dot(c.n[f]) <= 0.0) continue;
        const Vec3 q = ref_closest_on_face(c, f, x);
        if ((q - x).squaredNorm() < best_d2) {
          best_d2 = (q - x).squaredNorm();
          point = q;
        }
      }
      d = std::sqrt(best_d2);
      normal = (x - point) / d;
    }
    if (d >= rsum) return out;
    const double overlap = rsum - d;
    out.push_back({feature_key(kSpherePoly, 0, 0), point + normal * (b.radius[p] - 0.5 * overlap),
                   s == i ? normal : Vec3(-normal), overlap});
    return out;
  }
  const RefCore &ci = cores[i], &cj = cores[j];
  // Vertices of a against faces of c, from the outer side of the face plane only.
  auto vertex_face = [&](const RefCore& a, const RefCore& c, bool a_is_i) {
    for (std::size_t k = 0; k < a.v.size(); ++k)
      for (std::size_t f = 0; f < c.n.size(); ++f) {
        const double h = (a.v[k] - c.v[c.shape->faces[f][0]]).dot(c.n[f]);
        if (h <= 0.0 || h >= rsum) continue;
        const Vec3 q = ref_closest_on_face(c, f, a.v[k]);
        if (a_is_i)
          ref_emit(feature_key(kVertexFace, k, f), a.v[k], q, ri, rj, out);
        else
          ref_emit(feature_key(kFaceVertex, f, k), q, a.v[k], ri, rj, out);
      }
  };
  vertex_face(ci, cj, true);
  vertex_face(cj, ci, false);
  for (std::size_t a = 0; a < ci.shape->edges.size(); ++a)
    for (std::size_t e = 0; e < cj.shape->edges.size(); ++e) {
      const auto& ea = ci.shape->edges[a];
      const auto& ee = cj.shape->edges[e];
      Vec3 pa, pe;
      closest_between_segments(ci.v[ea[0]], ci.v[ea[1]], cj.v[ee[0]], cj.v[ee[1]], pa, pe);
      ref_emit(feature_key(kEdgeEdge, a, e), pa, pe, ri, rj, out);
    }
  return out;
}

// The contact effect, written plainly: all pairs, all features, springs in a map.
struct ReferenceContact {
  LinearSpring law;
  std::map<std::tuple<int, int, std::uint32_t>, Vec3> springs;
  std::size_t points = 0;  // contact points of the last substep

  void add(const Bodies& b, Loads& loads, double dt) {
    std::map<std::tuple<int, int, std::uint32_t>, Vec3> next;
    std::vector<RefCore> cores(b.size());
    for (std::size_t i = 0; i < b.size(); ++i)
      if (!b.is_sphere(i)) cores[i] = ref_core(b, i);
    points = 0;
    for (std::size_t i = 0; i < b.size(); ++i)
      for (std::size_t j = i + 1; j < b.size(); ++j) {
        if (b.fixed[i] == kFixAll && b.fixed[j] == kFixAll) continue;
        if ((b.x[i] - b.x[j]).norm() >= b.bound[i] + b.bound[j]) continue;  // cannot touch
        const std::vector<ContactPoint> pts = ref_points(b, cores, i, j);
        if (pts.empty()) continue;
        const double inv = b.inverse_mass(i) + b.inverse_mass(j);
        const double m = inv > 0.0 ? 1.0 / inv : 0.0;
        Vec3 f = Vec3::Zero(), ti = Vec3::Zero(), tj = Vec3::Zero();
        for (const ContactPoint& c : pts) {
          const auto key = std::make_tuple(int(i), int(j), c.key);
          Vec3 xi = springs.count(key) ? springs[key] : Vec3::Zero();
          const Vec3 v_rel = point_velocity(b, i, c.point) - point_velocity(b, j, c.point);
          const Vec3 fc = law.force(c, v_rel, m, dt, xi);
          f += fc;
          ti += (c.point - b.x[i]).cross(fc);
          tj -= (c.point - b.x[j]).cross(fc);
          next[key] = xi;
        }
        points += pts.size();
        loads.force[i] += f;
        loads.force[j] -= f;
        loads.torque[i] += ti;
        loads.torque[j] += tj;
      }
    springs = std::move(next);
  }
};

// ---- Side-by-side runs ----------------------------------------------------------------------

double max_norm(const std::vector<Vec3>& v) {
  double m = 0.0;
  for (const Vec3& x : v) m = std::max(m, x.norm());
  return m;
}
double max_diff(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).norm());
  return m;
}

struct Comparison {
  double force = 0.0, torque = 0.0;  // largest difference over the largest value, all substeps
  long identical_substeps = 0, substeps = 0, touching_substeps = 0;
  long builds = 0;  // candidate searches of the effect
};

// Steps `model` for n substeps of dt with `effect` as its particle contact (other effects of
// the model are kept), comparing effect with the reference at every substep.
Comparison compare(Model& model, ParticleContactEffect& effect, const LinearSpring& law, double dt,
                   int n) {
  Bodies& b = model.bodies;
  ReferenceContact ref{law, {}, 0};
  Comparison out;
  for (int s = 0; s < n; ++s) {
    const Substep step{s * dt, dt};
    Loads contact, expected, total;
    contact.reset(b.size());
    expected.reset(b.size());
    total.reset(b.size());
    effect.add(b, contact, step);
    ref.add(b, expected, dt);
    EXPECT_EQ(effect.active_points(), ref.points) << "substep " << s;
    const double fmax = max_norm(expected.force), tmax = max_norm(expected.torque);
    if (fmax > 0.0) {
      out.force = std::max(out.force, max_diff(contact.force, expected.force) / fmax);
      out.torque = std::max(out.torque, max_diff(contact.torque, expected.torque) / tmax);
      ++out.touching_substeps;
    }
    out.identical_substeps += contact.force == expected.force && contact.torque == expected.torque;
    for (const auto& e : model.effects)
      if (e->name() != "particle_contact") e->add(b, total, step);
    for (std::size_t i = 0; i < b.size(); ++i) {
      total.force[i] += contact.force[i];
      total.torque[i] += contact.torque[i];
    }
    integrate(b, total, dt);
    ++out.substeps;
  }
  out.builds = effect.candidate_builds();
  std::cout << "  max relative difference: force " << out.force << ", torque " << out.torque
            << "; bit-identical in " << out.identical_substeps << " of " << out.substeps
            << " substeps; " << out.builds << " candidate searches\n";
  return out;
}

// A bonded grid of 2 nx ny prisms (seed table 1), stirred: random velocities and spins.
std::unique_ptr<Model> stirred_grid(int nx, int ny, double speed, double spin) {
  std::ostringstream os;
  os << R"([run]
dt = 1e-5
duration = 1e-5
output_interval = 1e-5
seed = 7
[domain]
size = [0.05, 0.05, 0.01]
[solid]
effects = ["cohesion"]
substeps = 100
[solid.bonds]
normal_modulus = 1.75e6
tangential_modulus = 1.75e6
threshold = 0.002
threshold_is = "mean"
weibull_shape = 5.0
[[solid.prism_grid]]
radius = 1e-4
density = 5000.0
origin = [0.002, 0.002, 0.001]
cell = [0.002, 0.002, 0.0048]
)"
     << "nx = " << nx << "\nny = " << ny << "\n";
  auto m = build_model(solid_scene_from_text(os.str(), "grid"));
  for (std::size_t i = 0; i < m->bodies.size(); ++i) {
    const double a = 1.7 * i, c = 2.3 * i;
    m->bodies.v[i] += speed * Vec3(std::sin(a), std::cos(c), 0.3 * std::sin(a + c));
    m->bodies.omega[i] += spin * Vec3(std::cos(a), std::sin(c), std::cos(a - c));
  }
  return m;
}

const LinearSpring kTable1{2.1e5, 1.4e5, 0.4, LinearSpring::damping_for(0.5)};

}  // namespace

TEST(DemContactReference, StirredPrismGridDefaultSkin) {
  auto m = stirred_grid(8, 6, 0.05, 5.0);
  ParticleContactEffect effect(kTable1, 2.5e-4);  // about the default skin
  const Comparison c = compare(*m, effect, kTable1, 1.5e-7, 300);
  EXPECT_LE(c.force, kTolerance);
  EXPECT_LE(c.torque, kTolerance);
  EXPECT_EQ(c.touching_substeps, c.substeps);
}

TEST(DemContactReference, StirredPrismGridListsRemadeOften) {
  // A skin of 2e-7 m: the Verlet list and the candidate lists are remade every few substeps.
  auto m = stirred_grid(6, 5, 0.2, 50.0);
  ParticleContactEffect effect(kTable1, 2e-7);
  const Comparison c = compare(*m, effect, kTable1, 1.5e-7, 300);
  EXPECT_LE(c.force, kTolerance);
  EXPECT_LE(c.torque, kTolerance);
  EXPECT_GT(c.builds, 30);
  EXPECT_GT(effect.neighbors().builds(), 30);
}

TEST(DemContactReference, BondedPrismBarStruckByItsBall) {
  // The sample scene with the ball moved to 0.01 mm above the bar: it strikes after 25 substeps.
  std::ifstream in(std::string(PF_SCENES) + "/bonded_prism_bar.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string scene = text.str();
  const std::string from = "position = [0.022, 0.0125, 0.0029]";
  ASSERT_NE(scene.find(from), std::string::npos);
  scene.replace(scene.find(from), from.size(), "position = [0.022, 0.01201, 0.0029]");
  auto m = build_model(solid_scene_from_text(scene, "bar"));
  ParticleContactEffect* effect = nullptr;
  for (auto& e : m->effects)
    if (e->name() == "particle_contact") effect = dynamic_cast<ParticleContactEffect*>(e.get());
  ASSERT_NE(effect, nullptr);
  const std::size_t intact = std::count(m->bonds.intact.begin(), m->bonds.intact.end(), 1);
  const Comparison c = compare(*m, *effect, kTable1, m->substep, 250);
  EXPECT_LE(c.force, kTolerance);
  EXPECT_LE(c.torque, kTolerance);
  // The ball hit the bar and broke bonds, and the candidate lists were remade.
  EXPECT_LT(std::count(m->bonds.intact.begin(), m->bonds.intact.end(), 1), intact);
  EXPECT_GT(c.builds, 1);
}

TEST(DemContactReference, SpherePackAndPrisms) {
  // Spheres pressed into each other and against two prisms, with a small skin.
  Model m;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        const double a = i + 4.0 * j + 16.0 * k;
        m.bodies.add_sphere(static_cast<int>(a), 1e-3, 5000.0,
                            Vec3(0.01 + 1.98e-3 * i, 0.01 + 1.98e-3 * j, 0.0132 + 1.98e-3 * k),
                            0.05 * Vec3(std::sin(a), std::cos(1.3 * a), std::sin(0.7 * a)),
                            Vec3::Zero());
      }
  for (int p = 0; p < 2; ++p) {
    Polyhedron prism =
        make_prism({Vec2(0.009, 0.009), Vec2(0.018, 0.009), Vec2(0.009, 0.018)}, 0.0, 0.004);
    for (auto& v : prism.vertices) v.z() += 0.0079 + 0.0042 * p - 0.004;
    prism.finish();
    m.bodies.add_spheropolyhedron(100 + p, prism, 1e-4, 5000.0, Vec3::Zero(), Vec3(0, 0, 3.0));
  }
  ParticleContactEffect effect(kTable1, 1e-6);
  const Comparison c = compare(m, effect, kTable1, 1e-7, 300);
  EXPECT_LE(c.force, kTolerance);
  EXPECT_LE(c.torque, kTolerance);
  EXPECT_GT(effect.neighbors().builds(), 3);
  EXPECT_GT(c.touching_substeps, 250);
}
