#pragma once
// A meshed sample inside the solid model: the mesh and grains it was built from, which body
// each triangle is, and which bond each interior edge carries.
#include <vector>

#include "bonds/bonds.hpp"
#include "sample/grains.hpp"
#include "sample/sample_file.hpp"

namespace porefrac::dem {

struct SampleModel {
  SampleGeometry geometry;
  SampleMesh mesh;
  std::vector<Grain> grains;
  std::vector<int> body;  // body index of each triangle
  double radius = 0.0;
  SampleBondInfo edges;  // per mesh edge, set by attach_sample_bonds
};

// Ties the bonds found between the sample's grains to its mesh edges: a bond across a
// pre-cracked edge is broken from the start; each bond's flow channel is the two grain pieces
// on either side of its edge. Bonds between bodies that share no edge keep no channel.
void attach_sample_bonds(SampleModel& s, Bonds& bonds);

}  // namespace porefrac::dem
