#pragma once
// HDF5 helpers. H5Series: a file of time series whose datasets grow along the first (time)
// axis, flushed after every row so a crash keeps what was written; a checkpoint saves its rows
// and the calls that wrote them, which a resumed run replays. write_fields: one file of
// fixed-size arrays. Object timestamps are off so identical runs give identical bytes. A write
// that fails (a full disk) throws std::runtime_error naming the file and the system's reason.
#include <hdf5.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "run/state_file.hpp"

namespace porefrac::io {

class H5Series {
 public:
  explicit H5Series(const std::string& path);
  ~H5Series();
  H5Series(const H5Series&) = delete;
  H5Series& operator=(const H5Series&) = delete;

  // A dataset of rows of the given shape (empty: scalar rows), double or int64.
  void add(const std::string& name, const std::vector<hsize_t>& row_shape, bool integer = false);
  void append(const std::string& name, const void* row);
  // Fixed datasets written once (e.g. probe positions and names).
  void write_array(const std::string& name, const std::vector<hsize_t>& dims, const double* data);
  void write_strings(const std::string& name, const std::vector<std::string>& values);
  void flush();
  hsize_t rows(const std::string& name) const { return sets_.at(name).rows; }
  // Checkpoint: the rows so far and the order of the appends and flushes that wrote them.
  void save(StateWriter& out) const;
  // Writes the saved rows again, with the same calls in the same order, into this series,
  // freshly made with the same datasets: the file's bytes are those of the run that saved.
  void restore(StateReader& in);

 private:
  struct Set {
    hid_t id;
    hid_t type;
    std::vector<hsize_t> row_shape;
    hsize_t rows = 0;
    hsize_t row_values = 1;
    int order = 0;  // index in order of add
  };
  static constexpr std::int32_t kFlush = -1;
  std::string path_;
  hid_t file_;
  std::map<std::string, Set> sets_;
  std::vector<std::string> added_;   // names in order of add
  std::vector<std::int32_t> calls_;  // appends (the set's order) and flushes (kFlush)
};

struct FieldArray {
  std::string name;
  std::vector<hsize_t> dims;
  const double* data;
};
void write_fields(const std::string& path, const std::vector<FieldArray>& fields);

// Reads a whole double dataset (for tests and tools); dims receives its shape.
std::vector<double> read_doubles(const std::string& path, const std::string& name,
                                 std::vector<hsize_t>* dims = nullptr);

}  // namespace porefrac::io
