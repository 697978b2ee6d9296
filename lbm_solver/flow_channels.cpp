#include "flow_channels.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "cell_area.hpp"

namespace porefrac::lbm {
template <class T>
std::vector<Channel> flow_channels(const Grid<T>& g, const porefrac::bonds_t& bonds,
                                   const scene::LatticeUnits& u, double gamma) {
  // Per bond, the cells and the volume fraction its pieces cover (several pieces may share a
  // cell); ordered maps keep the links in cell order whatever the piece order.
  std::vector<std::map<std::size_t, double>> cover(bonds.n);
  for (int p = 0; p < bonds.n_pieces; ++p) {
    const int b = bonds.piece_bond[p];
    if (!bonds.intact[b]) continue;
    double quad[8];
    for (int c = 0; c < 8; ++c) quad[c] = u.length(bonds.piece_xy[p][c]);
    const int cells[3] = {g.nx, g.ny, g.nz};
    for_each_prism_cell(quad, 4, u.length(bonds.piece_z[p][0]), u.length(bonds.piece_z[p][1]),
                        cells,
                        [&](int i, int j, int k, double f) { cover[b][g.index(i, j, k)] += f; });
  }
  std::vector<Channel> out;
  for (int b = 0; b < bonds.n; ++b) {
    if (cover[b].empty()) continue;
    Channel ch{bonds.id[b], {}};
    for (const auto& [cell, fraction] : cover[b])
      ch.links.push_back({cell, -1, gamma * std::min(1.0, fraction)});
    out.push_back(std::move(ch));
  }
  return out;
}

template std::vector<Channel> flow_channels(const Grid<float>&, const porefrac::bonds_t&,
                                            const scene::LatticeUnits&, double);
template std::vector<Channel> flow_channels(const Grid<double>&, const porefrac::bonds_t&,
                                            const scene::LatticeUnits&, double);

}  // namespace porefrac::lbm
