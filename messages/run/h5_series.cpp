#include "run/h5_series.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <stdexcept>

#include "run/write_error.hpp"

namespace porefrac::io {
namespace {

// The errors are reported by our exceptions, one line each, not by HDF5's stack dumps.
const bool kQuietHdf5 = (H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr), true);

hid_t create_file(const std::string& path) {
  (void)kQuietHdf5;
  errno = 0;
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose(fcpl);
  if (f < 0) throw write_error(path);
  return f;
}

hid_t untimed_dcpl() {
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(dcpl, false);
  return dcpl;
}

}  // namespace

H5Series::H5Series(const std::string& path) : path_(path), file_(create_file(path)) {}

H5Series::~H5Series() {
  for (auto& [name, s] : sets_) H5Dclose(s.id);
  H5Fclose(file_);
}

void H5Series::add(const std::string& name, const std::vector<hsize_t>& row_shape, bool integer) {
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{64};
  for (hsize_t d : row_shape) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(d == 0 ? 1 : d);
  }
  hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data());
  hid_t dcpl = untimed_dcpl();
  H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
  const hid_t type = integer ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE;
  hid_t id = H5Dcreate2(file_, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  H5Sclose(space);
  if (id < 0) throw write_error(path_ + " (dataset " + name + ")");
  hsize_t values = 1;
  for (hsize_t d : row_shape) values *= d;
  sets_[name] = Set{id, type, row_shape, 0, values, static_cast<int>(added_.size())};
  added_.push_back(name);
}

void H5Series::append(const std::string& name, const void* row) {
  Set& s = sets_.at(name);
  std::vector<hsize_t> dims{s.rows + 1}, start{s.rows}, count{1};
  for (hsize_t d : s.row_shape) {
    dims.push_back(d);
    start.push_back(0);
    count.push_back(d);
  }
  errno = 0;
  if (H5Dset_extent(s.id, dims.data()) < 0) throw write_error(path_ + " (dataset " + name + ")");
  hid_t file_space = H5Dget_space(s.id);
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  hid_t mem_space = H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr);
  const herr_t rc = H5Dwrite(s.id, s.type, mem_space, file_space, H5P_DEFAULT, row);
  H5Sclose(mem_space);
  H5Sclose(file_space);
  if (rc < 0) throw write_error(path_ + " (dataset " + name + ")");
  ++s.rows;
  calls_.push_back(s.order);
}

void H5Series::write_array(const std::string& name, const std::vector<hsize_t>& dims,
                           const double* data) {
  hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  hid_t dcpl = untimed_dcpl();
  hid_t d =
      H5Dcreate2(file_, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(d);
  H5Pclose(dcpl);
  H5Sclose(space);
}

void H5Series::write_strings(const std::string& name, const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size() + 1);
  std::vector<char> buf(width * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i)
    std::copy(values[i].begin(), values[i].end(), buf.begin() + i * width);
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, width);
  const hsize_t n = values.size();
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t dcpl = untimed_dcpl();
  hid_t d = H5Dcreate2(file_, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
  H5Dclose(d);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Tclose(type);
}

void H5Series::flush() {
  errno = 0;
  if (H5Fflush(file_, H5F_SCOPE_LOCAL) < 0) throw write_error(path_);
  calls_.push_back(kFlush);
}

// Every value is 8 bytes (double or int64).
void H5Series::save(StateWriter& out) const {
  out.tag("h5 series");
  out.put(static_cast<std::uint64_t>(added_.size()));
  for (const std::string& name : added_) {
    const Set& s = sets_.at(name);
    std::vector<std::int64_t> values(s.rows * s.row_values);
    if (!values.empty() && H5Dread(s.id, s.type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
      throw std::runtime_error("cannot read back " + path_ + " (dataset " + name +
                               ") for the checkpoint");
    out.put(name);
    out.put(values);
  }
  out.put(calls_);
}

void H5Series::restore(StateReader& in) {
  in.tag("h5 series");
  in.expect(added_.size(), "datasets in " + path_);
  std::vector<std::vector<std::int64_t>> values(added_.size());
  for (std::size_t k = 0; k < added_.size(); ++k) {
    std::string name;
    in.get(name);
    if (name != added_[k] || sets_.at(name).rows != 0)
      in.corrupt("it does not match " + path_ + " (dataset " + name + ")");
    in.get(values[k]);
  }
  std::vector<std::int32_t> calls;
  in.get(calls);
  // The saved calls begin with those the writer's constructor has just made again.
  if (calls.size() < calls_.size() || !std::equal(calls_.begin(), calls_.end(), calls.begin()))
    in.corrupt("its " + path_ + " was written by another writer");
  std::vector<std::size_t> next(added_.size(), 0);
  for (std::size_t i = calls_.size(); i < calls.size(); ++i) {
    const std::int32_t c = calls[i];
    if (c == kFlush) {
      flush();
      continue;
    }
    const std::size_t k = static_cast<std::size_t>(c);
    const hsize_t width = k < added_.size() ? sets_.at(added_[k]).row_values : 0;
    if (c < 0 || k >= added_.size() || (next[k] + 1) * width > values[k].size())
      in.corrupt("its calls and rows of " + path_ + " differ (damaged)");
    append(added_[k], values[k].data() + next[k] * width);
    ++next[k];
  }
  for (std::size_t k = 0; k < added_.size(); ++k)
    if (next[k] * sets_.at(added_[k]).row_values != values[k].size())
      in.corrupt("its calls and rows of " + path_ + " differ (damaged)");
}

void write_fields(const std::string& path, const std::vector<FieldArray>& fields) {
  const std::string tmp = path + ".part";
  hid_t f = create_file(tmp);
  hid_t dcpl = untimed_dcpl();
  int failed = -1;  // errno of the first failure (0: HDF5 gave no system reason)
  const auto check = [&](herr_t rc) {
    if (rc < 0 && failed < 0) failed = errno;
    errno = 0;  // each call is judged by what it sets itself
  };
  errno = 0;
  for (const auto& a : fields) {
    if (failed >= 0) break;
    hid_t space = H5Screate_simple(static_cast<int>(a.dims.size()), a.dims.data(), nullptr);
    hid_t d =
        H5Dcreate2(f, a.name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    check(d < 0 ? -1 : H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data));
    if (d >= 0) check(H5Dclose(d));
    H5Sclose(space);
  }
  H5Pclose(dcpl);
  check(H5Fclose(f));
  // Readers never see a half-written snapshot, and a failed one never replaces a good one.
  if (failed >= 0) {
    std::remove(tmp.c_str());
    errno = failed;
    throw write_error(path);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const auto e = write_error(path + " (renaming " + tmp + ")");
    std::remove(tmp.c_str());
    throw e;
  }
}

std::vector<double> read_doubles(const std::string& path, const std::string& name,
                                 std::vector<hsize_t>* dims) {
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + path);
  hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  if (d < 0) {
    H5Fclose(f);
    throw std::runtime_error("no dataset " + name + " in " + path);
  }
  hid_t space = H5Dget_space(d);
  std::vector<hsize_t> shape(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, shape.data(), nullptr);
  hsize_t n = 1;
  for (hsize_t s : shape) n *= s;
  std::vector<double> out(n);
  if (n > 0) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  if (dims) *dims = shape;
  return out;
}

}  // namespace porefrac::io
