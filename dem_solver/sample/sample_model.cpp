#include "sample/sample_model.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace porefrac::dem {

void attach_sample_bonds(SampleModel& s, Bonds& bonds) {
  const SampleMesh& m = s.mesh;
  std::map<std::pair<int, int>, int> edge_of_pair;  // (body, body), smaller first
  for (std::size_t e = 0; e < m.edges.size(); ++e) {
    const SampleEdge& ed = m.edges[e];
    if (ed.t1 < 0) continue;
    const int a = s.body[ed.t0], b = s.body[ed.t1];
    edge_of_pair[{std::min(a, b), std::max(a, b)}] = static_cast<int>(e);
  }
  s.edges.bond.assign(m.edges.size(), -1);
  s.edges.threshold.assign(m.edges.size(), std::numeric_limits<double>::quiet_NaN());
  const double z0 = s.geometry.z0, z1 = s.geometry.z0 + s.geometry.thickness;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const auto it =
        edge_of_pair.find({std::min(bonds.a[k], bonds.b[k]), std::max(bonds.a[k], bonds.b[k])});
    if (it == edge_of_pair.end()) continue;
    const int e = it->second;
    const SampleEdge& ed = m.edges[e];
    s.edges.bond[e] = bonds.id[k];
    s.edges.threshold[e] = bonds.threshold[k];
    if (ed.precracked) bonds.intact[k] = 0;
    for (const int t : {ed.t0, ed.t1})
      for (int side = 0; side < 3; ++side) {
        if (m.triangle_edges[t][side] != e) continue;
        const auto& q = s.grains[t].pieces[side];
        if (quad_area(q) <= 0.0) continue;
        bonds.pieces.push_back({static_cast<int>(k), {q[0], q[1], q[2], q[3]}, z0, z1});
      }
  }
}

}  // namespace porefrac::dem
