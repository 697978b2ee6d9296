#include "interior_inertia.hpp"

namespace porefrac::lbm {

void add_interior_inertia(const FluidModel& model, const std::vector<ParticleMotion>& now,
                          std::vector<double>& last, std::vector<LinkLoad>& raw) {
  std::vector<InteriorFluid> fluid;
  model.interior_fluid(fluid);
  last.resize(6 * now.size(), 0.0);
  for (std::size_t p = 0; p < now.size() && p < raw.size(); ++p) {
    double* before = &last[6 * p];
    double dw[3];
    for (int a = 0; a < 3; ++a) {
      raw[p].force[a] += fluid[p].mass * (now[p].v[a] - before[a]);
      dw[a] = now[p].w[a] - before[3 + a];
      before[a] = now[p].v[a];
      before[3 + a] = now[p].w[a];
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) raw[p].torque[a] += fluid[p].inertia[a][b] * dw[b];
  }
}

}  // namespace porefrac::lbm
