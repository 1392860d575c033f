// Evaluation of dense maps against ground truth: ground-truth readers, the 400-pair protocol,
// heat and Dijkstra errors, the flip-tolerant variant, and the benchmark's own sample map.
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>
#include <CGAL/Symmetry_axis_correspondence/evaluate_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <CGAL/Real_timer.h>

#include <tbb/task_arena.h>

#include <fstream>
#include <iostream>
#include <sstream>

namespace SAC = CGAL::Symmetry_axis_correspondence;
using symaxis_test::Mesh;
using symaxis_test::Point;
using symaxis_test::nearest_vertex;
using Map = SAC::Surface_map<Mesh>;

namespace {

std::string write_file(const std::string& name, const std::string& text)
{
  const std::filesystem::path f = symaxis_test::scratch_dir("evaluation") / name;
  std::ofstream(f.string()) << text;
  return f.string();
}

// the message of the Input_error that `f` throws, or "" when it throws none
template <class F>
std::string input_error_of(F f, SAC::Input_problem* problem = nullptr)
{
  try {
    f();
  } catch (const SAC::Input_error& e) {
    if (problem != nullptr)
      *problem = e.problem();
    return e.what();
  }
  return "";
}

// the map that sends source vertex i to target vertex image[i]
Map vertex_map(const Mesh& source, const Mesh& target, const std::vector<std::size_t>& image)
{
  Map map(source, target);
  for (std::size_t i = 0; i < image.size(); ++i)
    map.set_image(i, CGAL::Polygon_mesh_processing::locate_vertex<double>(
                       Mesh::Vertex_index(Mesh::size_type(image[i])), target));
  return map;
}

double total_area(const Mesh& m)
{
  double a = 0;
  for (auto f : m.faces()) {
    const auto h = m.halfedge(f);
    a += std::sqrt(CGAL::squared_area(m.point(m.source(h)), m.point(m.target(h)),
                                      m.point(m.target(m.next(h)))));
  }
  return a;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Ground truth and the protocol

TEST(EvaluationGroundTruth, EvenlyChosenIndicesFollowRoundLinspace)
{
  const std::vector<std::size_t> ids = SAC::evenly_chosen_indices(12500, 400);
  ASSERT_EQ(ids.size(), 400u);
  EXPECT_EQ(ids.front(), 0u);
  EXPECT_EQ(ids.back(), 12499u);
  for (std::size_t k = 0; k < 400; ++k)
    EXPECT_EQ(ids[k], std::size_t(std::llround(double(k) * 12499.0 / 399.0))) << k;
  // fewer pairs than 400: every pair once (36 SHREC'07 landmarks)
  const std::vector<std::size_t> few = SAC::evenly_chosen_indices(36, 400);
  ASSERT_EQ(few.size(), 36u);
  for (std::size_t k = 0; k < 36; ++k)
    EXPECT_EQ(few[k], k);
  // ties round half to even, as NumPy: linspace(0, 3, 3) = 0, 1.5, 3 -> 0, 2, 3
  EXPECT_EQ(SAC::evenly_chosen_indices(4, 3), (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_EQ(SAC::evenly_chosen_indices(6, 3), (std::vector<std::size_t>{0, 2, 5}));
}

TEST(EvaluationGroundTruth, TruncatedIndicesFollowLinspaceAsInt)
{
  const auto truncated = SAC::Index_rounding::truncated;
  const std::vector<std::size_t> ids = SAC::evenly_chosen_indices(12500, 400, truncated);
  ASSERT_EQ(ids.size(), 400u);
  EXPECT_EQ(ids.back(), 12499u);
  std::size_t differ = 0;
  const std::vector<std::size_t> nearest = SAC::evenly_chosen_indices(12500, 400);
  for (std::size_t k = 0; k < 400; ++k) {
    // k * 12499 / 399 rounded down, in exact integers
    EXPECT_EQ(ids[k], std::size_t(k * 12499u / 399u)) << k;
    differ += ids[k] != nearest[k];
  }
  // the two rules pick different pairs wherever the fraction is at least one half
  EXPECT_GT(differ, 150u);
  EXPECT_LT(differ, 250u);
  // linspace(0, 3, 3) = 0, 1.5, 3 -> 0, 1, 3; linspace(0, 10, 4) = 0, 3.33, 6.67, 10 -> 0, 3, 6, 10
  EXPECT_EQ(SAC::evenly_chosen_indices(4, 3, truncated), (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_EQ(SAC::evenly_chosen_indices(11, 4, truncated), (std::vector<std::size_t>{0, 3, 6, 10}));
  EXPECT_EQ(SAC::evenly_chosen_indices(11, 4), (std::vector<std::size_t>{0, 3, 7, 10}));
  // fewer pairs than wanted: all of them, whatever the rounding
  EXPECT_EQ(SAC::evenly_chosen_indices(3, 400, truncated), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(EvaluationGroundTruth, ReadersAndTheirErrors)
{
  const std::string a = write_file("a.vts", "  3 0.1 0.2 0.3\n\n  7 1 2 3\n1 0 0 0\n");
  const std::string b = write_file("b.pid", "5 0 0 0\n2 0 0 0\n9 0 0 0\n");
  SAC::Ground_truth gt = SAC::read_row_ground_truth(a, b, 10, 10);
  ASSERT_EQ(gt.size(), 3u);
  EXPECT_EQ(gt.pairs[1].source, 7u);
  EXPECT_EQ(gt.pairs[1].target, 2u);
  EXPECT_FALSE(gt.has_symmetry());

  SAC::Input_problem problem{};
  std::string msg = input_error_of([&] { SAC::read_row_ground_truth(a, b, 10, 9); }, &problem);
  EXPECT_NE(msg.find("b.pid: line 3: vertex 9 is outside [0, 9)"), std::string::npos) << msg;
  EXPECT_EQ(problem, SAC::Input_problem::index_out_of_range);
  const std::string bad = write_file("bad.vts", "1 0 0 0\n2 x 0 0\n");
  msg = input_error_of([&] { SAC::read_row_ground_truth(bad, b, 10, 10); });
  EXPECT_NE(msg.find("bad.vts: line 2: is not a list of numbers"), std::string::npos) << msg;
  const std::string two = write_file("two.pid", "1\n2\n");
  msg = input_error_of([&] { SAC::read_row_ground_truth(two, b, 10, 10); });
  EXPECT_NE(msg.find("has 3 rows but"), std::string::npos) << msg;
  msg = input_error_of([&] { SAC::read_row_ground_truth(write_file("none", ""), b, 10, 10); });
  EXPECT_NE(msg.find("has 3 rows but"), std::string::npos) << msg;
  msg = input_error_of([&] { SAC::read_row_ground_truth("no/such/file.vts", b, 10, 10); }, &problem);
  EXPECT_EQ(problem, SAC::Input_problem::missing_file) << msg;

  // 1-based ids (the BCICP dataset's .vts): the same pairs as the 0-based files, and id 0 refused
  const std::string a1 = write_file("a1.vts", "4\n8\n2\n"), b1 = write_file("b1.vts", "6\n3\n10\n");
  const SAC::Ground_truth one_based = SAC::read_row_ground_truth(a1, b1, 10, 10, 1);
  ASSERT_EQ(one_based.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(one_based.pairs[k].source, gt.pairs[k].source);
    EXPECT_EQ(one_based.pairs[k].target, gt.pairs[k].target);
  }
  msg = input_error_of([&] { SAC::read_row_ground_truth(write_file("zero.vts", "4\n0\n2\n"), b1, 10, 10, 1); }, &problem);
  EXPECT_NE(msg.find("zero.vts: line 2: vertex 0 in a file of 1-based vertex ids"), std::string::npos) << msg;
  EXPECT_EQ(problem, SAC::Input_problem::index_out_of_range);
  msg = input_error_of([&] { SAC::read_row_ground_truth(a1, b1, 10, 9, 1); });
  EXPECT_NE(msg.find("b1.vts: line 3: vertex 9 is outside [0, 9)"), std::string::npos) << msg;

  // symmetry: rows 0 and 2 are mirrors, row 1 is on the axis
  SAC::read_symmetry_ground_truth(write_file("s.sym.info", "0 2\n\n1\n"), gt);
  EXPECT_TRUE(gt.has_symmetry());
  EXPECT_EQ(gt.pairs[0].mirror, 9u);
  EXPECT_EQ(gt.pairs[2].mirror, 5u);
  EXPECT_EQ(gt.pairs[1].mirror, 2u);
  msg = input_error_of([&] { SAC::read_symmetry_ground_truth(write_file("o.sym.info", "0 1\n0 3\n"), gt); });
  EXPECT_NE(msg.find("line 2: row 3 is outside [0, 3)"), std::string::npos) << msg;

  // vertex map: line i is the target of source i
  const SAC::Ground_truth vm = SAC::read_vertex_map_ground_truth(write_file("l2c", "4\n0\n2\n"), 3, 5);
  ASSERT_EQ(vm.size(), 3u);
  EXPECT_EQ(vm.pairs[2].source, 2u);
  EXPECT_EQ(vm.pairs[0].target, 4u);
  msg = input_error_of([&] { SAC::read_vertex_map_ground_truth(write_file("l2c_bad", "4\n0 1\n"), 3, 5); });
  EXPECT_NE(msg.find("line 2: has 2 numbers"), std::string::npos) << msg;
  msg = input_error_of([&] { SAC::read_vertex_map_ground_truth(write_file("l2c_long", "1\n1\n1\n1\n"), 3, 5); });
  EXPECT_NE(msg.find("line 4: is one more than the 3 source vertices"), std::string::npos) << msg;

  // file ids -> mesh ids: a pair on a point no face uses is dropped
  const std::size_t none = SAC::Input_report::no_vertex;
  std::size_t dropped = 0;
  std::vector<std::size_t> kept{7};
  const SAC::Ground_truth m =
    SAC::to_mesh_vertices(SAC::identity_ground_truth(3), {0, none, 1}, {2, 1, 0}, &dropped, &kept);
  EXPECT_EQ(dropped, 1u);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m.pairs[1].source, 1u);
  EXPECT_EQ(m.pairs[1].target, 0u);
  // the pairs kept are the first and the third of the input
  EXPECT_EQ(kept, (std::vector<std::size_t>{0, 2}));
}

TEST(EvaluationGroundTruth, SummaryAndCurve)
{
  const SAC::Error_summary s = SAC::summarize_errors({0.3, 0.0, 0.05, 0.02});
  EXPECT_EQ(s.number_of_pairs, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 0.0925);
  EXPECT_DOUBLE_EQ(s.median, 0.035);
  EXPECT_DOUBLE_EQ(s.fraction_below(0.025), 0.5);
  EXPECT_DOUBLE_EQ(s.fraction_below(0.05), 0.75); // at most the threshold
  EXPECT_DOUBLE_EQ(s.fraction_below(0.25), 0.75);
  const auto curve = s.curve();
  ASSERT_EQ(curve.size(), 51u);
  EXPECT_DOUBLE_EQ(curve.front().second, 0.25);
  EXPECT_DOUBLE_EQ(curve.back().first, 0.25);
  std::ostringstream csv;
  SAC::write_error_curve_csv(csv, s);
  EXPECT_EQ(csv.str().rfind("threshold,fraction\n0,0.25\n0.005,0.25\n0.01,0.25\n", 0), 0u) << csv.str();
}

// ---------------------------------------------------------------------------------------------
// Errors on generated meshes

TEST(EvaluationErrors, IdentityMapHasZeroError)
{
  const Mesh m = symaxis_test::icosphere(3);
  std::vector<std::size_t> id(num_vertices(m));
  for (std::size_t i = 0; i < id.size(); ++i)
    id[i] = i;
  const Map map = vertex_map(m, m, id);
  const SAC::Ground_truth gt = SAC::identity_ground_truth(id.size());
  for (const SAC::Correspondence_errors& e :
       {SAC::correspondence_errors(map, gt, SAC::Heat_method_geodesics()),
        SAC::correspondence_errors(map, gt, SAC::Edge_graph_dijkstra())}) {
    ASSERT_EQ(e.errors.size(), id.size());
    EXPECT_TRUE(e.flip_tolerant_errors.empty());
    EXPECT_NEAR(e.sqrt_target_area, std::sqrt(total_area(m)), 1e-9);
    const SAC::Error_summary s = SAC::summarize_errors(e.errors);
    EXPECT_LT(s.mean, 1e-9);
    EXPECT_DOUBLE_EQ(s.fraction_below(0.0), 1.0);
  }
}

// Every vertex mapped to a neighbour: the edge-graph distance between two adjacent vertices is
// the edge length exactly, and so is the exact geodesic (the edge is a straight path on the
// surface, and nothing is shorter than the chord). The heat method smooths distances near its
// source (time step h^2) and underestimates them there: on one-ring distances it is 10-20% short
// of the edge (measured: 13% on average), never longer than it.
TEST(EvaluationErrors, NeighbourShiftGivesTheEdgeLength)
{
  const Mesh m = symaxis_test::icosphere(3);
  std::vector<std::size_t> next(num_vertices(m));
  std::vector<double> edge(num_vertices(m));
  for (auto v : m.vertices()) {
    const auto w = m.source(m.halfedge(v));
    next[v.idx()] = w.idx();
    edge[v.idx()] = std::sqrt(CGAL::squared_distance(m.point(v), m.point(w)));
  }
  const Map map = vertex_map(m, m, next);
  const SAC::Ground_truth gt = SAC::identity_ground_truth(next.size());
  const SAC::Correspondence_errors dj = SAC::correspondence_errors(map, gt, SAC::Edge_graph_dijkstra());
  const SAC::Correspondence_errors heat = SAC::correspondence_errors(map, gt, SAC::Heat_method_geodesics());
  const double sa = std::sqrt(total_area(m));
  double mean_relative = 0;
  for (std::size_t i = 0; i < next.size(); ++i) {
    EXPECT_NEAR(dj.errors[i], edge[i] / sa, 1e-12) << i;
    EXPECT_GT(heat.errors[i], 0.75 * edge[i] / sa) << i;
    EXPECT_LT(heat.errors[i], 1.02 * edge[i] / sa) << i;
    mean_relative += std::abs(heat.errors[i] / dj.errors[i] - 1) / double(next.size());
  }
  EXPECT_LT(mean_relative, 0.2);
  std::cout << "neighbour shift: edge/sqrt(area) mean " << SAC::summarize_errors(dj.errors).mean
            << ", heat mean " << SAC::summarize_errors(heat.errors).mean
            << ", heat mean relative difference " << mean_relative << "\n";
}

// An image inside a face: Dijkstra measures min over the corners of d(corner) + |corner - x|,
// the straight segment from the true vertex when it is a corner of that face.
TEST(EvaluationErrors, ImageInsideAFace)
{
  const Mesh m = symaxis_test::icosphere(2);
  Map map(m, m);
  std::vector<double> expected(num_vertices(m));
  for (auto v : m.vertices()) {
    const auto f = m.face(m.halfedge(v));
    map.set_image(v.idx(), {f, {{1.0 / 3, 1.0 / 3, 1.0 / 3}}});
    expected[v.idx()] = std::sqrt(CGAL::squared_distance(m.point(v), map.image_point(v.idx())));
  }
  const SAC::Ground_truth gt = SAC::identity_ground_truth(num_vertices(m));
  const auto dj = SAC::correspondence_errors(map, gt, SAC::Edge_graph_dijkstra());
  const auto heat = SAC::correspondence_errors(map, gt);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(dj.errors[i] * dj.sqrt_target_area, expected[i], 1e-12);
    // heat: barycentric interpolation of (0, ~e, ~e) is about 2/3 e, above |c - x| = e/sqrt(3)
    EXPECT_NEAR(heat.errors[i] * heat.sqrt_target_area, expected[i], 0.35 * expected[i]);
  }
}

// Far images: every vertex of a sphere mapped to its antipode, at geodesic distance pi R. The
// heat method is within 3% of it; edge-graph paths are never shorter and at most 15% longer.
TEST(EvaluationErrors, AntipodalMapHeatAgainstDijkstra)
{
  const Mesh m = symaxis_test::icosphere(3);
  std::vector<std::size_t> antipode(num_vertices(m));
  for (auto v : m.vertices())
    antipode[v.idx()] = nearest_vertex(m, CGAL::ORIGIN - (m.point(v) - CGAL::ORIGIN));
  const Map map = vertex_map(m, m, antipode);
  const SAC::Ground_truth gt = SAC::evenly_chosen_pairs(SAC::identity_ground_truth(antipode.size()), 100);
  const auto heat = SAC::correspondence_errors(map, gt, SAC::Heat_method_geodesics());
  const auto dj = SAC::correspondence_errors(map, gt, SAC::Edge_graph_dijkstra());
  const double exact = std::acos(-1.0) / heat.sqrt_target_area; // R = 1, vertices on the sphere
  ASSERT_EQ(heat.errors.size(), 100u);
  for (std::size_t k = 0; k < gt.size(); ++k) {
    EXPECT_NEAR(heat.errors[k], exact, 0.03 * exact) << k;
    EXPECT_GE(dj.errors[k], exact * 0.995) << k; // inscribed polyhedron: a bit shorter than pi
    EXPECT_LE(dj.errors[k], exact * 1.15) << k;
  }
  const double ratio = SAC::summarize_errors(dj.errors).mean / SAC::summarize_errors(heat.errors).mean;
  std::cout << "antipodal map: exact " << exact << ", heat mean " << SAC::summarize_errors(heat.errors).mean
            << ", Dijkstra mean " << SAC::summarize_errors(dj.errors).mean << " (ratio " << ratio << ")\n";
  EXPECT_GT(ratio, 1.0);
}

TEST(EvaluationErrors, SameResultForAnyNumberOfThreads)
{
  const Mesh m = symaxis_test::icosphere(3);
  std::vector<std::size_t> image(num_vertices(m));
  for (std::size_t i = 0; i < image.size(); ++i)
    image[i] = (i * 37) % image.size();
  const Map map = vertex_map(m, m, image);
  const SAC::Ground_truth gt = SAC::identity_ground_truth(image.size());
  SAC::Correspondence_errors one_heat, one_dj;
  tbb::task_arena(1).execute([&] {
    one_heat = SAC::correspondence_errors(map, gt, SAC::Heat_method_geodesics());
    one_dj = SAC::correspondence_errors(map, gt, SAC::Edge_graph_dijkstra());
  });
  EXPECT_EQ(one_heat.errors, SAC::correspondence_errors(map, gt, SAC::Heat_method_geodesics()).errors);
  EXPECT_EQ(one_dj.errors, SAC::correspondence_errors(map, gt, SAC::Edge_graph_dijkstra()).errors);
}

// ---------------------------------------------------------------------------------------------
// Map files

TEST(EvaluationMapFile, BadLinesAreNamed)
{
  const Mesh m = symaxis_test::icosphere(1); // 42 vertices, 80 faces
  std::vector<std::size_t> id(42);
  for (std::size_t i = 0; i < id.size(); ++i)
    id[i] = i;
  auto read = [&](const std::string& text, const std::string& name) {
    std::istringstream in(text);
    return SAC::read_surface_map(in, m, m, id, id, name);
  };
  std::string lines;
  for (int i = 0; i < 42; ++i)
    lines += std::to_string(i) + (i == 2 ? " x\n" : "\n");
  std::string msg = input_error_of([&] { read(lines, "bad.map"); });
  EXPECT_NE(msg.find("bad.map: line 3 is not a list of numbers"), std::string::npos) << msg;
  SAC::Input_problem problem{};
  msg = input_error_of([&] { read("0\n1\n42\n", "range.map"); }, &problem);
  EXPECT_NE(msg.find("line 3 has vertex index 42 outside [0, 42)"), std::string::npos) << msg;
  EXPECT_EQ(problem, SAC::Input_problem::index_out_of_range);
  msg = input_error_of([&] { read("0\n1\n", "short.map"); });
  EXPECT_NE(msg.find("the map has 2 lines for 42 source vertices"), std::string::npos) << msg;
  msg = input_error_of([&] { read("0 80 1 0 0\n", "face.map"); });
  EXPECT_NE(msg.find("line 1 has face index 80 outside [0, 80)"), std::string::npos) << msg;
  msg = input_error_of([&] { read("0 1 0\n", "three.map"); });
  EXPECT_NE(msg.find("line 1 has 3 numbers, expected 1 or 5"), std::string::npos) << msg;

  // both formats give the same images: one vertex per line, and the 5-column text of write()
  std::string by_vertex;
  for (int i = 0; i < 42; ++i)
    by_vertex += std::to_string((i * 5) % 42) + "\n";
  const Map a = read(by_vertex, "a.map");
  std::ostringstream written;
  a.write(written);
  const Map b = read(written.str(), "b.map");
  for (std::size_t i = 0; i < 42; ++i) {
    EXPECT_LT(CGAL::squared_distance(a.image_point(i), b.image_point(i)), 1e-14);
    EXPECT_LT(CGAL::squared_distance(a.image_point(i), m.point(Mesh::Vertex_index(Mesh::size_type((i * 5) % 42)))), 1e-20);
  }
  // file ids carried to the mesh: file point 1 is unused, file vertex k > 1 is mesh vertex k - 1
  const std::size_t none = SAC::Input_report::no_vertex;
  std::vector<std::size_t> src(43), tgt(43);
  src[0] = tgt[0] = 0;
  src[1] = tgt[1] = none;
  for (std::size_t k = 2; k < 43; ++k)
    src[k] = tgt[k] = k - 1;
  std::string shifted = "0\n0\n";
  for (int k = 2; k < 43; ++k)
    shifted += std::to_string(k) + "\n";
  std::istringstream in(shifted);
  const Map c = SAC::read_surface_map(in, m, m, src, tgt, "shifted.map");
  for (std::size_t i = 0; i < 42; ++i)
    EXPECT_LT(CGAL::squared_distance(c.image_point(i), m.point(Mesh::Vertex_index(Mesh::size_type(i)))), 1e-20) << i;
  std::istringstream unused("1\n0\n" + shifted.substr(4));
  msg = input_error_of([&] { SAC::read_surface_map(unused, m, m, src, tgt, "unused.map"); });
  EXPECT_NE(msg.find("line 1 maps to target point 1, which no face uses"), std::string::npos) << msg;
}

// ---------------------------------------------------------------------------------------------
// Flip-tolerant variant

// An ellipsoid mapped onto its mirror image (x -> -x) is wrong everywhere off the plane x = 0
// for the plain error, and exact for the flip-tolerant one given the mirror ground truth.
TEST(EvaluationSymmetry, FlipTolerantAcceptsTheMirroredMap)
{
  Mesh m = symaxis_test::icosphere(3);
  for (auto v : m.vertices()) {
    const Point& p = m.point(v);
    m.point(v) = Point(2.0 * p.x(), p.y(), 0.6 * p.z());
  }
  std::vector<std::size_t> mirror(num_vertices(m));
  for (auto v : m.vertices()) {
    const Point& p = m.point(v);
    mirror[v.idx()] = nearest_vertex(m, Point(-p.x(), p.y(), p.z()));
    ASSERT_LT(CGAL::squared_distance(m.point(Mesh::Vertex_index(Mesh::size_type(mirror[v.idx()]))),
                                     Point(-p.x(), p.y(), p.z())), 1e-20);
  }
  const Map map = vertex_map(m, m, mirror);

  // synthetic feature ground truth: vertices by decreasing |x|, with their mirrors, and the
  // vertices on the plane as on-axis features
  std::string pid, sym;
  std::size_t rows = 0;
  for (auto v : m.vertices()) {
    const double x = m.point(v).x();
    if (x > 0.5 && rows < 40) {
      pid += std::to_string(v.idx()) + " 0 0 0\n" + std::to_string(mirror[v.idx()]) + " 0 0 0\n";
      sym += std::to_string(rows) + " " + std::to_string(rows + 1) + "\n";
      rows += 2;
    } else if (x == 0.0 && rows < 60) {
      pid += std::to_string(v.idx()) + " 0 0 0\n";
      sym += std::to_string(rows) + "\n";
      rows += 1;
    }
  }
  const std::string pid_file = write_file("ellipsoid.pid", pid);
  SAC::Ground_truth gt = SAC::read_row_ground_truth(pid_file, pid_file, num_vertices(m), num_vertices(m));
  SAC::read_symmetry_ground_truth(write_file("ellipsoid.sym.info", sym), gt);
  ASSERT_GE(gt.size(), 50u);
  for (const auto& e : {SAC::correspondence_errors(map, gt, SAC::Heat_method_geodesics()),
                        SAC::correspondence_errors(map, gt, SAC::Edge_graph_dijkstra())}) {
    ASSERT_EQ(e.flip_tolerant_errors.size(), gt.size());
    const SAC::Error_summary plain = SAC::summarize_errors(e.errors);
    const SAC::Error_summary flip = SAC::summarize_errors(e.flip_tolerant_errors);
    EXPECT_LT(flip.mean, 1e-9);
    EXPECT_DOUBLE_EQ(flip.fraction_below(0.025), 1.0);
    EXPECT_GT(plain.mean, 0.1);
    EXPECT_LT(plain.fraction_below(0.05), 0.5); // only the on-axis features are right
  }
  // the same with a dense symmetry map over the identity ground truth
  std::string dense;
  for (std::size_t r : mirror)
    dense += std::to_string(r) + "\n";
  SAC::Ground_truth id = SAC::identity_ground_truth(num_vertices(m));
  SAC::read_symmetry_map(write_file("ellipsoid.symmetry_map.txt", dense), id, num_vertices(m));
  const auto e = SAC::correspondence_errors(map, SAC::evenly_chosen_pairs(id), SAC::Edge_graph_dijkstra());
  EXPECT_LT(SAC::summarize_errors(e.flip_tolerant_errors).mean, 1e-12);
  EXPECT_GT(SAC::summarize_errors(e.errors).mean, 0.1);
}

// ---------------------------------------------------------------------------------------------
// Real data: the benchmark's own sample map

TEST(EvaluationRealData, ScapeSampleMapReproducesTheBaseline)
{
  SYMAXIS_REQUIRE_DATA(source_file, "klf11/SCAPE/Meshes/mesh000.off");
  SYMAXIS_REQUIRE_DATA(target_file, "klf11/SCAPE/Meshes/mesh001.off");
  SYMAXIS_REQUIRE_DATA(map_file, "klf11/SampleMaps/scape_0_to_1_blended.map");
  Mesh source, target;
  const SAC::Input_report sr = SAC::read_input(source_file.string(), source);
  const SAC::Input_report tr = SAC::read_input(target_file.string(), target);
  // read_input keeps the file's vertex order, but splits non-manifold points into one vertex per
  // fan (appended): ids are carried through input_vertex_to_mesh_vertex
  std::cout << "mesh000: " << num_vertices(source) << " mesh vertices, " << sr.number_of_points_duplicated
            << " points duplicated; mesh001: " << num_vertices(target) << ", "
            << tr.number_of_points_duplicated << "\n";
  ASSERT_EQ(sr.input_vertex_to_mesh_vertex.size(), 12500u);
  ASSERT_EQ(tr.input_vertex_to_mesh_vertex.size(), 12500u);
  for (std::size_t i = 0; i < 12500; ++i) {
    ASSERT_EQ(sr.input_vertex_to_mesh_vertex[i], i);
    ASSERT_EQ(tr.input_vertex_to_mesh_vertex[i], i);
  }
  std::ifstream in(map_file.string());
  const Map map = SAC::read_surface_map(in, source, target, sr.input_vertex_to_mesh_vertex,
                                        tr.input_vertex_to_mesh_vertex, map_file.string());
  const SAC::Ground_truth gt =
    SAC::to_mesh_vertices(SAC::evenly_chosen_pairs(SAC::identity_ground_truth(12500)),
                          sr.input_vertex_to_mesh_vertex, tr.input_vertex_to_mesh_vertex);
  CGAL::Real_timer timer;
  timer.start();
  const auto dj = SAC::correspondence_errors(map, gt, SAC::Edge_graph_dijkstra());
  const double t_dj = timer.time();
  timer.reset();
  const auto heat = SAC::correspondence_errors(map, gt, SAC::Heat_method_geodesics());
  const double t_heat = timer.time();
  const SAC::Error_summary d = SAC::summarize_errors(dj.errors), h = SAC::summarize_errors(heat.errors);
  std::cout << "scape_0_to_1_blended.map, 400 pairs (baseline: 0.963 / 1.000 / 0.0168):\n"
            << "  Dijkstra: <=0.05 " << d.fraction_below(0.05) << "  <=0.25 " << d.fraction_below(0.25)
            << "  mean " << d.mean << "  median " << d.median << "  (" << t_dj << " s)\n"
            << "  heat:     <=0.05 " << h.fraction_below(0.05) << "  <=0.25 " << h.fraction_below(0.25)
            << "  mean " << h.mean << "  median " << h.median << "  (" << t_heat << " s)\n";
  EXPECT_EQ(d.number_of_pairs, 400u);
  // Measured: 0.950 / 1.000 / 0.0175, 5 pairs short of the published 0.963. Not the metric
  // (exact geodesics, Surface_mesh_shortest_path, give 0.9575 / 1.000 / 0.0166) but the pairs:
  // the table's figures follow linspace(0, n-1, 400) rounded toward zero, below.
  EXPECT_NEAR(d.fraction_below(0.05), 0.963, 0.015);
  EXPECT_NEAR(d.fraction_below(0.25), 1.000, 0.002);
  EXPECT_NEAR(d.mean, 0.0168, 0.002);
  const SAC::Ground_truth gt_truncated = SAC::to_mesh_vertices(
    SAC::evenly_chosen_pairs(SAC::identity_ground_truth(12500), 400, SAC::Index_rounding::truncated),
    sr.input_vertex_to_mesh_vertex, tr.input_vertex_to_mesh_vertex);
  const SAC::Error_summary t =
    SAC::summarize_errors(SAC::correspondence_errors(map, gt_truncated, SAC::Edge_graph_dijkstra()).errors);
  std::cout << "  Dijkstra, truncated indices: <=0.05 " << t.fraction_below(0.05) << "  <=0.25 "
            << t.fraction_below(0.25) << "  mean " << t.mean << "\n";
  // measured 0.9625 / 1 / 0.016752: the published 0.963 / 1.000 / 0.0168 to their digits (the
  // nearest indices give 0.950 and 0.0175)
  EXPECT_NEAR(t.fraction_below(0.05), 0.963, 0.001);
  EXPECT_NEAR(t.fraction_below(0.25), 1.000, 1e-12);
  EXPECT_NEAR(t.mean, 0.0168, 0.00005);
  // heat geodesics are shorter than edge paths: the mean is a little lower, within 15%
  EXPECT_LT(h.mean, d.mean);
  EXPECT_GT(h.mean, 0.85 * d.mean);
}

// The benchmark's feature points with the mirror ground truth: the flip-tolerant errors are never
// larger than the plain ones, and the sample map, which is not flipped, gains little (a few
// features lie close to their mirror images, near the axis).
TEST(EvaluationRealData, ScapeFeaturePointsWithSymmetry)
{
  SYMAXIS_REQUIRE_DATA(source_file, "klf11/SCAPE/Meshes/mesh000.off");
  SYMAXIS_REQUIRE_DATA(target_file, "klf11/SCAPE/Meshes/mesh001.off");
  SYMAXIS_REQUIRE_DATA(map_file, "klf11/SampleMaps/scape_0_to_1_blended.map");
  SYMAXIS_REQUIRE_DATA(pid, "klf11/SCAPE/Corrs/1.pid");
  SYMAXIS_REQUIRE_DATA(sym, "klf11/SCAPE/Corrs/1.sym.info");
  Mesh source, target;
  const SAC::Input_report sr = SAC::read_input(source_file.string(), source);
  const SAC::Input_report tr = SAC::read_input(target_file.string(), target);
  std::ifstream in(map_file.string());
  const Map map = SAC::read_surface_map(in, source, target, sr.input_vertex_to_mesh_vertex,
                                        tr.input_vertex_to_mesh_vertex, map_file.string());
  SAC::Ground_truth gt = SAC::read_row_ground_truth(pid.string(), pid.string(), 12500, 12500);
  SAC::read_symmetry_ground_truth(sym.string(), gt);
  gt = SAC::to_mesh_vertices(gt, sr.input_vertex_to_mesh_vertex, tr.input_vertex_to_mesh_vertex);
  ASSERT_EQ(gt.size(), 36u);
  const auto e = SAC::correspondence_errors(map, gt, SAC::Edge_graph_dijkstra());
  ASSERT_EQ(e.flip_tolerant_errors.size(), 36u);
  for (std::size_t k = 0; k < 36; ++k)
    EXPECT_LE(e.flip_tolerant_errors[k], e.errors[k]);
  const SAC::Error_summary plain = SAC::summarize_errors(e.errors);
  const SAC::Error_summary flip = SAC::summarize_errors(e.flip_tolerant_errors);
  std::cout << "SCAPE features (36): mean " << plain.mean << ", flip-tolerant " << flip.mean << "\n";
  EXPECT_GT(flip.mean, 0.7 * plain.mean);
  EXPECT_LT(plain.mean, 0.03);
}
