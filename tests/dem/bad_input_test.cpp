// Scenes the solid must refuse (exit 2): each error names the file and the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "model.hpp"

using namespace porefrac;

namespace {

const char* kBase = R"([run]
dt = 1.0e-4
duration = 0.01
output_interval = 0.001
[domain]
size = [0.1, 0.1, 0.1]
)";

// Loads the scene and builds the model; returns the error text ("" when accepted).
std::string error_of(const std::string& solid) {
  // One file per process: ctest runs these tests in parallel processes.
  const std::string file =
      testing::TempDir() + "dem_bad_input_" + std::to_string(getpid()) + ".toml";
  std::ofstream(file) << kBase << solid;
  try {
    const auto scene = dem::load_solid_scene(file, "porefrac_dem");
    dem::build_model(scene);
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  return "";
}

const std::string kPrism = R"(
[[solid.prisms]]
a = [0.02, 0.02, 0.02]
b = [0.05, 0.02, 0.02]
c = [0.02, 0.05, 0.02]
thickness = 0.01
radius = 0.001
density = 2500.0
)";

}  // namespace

TEST(DemBadInput, GoodSceneIsAccepted) {
  EXPECT_EQ(error_of("[solid]\neffects = [\"gravity\"]\n" + kPrism), "");
}

TEST(DemBadInput, DegeneratePrism) {
  std::string p = kPrism;
  p.replace(p.find("c = [0.02, 0.05, 0.02]"), 22, "c = [0.08, 0.02, 0.02]");
  EXPECT_NE(error_of("[solid]\neffects = []\n" + p).find("key 'solid.prisms[0]'"),
            std::string::npos);
}

TEST(DemBadInput, NonPositiveDensityAndStiffness) {
  std::string p = kPrism;
  p.replace(p.find("density = 2500.0"), 16, "density = 0.0");
  EXPECT_NE(error_of("[solid]\neffects = []\n" + p).find("'solid.prisms[0].density': must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of("[solid]\neffects = [\"particle_contact\"]\n[solid.contact]\n"
                     "normal_stiffness = -1.0\n" +
                     kPrism)
                .find("'solid.contact.normal_stiffness'"),
            std::string::npos);
}

TEST(DemBadInput, OverlappingParticles) {
  const std::string two = R"([solid]
effects = []
[[solid.spheres]]
radius = 0.01
density = 1000.0
position = [0.05, 0.05, 0.05]
[[solid.spheres]]
radius = 0.01
density = 1000.0
position = [0.065, 0.05, 0.05]
)";
  const std::string e = error_of(two);
  EXPECT_NE(e.find("key 'solid.spheres[0]': overlaps solid.spheres[1]"), std::string::npos) << e;
  // At the same centre there is no contact normal: refused all the same.
  std::string same = two;
  same.replace(same.rfind("0.065"), 5, "0.05");
  const std::string c = error_of(same);
  EXPECT_NE(c.find("key 'solid.spheres[0]': has the same centre as solid.spheres[1]"),
            std::string::npos)
      << c;
}

TEST(DemBadInput, SubstepAboveStabilityEstimate) {
  const std::string e =
      error_of("[solid]\neffects = [\"wall_contact\"]\nwall_stiffness = 1.0e9\n" + kPrism);
  EXPECT_NE(e.find("key 'solid.substeps': substep 0.0001 s exceeds the stability estimate"),
            std::string::npos)
      << e;
}

TEST(DemBadInput, HeterogeneityOutOfRangeAndBothParameters) {
  const std::string bonds =
      "[solid.bonds]\nnormal_modulus = 1e6\ntangential_modulus = 1e6\n"
      "threshold = 0.01\nthreshold_is = \"mean\"\n";
  EXPECT_NE(
      error_of("[solid]\neffects = [\"cohesion\"]\n" + bonds + "heterogeneity = 1e-6\n" + kPrism)
          .find("'solid.bonds.heterogeneity'"),
      std::string::npos);
  EXPECT_NE(error_of("[solid]\neffects = [\"cohesion\"]\n" + bonds +
                     "heterogeneity = 0.2\nweibull_shape = 3.0\n" + kPrism)
                .find("'solid.bonds.heterogeneity'"),
            std::string::npos);
}
