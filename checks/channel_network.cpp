#include "channel_network.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "psm_cell.hpp"

namespace porefrac::checks {

using namespace porefrac;
using Eigen::Vector2d;

dem::SampleMesh network_sample() {
  dem::SampleGeometry g;
  g.outline = {{0, 0}, {kNetworkNx, 0}, {kNetworkNx, kNetworkNy}, {0, kNetworkNy}};
  g.element_size = 16.0;
  g.thickness = 1.0;
  return dem::mesh_sample(g);
}

double network_flow(const dem::SampleMesh& m, double p_in, double gamma, double tau) {
  const double nu = (tau - 0.5) / 3.0, w = 2.0 * kNetworkRadius;
  const double k = nu / (2.0 * lbm::psm_weight(gamma, tau)), d = std::sqrt(k);
  const double slot = k / nu * w * (1.0 - 2.0 * d / w * std::tanh(w / (2.0 * d)));
  const int n = static_cast<int>(m.vertices.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  std::vector<int> fixed(n, 0);
  for (int v = 0; v < n; ++v) {
    if (m.vertices[v].x() < 1e-9) fixed[v] = 1;
    if (m.vertices[v].x() > kNetworkNx - 1e-9) fixed[v] = 2;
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

double lattice_network_flow(const dem::SampleMesh& m, const std::vector<dem::Grain>& grains,
                            double gamma, double tau, const lbm::Collision& c) {
  lbm::ModelSetup s;
  s.cells = {kNetworkNx, kNetworkNy, 1};
  s.update.tau = tau;
  s.update.collision = c;
  s.boundaries.faces[0] = lbm::Pressure{kNetworkRhoIn};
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
  b.gap.assign(b.n, 2.0 * kNetworkRadius);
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
    // The flux through the plane x = kNetworkNx / 2: (1 - B) rho u_x summed over its cells
    // (tests/lbm/open_channel_test.cpp derives it).
    q = 0.0;
    for (int j = 0; j < kNetworkNy; ++j) {
      const std::size_t c = kNetworkNx / 2 + static_cast<std::size_t>(kNetworkNx) * j;
      const double rho = 1.0 + 3.0 * f.pressure[c];
      q += (1.0 - lbm::psm_weight(f.solid_fraction[c], tau)) * rho * f.velocity[3 * c];
    }
    if (std::abs(q - last) < 1e-6 * std::abs(q)) break;
    last = q;
  }
  return q;
}

}  // namespace porefrac::checks
