// FailureLog: failures.h5 holds exactly the appended events, in order, with one column per
// field; a log with no events is still a valid file whose columns have zero rows.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "failure_log.hpp"
#include "h5_read.hpp"
#include "temp_dir.hpp"

using namespace porefrac;
using coupler::FailureLog;
using test::h5_dims;
using test::h5_doubles;
using test::h5_int64s;

namespace {

const char* kIntColumns[] = {"step", "bond", "particle_a", "particle_b", "mode"};
const char* kScalarColumns[] = {"time", "eps_n", "eps_t"};

failure_event_t event(int bond, int a, int b, double time, double eps_n, double eps_t,
                      std::int8_t mode) {
  failure_event_t e{};
  e.bond = bond;
  e.particle_a = a;
  e.particle_b = b;
  e.time = time;
  e.position[0] = 0.1 * bond + 1.0 / 3.0;  // values that do not survive a float round trip
  e.position[1] = -std::ldexp(1.0, -40) * a;
  e.position[2] = 7e-3 + 1e-17 * b;
  e.eps_n = eps_n;
  e.eps_t = eps_t;
  e.mode = mode;
  return e;
}

failure_t batch(std::int64_t step, std::vector<failure_event_t> events) {
  failure_t f{};
  f.step = step;
  f.n = static_cast<std::int32_t>(events.size());
  f.events = std::move(events);
  return f;
}

struct Row {
  std::int64_t step;
  failure_event_t e;
};

// Checks every column of the file against the expected rows, exactly.
void expect_rows(const std::string& path, const std::vector<Row>& rows) {
  const hsize_t n = rows.size();
  for (const char* c : kIntColumns) EXPECT_EQ(h5_dims(path, c), std::vector<hsize_t>{n}) << c;
  for (const char* c : kScalarColumns) EXPECT_EQ(h5_dims(path, c), std::vector<hsize_t>{n}) << c;
  EXPECT_EQ(h5_dims(path, "position"), (std::vector<hsize_t>{n, 3}));
  const auto time = h5_doubles(path, "time"), eps_n = h5_doubles(path, "eps_n");
  const auto eps_t = h5_doubles(path, "eps_t"), position = h5_doubles(path, "position");
  const auto step = h5_int64s(path, "step"), bond = h5_int64s(path, "bond");
  const auto pa = h5_int64s(path, "particle_a"), pb = h5_int64s(path, "particle_b");
  const auto mode = h5_int64s(path, "mode");
  ASSERT_EQ(time.size(), n);
  ASSERT_EQ(position.size(), 3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const failure_event_t& e = rows[i].e;
    SCOPED_TRACE("row " + std::to_string(i));
    EXPECT_EQ(step[i], rows[i].step);
    EXPECT_EQ(bond[i], e.bond);
    EXPECT_EQ(pa[i], e.particle_a);
    EXPECT_EQ(pb[i], e.particle_b);
    EXPECT_EQ(mode[i], e.mode);
    EXPECT_EQ(time[i], e.time);
    EXPECT_EQ(eps_n[i], e.eps_n);
    EXPECT_EQ(eps_t[i], e.eps_t);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(position[3 * i + k], e.position[k]) << "axis " << k;
  }
}

}  // namespace

TEST(FailureLog, EmptyLogIsAValidFileWithZeroRows) {
  test::TempDir dir;
  const std::string path = dir.file("failures.h5");
  {
    FailureLog log(path);
    EXPECT_EQ(log.count(), 0);
    log.append(4, batch(4, {}));  // a step that announced nothing adds nothing
    EXPECT_EQ(log.count(), 0);
  }
  expect_rows(path, {});
  // Integer columns are stored as integers, not doubles.
  EXPECT_THROW(h5_doubles(path, "bond"), std::runtime_error);
  EXPECT_THROW(h5_int64s(path, "time"), std::runtime_error);
}

TEST(FailureLog, EventsReadBackExactlyInOrderOverSeveralAppends) {
  test::TempDir dir;
  const std::string path = dir.file("failures.h5");
  const double tiny = std::numeric_limits<double>::denorm_min();
  std::vector<Row> rows = {
      {2, event(17, 3, 4, 2.5e-4, 1.0 / 7.0, -2.0 / 9.0, failure_event_t::TENSILE)},
      {2, event(5, 0, 9, 2.5e-4, tiny, 0.0, failure_event_t::SHEAR)},
      {9, event(2147483647, 1, 2, 1.125e-3, -1e300, 1e-300, failure_event_t::SHEAR)},
      {9, event(0, 8, 7, 1.125e-3, 3e-5, 4e-5, failure_event_t::TENSILE)},
      {11, event(42, 12, 13, 1.375e-3, 0.5, 0.25, failure_event_t::TENSILE)}};
  {
    FailureLog log(path);
    log.append(2, batch(2, {rows[0].e, rows[1].e}));
    log.append(5, batch(5, {}));
    log.append(9, batch(9, {rows[2].e, rows[3].e}));
    log.append(11, batch(11, {rows[4].e}));
    EXPECT_EQ(log.count(), 5);
    EXPECT_EQ(log.tensile(), 3);
  }
  expect_rows(path, rows);
}

TEST(FailureLog, RowsAreOnDiskAfterEveryAppend) {
  // A run that crashes never closes the log; what was appended must already be readable.
  test::TempDir dir;
  const std::string path = dir.file("failures.h5"), copy = dir.file("snapshot.h5");
  const Row row{3, event(6, 1, 2, 7.5e-4, 0.125, 0.0, failure_event_t::TENSILE)};
  FailureLog log(path);
  log.append(3, batch(3, {row.e}));
  std::filesystem::copy_file(path, copy);
  expect_rows(copy, {row});
}

TEST(FailureLog, ANewLogReplacesAnOldFile) {
  test::TempDir dir;
  const std::string path = dir.file("failures.h5");
  {
    FailureLog log(path);
    log.append(1, batch(1, {event(1, 0, 1, 1e-4, 0.1, 0.2, failure_event_t::SHEAR)}));
  }
  { FailureLog log(path); }
  expect_rows(path, {});
}
