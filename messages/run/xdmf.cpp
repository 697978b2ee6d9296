#include "run/xdmf.hpp"

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "run/output_names.hpp"
#include "run/write_error.hpp"

namespace porefrac::io {
namespace {

// A failed write (a full disk) leaves the previous file in place and no .part behind.
void replace_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".part";
  errno = 0;
  std::ofstream out(tmp);
  out << text;
  out.close();
  if (!out || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const auto e = write_error(path);
    std::remove(tmp.c_str());
    throw e;
  }
}

const char* kHeader =
    "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
    "<Grid Name=\"series\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
const char* kFooter = "</Grid>\n</Domain>\n</Xdmf>\n";

// One time row of a (T x P x width) dataset, as an XDMF hyperslab.
std::string slab(const std::string& h5, const std::string& set, std::size_t t, std::size_t nt,
                 int np, int width) {
  std::ostringstream s;
  s << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << np << " " << width << "\">\n"
    << "<DataItem Dimensions=\"3 3\" Format=\"XML\">" << t << " 0 0 1 1 1 1 " << np << " " << width
    << "</DataItem>\n"
    << "<DataItem Dimensions=\"" << nt << " " << np << " " << width
    << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/" << set
    << "</DataItem>\n</DataItem>\n";
  return s.str();
}

}  // namespace

void write_particles_xdmf(const std::string& path, const std::string& h5_name,
                          const std::vector<double>& times, int n_particles) {
  std::ostringstream x;
  x << std::setprecision(17) << kHeader;
  const std::size_t nt = times.size();
  for (std::size_t t = 0; t < nt; ++t) {
    x << "<Grid Name=\"particles\" GridType=\"Uniform\">\n<Time Value=\"" << times[t] << "\"/>\n"
      << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n_particles << "\"/>\n"
      << "<Geometry GeometryType=\"XYZ\">\n"
      << slab(h5_name, particles::kPosition, t, nt, n_particles, 3) << "</Geometry>\n";
    for (const char* a :
         {particles::kVelocity, particles::kOmega, particles::kHydroForce, particles::kHydroTorque})
      x << "<Attribute Name=\"" << a << "\" AttributeType=\"Vector\" Center=\"Node\">\n"
        << slab(h5_name, a, t, nt, n_particles, 3) << "</Attribute>\n";
    x << "<Attribute Name=\"" << particles::kOrientation
      << "\" AttributeType=\"Vector\" Center=\"Node\">\n"
      << slab(h5_name, particles::kOrientation, t, nt, n_particles, 4) << "</Attribute>\n</Grid>\n";
  }
  x << kFooter;
  replace_file(path, x.str());
}

void write_fluid_xdmf(const std::string& path, const std::vector<FluidSnapshot>& snapshots,
                      std::array<int, 3> cells, std::array<double, 3> origin, double spacing) {
  std::ostringstream x;
  x << std::setprecision(17) << kHeader;
  const int nx = cells[0], ny = cells[1], nz = cells[2];
  const std::string dims = std::to_string(nz) + " " + std::to_string(ny) + " " + std::to_string(nx);
  for (const auto& s : snapshots) {
    x << "<Grid Name=\"fluid\" GridType=\"Uniform\">\n<Time Value=\"" << s.time << "\"/>\n"
      << "<Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << nz + 1 << " " << ny + 1 << " "
      << nx + 1 << "\"/>\n<Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
      << "<DataItem Dimensions=\"3\" Format=\"XML\">" << origin[2] << " " << origin[1] << " "
      << origin[0] << "</DataItem>\n"
      << "<DataItem Dimensions=\"3\" Format=\"XML\">" << spacing << " " << spacing << " " << spacing
      << "</DataItem>\n</Geometry>\n";
    for (const char* a : {fluid::kPressure, fluid::kSolidFraction})
      x << "<Attribute Name=\"" << a << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
        << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"Float\" Precision=\"8\" "
        << "Format=\"HDF\">" << s.h5_name << ":/" << a << "</DataItem>\n</Attribute>\n";
    x << "<Attribute Name=\"" << fluid::kVelocity
      << "\" AttributeType=\"Vector\" Center=\"Cell\">\n"
      << "<DataItem Dimensions=\"" << dims << " 3\" NumberType=\"Float\" Precision=\"8\" "
      << "Format=\"HDF\">" << s.h5_name << ":/" << fluid::kVelocity
      << "</DataItem>\n</Attribute>\n</Grid>\n";
  }
  x << kFooter;
  replace_file(path, x.str());
}

}  // namespace porefrac::io
