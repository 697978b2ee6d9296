// Checkpoint state files and the replay of HDF5 series: what is saved comes back bit for bit,
// a series written again from a checkpoint has the bytes of the one that saved, and a file of
// another role or scene, a truncated file or a count beyond the file is refused by name.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "run/h5_series.hpp"
#include "run/state_file.hpp"

using namespace porefrac::io;

namespace {

std::string fresh_folder(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/pf_state_" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct Pod {
  int a;
  double b;
};

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(StateFile, WhatIsSavedComesBackAndOnlyWhenCommitted) {
  const std::string dir = fresh_folder("round");
  const std::vector<double> values{1.5, -0.0, 1e-300};
  const std::vector<std::vector<int>> nested{{1, 2}, {}, {3}};
  {
    StateWriter w(state_path(dir, "solid"), "solid", 42, 7);
    w.tag("part");
    w.put(values), w.put(nested), w.put(std::string("name")), w.put(Pod{3, 2.5});
  }  // not committed: nothing is left
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  StateWriter w(state_path(dir, "solid"), "solid", 42, 7);
  w.tag("part");
  w.put(values), w.put(nested), w.put(std::string("name")), w.put(Pod{3, 2.5});
  w.commit();
  StateReader r(dir, "solid", 7);
  EXPECT_EQ(r.step(), 42);
  std::vector<double> v;
  std::vector<std::vector<int>> n;
  std::string s;
  Pod p{};
  r.tag("part");
  r.get(v), r.get(n), r.get(s), r.get(p);
  r.finish();
  EXPECT_EQ(std::memcmp(v.data(), values.data(), sizeof(double) * 3), 0);  // -0.0 kept
  EXPECT_EQ(n, nested);
  EXPECT_EQ(s, "name");
  EXPECT_EQ(p.a, 3);
  EXPECT_EQ(p.b, 2.5);
}

TEST(StateFile, AnotherSceneRoleOrADamagedFileIsRefusedByName) {
  const std::string dir = fresh_folder("refuse");
  StateWriter w(state_path(dir, "fluid"), "fluid", 3, 11);
  w.put(std::vector<double>(100, 1.0));
  w.commit();
  EXPECT_NE(error_of([&] { StateReader(dir, "fluid", 12); }).find("written for another scene"),
            std::string::npos);
  EXPECT_NE(error_of([&] { StateReader(dir, "solid", 11); }).find("cannot be read"),
            std::string::npos);
  std::filesystem::copy_file(state_path(dir, "fluid"), state_path(dir, "solid"));
  EXPECT_NE(error_of([&] { StateReader(dir, "solid", 11); }).find("holds the fluid state"),
            std::string::npos);
  // Truncated: the array ends early.
  std::filesystem::resize_file(state_path(dir, "fluid"),
                               std::filesystem::file_size(state_path(dir, "fluid")) - 8);
  EXPECT_NE(error_of([&] {
              StateReader r(dir, "fluid", 11);
              std::vector<double> v;
              r.get(v);
            }).find("a count exceeds the file"),
            std::string::npos);
  // Not a state file at all.
  std::ofstream(state_path(dir, "coupler")) << "hello";
  EXPECT_NE(error_of([&] { StateReader(dir, "coupler", 11); }).find("not a porefrac state file"),
            std::string::npos);
}

TEST(StateFile, ACountBeyondTheFileIsRefusedBeforeItSizesAnything) {
  const std::string dir = fresh_folder("count");
  StateWriter w(state_path(dir, "fluid"), "fluid", 0, 1);
  w.put(std::uint64_t{1} << 60);  // a count of 2^60 elements, then nothing
  w.commit();
  StateReader r(dir, "fluid", 1);
  std::vector<double> v;
  EXPECT_THROW(r.get(v), CheckpointError);
  EXPECT_TRUE(v.empty());
}

TEST(H5Series, ASeriesWrittenAgainFromItsCheckpointHasTheSameBytes) {
  const std::string dir = fresh_folder("series");
  const auto make = [](const std::string& path) {
    auto s = std::make_unique<H5Series>(path);
    s->add("time", {});
    s->add("x", {4, 3});
    s->add("id", {}, true);
    s->flush();
    return s;
  };
  const auto rows = [](H5Series& s, int from, int to) {
    for (int r = from; r < to; ++r) {
      const double t = 0.1 * r;
      std::vector<double> x(12, r * 1.25);
      const std::int64_t id = 1000 + r;
      s.append("time", &t);
      s.append("x", x.data());
      if (r % 3 == 0) s.append("id", &id);
      s.flush();
    }
  };
  {
    auto whole = make(dir + "/whole.h5");
    rows(*whole, 0, 50);
  }
  {
    auto first = make(dir + "/first.h5");
    rows(*first, 0, 20);
    StateWriter w(state_path(dir, "solid"), "solid", 20, 0);
    first->save(w);
    w.commit();
    rows(*first, 20, 27);  // written after the checkpoint, then lost to a kill
  }
  auto resumed = make(dir + "/first.h5");
  StateReader r(dir, "solid", 0);
  resumed->restore(r);
  r.finish();
  rows(*resumed, 20, 50);
  resumed.reset();
  EXPECT_EQ(bytes_of(dir + "/first.h5"), bytes_of(dir + "/whole.h5"));
  EXPECT_EQ(read_doubles(dir + "/first.h5", "x").size(), 50u * 12u);
}
