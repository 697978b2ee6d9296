#include "h5_read.hpp"

#include <stdexcept>

namespace porefrac::test {
namespace {

// The open file and dataset path:/name; closes both when it goes.
struct Dataset {
  hid_t f, d;
  Dataset(const std::string& path, const std::string& name) {
    f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) throw std::runtime_error("cannot open " + path);
    d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    if (d < 0) {
      H5Fclose(f);
      throw std::runtime_error("no dataset " + name + " in " + path);
    }
  }
  ~Dataset() {
    H5Dclose(d);
    H5Fclose(f);
  }
  std::vector<hsize_t> shape() const {
    hid_t space = H5Dget_space(d);
    std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    H5Sclose(space);
    return dims;
  }
};

// Opens path:/name, checks the type class, reads everything as mem_type.
template <class T>
std::vector<T> read_all(const std::string& path, const std::string& name, H5T_class_t cls,
                        hid_t mem_type, std::vector<hsize_t>* dims) {
  const Dataset ds(path, name);
  hid_t type = H5Dget_type(ds.d);
  const H5T_class_t stored = H5Tget_class(type);
  H5Tclose(type);
  const std::vector<hsize_t> shape = ds.shape();
  hsize_t n = 1;
  for (hsize_t s : shape) n *= s;
  std::vector<T> out(n);
  herr_t rc = 0;
  if (stored == cls && n > 0)
    rc = H5Dread(ds.d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  if (stored != cls) throw std::runtime_error("dataset " + name + " has the wrong type class");
  if (rc < 0) throw std::runtime_error("cannot read " + name);
  if (dims) *dims = shape;
  return out;
}

}  // namespace

std::vector<double> h5_doubles(const std::string& path, const std::string& name,
                               std::vector<hsize_t>* dims) {
  return read_all<double>(path, name, H5T_FLOAT, H5T_NATIVE_DOUBLE, dims);
}

std::vector<std::int64_t> h5_int64s(const std::string& path, const std::string& name,
                                    std::vector<hsize_t>* dims) {
  return read_all<std::int64_t>(path, name, H5T_INTEGER, H5T_NATIVE_INT64, dims);
}

std::vector<hsize_t> h5_dims(const std::string& path, const std::string& name) {
  return Dataset(path, name).shape();
}

}  // namespace porefrac::test
