// XDMF companions (messages/run/xdmf.*): the XML is well formed, every HDF DataItem names a
// dataset of the right file with exactly the Dimensions the file holds, hyperslabs select one
// time row inside the dataset, and the time values are the ones given.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "h5_read.hpp"
#include "mini_xml.hpp"
#include "run/h5_series.hpp"
#include "run/xdmf.hpp"
#include "temp_dir.hpp"

using namespace porefrac;
using test::xml::Element;

namespace {

std::vector<hsize_t> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<hsize_t> out;
  for (hsize_t v; in >> v;) out.push_back(v);
  return out;
}

std::vector<double> reals(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::unique_ptr<Element> parse_file(const std::string& path) {
  const int rc = std::system(("/usr/bin/python3 -c 'import sys, xml.dom.minidom; "
                              "xml.dom.minidom.parse(sys.argv[1])' " +
                              path)
                                 .c_str());
  EXPECT_EQ(rc, 0) << path << " is not well-formed XML for python's minidom";
  return test::xml::parse(slurp(path));
}

// Every DataItem under root: HDF items name an existing double dataset of the given file with
// exactly the stated Dimensions; XML items hold as many numbers as their Dimensions say;
// hyperslabs pick a single first-axis row that lies inside their HDF source.
void check_data_items(const Element& root, const std::string& dir, const std::string& h5) {
  std::vector<const Element*> items;
  root.collect("DataItem", items);
  ASSERT_FALSE(items.empty());
  for (const Element* d : items) {
    const auto dims = numbers(d->attr("Dimensions"));
    hsize_t size = 1;
    for (hsize_t v : dims) size *= v;
    const std::string type = d->attributes.count("ItemType") ? d->attr("ItemType") : "Uniform";
    if (type == "HyperSlab") {
      ASSERT_EQ(d->children.size(), 2u);
      const Element &sel = *d->children[0], &src = *d->children[1];
      ASSERT_EQ(src.attr("Format"), "HDF");
      const auto src_dims = numbers(src.attr("Dimensions"));
      const auto s = numbers(sel.text);  // start, stride, count: one row each
      ASSERT_EQ(s.size(), 3 * src_dims.size());
      const std::size_t r = src_dims.size();
      EXPECT_EQ(s[2 * r], 1u) << "one time row";
      for (std::size_t a = 0; a < r; ++a) {
        EXPECT_LT(s[a] + (s[2 * r + a] - 1) * s[r + a], src_dims[a]) << "axis " << a;
        if (a > 0) {
          EXPECT_EQ(s[2 * r + a], dims[a - 1]) << "count matches the slab's Dimensions";
        }
      }
      EXPECT_EQ(dims.size(), r - 1);
    } else if (d->attr("Format") == "XML") {
      EXPECT_EQ(reals(d->text).size(), size) << d->text;
    } else {
      ASSERT_EQ(d->attr("Format"), "HDF");
      EXPECT_EQ(d->attr("NumberType"), "Float");
      EXPECT_EQ(d->attr("Precision"), "8");
      const auto colon = d->text.find(":/");
      ASSERT_NE(colon, std::string::npos) << d->text;
      const std::string file = d->text.substr(0, colon), set = d->text.substr(colon + 2);
      if (!h5.empty()) {
        EXPECT_EQ(file, h5);
      }
      std::vector<hsize_t> stored;
      ASSERT_NO_THROW(test::h5_doubles(dir + "/" + file, set, &stored)) << d->text;
      EXPECT_EQ(stored, dims) << d->text;
    }
  }
}

// The temporal collection and its member grids.
std::vector<const Element*> time_grids(const Element& root) {
  EXPECT_EQ(root.name, "Xdmf");
  const auto domains = root.children_named("Domain");
  EXPECT_EQ(domains.size(), 1u);
  const auto series = domains.at(0)->children_named("Grid");
  EXPECT_EQ(series.size(), 1u);
  EXPECT_EQ(series.at(0)->attr("GridType"), "Collection");
  EXPECT_EQ(series.at(0)->attr("CollectionType"), "Temporal");
  return series.at(0)->children_named("Grid");
}

double time_of(const Element& grid) {
  const auto t = grid.children_named("Time");
  EXPECT_EQ(t.size(), 1u);
  return std::stod(t.at(0)->attr("Value"));
}

}  // namespace

TEST(MiniXml, RejectsMalformedText) {
  using test::xml::parse;
  EXPECT_NO_THROW(parse("<?xml version=\"1.0\" ?>\n<a x=\"1\"><b/>t<c></c></a>\n"));
  for (const char* bad : {"<a><b></a></b>", "<a>", "<a x=1/>", "<a/><b/>", "<a x=\"1\" x=\"2\"/>"})
    EXPECT_THROW(parse(bad), test::xml::ParseError) << bad;
}

TEST(Xdmf, ParticlesNameEveryDatasetWithItsShapeAndTime) {
  test::TempDir dir;
  const int np = 3;
  const std::vector<double> times = {0.0, 1.0 / 3.0, 0.7, 1e-7 + 1.0};
  {
    io::H5Series h5(dir.file("particles.h5"));
    h5.add("time", {});
    for (const char* s : {"position", "velocity", "omega", "hydro_force", "hydro_torque"})
      h5.add(s, {np, 3});
    h5.add("orientation", {np, 4});
    std::vector<double> row(4 * np, 0.5);
    for (double t : times) {
      h5.append("time", &t);
      for (const char* s :
           {"position", "velocity", "omega", "hydro_force", "hydro_torque", "orientation"})
        h5.append(s, row.data());
    }
  }
  io::write_particles_xdmf(dir.file("particles.xdmf"), "particles.h5", times, np);
  const auto root = parse_file(dir.file("particles.xdmf"));
  ASSERT_TRUE(root);
  check_data_items(*root, dir.str(), "particles.h5");
  const auto grids = time_grids(*root);
  ASSERT_EQ(grids.size(), times.size());
  for (std::size_t t = 0; t < times.size(); ++t) {
    const Element& g = *grids[t];
    SCOPED_TRACE("grid " + std::to_string(t));
    EXPECT_EQ(time_of(g), times[t]);  // printed with 17 digits: exact
    EXPECT_EQ(g.children_named("Topology").at(0)->attr("NumberOfElements"), std::to_string(np));
    // Row t of the dataset named after each attribute (and position for the geometry).
    std::vector<std::pair<std::string, const Element*>> uses = {
        {"position", g.children_named("Geometry").at(0)}};
    for (const Element* a : g.children_named("Attribute")) uses.emplace_back(a->attr("Name"), a);
    ASSERT_EQ(uses.size(), 6u);
    for (const auto& [set, holder] : uses) {
      const Element& slab = *holder->children.at(0);
      EXPECT_EQ(numbers(slab.children.at(0)->text).at(0), t) << set;
      EXPECT_EQ(slab.children.at(1)->text, "particles.h5:/" + set);
    }
  }
}

TEST(Xdmf, FluidSnapshotsMatchTheirFilesAndGrid) {
  test::TempDir dir;
  const std::array<int, 3> cells = {5, 4, 3};  // nx, ny, nz: all different, to catch swaps
  const std::array<double, 3> origin = {0.1, 0.2, 0.3};
  const double spacing = 0.015;
  const hsize_t nx = 5, ny = 4, nz = 3, n = nx * ny * nz;
  std::vector<double> scalar(n, 1.0), vector(3 * n, 2.0);
  const std::vector<io::FluidSnapshot> snaps = {
      {0.0, "fluid_000000.h5"}, {0.125, "fluid_000010.h5"}, {2.0 / 3.0, "fluid_000020.h5"}};
  for (const auto& s : snaps)
    io::write_fields(dir.file(s.h5_name), {{"pressure", {nz, ny, nx}, scalar.data()},
                                           {"velocity", {nz, ny, nx, 3}, vector.data()},
                                           {"solid_fraction", {nz, ny, nx}, scalar.data()}});
  io::write_fluid_xdmf(dir.file("fluid.xdmf"), snaps, cells, origin, spacing);
  const auto root = parse_file(dir.file("fluid.xdmf"));
  ASSERT_TRUE(root);
  check_data_items(*root, dir.str(), "");
  const auto grids = time_grids(*root);
  ASSERT_EQ(grids.size(), snaps.size());
  for (std::size_t t = 0; t < snaps.size(); ++t) {
    const Element& g = *grids[t];
    SCOPED_TRACE("grid " + std::to_string(t));
    EXPECT_EQ(time_of(g), snaps[t].time);
    const Element& topo = *g.children_named("Topology").at(0);
    EXPECT_EQ(topo.attr("TopologyType"), "3DCoRectMesh");
    EXPECT_EQ(numbers(topo.attr("Dimensions")), (std::vector<hsize_t>{nz + 1, ny + 1, nx + 1}));
    const Element& geo = *g.children_named("Geometry").at(0);
    EXPECT_EQ(geo.attr("GeometryType"), "ORIGIN_DXDYDZ");
    ASSERT_EQ(geo.children.size(), 2u);
    EXPECT_EQ(reals(geo.children[0]->text), (std::vector<double>{0.3, 0.2, 0.1}));  // z y x
    EXPECT_EQ(reals(geo.children[1]->text), (std::vector<double>(3, spacing)));
    std::vector<std::string> names;
    for (const Element* a : g.children_named("Attribute")) {
      names.push_back(a->attr("Name"));
      EXPECT_EQ(a->attr("Center"), "Cell");
      EXPECT_EQ(a->attr("AttributeType"), names.back() == "velocity" ? "Vector" : "Scalar");
      EXPECT_EQ(a->children.at(0)->text, snaps[t].h5_name + ":/" + names.back());
    }
    EXPECT_EQ(names, (std::vector<std::string>{"pressure", "solid_fraction", "velocity"}));
  }
}
