#pragma once
// failures.h5: one row per bond-breaking event, time axis first. Created at the start of
// every run (empty when nothing breaks) so the channel and the file always exist.
#include "porefrac/failure_t.hpp"
#include "run/h5_series.hpp"

namespace porefrac::coupler {

class FailureLog {
 public:
  explicit FailureLog(const std::string& path);
  void append(std::int64_t step, const porefrac::failure_t& batch);
  std::int64_t count() const { return count_; }
  std::int64_t tensile() const { return tensile_; }
  void save(io::StateWriter& out) const {
    h5_.save(out);
    out.all(count_, tensile_);
  }
  void load(io::StateReader& in) {
    h5_.restore(in);
    in.all(count_, tensile_);
  }

 private:
  io::H5Series h5_;
  std::int64_t count_ = 0, tensile_ = 0;
};

}  // namespace porefrac::coupler
