// The reduced hydrofracturing scene end to end (tests/scenes/hydrofrac_small.toml): the sample
// is meshed and written, injection breaks bonds, their channels open, the hole's pressure
// follows the inlet, and the run is bit-identical with 1 and 2 threads and with lost datagrams.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <regex>

#include "run/h5_series.hpp"
#include "run_helpers.hpp"

using namespace porefrac::test;
using porefrac::io::read_doubles;

namespace {

const std::string kScene = root_path("tests/scenes/hydrofrac_small.toml");

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int logged_count(const std::string& log, const std::string& pattern) {
  std::smatch m;
  const std::string text = slurp(log);
  if (!std::regex_search(text, m, std::regex(pattern))) return -1;
  return std::stoi(m[1]);
}

}  // namespace

TEST(Hydrofrac, ReducedSampleBreaksOpensChannelsAndIsDeterministic) {
  const std::string two = fresh_out_dir("hydrofrac_2"), one = fresh_out_dir("hydrofrac_1"),
                    lossy = fresh_out_dir("hydrofrac_drop");
  const RunResult r = run_scene(kScene, two);
  ASSERT_EQ(r.status, 0) << r.output;

  // The sample: every triangle a particle, every bonded edge in sample.h5.
  std::vector<hsize_t> dims;
  read_doubles(two + "/sample.h5", "triangles", &dims);
  const std::size_t elements = dims[0];
  EXPECT_GE(elements, 76u);  // asked for 80
  EXPECT_LE(elements, 84u);
  const auto bond = read_doubles(two + "/sample.h5", "bond");
  const auto cracked = read_doubles(two + "/sample.h5", "precracked");
  EXPECT_GT(std::count(cracked.begin(), cracked.end(), 1.0), 0);

  // Bonds break, each one's channel opens, none of them a pre-cracked edge.
  const auto broken = read_doubles(two + "/failures.h5", "bond");
  ASSERT_GT(broken.size(), 0u) << "no bond broke";
  for (double b : broken) {
    const auto e = std::find(bond.begin(), bond.end(), b);
    ASSERT_NE(e, bond.end()) << "bond " << b << " is on no mesh edge";
    EXPECT_EQ(cracked[e - bond.begin()], 0.0) << "a pre-cracked bond was reported broken";
  }
  EXPECT_EQ(logged_count(two + "/fluid.log", "fluid: ([0-9]+) flow channels opened"),
            static_cast<int>(broken.size()));

  // The probe in the hole follows the 240 kPa inlet (after the ramp and its overshoot).
  const auto p = read_doubles(two + "/probes.h5", "pressure");
  EXPECT_NEAR(p.back(), 2.4e5, 0.05 * 2.4e5);
  EXPECT_NEAR(p.front(), 0.0, 1e-3);  // at rest: 0 up to the lattice round-off

  ASSERT_EQ(run_scene(kScene, one, {"--threads", "1"}).status, 0);
  const RunResult d = run_scene(kScene, lossy, {"--fault-drop", "0.1"});
  ASSERT_EQ(d.status, 0) << d.output;
  for (const std::string& other : {one, lossy})
    for (const char* file :
         {"particles.h5", "failures.h5", "probes.h5", "sample.h5", "fluid_000376.h5"})
      EXPECT_EQ(slurp(two + "/" + file), slurp(other + "/" + file)) << other << " " << file;
  EXPECT_TRUE(
      std::regex_search(slurp(lossy + "/summary.json"), std::regex("\"dropped\": [1-9][0-9]*")));
}
