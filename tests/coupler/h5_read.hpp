#pragma once
// Reads whole datasets with the HDF5 C API, independently of the writers under test; checks
// the stored type class (float or integer), so a column written with the wrong type fails.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace porefrac::test {

std::vector<double> h5_doubles(const std::string& path, const std::string& name,
                               std::vector<hsize_t>* dims = nullptr);
std::vector<std::int64_t> h5_int64s(const std::string& path, const std::string& name,
                                    std::vector<hsize_t>* dims = nullptr);
// Shape of a dataset; throws when the file or dataset is missing.
std::vector<hsize_t> h5_dims(const std::string& path, const std::string& name);

}  // namespace porefrac::test
