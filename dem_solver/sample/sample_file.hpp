#pragma once
// sample.h5: the meshed sample, its grains and bonds, for plots and analysis tools.
#include <string>
#include <vector>

#include "sample/grains.hpp"
#include "sample/mesher.hpp"
#include "sample/sample_geometry.hpp"

namespace porefrac::dem {

// Per mesh edge: the bond across it (-1: none) and its threshold (NaN: none).
struct SampleBondInfo {
  std::vector<int> bond;
  std::vector<double> threshold;
};

// Writes path + ".tmp" and renames it to path, so readers never see half a file. Datasets:
// vertices (V x 2, m), triangles (T x 3), particle (T), cores (T x 3 x 2, m), edges (E x 2),
// edge_triangles (E x 2, -1 none), precracked (E, int8), bond (E), threshold (E); root
// attributes: thickness, z0, radius, hole_centre, hole_radius, crack (if any), elements,
// interior_edges, boundary_edges, min_angle_deg. Throws std::runtime_error on I/O failure.
void write_sample_file(const std::string& path, const SampleGeometry& g, const SampleMesh& m,
                       const std::vector<Grain>& grains, double radius,
                       const std::vector<int>& particle_of_triangle, const SampleBondInfo& b);

}  // namespace porefrac::dem
