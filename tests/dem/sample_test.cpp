// The sample generator (dem_solver/sample/): the seed's rock sample (Chen & Wang 2017, §3.1,
// figs. 4, 6, B1) meshed, eroded into grains and written to sample.h5.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "run/h5_series.hpp"
#include "sample/boundary.hpp"
#include "sample/grains.hpp"
#include "sample/mesher.hpp"
#include "sample/sample_file.hpp"
#include "sample/sample_geometry.hpp"

using namespace porefrac;
using dem::SampleMesh;
using Eigen::Vector2d;

namespace {

constexpr double kPi = 3.14159265358979323846;
const scene::DomainSpec kDomain{{0.2, 0.16, 0.0048}, {0.0, 0.0, 0.0}};

// The seed's sample with a [solid.sample] table body `extra` appended.
std::string seed_table(const std::string& keys) {
  return "hole_centre = [0.0, 0.08]\nhole_radius = 0.02\n"
         "crack = { from = [0.02, 0.08], to = [0.04, 0.08] }\n" +
         keys;
}

dem::SampleGeometry geometry(const std::string& keys) {
  const toml::table root = scene::parse_scene_text(keys, "sample_test.toml");
  const scene::TableReader t(root, "solid.sample", "sample_test.toml");
  return dem::read_sample_geometry(t, kDomain);
}

// The error text ("" when accepted).
std::string error_of(const std::string& keys) {
  try {
    const toml::table root = scene::parse_scene_text(keys, "sample_test.toml");
    const scene::TableReader t(root, "solid.sample", "sample_test.toml");
    const auto g = dem::read_sample_geometry(t, kDomain);
    dem::mesh_sample(g, t);
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  return "";
}

double triangle_area(const SampleMesh& m, int t) {
  const auto& v = m.triangles[t];
  const Vector2d a = m.vertices[v[1]] - m.vertices[v[0]], b = m.vertices[v[2]] - m.vertices[v[0]];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

double triangle_area(const std::array<Vector2d, 3>& v) {
  const Vector2d a = v[1] - v[0], b = v[2] - v[0];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

const SampleMesh& coarse() {
  static const SampleMesh m = dem::mesh_sample(
      geometry(seed_table("elements = 503\nboundary_spacing = 0.00395\nmin_angle = 15.0\n")));
  return m;
}

}  // namespace

TEST(SampleMesh, SeedCoarseCounts) {
  const SampleMesh& m = coarse();
  const int t = static_cast<int>(m.triangles.size());
  std::printf(
      "503: %d triangles, %d interior, %d boundary edges, min angle %.2f deg, "
      "size bound %.5f m, edges %.5f..%.5f m\n",
      t, m.interior_edges(), m.boundary_edges(), m.min_angle_deg, m.size_bound, m.min_edge,
      m.max_edge);
  EXPECT_NEAR(t, 503, 0.02 * 503);
  EXPECT_NEAR(m.interior_edges(), 659, 0.03 * 659);
  EXPECT_EQ(3 * t, 2 * m.interior_edges() + m.boundary_edges());
  EXPECT_GE(m.min_angle_deg, 15.0);
}

TEST(SampleMesh, SeedFineCounts) {
  const SampleMesh m = dem::mesh_sample(
      geometry(seed_table("elements = 989\nboundary_spacing = 0.00215\nmin_angle = 15.0\n")));
  const int t = static_cast<int>(m.triangles.size());
  std::printf("989: %d triangles, %d interior, %d boundary edges, min angle %.2f deg\n", t,
              m.interior_edges(), m.boundary_edges(), m.min_angle_deg);
  EXPECT_NEAR(t, 989, 0.02 * 989);
  EXPECT_NEAR(m.interior_edges(), 1309, 0.03 * 1309);
}

TEST(SampleMesh, Deterministic) {
  const SampleMesh a = dem::mesh_sample(
      geometry(seed_table("elements = 503\nboundary_spacing = 0.00395\nmin_angle = 15.0\n")));
  const SampleMesh& b = coarse();
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(a.vertices[i].x(), b.vertices[i].x());
    EXPECT_EQ(a.vertices[i].y(), b.vertices[i].y());
  }
  EXPECT_EQ(a.triangles, b.triangles);
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t i = 0; i < a.edges.size(); ++i) {
    EXPECT_EQ(a.edges[i].t0, b.edges[i].t0);
    EXPECT_EQ(a.edges[i].t1, b.edges[i].t1);
    EXPECT_EQ(a.edges[i].precracked, b.edges[i].precracked);
  }
}

TEST(SampleMesh, MeshSeedPerturbs) {
  const SampleMesh a = dem::mesh_sample(geometry(
      seed_table("elements = 503\nboundary_spacing = 0.00395\nmin_angle = 15.0\nmesh_seed = 7\n")));
  const SampleMesh b = dem::mesh_sample(geometry(
      seed_table("elements = 503\nboundary_spacing = 0.00395\nmin_angle = 15.0\nmesh_seed = 7\n")));
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_NE(a.vertices.size() == coarse().vertices.size() && a.triangles == coarse().triangles,
            true);
  EXPECT_NEAR(static_cast<double>(a.triangles.size()), 503, 0.02 * 503);
}

TEST(SampleMesh, TrianglesTileTheSample) {
  const SampleMesh& m = coarse();
  double sum = 0.0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    EXPECT_GT(triangle_area(m, t), 0.0) << "triangle " << t;
    sum += triangle_area(m, t);
  }
  // Rectangle minus a half disc, whose rim is 16 equal chords (3.95 mm spacing: 8 per quarter,
  // split at the crack's start); their polygon falls short of the half disc by 4.0e-6 m^2.
  const double exact = 0.2 * 0.16 - 0.5 * kPi * 0.02 * 0.02;
  const double chords = 0.2 * 0.16 - 0.5 * 0.02 * 0.02 * 16 * std::sin(kPi / 16);
  EXPECT_NEAR(sum, chords, 1e-12 * chords);
  EXPECT_NEAR(sum, exact, 4.1e-6);
  // Every boundary edge lies on the outline or on the rim.
  for (const auto& e : m.edges) {
    if (e.t1 >= 0) continue;
    for (int v : {e.v0, e.v1}) {
      const Vector2d p = m.vertices[v];
      const bool outline =
          p.x() < 1e-12 || p.y() < 1e-12 || p.x() > 0.2 - 1e-12 || p.y() > 0.16 - 1e-12;
      const bool rim = std::abs((p - Vector2d(0.0, 0.08)).norm() - 0.02) < 1e-12;
      EXPECT_TRUE(outline || rim) << p.transpose();
    }
  }
}

TEST(SampleMesh, CrackEdgesAreFlaggedOnTheSegment) {
  const SampleMesh& m = coarse();
  double length = 0.0;
  for (const auto& e : m.edges) {
    if (!e.precracked) continue;
    EXPECT_GE(e.t1, 0) << "a crack edge has a grain on each side";
    for (int v : {e.v0, e.v1}) {
      EXPECT_NEAR(m.vertices[v].y(), 0.08, 1e-15);
      EXPECT_GE(m.vertices[v].x(), 0.02 - 1e-15);
      EXPECT_LE(m.vertices[v].x(), 0.04 + 1e-15);
    }
    length += (m.vertices[e.v1] - m.vertices[e.v0]).norm();
  }
  EXPECT_NEAR(length, 0.02, 1e-14);
}

TEST(SampleMesh, EnclosedHole) {
  const SampleMesh m = dem::mesh_sample(
      geometry("hole_centre = [0.1, 0.08]\nhole_radius = 0.02\nelement_size = 0.01\n"));
  double sum = 0.0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) sum += triangle_area(m, t);
  // The rim: 13 equal chords (the longest of 10 mm has an angle 2 asin(1/4) > 2 pi / 13).
  EXPECT_NEAR(sum, 0.2 * 0.16 - 0.5 * 13 * 0.02 * 0.02 * std::sin(2.0 * kPi / 13), 1e-15);
  EXPECT_LE(m.max_edge, 0.01);
}

TEST(SampleMesh, NonConvexOutline) {
  const SampleMesh m = dem::mesh_sample(
      geometry("outline = [{x = 0.01, y = 0.01}, {x = 0.19, y = 0.01}, {x = 0.19, y = 0.15}, "
               "{x = 0.1, y = 0.1}, {x = 0.01, y = 0.15}]\nelement_size = 0.01\n"));
  double sum = 0.0;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) sum += triangle_area(m, t);
  const double area = 0.18 * 0.14 - 0.5 * 0.18 * 0.05;
  EXPECT_NEAR(sum, area, 1e-12 * area);
  EXPECT_GE(m.min_angle_deg, 20.7);
}

TEST(SampleGrains, PiecesAndCoreTileEachTriangle) {
  const SampleMesh& m = coarse();
  const double radius = 2e-4;
  const auto grains = dem::make_grains(m, radius);
  ASSERT_EQ(grains.size(), m.triangles.size());
  for (std::size_t t = 0; t < grains.size(); ++t) {
    const double area = triangle_area(m, static_cast<int>(t));
    double sum = triangle_area(grains[t].core);
    EXPECT_GT(triangle_area(grains[t].core), 0.0);
    for (int k = 0; k < 3; ++k) {
      const double piece = dem::quad_area(grains[t].pieces[k]);
      sum += piece;
      const bool interior = m.edges[m.triangle_edges[t][k]].t1 >= 0;
      if (interior) {
        // A strip of width radius along the edge, less its corners.
        const auto& v = m.triangles[t];
        const double len = (m.vertices[v[(k + 1) % 3]] - m.vertices[v[k]]).norm();
        EXPECT_GT(piece, 0.0);
        EXPECT_LT(piece, radius * len * (1.0 + 1e-12));
      } else {
        EXPECT_NEAR(piece, 0.0, 1e-12 * area) << "outline edges are not eroded";
      }
    }
    EXPECT_NEAR(sum, area, 1e-12 * area) << "triangle " << t;
  }
}

TEST(SampleGrains, TooLargeRadiusNamesTheTriangle) {
  try {
    dem::make_grains(coarse(), 0.01);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("triangle"), std::string::npos) << e.what();
  }
}

TEST(SampleFile, WritesAndReadsBack) {
  const SampleMesh& m = coarse();
  const auto g =
      geometry(seed_table("elements = 503\nboundary_spacing = 0.00395\nmin_angle = 15.0\n"));
  const auto grains = dem::make_grains(m, 2e-4);
  std::vector<int> particle(m.triangles.size());
  for (std::size_t i = 0; i < particle.size(); ++i) particle[i] = static_cast<int>(i);
  dem::SampleBondInfo b{std::vector<int>(m.edges.size(), -1),
                        std::vector<double>(m.edges.size(), std::nan(""))};
  const std::string path =
      testing::TempDir() + "sample_test_" + std::to_string(getpid()) + ".h5";  // one per process
  dem::write_sample_file(path, g, m, grains, 2e-4, particle, b);
  std::vector<hsize_t> dims;
  const auto xy = io::read_doubles(path, "vertices", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{m.vertices.size(), 2}));
  EXPECT_EQ(xy[2], m.vertices[1].x());
  const auto cores = io::read_doubles(path, "cores", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{m.triangles.size(), 3, 2}));
  EXPECT_EQ(cores[0], grains[0].core[0].x());
}

TEST(SampleGeometryInput, BadValuesNameTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"hole_centre", "hole_centre = [0.5, 0.5]\nhole_radius = 0.01\nelements = 100\n"},
      {"hole_radius", "hole_centre = [0.1, 0.08]\nelements = 100\n"},
      {"crack", "crack = { from = [0.1, 0.08], to = [0.3, 0.08] }\nelements = 100\n"},
      {"crack",
       "hole_centre = [0.0, 0.08]\nhole_radius = 0.02\nelements = 100\n"
       "crack = { from = [0.01, 0.08], to = [0.04, 0.08] }\n"},
      {"crack",
       "hole_centre = [0.1, 0.08]\nhole_radius = 0.02\nelements = 100\n"
       "crack = { from = [0.05, 0.08], to = [0.15, 0.08] }\n"},
      {"element_size", "element_size = 0.0\n"},
      {"element_size", "element_size = -1.0\n"},
      {"elements", "elements = 100\nelement_size = 0.01\n"},
      {"elements", "elements = 2000000\n"},
      {"boundary_spacing", "elements = 100\nboundary_spacing = 0.0001\n"},
      {"hole_radius", "hole_centre = [0.1, 0.08]\nhole_radius = 0.3\nelements = 100\n"},
      {"outline",
       "outline = [{x = 0.0, y = 0.0}, {x = 0.3, y = 0.0}, {x = 0.0, y = 0.1}]\n"
       "elements = 100\n"},
      {"min_angle", "elements = 100\nmin_angle = 40.0\n"},
  };
  for (const auto& [key, keys] : cases) {
    const std::string e = error_of(keys);
    EXPECT_NE(e.find("'solid.sample." + key + "'"), std::string::npos) << "for:\n"
                                                                       << keys << "got: " << e;
  }
}

TEST(SampleGeometryInput, HoleThatSplitsTheSample) {
  // A disc across the whole height leaves two pieces.
  const std::string e = error_of("hole_centre = [0.1, 0.08]\nhole_radius = 0.09\nelements = 200\n");
  EXPECT_NE(e.find("hole_radius"), std::string::npos) << e;
}
