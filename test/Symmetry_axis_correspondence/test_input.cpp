// Reading, validation, repair and classification of input files.
#include "bad_inputs.h"
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Mesh_classification.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_map.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <CGAL/IO/polygon_soup_io.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace SAC = CGAL::Symmetry_axis_correspondence;
using namespace symaxis_test;

namespace {

std::string write_file(const std::string& name, const std::string& content)
{
  const std::filesystem::path p = scratch_dir("input") / name;
  std::ofstream(p, std::ios::binary) << content;
  return p.string();
}

// Expects read_input to throw an Input_error of `kind` whose message contains `needle`.
void expect_error(const std::string& file, SAC::Input_problem kind, const std::string& needle)
{
  Mesh m;
  try {
    SAC::read_input(file, m);
    ADD_FAILURE() << "no error for " << file;
  } catch (const SAC::Input_error& e) {
    EXPECT_EQ(e.problem(), kind) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
      << "message '" << e.what() << "' lacks '" << needle << "'";
    EXPECT_NE(std::string(e.what()).find(std::filesystem::path(file).filename().string()),
              std::string::npos)
      << "message does not name the file: " << e.what();
  }
}

const char* octahedron_off = "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
                             "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";

std::string soup_to_off(const std::vector<Point>& p, const std::vector<Triangle>& t)
{
  std::ostringstream s;
  s.precision(17);
  s << "OFF\n" << p.size() << " " << t.size() << " 0\n";
  for (const Point& q : p)
    s << q << "\n";
  for (const Triangle& f : t)
    s << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  return s.str();
}

} // namespace

TEST(InputErrors, MissingFile)
{
  expect_error((scratch_dir("input") / "does_not_exist.off").string(),
               SAC::Input_problem::missing_file, "no such file");
}

// Every entry of the shared table of bad (and good but nasty) files: the problem and the
// message read_input() reports, or a valid mesh for the good ones. One test per entry, named
// after its file.
class BadInputTable : public ::testing::TestWithParam<std::size_t>
{};

TEST_P(BadInputTable, ReadsOrReportsTheExpectedProblem)
{
  const symaxis_bad_inputs::Bad_input& b = symaxis_bad_inputs::bad_inputs()[GetParam()];
  // a folder of its own: the other tests write files of the same names
  const std::filesystem::path file = scratch_dir("bad_inputs") / b.name;
  std::ofstream(file, std::ios::binary).write(b.bytes.data(), std::streamsize(b.bytes.size()));
  if (b.problem) {
    expect_error(file.string(), *b.problem, b.message);
    return;
  }
  Mesh m;
  SAC::Input_report r;
  ASSERT_NO_THROW(r = SAC::read_input(file.string(), m)) << b.name;
  EXPECT_TRUE(m.is_valid(false)) << b.name;
  EXPECT_GT(num_faces(m), 0u) << b.name;
  EXPECT_GT(r.area, 0) << b.name;
  EXPECT_EQ(r.input_vertex_to_mesh_vertex.size(), r.number_of_input_points) << b.name;
}

namespace {

std::vector<std::size_t> bad_input_indices()
{
  std::vector<std::size_t> ids(symaxis_bad_inputs::bad_inputs().size());
  for (std::size_t i = 0; i < ids.size(); ++i)
    ids[i] = i;
  return ids;
}

} // namespace

INSTANTIATE_TEST_SUITE_P(Files, BadInputTable, ::testing::ValuesIn(bad_input_indices()),
                         [](const ::testing::TestParamInfo<std::size_t>& info) {
                           std::string name = symaxis_bad_inputs::bad_inputs()[info.param].name;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c)))
                               c = '_';
                           return name;
                         });

TEST(InputErrors, TableNamesAreUniqueAndEveryFormatIsCovered)
{
  std::set<std::string> names;
  std::map<std::string, int> bad_per_format;
  for (const auto& b : symaxis_bad_inputs::bad_inputs()) {
    EXPECT_TRUE(names.insert(b.name).second) << "duplicate entry " << b.name;
    if (b.problem)
      ++bad_per_format[SAC::internal::lower_extension(b.name)];
    else
      EXPECT_TRUE(b.message.empty()) << b.name;
  }
  for (const char* ext : {"off", "obj", "ply", "stl"})
    EXPECT_GE(bad_per_format[ext], 8) << ext;
}

// A file whose name ends in a known extension but whose bytes are another format's.
TEST(InputErrors, WrongFormatForTheExtension)
{
  for (const auto& b : symaxis_bad_inputs::bad_inputs())
    if (b.name == "octahedron_binary.stl")
      expect_error(write_file("binary_stl_named.obj", b.bytes), SAC::Input_problem::unreadable_file, "");
  expect_error(write_file("off_named.ply", octahedron_off), SAC::Input_problem::unreadable_file,
               "CGAL cannot parse the file as PLY");
}

TEST(InputRead, OctahedronAllFormats)
{
  const std::string off = write_file("octa.off", octahedron_off);
  Mesh m;
  const SAC::Input_report r = SAC::read_input(off, m);
  EXPECT_EQ(r.format, "OFF");
  EXPECT_EQ(num_vertices(m), 6u);
  EXPECT_EQ(num_faces(m), 8u);
  EXPECT_TRUE(r.is_closed_genus_zero_manifold());
  EXPECT_NEAR(r.area, 8 * std::sqrt(3.0) / 2, 1e-12);
  // the same surface written by CGAL in the other formats reads back the same
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> polys;
  ASSERT_TRUE(CGAL::IO::read_polygon_soup(off, pts, polys));
  for (const std::string ext : {"obj", "ply", "stl"}) {
    const std::string f = (scratch_dir("input") / ("octa." + ext)).string();
    ASSERT_TRUE(CGAL::IO::write_polygon_soup(f, pts, polys, CGAL::parameters::stream_precision(17)));
    Mesh k;
    const SAC::Input_report rk = SAC::read_input(f, k);
    EXPECT_EQ(num_vertices(k), 6u) << ext;
    EXPECT_EQ(num_faces(k), 8u) << ext;
    EXPECT_TRUE(rk.is_closed_genus_zero_manifold()) << ext;
    EXPECT_NEAR(rk.area, r.area, 1e-6) << ext;
  }
}

TEST(InputRead, SoupWithSeparateCornersIsMerged)
{
  // every triangle with its own three corners, as exporters of soups write: 24 points
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> polys;
  ASSERT_TRUE(CGAL::IO::read_polygon_soup(write_file("o.off", octahedron_off), pts, polys));
  std::ostringstream obj;
  for (const auto& f : polys)
    for (std::size_t id : f)
      obj << "v " << pts[id] << "\n";
  for (std::size_t k = 0; k < polys.size(); ++k)
    obj << "f " << 3 * k + 1 << " " << 3 * k + 2 << " " << 3 * k + 3 << "\n";
  Mesh m;
  const SAC::Input_report r = SAC::read_input(write_file("octa_soup.obj", obj.str()), m);
  EXPECT_EQ(r.number_of_input_points, 24u);
  EXPECT_EQ(r.number_of_merged_points, 18u);
  EXPECT_EQ(num_vertices(m), 6u);
  EXPECT_EQ(r.classification.number_of_components, 1u);
  EXPECT_TRUE(r.is_closed_genus_zero_manifold());
  // every input point maps to a mesh vertex at the same position
  ASSERT_EQ(r.input_vertex_to_mesh_vertex.size(), 24u);
  for (std::size_t i = 0; i < 24; ++i) {
    const Point p = m.point(Mesh::Vertex_index(Mesh::size_type(r.input_vertex_to_mesh_vertex[i])));
    EXPECT_EQ(p.x(), r.input_points[i][0]);
    EXPECT_EQ(p.y(), r.input_points[i][1]);
    EXPECT_EQ(p.z(), r.input_points[i][2]);
  }
}

TEST(InputRead, PinchedVertexIsKeptAndSplit)
{
  // two octahedra touching at one point, stored as two separate points: not merged (they are
  // inside manifold surfaces), so the surface stays two components
  std::ostringstream off;
  off << "OFF\n12 16 0\n";
  for (double dx : {0.0, 2.0})
    off << 1 + dx << " 0 0\n" << -1 + dx << " 0 0\n" << dx << " 1 0\n" << dx << " -1 0\n"
        << dx << " 0 1\n" << dx << " 0 -1\n";
  const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                       {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int o : {0, 6})
    for (const auto& t : f)
      off << "3 " << t[0] + o << " " << t[1] + o << " " << t[2] + o << "\n";
  Mesh m;
  const SAC::Input_report r = SAC::read_input(write_file("touching.off", off.str()), m);
  EXPECT_EQ(r.number_of_merged_points, 0u);
  EXPECT_EQ(r.classification.number_of_components, 2u);
  EXPECT_TRUE(r.classification.is_manifold());
}

// A closed surface pinched at one point (a horn torus: two cones from the origin joined by a
// tube). The reader splits the pinched point into one vertex per fan; both copies keep the file
// id of the point they come from, the id map.txt's first column reports.
TEST(InputRead, SplitCopiesKeepTheFileIdOfTheirPoint)
{
  const int k = 12;
  const double pi = 3.14159265358979323846;
  std::ostringstream off;
  off << "OFF\n" << 2 * k + 1 << " " << 4 * k << " 0\n0 0 0\n";
  for (double z : {1.0, -1.0})
    for (int i = 0; i < k; ++i)
      off << std::cos(2 * pi * i / k) << " " << std::sin(2 * pi * i / k) << " " << z << "\n";
  for (int i = 0; i < k; ++i) {
    const int a0 = 1 + i, a1 = 1 + (i + 1) % k, b0 = 1 + k + i, b1 = 1 + k + (i + 1) % k;
    off << "3 0 " << a0 << " " << a1 << "\n3 " << a1 << " " << a0 << " " << b0 << "\n3 " << a1 << " " << b0
        << " " << b1 << "\n3 0 " << b1 << " " << b0 << "\n";
  }
  Mesh m;
  const SAC::Input_report r = SAC::read_input(write_file("horn_torus.off", off.str()), m);
  EXPECT_FALSE(r.classification.is_manifold());
  EXPECT_EQ(r.number_of_points_duplicated, 1u);
  ASSERT_EQ(num_vertices(m), std::size_t(2 * k + 2));
  EXPECT_TRUE(r.is_closed_genus_zero_manifold());
  // every mesh vertex has the file id of the point at its position; both copies of the pinched
  // point have id 0
  ASSERT_EQ(r.mesh_vertex_to_input_vertex.size(), num_vertices(m));
  std::size_t at_origin = 0;
  for (auto v : m.vertices()) {
    const std::size_t id = r.mesh_vertex_to_input_vertex[v.idx()];
    ASSERT_LT(id, r.input_points.size());
    EXPECT_EQ(m.point(v).x(), r.input_points[id][0]);
    EXPECT_EQ(m.point(v).y(), r.input_points[id][1]);
    EXPECT_EQ(m.point(v).z(), r.input_points[id][2]);
    if (m.point(v) == Point(0, 0, 0)) {
      EXPECT_EQ(id, 0u);
      ++at_origin;
    }
  }
  EXPECT_EQ(at_origin, 2u);
  // the map of the surface onto itself at its vertices: each image's vertex (the corner of
  // largest weight) is the vertex itself, so its reported id is that of its file point
  std::vector<SAC::Surface_map<Mesh>::Face_location> images;
  for (auto v : m.vertices())
    images.push_back(CGAL::Polygon_mesh_processing::locate_vertex<double>(v, m));
  const SAC::Surface_map<Mesh> identity(m, m, images);
  for (auto v : m.vertices())
    EXPECT_EQ(identity.nearest_target_vertex(v.idx()), v.idx());
}

TEST(InputRead, PolygonsAreTriangulatedAndDegenerateFacesDropped)
{
  // a cube of quads, plus one face repeating a vertex and one duplicated face
  const std::string cube = "OFF\n8 8 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                           "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n"
                           "3 0 0 1\n4 4 5 6 7\n";
  Mesh m;
  const SAC::Input_report r = SAC::read_input(write_file("cube.off", cube), m);
  EXPECT_EQ(r.number_of_polygons_triangulated, 7u);
  EXPECT_EQ(r.number_of_degenerate_faces_removed, 1u);
  EXPECT_EQ(r.number_of_duplicate_faces_removed, 2u); // the repeated quad gives two triangles
  EXPECT_EQ(num_faces(m), 12u);
  EXPECT_TRUE(r.is_closed_genus_zero_manifold());
  EXPECT_NEAR(r.area, 6.0, 1e-12);
  // a pentagon: 3 triangles
  Mesh p;
  const SAC::Input_report rp = SAC::read_input(
    write_file("pentagon.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n"), p);
  EXPECT_EQ(num_faces(p), 3u);
  EXPECT_NEAR(rp.area, 3.0, 1e-12);
  EXPECT_EQ(rp.classification.number_of_boundary_edges, 5u);
}

TEST(Classification, Sphere)
{
  const SAC::Mesh_classification c = SAC::classify_mesh(icosphere(2));
  EXPECT_TRUE(c.is_closed());
  EXPECT_TRUE(c.is_connected());
  EXPECT_TRUE(c.is_manifold());
  EXPECT_EQ(c.euler_characteristic, 2);
  EXPECT_EQ(c.genus, 0);
  EXPECT_TRUE(c.is_closed_genus_zero_manifold());
}

TEST(Classification, Torus)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  torus_soup(24, 12, 2.0, 0.5, p, t);
  const SAC::Mesh_classification c = SAC::classify_triangle_soup(p.size(), t);
  EXPECT_TRUE(c.is_closed());
  EXPECT_TRUE(c.is_manifold());
  EXPECT_EQ(c.euler_characteristic, 0);
  EXPECT_EQ(c.genus, 1);
  EXPECT_FALSE(c.is_closed_genus_zero_manifold());
  // and through a file
  Mesh m;
  const SAC::Input_report r = SAC::read_input(write_file("torus.off", soup_to_off(p, t)), m);
  EXPECT_EQ(r.classification.genus, 1);
}

TEST(Classification, TwoSpheres)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  icosphere_soup(1, 1.0, Vector(0, 0, 0), p, t);
  icosphere_soup(1, 1.0, Vector(3, 0, 0), p, t);
  Mesh m;
  const SAC::Input_report r = SAC::read_input(write_file("two.off", soup_to_off(p, t)), m);
  const auto& c = r.classification;
  EXPECT_EQ(c.number_of_components, 2u);
  EXPECT_TRUE(c.is_closed());
  EXPECT_TRUE(c.is_manifold());
  EXPECT_EQ(c.euler_characteristic, 4);
  EXPECT_EQ(c.genus, -1);
  EXPECT_FALSE(r.is_closed_genus_zero_manifold());
}

TEST(Classification, OpenCylinder)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  open_cylinder_soup(16, 5, p, t);
  const SAC::Mesh_classification c = SAC::classify_triangle_soup(p.size(), t);
  EXPECT_FALSE(c.is_closed());
  EXPECT_EQ(c.number_of_boundary_edges, 32u);
  EXPECT_EQ(c.number_of_boundary_loops, 2u);
  EXPECT_TRUE(c.is_manifold());
  EXPECT_EQ(c.euler_characteristic, 0);
  EXPECT_EQ(c.genus, 0); // a sphere with two holes
  EXPECT_FALSE(c.is_closed_genus_zero_manifold());
}

TEST(Classification, NonManifoldSoup)
{
  // three triangles on one edge (0,1): a non-manifold edge
  const std::vector<Triangle> fin = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const SAC::Mesh_classification c = SAC::classify_triangle_soup(5, fin);
  EXPECT_EQ(c.number_of_non_manifold_edges, 1u);
  EXPECT_FALSE(c.is_manifold());
  EXPECT_EQ(c.genus, -1);
  // two tetrahedra sharing one vertex: a non-manifold vertex
  const std::vector<Triangle> bowtie = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0},
                                        {0, 5, 4}, {0, 6, 5}, {4, 5, 6}, {4, 6, 0}};
  const SAC::Mesh_classification b = SAC::classify_triangle_soup(7, bowtie);
  EXPECT_EQ(b.number_of_non_manifold_vertices, 1u);
  EXPECT_EQ(b.number_of_non_manifold_edges, 0u);
  EXPECT_FALSE(b.is_manifold());
  // read as a file: the soup is still turned into a mesh (the vertex is split)
  const std::string off = "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
                          "3 0 1 2\n3 0 3 1\n3 1 3 2\n3 2 3 0\n3 0 5 4\n3 0 6 5\n3 4 5 6\n3 4 6 0\n";
  Mesh m;
  const SAC::Input_report r = SAC::read_input(write_file("bowtie.off", off), m);
  EXPECT_EQ(r.classification.number_of_non_manifold_vertices, 1u);
  EXPECT_EQ(r.number_of_points_duplicated, 1u);
  EXPECT_EQ(num_faces(m), 8u);
  EXPECT_TRUE(m.is_valid(false));
}

TEST(InputRead, OutwardOrientation)
{
  // an octahedron written with every face flipped is oriented outward on reading
  std::string flipped = "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
                        "3 0 4 2\n3 2 4 1\n3 1 4 3\n3 3 4 0\n3 2 5 0\n3 1 5 2\n3 3 5 1\n3 0 5 3\n";
  Mesh m;
  SAC::read_input(write_file("flipped.off", flipped), m);
  double volume = 0;
  for (auto f : faces(m)) {
    std::vector<Point> q;
    for (auto v : vertices_around_face(halfedge(f, m), m))
      q.push_back(m.point(v));
    volume += CGAL::to_double(CGAL::scalar_product(q[0] - CGAL::ORIGIN,
                                                   CGAL::cross_product(q[1] - CGAL::ORIGIN,
                                                                       q[2] - CGAL::ORIGIN))) / 6;
  }
  EXPECT_NEAR(volume, 4.0 / 3.0, 1e-12);
}

TEST(InputRealData, Camel)
{
  SYMAXIS_REQUIRE_DATA(file, "cgal/camel.off");
  Mesh m;
  const SAC::Input_report r = SAC::read_input(file.string(), m);
  EXPECT_TRUE(r.is_closed_genus_zero_manifold());
  EXPECT_EQ(num_vertices(m), 9770u);
  std::cout << "camel: " << num_vertices(m) << " vertices, " << num_faces(m) << " faces\n";
}

TEST(InputRealData, BoeingHasManyComponentsAndBoundaries)
{
  SYMAXIS_REQUIRE_DATA(file, "cgal/boeing.off");
  Mesh m;
  const SAC::Input_report r = SAC::read_input(file.string(), m);
  // 122 open parts in the file, whose seams close once coincident boundary points are merged
  EXPECT_GT(r.number_of_merged_points, 1000u);
  EXPECT_GT(r.classification.genus, 0);
  EXPECT_FALSE(r.is_closed_genus_zero_manifold());
  std::cout << "boeing: " << r.number_of_merged_points << " points merged, "
            << r.classification.number_of_components << " components, genus "
            << r.classification.genus << "\n";
}
