// Same model, 1 and 2 threads: bit-identical state (forces are summed in a fixed order).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>

#include "model.hpp"
#include "solid_run.hpp"

using namespace porefrac;

namespace {

// A bonded sample of 2 x 20 x 16 prisms (above the serial threshold) plus a ball hitting it.
std::unique_ptr<dem::Model> sample() {
  return dem::build_model(dem::solid_scene_from_text(R"(
[run]
dt = 1e-5
duration = 1e-5
output_interval = 1e-5
seed = 4
[domain]
size = [0.05, 0.05, 0.01]
[solid]
effects = ["particle_contact", "cohesion"]
substeps = 100
[solid.contact]
normal_stiffness = 2.1e5
tangential_stiffness = 1.4e5
friction = 0.4
restitution = 0.5
[solid.bonds]
normal_modulus = 1.75e6
tangential_modulus = 1.75e6
threshold = 0.002
threshold_is = "mean"
weibull_shape = 5.0
[[solid.prism_grid]]
radius = 1e-4
density = 5000.0
origin = [0.002, 0.002, 0.001]
cell = [0.002, 0.002, 0.0048]
nx = 20
ny = 16
[[solid.spheres]]
radius = 0.002
density = 7800.0
position = [0.02, 0.0365, 0.0034]
velocity = [0.0, -3.0, 0.0]
)",
                                                     "determinism"));
}

}  // namespace

TEST(DemDeterminism, OneAndTwoThreadsGiveIdenticalStates) {
  std::vector<std::unique_ptr<dem::Model>> runs;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    runs.push_back(sample());
    for (int n = 0; n < 30; ++n) dem::advance(*runs.back(), n * 1e-5, 1e-5, 10);
  }
  omp_set_num_threads(1);
  const auto &a = runs[0]->bodies, &b = runs[1]->bodies;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.x.data(), b.x.data(), a.size() * sizeof(dem::Vec3)), 0);
  EXPECT_EQ(std::memcmp(a.q.data(), b.q.data(), a.size() * sizeof(dem::Quat)), 0);
  EXPECT_EQ(std::memcmp(a.v.data(), b.v.data(), a.size() * sizeof(dem::Vec3)), 0);
  EXPECT_EQ(runs[0]->bonds.intact, runs[1]->bonds.intact);
}
