#pragma once
// Meshes a sample geometry into triangles (CGAL's constrained Delaunay refinement; all CGAL
// stays in mesher.cpp). The result depends only on the geometry: same bits every run.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "sample/sample_geometry.hpp"

namespace porefrac::dem {

struct SampleEdge {
  int v0, v1;       // v0 < v1
  int t0, t1;       // t0 < t1; t1 = -1: on the outline or the hole rim
  bool precracked;  // on the pre-existing crack
};

struct SampleMesh {
  std::vector<Eigen::Vector2d> vertices;      // sorted by (x, y)
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise, smallest vertex first, sorted
  std::vector<SampleEdge> edges;              // every edge once, sorted by (v0, v1)
  std::vector<std::array<int, 3>> triangle_edges;  // edge index of triangle edge k = (v_k, v_k+1)
  double min_angle_deg = 0.0, max_edge = 0.0, min_edge = 0.0;  // quality
  double size_bound = 0.0;                                     // the element size bound used, m
  double boundary_spacing = 0.0;                               // the boundary spacing used, m
  int interior_edges() const;
  int boundary_edges() const;
};

// Throws SampleError naming the key to blame when the mesh cannot be made (a hole that cuts
// the sample in two, a boundary too fine for `elements`, degenerate triangles).
SampleMesh mesh_sample(const SampleGeometry& g);

// mesh_sample, its errors as t.fail(key, ...).
SampleMesh mesh_sample(const SampleGeometry& g, const scene::TableReader& t);

}  // namespace porefrac::dem
