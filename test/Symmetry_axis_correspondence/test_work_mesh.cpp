// The work mesh and the locations between it and the input.
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <CGAL/Polygon_mesh_processing/distance.h>

#include <tbb/global_control.h>

#include <algorithm>

namespace SAC = CGAL::Symmetry_axis_correspondence;
using namespace symaxis_test;

namespace {

// input vertex -> work mesh location -> point -> location on the input -> point
double max_round_trip_error(const SAC::Work_mesh<Mesh>& w, const Mesh& input)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>> tree;
  PMP::build_AABB_tree(input, tree);
  double worst = 0;
  for (auto v : vertices(input)) {
    if (halfedge(v, input) == Mesh::null_halfedge())
      continue; // a vertex of no face is located by closest point only
    const Point on_work = w.point_on_work_mesh(w.input_vertex_location(v.idx()));
    const auto back = PMP::locate_with_AABB_tree(on_work, tree, input);
    const Point p = w.point_on_input_mesh(back);
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(p, input.point(v))));
  }
  return worst;
}

} // namespace

TEST(WorkMesh, UntouchedWhenNearTarget)
{
  const Mesh sphere = icosphere(3); // 642 vertices
  const SAC::Work_mesh<Mesh> w(sphere, SAC::parameters::number_of_work_vertices(std::size_t(600)));
  EXPECT_FALSE(w.is_remeshed());
  EXPECT_EQ(num_vertices(w.mesh()), num_vertices(sphere));
  EXPECT_LT(max_round_trip_error(w, sphere), 1e-9);
  // each work vertex sits exactly on an input vertex
  for (auto v : vertices(w.mesh()))
    EXPECT_LT(std::sqrt(CGAL::squared_distance(w.point_on_input_mesh(w.work_vertex_location(v.idx())),
                                               w.mesh().point(v))),
              1e-12);
}

TEST(WorkMesh, RemeshedToTarget)
{
  const Mesh sphere = icosphere(3); // 642 vertices
  const SAC::Work_mesh<Mesh> w(sphere, SAC::parameters::number_of_work_vertices(std::size_t(3000)));
  ASSERT_TRUE(w.is_remeshed());
  const double n = double(num_vertices(w.mesh()));
  EXPECT_NEAR(n / 3000.0, 1.0, 0.1) << n << " vertices";
  EXPECT_TRUE(SAC::classify_mesh(w.mesh()).is_closed_genus_zero_manifold());
  // round trip within the remeshing tolerance: the work mesh deviates from the input by far
  // less than an edge length
  const double err = max_round_trip_error(w, sphere);
  std::cout << "remeshed sphere: " << n << " vertices, round-trip error " << err
            << ", deviation " << w.deviation() << ", edge length " << w.target_edge_length()
            << "\n";
  EXPECT_LT(err, 0.1 * w.target_edge_length());
  EXPECT_LE(err, 2 * w.deviation() + 1e-9);
  EXPECT_GT(w.deviation(), 0.0);
  // work vertices located on the input are close to the work vertices themselves
  for (auto v : vertices(w.mesh())) {
    const double d = std::sqrt(CGAL::squared_distance(
      w.point_on_input_mesh(w.work_vertex_location(v.idx())), w.mesh().point(v)));
    ASSERT_LT(d, 0.1 * w.target_edge_length());
  }
  // coarsening works too
  const SAC::Work_mesh<Mesh> c(sphere, SAC::parameters::number_of_work_vertices(std::size_t(200)));
  EXPECT_TRUE(c.is_remeshed());
  EXPECT_NEAR(double(num_vertices(c.mesh())) / 200.0, 1.0, 0.15);
}

// The one rule between the work mesh and the input: a vertex goes to the corner of largest
// barycentric weight of its location on the other mesh (both ways, remeshed or not).
TEST(WorkMesh, VerticesGoToTheCornerOfLargestWeight)
{
  const Mesh sphere = icosphere(3); // 642 vertices
  auto corner_of_largest_weight = [](const SAC::Work_mesh<Mesh>::Face_location& loc, const Mesh& m) {
    const int k = int(std::max_element(loc.second.begin(), loc.second.end()) - loc.second.begin());
    auto h = m.halfedge(loc.first);
    for (int j = 0; j < k; ++j)
      h = m.next(h);
    return std::size_t(m.source(h).idx());
  };
  for (std::size_t n : {std::size_t(600), std::size_t(3000)}) {
    const SAC::Work_mesh<Mesh> w(sphere, SAC::parameters::number_of_work_vertices(n));
    EXPECT_EQ(w.is_remeshed(), n == 3000);
    std::size_t off_corner = 0;
    for (auto v : vertices(w.mesh())) {
      const auto& loc = w.work_vertex_location(v.idx());
      EXPECT_EQ(w.input_vertex(v.idx()), corner_of_largest_weight(loc, sphere));
      off_corner += *std::max_element(loc.second.begin(), loc.second.end()) < 1.0 - 1e-9;
    }
    for (auto v : vertices(sphere)) {
      EXPECT_EQ(w.work_vertex(v.idx()), corner_of_largest_weight(w.input_vertex_location(v.idx()), w.mesh()));
      if (!w.is_remeshed()) // an untouched copy: the rule is the identity both ways
        EXPECT_EQ(w.input_vertex(w.work_vertex(v.idx())), std::size_t(v.idx()));
    }
    if (w.is_remeshed()) // most remeshed vertices lie inside input faces: the rule decides
      EXPECT_GT(off_corner, num_vertices(w.mesh()) / 2);
  }
}

TEST(WorkMesh, SettingsAreReadOnceFromTheNamedParameters)
{
  const SAC::Work_mesh_settings d = SAC::Work_mesh_settings::from_named_parameters(CGAL::parameters::default_values());
  const SAC::Work_mesh_settings e;
  EXPECT_EQ(d.number_of_work_vertices, e.number_of_work_vertices);
  EXPECT_EQ(d.number_of_work_vertices, SAC::Wrap_settings().number_of_work_vertices);
  EXPECT_EQ(d.work_mesh_tolerance, e.work_mesh_tolerance);
  EXPECT_EQ(d.number_of_remeshing_iterations, e.number_of_remeshing_iterations);
  EXPECT_EQ(d.fill_holes, e.fill_holes);
  EXPECT_EQ(d.allow_higher_genus, e.allow_higher_genus);
  EXPECT_EQ(d.wrap_mode, e.wrap_mode);
  EXPECT_EQ(d.wrap_method, e.wrap_method);
  EXPECT_EQ(d.wrap_resolution, e.wrap_resolution);
  const SAC::Work_mesh_settings s = SAC::Work_mesh_settings::from_named_parameters(
    SAC::parameters::number_of_work_vertices(std::size_t(3000),
      SAC::parameters::work_mesh_tolerance(0.1, SAC::parameters::wrap_mode(SAC::Wrap_mode::never,
        SAC::parameters::wrap_resolution(40)))));
  EXPECT_EQ(s.number_of_work_vertices, 3000u);
  EXPECT_EQ(s.work_mesh_tolerance, 0.1);
  EXPECT_EQ(s.wrap_mode, SAC::Wrap_mode::never);
  EXPECT_EQ(s.wrap_resolution, 40);
  EXPECT_EQ(s.fill_holes, e.fill_holes);
  // the constructor from settings builds what the one from named parameters builds
  const Mesh sphere = icosphere(3);
  const SAC::Work_mesh<Mesh> a(sphere, SAC::parameters::number_of_work_vertices(std::size_t(3000)));
  SAC::Work_mesh_settings t;
  t.number_of_work_vertices = 3000;
  const SAC::Work_mesh<Mesh> b(sphere, t);
  EXPECT_EQ(b.settings().number_of_work_vertices, 3000u);
  EXPECT_EQ(a.target_edge_length(), b.target_edge_length());
  ASSERT_EQ(num_vertices(a.mesh()), num_vertices(b.mesh()));
  for (auto v : a.mesh().vertices())
    ASSERT_EQ(a.mesh().point(v), b.mesh().point(v)) << "vertex " << v.idx();
}

TEST(WorkMesh, HolesAreFilledKeepingTheInputVertices)
{
  // a sphere with three holes cut out (one face, and two fans of faces)
  std::vector<Point> p;
  std::vector<Triangle> t, kept;
  icosphere_soup(3, 1.0, Vector(0, 0, 0), p, t);
  const std::vector<std::size_t> hole_centres = {0, 5, 9}; // icosahedron vertices
  for (std::size_t k = 0; k < t.size(); ++k) {
    const bool cut = k == 100 || std::any_of(hole_centres.begin() + 1, hole_centres.end(),
                                             [&](std::size_t c) {
                                               return t[k][0] == c || t[k][1] == c || t[k][2] == c;
                                             });
    if (!cut)
      kept.push_back(t[k]);
  }
  const Mesh holed = mesh_from_soup(p, kept);
  const SAC::Mesh_classification c = SAC::classify_mesh(holed);
  ASSERT_EQ(c.number_of_boundary_loops, 3u);
  ASSERT_EQ(c.genus, 0);
  // untouched (the vertex count is within tolerance): locations stay exact
  const SAC::Work_mesh<Mesh> w(holed, SAC::parameters::number_of_work_vertices(std::size_t(642)));
  EXPECT_EQ(w.number_of_holes_filled(), 3u);
  EXPECT_FALSE(w.is_remeshed());
  EXPECT_TRUE(SAC::classify_mesh(w.mesh()).is_closed_genus_zero_manifold());
  EXPECT_GE(num_vertices(w.mesh()), num_vertices(holed));
  EXPECT_LT(max_round_trip_error(w, holed), 1e-9);
  // the filling covers about the area of the removed faces (11 of 1280), no more
  EXPECT_GT(w.filled_area(), 0.0);
  EXPECT_LT(w.filled_area() / w.input_area(), 2.0 * 11.0 / 1269.0);
  // remeshed: still closed genus zero and close to the input
  const SAC::Work_mesh<Mesh> r(holed, SAC::parameters::number_of_work_vertices(std::size_t(2000)));
  EXPECT_TRUE(r.is_remeshed());
  EXPECT_TRUE(SAC::classify_mesh(r.mesh()).is_closed_genus_zero_manifold());
  EXPECT_LT(r.deviation(), 0.1 * r.target_edge_length());
  // filling can be switched off
  EXPECT_THROW(SAC::Work_mesh<Mesh>(holed, SAC::parameters::fill_holes(false, SAC::parameters::wrap_mode(SAC::Wrap_mode::never))),
               SAC::Input_error);
}

TEST(WorkMesh, RefusesSurfacesThatNeedTheWrap)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  torus_soup(24, 12, 2.0, 0.5, p, t);
  const Mesh torus = mesh_from_soup(p, t);
  try {
    SAC::Work_mesh<Mesh> w(torus, SAC::parameters::wrap_mode(SAC::Wrap_mode::never));
    ADD_FAILURE() << "a torus was accepted";
  } catch (const SAC::Input_error& e) {
    EXPECT_EQ(e.problem(), SAC::Input_problem::unsupported_surface);
    EXPECT_NE(std::string(e.what()).find("genus 1"), std::string::npos) << e.what();
  }
  // a disc (an open patch) is not a closed object with a small hole
  std::vector<Point> q;
  std::vector<Triangle> d;
  open_cylinder_soup(16, 5, q, d);
  const Mesh tube = mesh_from_soup(q, d);
  try {
    SAC::Work_mesh<Mesh> w(tube, SAC::parameters::wrap_mode(SAC::Wrap_mode::never));
    ADD_FAILURE() << "an open tube was accepted";
  } catch (const SAC::Input_error& e) {
    EXPECT_EQ(e.problem(), SAC::Input_problem::unsupported_surface);
    EXPECT_NE(std::string(e.what()).find("more than 10%"), std::string::npos) << e.what();
  }
}

// Each remeshing pass works under a budget (`maximum_remeshing_growth`): no pass grows past it,
// and when every pass is stopped the work mesh is the input unremeshed.
TEST(WorkMesh, RemeshingStopsAtItsBudget)
{
  const Mesh sphere = icosphere(2); // 162 vertices
  SAC::Work_mesh_settings s;
  s.number_of_work_vertices = 2000;
  const SAC::Work_mesh<Mesh> free_run(sphere, s);
  ASSERT_TRUE(free_run.is_remeshed());
  EXPECT_NEAR(double(num_vertices(free_run.mesh())) / 2000.0, 1.0, 0.15);
  s.maximum_remeshing_growth = 0.5; // at most 1000 vertices in any pass: the target is out of reach
  const SAC::Work_mesh<Mesh> bounded(sphere, s);
  EXPECT_LE(num_vertices(bounded.mesh()), 1000u);
  s.maximum_remeshing_growth = 0.5 * 162.0 / 2000.0; // below the input itself: every pass stops
  const SAC::Work_mesh<Mesh> stopped(sphere, s);
  EXPECT_FALSE(stopped.is_remeshed());
  EXPECT_EQ(stopped.target_edge_length(), 0.0);
  EXPECT_EQ(num_vertices(stopped.mesh()), num_vertices(sphere));
  EXPECT_LT(max_round_trip_error(stopped, sphere), 1e-9);
}

// A needle (one vertex of a coarse sphere pulled 10^5 radii away): splitting its long edges makes
// edges back to the tip as long, the vertex count growing with the square of the needle's
// length over the edge length; under the default budget the work mesh is built at once, closed
// genus zero, no pass above the budget.
TEST(WorkMesh, NeedleSurfaceEndsWithinTheBudget)
{
  Mesh needle = icosphere(1); // 42 vertices
  needle.point(*vertices(needle).begin()) = Point(1e5, 0, 0);
  SAC::Work_mesh_settings s;
  s.number_of_work_vertices = 200;
  s.wrap_mode = SAC::Wrap_mode::never;
  const SAC::Work_mesh<Mesh> w(needle, s);
  EXPECT_TRUE(SAC::classify_mesh(w.mesh()).is_closed_genus_zero_manifold());
  EXPECT_LE(double(num_vertices(w.mesh())), s.maximum_remeshing_growth * 200.0);
}

// An octahedron with two opposite vertices at one point: its faces fold flat onto each other in
// pairs, which the isotropic remeshing cannot take (it crashed on it). The surface is wrapped, or
// refused with --wrap never, saying where the fold is.
TEST(WorkMesh, FoldedSurfaceIsWrappedOrRefused)
{
  // the octahedron of the CLI test, its vertex 1 (-1, 0, 0) moved onto vertex 0 (1, 0, 0)
  const Mesh folded = mesh_from_soup({Point(1, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, -1, 0), Point(0, 0, 1),
                                      Point(0, 0, -1)},
                                     {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
  ASSERT_TRUE(SAC::classify_mesh(folded).is_closed_genus_zero_manifold());
  const SAC::Work_mesh<Mesh> w(folded, SAC::parameters::number_of_work_vertices(std::size_t(200)));
  EXPECT_TRUE(w.is_wrapped());
  EXPECT_TRUE(SAC::classify_mesh(w.mesh()).is_closed_genus_zero_manifold());
  std::string msg;
  try {
    SAC::Work_mesh<Mesh>(folded, SAC::parameters::number_of_work_vertices(
                                   std::size_t(200), SAC::parameters::wrap_mode(SAC::Wrap_mode::never)));
  } catch (const SAC::Input_error& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("folded flat onto each other"), std::string::npos) << msg;
  // untouched (no remeshing), the surface is used as it is
  const SAC::Work_mesh<Mesh> as_is(folded, SAC::parameters::number_of_work_vertices(std::size_t(6)));
  EXPECT_FALSE(as_is.is_wrapped());
}

// A surface far above the target is coarsened by edge collapses before its remeshing: the work
// mesh has the target's size and topology and hugs the input, every input vertex located on it.
TEST(WorkMesh, LargeSurfaceCoarsenedBeforeRemeshing)
{
  const Mesh sphere = icosphere(7); // 163842 vertices, above 50000
  const SAC::Work_mesh<Mesh> w(sphere, SAC::parameters::number_of_work_vertices(std::size_t(3000)));
  ASSERT_TRUE(w.is_remeshed());
  const auto& t = w.timings();
  EXPECT_TRUE(std::any_of(t.begin(), t.end(), [](const auto& p) { return p.first == "coarsen"; }));
  EXPECT_NEAR(double(num_vertices(w.mesh())) / 3000.0, 1.0, 0.1);
  EXPECT_TRUE(SAC::classify_mesh(w.mesh()).is_closed_genus_zero_manifold());
  EXPECT_GT(w.deviation(), 0.0);
  EXPECT_LT(w.deviation(), 0.1 * w.target_edge_length());
  for (auto v : vertices(sphere)) {
    const double r = std::sqrt(CGAL::squared_distance(
      w.point_on_work_mesh(w.input_vertex_location(v.idx())), Point(0, 0, 0)));
    ASSERT_NEAR(r, 1.0, 0.01) << "input vertex " << v.idx();
  }
  // the same on one thread
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const SAC::Work_mesh<Mesh> again(sphere, SAC::parameters::number_of_work_vertices(std::size_t(3000)));
  ASSERT_EQ(num_vertices(again.mesh()), num_vertices(w.mesh()));
  for (auto v : w.mesh().vertices())
    ASSERT_EQ(again.mesh().point(v), w.mesh().point(v)) << "vertex " << v.idx();
  for (auto v : vertices(sphere)) {
    ASSERT_EQ(again.input_vertex_location(v.idx()).first, w.input_vertex_location(v.idx()).first);
    ASSERT_EQ(again.input_vertex_location(v.idx()).second, w.input_vertex_location(v.idx()).second);
  }
}

TEST(WorkMeshRealData, ToscaCatHolesFilled)
{
  SYMAXIS_REQUIRE_DATA(file, "klf11/TOSCA/Meshes/cat0.off");
  Mesh cat;
  SAC::read_input(file.string(), cat);
  const SAC::Work_mesh<Mesh> w(cat);
  EXPECT_EQ(w.number_of_holes_filled(), 2u);
  EXPECT_TRUE(w.is_remeshed());
  EXPECT_TRUE(SAC::classify_mesh(w.mesh()).is_closed_genus_zero_manifold());
  EXPECT_NEAR(double(num_vertices(w.mesh())) / 10000.0, 1.0, 0.1);
  std::cout << "cat0: " << num_vertices(cat) << " -> " << num_vertices(w.mesh())
            << " vertices, deviation / sqrt(area) " << w.deviation() / std::sqrt(w.input_area())
            << ", filled area fraction " << w.filled_area() / w.input_area() << "\n";
  EXPECT_LT(w.deviation() / std::sqrt(w.input_area()), 0.02);
}

TEST(WorkMeshRealData, CamelUntouchedCowRemeshed)
{
  SYMAXIS_REQUIRE_DATA(camel_file, "cgal/camel.off");
  SYMAXIS_REQUIRE_DATA(cow_file, "cgal/cow.off");
  Mesh camel, cow;
  SAC::read_input(camel_file.string(), camel);
  SAC::read_input(cow_file.string(), cow);
  const SAC::Work_mesh<Mesh> wc(camel);
  EXPECT_FALSE(wc.is_remeshed());
  EXPECT_LT(max_round_trip_error(wc, camel), 1e-9);
  const SAC::Work_mesh<Mesh> we(cow);
  EXPECT_TRUE(we.is_remeshed());
  EXPECT_NEAR(double(num_vertices(we.mesh())) / 10000.0, 1.0, 0.1);
  const double err = max_round_trip_error(we, cow);
  std::cout << "cow: " << num_vertices(cow) << " -> " << num_vertices(we.mesh())
            << " vertices, round-trip error " << err << ", deviation " << we.deviation()
            << " (edge length " << we.target_edge_length() << ", sqrt(area) "
            << std::sqrt(we.input_area()) << ")\n";
  // the work mesh hugs the input: remeshing rounds the cow's horn tips off by about an edge
  EXPECT_LT(we.deviation(), 1.5 * we.target_edge_length());
  EXPECT_LE(err, 2 * we.deviation() + 1e-9);
}
