#include "sample/sample_file.hpp"

#include <hdf5.h>

#include <cstdint>
#include <cstdio>
#include <stdexcept>

namespace porefrac::dem {
namespace {

class File {
 public:
  explicit File(const std::string& path) : path_(path) {
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0) throw std::runtime_error("cannot create " + path);
    dcpl_ = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_obj_track_times(dcpl_, false);  // identical runs, identical bytes
  }
  ~File() {
    H5Pclose(dcpl_);
    if (file_ >= 0) H5Fclose(file_);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  void dataset(const char* name, std::vector<hsize_t> dims, hid_t type, const void* data) {
    hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    hid_t d = H5Dcreate2(file_, name, type, space, H5P_DEFAULT, dcpl_, H5P_DEFAULT);
    const herr_t rc = d < 0 ? -1 : H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    if (d >= 0) H5Dclose(d);
    H5Sclose(space);
    if (rc < 0) throw std::runtime_error(std::string("cannot write ") + name + " to " + path_);
  }
  void attribute(const char* name, hid_t type, const void* data, hsize_t n = 0) {
    hid_t space = n ? H5Screate_simple(1, &n, nullptr) : H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(file_, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t rc = a < 0 ? -1 : H5Awrite(a, type, data);
    if (a >= 0) H5Aclose(a);
    H5Sclose(space);
    if (rc < 0) throw std::runtime_error(std::string("cannot write ") + name + " to " + path_);
  }
  void close() {
    if (H5Fclose(file_) < 0) throw std::runtime_error("cannot close " + path_);
    file_ = -1;
  }

 private:
  std::string path_;
  hid_t file_ = -1, dcpl_ = -1;
};

}  // namespace

void write_sample_file(const std::string& path, const SampleGeometry& g, const SampleMesh& m,
                       const std::vector<Grain>& grains, double radius,
                       const std::vector<int>& particle_of_triangle, const SampleBondInfo& b) {
  const hsize_t nv = m.vertices.size(), nt = m.triangles.size(), ne = m.edges.size();
  if (grains.size() != nt || particle_of_triangle.size() != nt || b.bond.size() != ne ||
      b.threshold.size() != ne)
    throw std::invalid_argument("write_sample_file: array sizes do not match the mesh");
  std::vector<double> xy, cores;
  for (const auto& v : m.vertices) xy.insert(xy.end(), {v.x(), v.y()});
  for (const auto& gr : grains)
    for (const auto& c : gr.core) cores.insert(cores.end(), {c.x(), c.y()});
  std::vector<std::int32_t> tris,
      particle(particle_of_triangle.begin(), particle_of_triangle.end());
  for (const auto& t : m.triangles) tris.insert(tris.end(), t.begin(), t.end());
  std::vector<std::int32_t> ev, et, bond(b.bond.begin(), b.bond.end());
  std::vector<std::int8_t> cracked;
  for (const auto& e : m.edges) {
    ev.insert(ev.end(), {e.v0, e.v1});
    et.insert(et.end(), {e.t0, e.t1});
    cracked.push_back(e.precracked ? 1 : 0);
  }

  const std::string tmp = path + ".tmp";
  try {
    File f(tmp);
    f.dataset("vertices", {nv, 2}, H5T_NATIVE_DOUBLE, xy.data());
    f.dataset("triangles", {nt, 3}, H5T_NATIVE_INT32, tris.data());
    f.dataset("particle", {nt}, H5T_NATIVE_INT32, particle.data());
    f.dataset("cores", {nt, 3, 2}, H5T_NATIVE_DOUBLE, cores.data());
    f.dataset("edges", {ne, 2}, H5T_NATIVE_INT32, ev.data());
    f.dataset("edge_triangles", {ne, 2}, H5T_NATIVE_INT32, et.data());
    f.dataset("precracked", {ne}, H5T_NATIVE_INT8, cracked.data());
    f.dataset("bond", {ne}, H5T_NATIVE_INT32, bond.data());
    f.dataset("threshold", {ne}, H5T_NATIVE_DOUBLE, b.threshold.data());
    f.attribute("thickness", H5T_NATIVE_DOUBLE, &g.thickness);
    f.attribute("z0", H5T_NATIVE_DOUBLE, &g.z0);
    f.attribute("radius", H5T_NATIVE_DOUBLE, &radius);
    if (g.hole) {
      const double c[2] = {g.hole->centre.x(), g.hole->centre.y()};
      f.attribute("hole_centre", H5T_NATIVE_DOUBLE, c, 2);
      f.attribute("hole_radius", H5T_NATIVE_DOUBLE, &g.hole->radius);
    }
    if (g.crack) {
      const auto& [c0, c1] = *g.crack;
      const double c[4] = {c0.x(), c0.y(), c1.x(), c1.y()};
      f.attribute("crack", H5T_NATIVE_DOUBLE, c, 4);
    }
    const std::int64_t counts[3] = {static_cast<std::int64_t>(nt), m.interior_edges(),
                                    m.boundary_edges()};
    f.attribute("elements", H5T_NATIVE_INT64, &counts[0]);
    f.attribute("interior_edges", H5T_NATIVE_INT64, &counts[1]);
    f.attribute("boundary_edges", H5T_NATIVE_INT64, &counts[2]);
    f.attribute("min_angle_deg", H5T_NATIVE_DOUBLE, &m.min_angle_deg);
    f.close();
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace porefrac::dem
