#include "channel_flux.hpp"

#include <algorithm>
#include <vector>

#include "psm_cell.hpp"

namespace porefrac::checks {

using namespace porefrac::lbm;

ChannelFlux open_channel_flux(const Collision& c, double tau, double y0, double w, int depth,
                              double tol) {
  const int nx = 2, nz = 1;
  const int ny = static_cast<int>(std::ceil(y0 + w)) + 2;
  const double nu = (tau - 0.5) / 3.0, umax = 0.01;
  ModelSetup s;
  s.cells = {nx, ny, nz};
  s.update.tau = tau;
  s.update.collision = c;
  for (int face : {0, 1, 4, 5}) s.boundaries.faces[face] = Periodic{};
  s.update.accel[0] = 8.0 * nu * umax / (w * w);
  s.sampling_depth = depth;
  const double big = 20.0;  // half extent of the grains, far beyond the lattice
  const ConvexPolyhedron core = box_polyhedron(big, big, big);
  std::vector<ParticleMotion> grains{
      ParticleMotion{
          {nx / 2.0, y0 - big, nz / 2.0}, {0, 0, 0}, {0, 0, 0}, 0.0, {1, 0, 0, 0}, &core},
      ParticleMotion{
          {nx / 2.0, y0 + w + big, nz / 2.0}, {0, 0, 0}, {0, 0, 0}, 0.0, {1, 0, 0, 0}, &core}};
  auto m = make_model(s);
  m->set_particles(grains);
  FieldWindow all;
  all.hi = s.cells;
  std::vector<LinkLoad> loads;
  FluidFields f, last;
  int n = 1;
  for (const int max_steps = 400000; n <= max_steps; ++n) {
    m->apply_boundaries();
    m->advance(grains.size(), loads);
    if (n % 500) continue;
    m->apply_boundaries();
    f = m->fields(all);
    if (!last.velocity.empty()) {
      double diff = 0.0, size = 1e-300;
      for (std::size_t i = 0; i < f.velocity.size(); ++i) {
        diff = std::max(diff, std::abs(f.velocity[i] - last.velocity[i]));
        size = std::max(size, std::abs(f.velocity[i]));
      }
      if (diff < tol * size) break;
    }
    last = f;
  }
  // What is summed, and why it is the volumetric flux. The steady flow is uniform in x, so the
  // mass crossing a plane x = const in one step is the x-momentum sum_i f_i e_ix of the
  // post-collision populations of one column of cells (those bounced back by the y walls
  // return to their cell without crossing it; counting them once out and once back gives
  // the time-centred momentum below). In a cell of solid fraction gamma at rest with pre-collision
  // momentum m and force density F = rho g, the PSM update (psm_cell.hpp) gives the
  // post-collision momentum m' = m + (1 - B) F - 2 B m, since the fluid collision adds F and
  // the solid term sum_i Omega^s_i e_i = -2 m. The time-centred momentum is therefore
  // (m + m') / 2 = (1 - B) (m + F / 2) = (1 - B) rho u, u = (m + F / 2) / rho being the cell
  // velocity fields() reports. So the flux per unit depth is q = sum_j (1 - B_j) u_x(j) with
  // rho = 1 (to O(u^2)). Open cells (B = 0) count fully, fully covered cells (B = 1) not at
  // all; when the grain faces lie on cell faces this is the sum of u_x over the w channel
  // cells. Partial cells contribute their (1 - B) share.
  ChannelFlux r{0.0, 0.0, 0.0, s.update.accel[0], nu, 0.0, 0.0, std::min(n, 400000)};
  for (int j = 0; j < ny; ++j) {
    const double gamma = f.solid_fraction[j * nx];
    const double u = f.velocity[3 * static_cast<std::size_t>(j * nx)];
    r.q += (1.0 - psm_weight(gamma, tau)) * u;
    if (gamma < 1.0) r.q_unweighted += u;
  }
  r.q_exact = r.g * w * w * w / (12.0 * nu);
  r.gamma_lo = f.solid_fraction[static_cast<int>(std::floor(y0)) * nx];
  r.gamma_hi = f.solid_fraction[static_cast<int>(std::floor(y0 + w)) * nx];
  return r;
}

}  // namespace porefrac::checks
