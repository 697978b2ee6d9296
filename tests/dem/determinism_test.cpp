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
  dem::SolidScene s;
  s.file = "determinism";
  s.run.dt = 1e-5;
  s.run.seed = 4;
  s.domain.size = {0.05, 0.05, 0.01};
  dem::SolidSpec solid;
  solid.effects = {"particle_contact", "cohesion"};
  solid.substeps = 100;
  solid.contact = {2.1e5, 1.4e5, 0.4, 0.5, -1.0};
  solid.bonds = {1.75e6, 1.75e6, 0.002, true, 5.0, 0.0, -1.0};
  dem::PrismGridSpec g;
  g.radius = 1e-4;
  g.density = 5000.0;
  g.origin = {0.002, 0.002, 0.001};
  g.cell = {0.002, 0.002, 0.0048};
  g.nx = 20;
  g.ny = 16;
  solid.prism_grids.push_back(g);
  dem::SphereSpec ball;
  ball.radius = 0.002;
  ball.density = 7800.0;
  ball.position = {0.02, 0.0365, 0.0034};
  ball.velocity = {0.0, -3.0, 0.0};
  solid.spheres.push_back(ball);
  s.solid = solid;
  return dem::build_model(s);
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
