// An intact sample with fixed grains conducts as its channel network predicts. The network is
// solved independently of the lattice: nodes are the mesh vertices, each bonded edge a slot of
// width 2R and the edge's length filled with the channel's Brinkman medium (permeability
// k = nu / (2 B), tests/lbm/porous_test.cpp), whose flux between walls is
// q = (k / mu) grad p w [1 - (2 d / w) tanh(w / (2 d))], d = sqrt(k) (Brinkman's slot);
// Kirchhoff's law at every vertex gives the pressures and the flow rate. Lattice units,
// pseudo-2D (one periodic layer in z).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "lbm_model.hpp"
#include "psm_cell.hpp"
#include "sample/grains.hpp"

namespace {

using namespace porefrac;
using Eigen::Vector2d;

constexpr int kNx = 60, kNy = 40;
constexpr double kRadius = 2.0, kRhoIn = 1.003;

dem::SampleMesh sample_mesh() {
  dem::SampleGeometry g;
  g.outline = {{0, 0}, {kNx, 0}, {kNx, kNy}, {0, kNy}};
  g.element_size = 16.0;
  g.thickness = 1.0;
  return dem::mesh_sample(g);
}

// Flow rate of the network with vertices at x = 0 held at p_in and at x = kNx at 0.
double network_flow(const dem::SampleMesh& m, double p_in, double gamma, double tau) {
  const double nu = (tau - 0.5) / 3.0, w = 2.0 * kRadius;
  const double k = nu / (2.0 * lbm::psm_weight(gamma, tau)), d = std::sqrt(k);
  const double slot = k / nu * w * (1.0 - 2.0 * d / w * std::tanh(w / (2.0 * d)));
  const int n = static_cast<int>(m.vertices.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  std::vector<int> fixed(n, 0);
  for (int v = 0; v < n; ++v) {
    if (m.vertices[v].x() < 1e-9) fixed[v] = 1;
    if (m.vertices[v].x() > kNx - 1e-9) fixed[v] = 2;
  }
  for (const auto& e : m.edges) {
    if (e.t1 < 0) continue;  // outline: not eroded, no channel
    const double g = slot / (m.vertices[e.v0] - m.vertices[e.v1]).norm();
    for (auto [i, j] : {std::pair{e.v0, e.v1}, std::pair{e.v1, e.v0}}) {
      a(i, i) += g;
      a(i, j) -= g;
    }
  }
  Eigen::MatrixXd lhs = a;
  for (int v = 0; v < n; ++v)
    if (fixed[v]) {
      lhs.row(v).setZero();
      lhs(v, v) = 1.0;
      b[v] = fixed[v] == 1 ? p_in : 0.0;
    }
  const Eigen::VectorXd p = lhs.fullPivLu().solve(b);
  double q = 0.0;  // what leaves the inlet vertices
  for (int v = 0; v < n; ++v)
    if (fixed[v] == 1) q += (a.row(v) * p)(0);
  return q;
}

// The grains' cores as fixed upright prisms, and the bonds' channels, on the lattice.
double lattice_flow(const dem::SampleMesh& m, const std::vector<dem::Grain>& grains, double gamma,
                    double tau) {
  lbm::ModelSetup s;
  s.cells = {kNx, kNy, 1};
  s.update.tau = tau;
  s.boundaries.faces[0] = lbm::Pressure{kRhoIn};
  s.boundaries.faces[1] = lbm::Pressure{1.0};
  s.boundaries.faces[4] = lbm::Periodic{};
  s.boundaries.faces[5] = lbm::Periodic{};
  auto model = lbm::make_model(s);
  std::vector<lbm::ConvexPolyhedron> cores;
  cores.reserve(grains.size());
  std::vector<lbm::ParticleMotion> motion;
  for (const auto& g : grains) {
    const Vector2d c = (g.core[0] + g.core[1] + g.core[2]) / 3.0;
    std::vector<lbm::Point> v;
    for (double z : {-0.5, 0.5})
      for (const auto& p : g.core) v.push_back({p.x() - c.x(), p.y() - c.y(), z});
    cores.emplace_back(v, std::vector<std::vector<int>>{
                              {0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}});
  }
  for (std::size_t t = 0; t < grains.size(); ++t) {
    const Vector2d c = (grains[t].core[0] + grains[t].core[1] + grains[t].core[2]) / 3.0;
    motion.push_back({{c.x(), c.y(), 0.5}, {0, 0, 0}, {0, 0, 0}, 0.0, {1, 0, 0, 0}, &cores[t]});
  }
  porefrac::bonds_t b{};
  for (const auto& e : m.edges) {
    if (e.t1 < 0) continue;
    const int k = b.n++;
    b.id.push_back(k);
    b.intact.push_back(1);
    for (int t : {e.t0, e.t1})
      for (int side = 0; side < 3; ++side)
        if (m.triangle_edges[t][side] == static_cast<int>(&e - m.edges.data())) {
          std::vector<double> xy;
          for (const auto& p : grains[t].pieces[side]) xy.insert(xy.end(), {p.x(), p.y()});
          b.piece_bond.push_back(k);
          b.piece_xy.push_back(xy);
          b.piece_z.push_back({0.0, 1.0});
          ++b.n_pieces;
        }
  }
  for (auto* v : {&b.particle_a, &b.particle_b, &b.face_a, &b.face_b}) v->assign(b.n, 0);
  b.area.assign(b.n, 1.0);
  b.gap.assign(b.n, 2.0 * kRadius);
  b.centre.assign(b.n, {0, 0, 0});
  b.normal.assign(b.n, {1, 0, 0});
  model->set_channels(b, gamma);
  model->set_particles(motion);
  std::vector<lbm::LinkLoad> loads;
  double last = 0.0, q = 0.0;
  lbm::FieldWindow win;
  win.hi = s.cells;
  for (int step = 1; step <= 60000; ++step) {
    model->apply_boundaries();
    model->advance(motion.size(), loads);
    if (step % 1000) continue;
    model->apply_boundaries();
    const lbm::FluidFields f = model->fields(win);
    // The flux through the plane x = kNx / 2: (1 - B) rho u_x summed over its cells
    // (tests/lbm/open_channel_test.cpp derives it).
    q = 0.0;
    for (int j = 0; j < kNy; ++j) {
      const std::size_t c = kNx / 2 + static_cast<std::size_t>(kNx) * j;
      const double rho = 1.0 + 3.0 * f.pressure[c];
      q += (1.0 - lbm::psm_weight(f.solid_fraction[c], tau)) * rho * f.velocity[3 * c];
    }
    if (std::abs(q - last) < 1e-6 * std::abs(q)) break;
    last = q;
  }
  return q;
}

}  // namespace

// Measured: 7.1 % above the network at gamma 0.5, tau 0.8 and 1.0 % at the seed's gamma 0.8,
// tau 0.55. The network neglects the junctions (zero-resistance nodes, channels the full edge
// length) and the partly covered cells at the grains' faces; both add conductance, the more so
// the wider the Brinkman layer d (0.52 cells at gamma 0.5, tau 0.8; 0.23 at the seed's values).
TEST(ChannelNetwork, IntactSampleConductsAsItsKirchhoffNetwork) {
  const dem::SampleMesh m = sample_mesh();
  const auto grains = dem::make_grains(m, kRadius);
  for (auto [gamma, tau] : {std::pair{0.5, 0.8}, std::pair{0.8, 0.55}}) {
    const double q_net = network_flow(m, (kRhoIn - 1.0) / 3.0, gamma, tau);
    const double q_lbm = lattice_flow(m, grains, gamma, tau);
    std::printf(
        "%zu elements, %d channels, gamma %.1f, tau %.2f: lattice flow %.6g, network %.6g "
        "(ratio %.4f)\n",
        m.triangles.size(), m.interior_edges(), gamma, tau, q_lbm, q_net, q_lbm / q_net);
    EXPECT_GT(q_lbm, q_net);
    EXPECT_LT(q_lbm / q_net, 1.10) << "gamma " << gamma << " tau " << tau;
  }
}
