#pragma once
// XDMF companions so ParaView opens the HDF5 output directly. Each writer rewrites the whole
// .xdmf file (through a temporary and a rename) so it is valid after every output.
#include <array>
#include <string>
#include <vector>

namespace porefrac::io {

// Particles as a temporal collection of point clouds over the datasets of particles.h5.
void write_particles_xdmf(const std::string& path, const std::string& h5_name,
                          const std::vector<double>& times, int n_particles);

struct FluidSnapshot {
  double time;
  std::string h5_name;  // file beside the .xdmf
};
// Cell-centred fields on a uniform grid: pressure, velocity (3), solid_fraction.
// origin: corner of the first cell (m); spacing: cell size (m).
void write_fluid_xdmf(const std::string& path, const std::vector<FluidSnapshot>& snapshots,
                      std::array<int, 3> cells, std::array<double, 3> origin, double spacing);

}  // namespace porefrac::io
