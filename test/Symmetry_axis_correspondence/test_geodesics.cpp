// Heat-method geodesics, farthest-point sampling, AGD and AGD feature points.
#include "four_legged_shape.h"
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/surface_geodesics.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/helpers.h>

#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <numeric>
#include <set>
#include <thread>
#include <vector>

namespace SAC = CGAL::Symmetry_axis_correspondence;
using symaxis_test::Kernel;
using symaxis_test::Mesh;
using symaxis_test::Point;
using symaxis_test::Vector;

namespace {

using Solver = SAC::Geodesic_distance_solver<Mesh>;
using Cgal_solver = SAC::Geodesic_distance_solver<Mesh, CGAL::Heat_method_3::Intrinsic_Delaunay,
                                                  CGAL::Default, SAC::Per_thread_cgal_solvers>;
using Vertex = Mesh::Vertex_index;

typedef CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh> Sp_traits;
typedef CGAL::Surface_mesh_shortest_path<Sp_traits> Shortest_path;

std::vector<double> exact_distances(const Mesh& m, Vertex source)
{
  Shortest_path sp(m);
  sp.add_source_point(source);
  sp.build_sequence_tree();
  std::vector<double> d(m.number_of_vertices());
  for (Vertex v : m.vertices())
    d[v.idx()] = CGAL::to_double(sp.shortest_distance_to_source_points(v).first);
  return d;
}

std::vector<double> exact_distances(const Mesh& m, const Solver::Face_location& loc)
{
  Shortest_path sp(m);
  sp.add_source_point(loc.first, loc.second);
  sp.build_sequence_tree();
  std::vector<double> d(m.number_of_vertices());
  for (Vertex v : m.vertices())
    d[v.idx()] = CGAL::to_double(sp.shortest_distance_to_source_points(v).first);
  return d;
}

double mean_edge_length(const Mesh& m)
{
  double s = 0;
  for (auto e : m.edges())
    s += std::sqrt(CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))));
  return s / double(m.number_of_edges());
}

// Mean of |a - b| / b over vertices whose exact distance b is at least `min_distance`.
double mean_relative_error(const std::vector<double>& a, const std::vector<double>& exact, double min_distance)
{
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (exact[i] >= min_distance) {
      s += std::abs(a[i] - exact[i]) / exact[i];
      ++n;
    }
  EXPECT_GT(n, a.size() / 2);
  return s / double(n);
}

Mesh read_mesh(const std::filesystem::path& path)
{
  Mesh m;
  std::ifstream in(path);
  in >> m;
  return m;
}

double distance(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

// Bitwise equality (unlike ==, it tells -0 from +0).
bool bit_identical(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// An asymmetric bumpy sphere: no two fields alike, uneven triangles for the intrinsic flips.
Mesh bumpy_sphere(int subdivisions)
{
  Mesh m = symaxis_test::icosphere(subdivisions);
  for (Vertex v : m.vertices()) {
    const Point& q = m.point(v);
    const double r = 1.0 + 0.15 * std::sin(3.0 * q.x() + 1.0) * std::cos(2.0 * q.y() - 0.5) + 0.05 * q.z();
    m.point(v) = Point(1.8 * r * q.x(), r * q.y() * (1.0 + 0.3 * q.x()), 0.6 * r * q.z());
  }
  return m;
}

// The blocked solves (every block size 1..8, every grouping) give each field exactly the values
// of Eigen's SimplicialLDLT::solve() path, the former implementation.
template <class Mode>
void check_blocked_solves_equal_eigen(const Mesh& m, std::size_t fields)
{
  const SAC::internal::Geodesics_factored_engine<Point, Mode> engine(m);
  const std::size_t n = m.number_of_vertices();
  std::vector<std::size_t> sources;
  for (std::size_t i = 0; i < fields; ++i)
    sources.push_back((i * 7919 + 3) % n);
  std::vector<std::vector<double>> reference(fields, std::vector<double>(n)), single = reference;
  double worst = 0.0;
  for (std::size_t i = 0; i < fields; ++i) {
    engine.solve_reference({sources[i]}, reference[i].data());
    double* out = single[i].data();
    engine.solve_singles(&sources[i], 1, &out);
    for (std::size_t v = 0; v < n; ++v)
      worst = std::max(worst, std::abs(reference[i][v] - single[i][v]));
    EXPECT_TRUE(bit_identical(reference[i], single[i])) << "source " << sources[i];
    EXPECT_EQ(single[i][sources[i]], 0.0);
    EXPECT_GT(*std::max_element(single[i].begin(), single[i].end()), 0.0);
  }
  std::cout << "[ figure ] " << n << " vertices: max |Eigen solve - blocked solve| = " << worst << std::endl;
  EXPECT_EQ(worst, 0.0);
  EXPECT_FALSE(bit_identical(single[0], single[1]));
  for (std::size_t block = 2; block <= engine.block_size; ++block)
    for (std::size_t first = 0; first < fields; first += block) {
      const std::size_t count = std::min(block, fields - first);
      std::vector<std::vector<double>> fields_of_block(count, std::vector<double>(n, -1.0));
      double* out[8];
      for (std::size_t k = 0; k < count; ++k)
        out[k] = fields_of_block[k].data();
      engine.solve_singles(&sources[first], count, out);
      for (std::size_t k = 0; k < count; ++k)
        EXPECT_TRUE(bit_identical(fields_of_block[k], single[first + k]))
          << "block of " << count << ", column " << k;
    }
  // The multiple-source field too.
  const std::vector<std::size_t> set = {sources[0], sources[1], sources[2]};
  std::vector<double> eigen_set(n), blocked_set(n);
  engine.solve_reference(set, eigen_set.data());
  engine.solve(set, blocked_set.data());
  EXPECT_TRUE(bit_identical(eigen_set, blocked_set));
  for (std::size_t s : set)
    EXPECT_EQ(blocked_set[s], 0.0);
}

} // namespace

TEST(GeodesicSolver, SphereMatchesExactGeodesics)
{
  const Mesh m = symaxis_test::icosphere(4); // 2562 vertices
  const Solver solver(m);
  const Vertex source(7);
  const std::vector<double> heat = solver.distances_from(source);
  const std::vector<double> exact = exact_distances(m, source);
  EXPECT_EQ(heat[source.idx()], 0.0);
  const double err = mean_relative_error(heat, exact, 3.0 * mean_edge_length(m));
  std::cout << "[ figure ] icosphere(4), 2562 vertices: heat vs exact mean relative error = "
            << 100.0 * err << " %" << std::endl;
  RecordProperty("sphere_mean_relative_error_percent", std::to_string(100.0 * err));
  EXPECT_LT(err, 0.05);
  // The exact polyhedral distance to the antipode is about pi on a unit sphere.
  const std::size_t far = std::max_element(heat.begin(), heat.end()) - heat.begin();
  EXPECT_NEAR(exact[far], std::acos(-1.0), 0.05);
}

TEST(GeodesicSolver, CamelMatchesExactGeodesics)
{
  SYMAXIS_REQUIRE_DATA(path, "cgal/camel.off");
  const Mesh m = read_mesh(path);
  ASSERT_GT(m.number_of_vertices(), 9000u);
  const Solver solver(m);
  const Vertex source(1234);
  const std::vector<double> heat = solver.distances_from(source);
  const std::vector<double> exact = exact_distances(m, source);
  const double err = mean_relative_error(heat, exact, 3.0 * mean_edge_length(m));
  std::cout << "[ figure ] camel.off, " << m.number_of_vertices()
            << " vertices: heat vs exact mean relative error = " << 100.0 * err << " %" << std::endl;
  RecordProperty("camel_mean_relative_error_percent", std::to_string(100.0 * err));
  EXPECT_LT(err, 0.05);
}

TEST(GeodesicSolver, VertexSetIsMinimumOfSingleSourceFields)
{
  const Mesh m = symaxis_test::icosphere(4);
  const Solver solver(m);
  const std::vector<Vertex> sources = {Vertex(0), Vertex(3), Vertex(11)};
  const std::vector<double> set = solver.distances_from_vertices(sources);
  const std::vector<std::vector<double>> single = solver.distances_from_many(sources);
  std::vector<double> minimum(set.size(), 1e300);
  for (const auto& f : single)
    for (std::size_t i = 0; i < f.size(); ++i)
      minimum[i] = std::min(minimum[i], f[i]);
  for (Vertex s : sources)
    EXPECT_EQ(set[s.idx()], 0.0);
  const double err = mean_relative_error(set, minimum, 3.0 * mean_edge_length(m));
  std::cout << "[ figure ] vertex-set field vs min of single fields: mean relative difference = "
            << 100.0 * err << " %" << std::endl;
  EXPECT_LT(err, 0.05);
  // The set field is much closer to the minimum than to any single field.
  for (const auto& f : single)
    EXPECT_GT(mean_relative_error(f, minimum, 3.0 * mean_edge_length(m)), 4.0 * err);
}

TEST(GeodesicSolver, LocationSources)
{
  const Mesh m = symaxis_test::icosphere(4);
  const Solver solver(m);
  const Mesh::Face_index f(100);
  const auto h = m.halfedge(f);
  // A location at a corner gives that corner's field, exactly.
  const Solver::Face_location at_target{f, {{0.0, 1.0, 0.0}}};
  EXPECT_EQ(solver.distances_from_location(at_target), solver.distances_from(m.target(h)));
  const Solver::Face_location at_source{f, {{1.0, 0.0, 0.0}}};
  EXPECT_EQ(solver.distances_from_location(at_source), solver.distances_from(m.source(h)));

  // An interior point: compare with the exact distance from that point.
  const Solver::Face_location inside{f, {{0.2, 0.3, 0.5}}};
  const std::vector<double> heat = solver.distances_from_location(inside);
  const std::vector<double> exact = exact_distances(m, inside);
  const double err = mean_relative_error(heat, exact, 3.0 * mean_edge_length(m));
  std::cout << "[ figure ] surface-point source: heat mean relative error = " << 100.0 * err << " %"
            << std::endl;
  EXPECT_LT(err, 0.05);
  // The approximation itself, fed with exact corner fields, beats the plain bound
  // min_k (|p - c_k| + d(c_k, x)) and is close to exact.
  const Vertex c[3] = {m.source(h), m.target(h), m.target(m.next(h))};
  const Point p = CGAL::barycenter(m.point(c[0]), 0.2, m.point(c[1]), 0.3, m.point(c[2]), 0.5);
  std::vector<double> exact_corner[3];
  std::array<double, 3> e;
  for (int k = 0; k < 3; ++k) {
    exact_corner[k] = exact_distances(m, c[k]);
    e[k] = distance(p, m.point(c[k]));
  }
  std::vector<double> combined;
  SAC::internal::geodesics_combine_corner_fields({{0.2, 0.3, 0.5}}, e,
                                                 {{&exact_corner[0], &exact_corner[1], &exact_corner[2]}},
                                                 combined);
  std::vector<double> bound(heat.size(), 1e300);
  for (int k = 0; k < 3; ++k)
    for (std::size_t i = 0; i < bound.size(); ++i)
      bound[i] = std::min(bound[i], e[k] + exact_corner[k][i]);
  const double combined_err = mean_relative_error(combined, exact, 3.0 * mean_edge_length(m));
  const double bound_err = mean_relative_error(bound, exact, 3.0 * mean_edge_length(m));
  std::cout << "[ figure ] with exact corner fields: interpolation " << 100.0 * combined_err
            << " %, corner bound " << 100.0 * bound_err << " %" << std::endl;
  EXPECT_LT(combined_err, 0.5 * bound_err);
  EXPECT_LT(combined_err, 0.002);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(combined[c[k].idx()], e[k], 1e-9);
  // Corners of the face are at their exact Euclidean distance from p, up to the heat error.
  for (Vertex v : c)
    EXPECT_NEAR(heat[v.idx()], distance(p, m.point(v)), 0.1 * distance(p, m.point(v)) + 1e-12);
}

template <class S>
void check_bit_identical_for_any_thread_count()
{
  const Mesh m = symaxis_test::icosphere(4);
  std::vector<Vertex> sources;
  for (std::size_t i = 0; i < 48; ++i)
    sources.push_back(Vertex(static_cast<Mesh::size_type>((i * 53) % m.number_of_vertices())));
  std::vector<std::vector<double>> one, two;
  std::size_t factorisations_one = 0, factorisations_two = 0;
  {
    const S solver(m);
    tbb::task_arena arena(1);
    arena.execute([&] { one = solver.distances_from_many(sources); });
    factorisations_one = solver.number_of_factorisations();
  }
  {
    const S solver(m);
    tbb::task_arena arena(2);
    arena.execute([&] { two = solver.distances_from_many(sources); });
    factorisations_two = solver.number_of_factorisations();
  }
  std::cout << "[ figure ] factorisations: " << factorisations_one << " (1 thread), "
            << factorisations_two << " (2 threads)" << std::endl;
  EXPECT_EQ(factorisations_one, 1u);
  ASSERT_EQ(one.size(), sources.size());
  for (std::size_t k = 0; k < sources.size(); ++k) {
    EXPECT_EQ(one[k], two[k]) << "source " << k;
    EXPECT_EQ(one[k][sources[k].idx()], 0.0);
  }
  // The rows are the single-source fields, in the order of the sources.
  const S solver(m);
  EXPECT_EQ(one[5], solver.distances_from(sources[5]));
  EXPECT_NE(one[5], one[6]);
}

TEST(GeodesicSolver, ManySourcesAreBitIdenticalForAnyThreadCount)
{
  check_bit_identical_for_any_thread_count<Solver>();
}

TEST(GeodesicSolver, ManySourcesAreBitIdenticalForAnyThreadCountWithCgalInstances)
{
  check_bit_identical_for_any_thread_count<Cgal_solver>();
  // A query from another thread factors a second CGAL instance, with identical results.
  const Mesh m = symaxis_test::icosphere(3);
  const Cgal_solver solver(m);
  const std::vector<Vertex> sources = {Vertex(1), Vertex(2), Vertex(3)};
  const std::vector<std::vector<double>> here = solver.distances_from_many(sources);
  const std::size_t before = solver.number_of_factorisations();
  std::vector<double> there;
  std::thread other([&] { there = solver.distances_from(sources[0]); }); // runs in that thread
  other.join();
  EXPECT_EQ(solver.number_of_factorisations(), before + 1);
  EXPECT_EQ(here[0], there);
}

// The factored operators reproduce CGAL's Surface_mesh_geodesic_distances_3 to rounding.
template <class Mode>
double max_difference_to_cgal(const Mesh& m, const std::vector<Vertex>& sources)
{
  const SAC::Geodesic_distance_solver<Mesh, Mode> fast(m);
  const SAC::Geodesic_distance_solver<Mesh, Mode, CGAL::Default, SAC::Per_thread_cgal_solvers> reference(m);
  double worst = 0, scale = 0;
  for (Vertex s : sources) {
    const std::vector<double> a = fast.distances_from(s), b = reference.distances_from(s);
    for (std::size_t i = 0; i < a.size(); ++i) {
      worst = std::max(worst, std::abs(a[i] - b[i]));
      scale = std::max(scale, b[i]);
    }
  }
  const std::vector<double> a = fast.distances_from_vertices(sources);
  const std::vector<double> b = reference.distances_from_vertices(sources);
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst / scale;
}

TEST(GeodesicSolver, FactoredOperatorsEqualCgalClass)
{
  Mesh m = symaxis_test::icosphere(3);
  // Make the triangles uneven so that the intrinsic Delaunay flips do something.
  for (Vertex v : m.vertices()) {
    const Point& q = m.point(v);
    m.point(v) = Point(q.x() * 1.8, q.y() * (1.0 + 0.3 * q.x()), q.z() * 0.6);
  }
  const std::vector<Vertex> sources = {Vertex(0), Vertex(77), Vertex(400)};
  const double idt = max_difference_to_cgal<CGAL::Heat_method_3::Intrinsic_Delaunay>(m, sources);
  const double direct = max_difference_to_cgal<CGAL::Heat_method_3::Direct>(m, sources);
  std::cout << "[ figure ] factored vs CGAL class, max difference / max distance: " << idt
            << " (intrinsic Delaunay), " << direct << " (direct)" << std::endl;
  EXPECT_LT(idt, 1e-9);
  EXPECT_LT(direct, 1e-9);
  // The two modes differ on this mesh (otherwise the comparison above would not test both).
  const SAC::Geodesic_distance_solver<Mesh, CGAL::Heat_method_3::Direct> direct_solver(m);
  const Solver idt_solver(m);
  EXPECT_NE(direct_solver.distances_from(Vertex(0)), idt_solver.distances_from(Vertex(0)));
}

TEST(GeodesicSolver, FactoredOperatorsEqualCgalClassOnCamel)
{
  SYMAXIS_REQUIRE_DATA(path, "cgal/camel.off");
  const Mesh m = read_mesh(path);
  const double idt = max_difference_to_cgal<CGAL::Heat_method_3::Intrinsic_Delaunay>(m, {Vertex(1234)});
  std::cout << "[ figure ] camel: factored vs CGAL class, max difference / max distance: " << idt << std::endl;
  EXPECT_LT(idt, 1e-9);
}

TEST(GeodesicSolver, BlockedSolvesAreBitIdenticalToEigenSolve)
{
  const Mesh m = bumpy_sphere(3);
  check_blocked_solves_equal_eigen<CGAL::Heat_method_3::Intrinsic_Delaunay>(m, 13);
  check_blocked_solves_equal_eigen<CGAL::Heat_method_3::Direct>(m, 9);
}

TEST(GeodesicSolver, BlockedSolvesAreBitIdenticalToEigenSolveOnScape)
{
  SYMAXIS_REQUIRE_DATA(path, "klf11/SCAPE/Meshes/mesh000.off");
  Mesh m;
  SAC::read_input(path.string(), m);
  ASSERT_GT(m.number_of_vertices(), 12000u);
  check_blocked_solves_equal_eigen<CGAL::Heat_method_3::Intrinsic_Delaunay>(m, 11);
}

// Whatever the number of sources and of threads (hence the grouping into blocks), each row of
// distances_from_many_indices() is bit-identical to the single-source field.
TEST(GeodesicSolver, ManyIndicesRowsAreSingleFieldsForAnyBlocking)
{
  const Mesh m = bumpy_sphere(3);
  const Solver solver(m);
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < 19; ++i)
    all.push_back((i * 31 + 5) % m.number_of_vertices());
  std::vector<std::vector<double>> single;
  for (std::size_t s : all)
    single.push_back(solver.distances_from_index(s));
  for (int threads : {1, 2, 3})
    for (std::size_t count : {std::size_t(1), std::size_t(2), std::size_t(3), std::size_t(9), std::size_t(17),
                              std::size_t(19)}) {
      const std::vector<std::size_t> sources(all.begin(), all.begin() + count);
      std::vector<std::vector<double>> rows;
      tbb::task_arena arena(threads);
      arena.execute([&] { rows = solver.distances_from_many_indices(sources); });
      ASSERT_EQ(rows.size(), count);
      for (std::size_t k = 0; k < count; ++k)
        EXPECT_TRUE(bit_identical(rows[k], single[k])) << threads << " threads, " << count << " sources, row " << k;
    }
  EXPECT_TRUE(solver.distances_from_many_indices({}).empty());
}

TEST(GeodesicSolver, ScalingAndVertexPointMap)
{
  Mesh m = symaxis_test::icosphere(3);
  auto scaled = m.add_property_map<Vertex, Point>("v:scaled").first;
  for (Vertex v : m.vertices())
    scaled[v] = CGAL::ORIGIN + 3.0 * (m.point(v) - CGAL::ORIGIN);
  std::vector<double> d1(m.number_of_vertices()), d3(m.number_of_vertices());
  SAC::geodesic_distances_from_vertex(m, Vertex(2), CGAL::make_property_map(d1));
  SAC::geodesic_distances_from_vertex(m, Vertex(2), CGAL::make_property_map(d3),
                                      CGAL::parameters::vertex_point_map(scaled));
  double worst = 0;
  for (std::size_t i = 0; i < d1.size(); ++i)
    worst = std::max(worst, std::abs(d3[i] - 3.0 * d1[i]));
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(*std::max_element(d3.begin(), d3.end()), 9.0);
}

TEST(GeodesicSolver, PolyhedronGivesTheSameFields)
{
  typedef CGAL::Polyhedron_3<Kernel> Polyhedron;
  std::vector<Point> p;
  std::vector<symaxis_test::Triangle> t;
  symaxis_test::icosphere_soup(3, 1.0, Vector(0, 0, 0), p, t);
  Polyhedron poly;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(p, t, poly);
  const Mesh m = symaxis_test::mesh_from_soup(p, t);
  SAC::Geodesic_distance_solver<Polyhedron> poly_solver(poly);
  const Solver mesh_solver(m);
  ASSERT_EQ(poly_solver.number_of_vertices(), p.size());
  // Same geometry: the field from the vertex at the same point must agree.
  std::size_t poly_source = 0;
  while (!(poly_solver.vertex(poly_source)->point() == p[0]))
    ++poly_source;
  const std::vector<double> dp = poly_solver.distances_from(poly_solver.vertex(poly_source));
  const std::vector<double> dm = mesh_solver.distances_from(Vertex(0));
  for (std::size_t i = 0; i < dp.size(); ++i) {
    const Point& q = poly_solver.vertex(i)->point();
    const std::size_t j = std::find(p.begin(), p.end(), q) - p.begin();
    ASSERT_LT(j, p.size());
    EXPECT_NEAR(dp[i], dm[j], 1e-9);
  }
  // And the features run on it.
  std::vector<Polyhedron::Vertex_handle> samples;
  SAC::farthest_point_samples(poly, std::back_inserter(samples), SAC::parameters::number_of_samples(16));
  EXPECT_EQ(samples.size(), 16u);
  EXPECT_EQ(std::set<Polyhedron::Vertex_handle>(samples.begin(), samples.end()).size(), 16u);
}

TEST(FarthestPointSampling, DistinctFromStartWithDecreasingCoveringRadius)
{
  const Mesh m = symaxis_test::icosphere(4);
  const Solver solver(m);
  const Vertex start(42);
  const SAC::Geodesic_samples s = SAC::compute_farthest_point_samples(
    solver, SAC::parameters::number_of_samples(64, SAC::parameters::first_sample(start)));
  ASSERT_EQ(s.samples.size(), 64u);
  EXPECT_EQ(s.samples.front(), start.idx());
  EXPECT_EQ(std::set<std::size_t>(s.samples.begin(), s.samples.end()).size(), s.samples.size());
  ASSERT_EQ(s.covering_radii.size(), s.samples.size());
  for (std::size_t k = 1; k < s.covering_radii.size(); ++k)
    EXPECT_LE(s.covering_radii[k], s.covering_radii[k - 1]);
  // Two samples of a sphere are antipodal: the first radius is ~pi, and 64 samples cover it
  // within ~ the radius of a cap of area 4pi/64 (~0.25), far below.
  EXPECT_GT(s.covering_radii.front(), 3.0);
  EXPECT_LT(s.covering_radii.back(), 0.5);
  // Each sample k+1 is the vertex that realises the covering radius of samples 0..k.
  for (std::size_t k = 0; k + 1 < s.samples.size(); ++k) {
    double nearest = 1e300;
    for (std::size_t j = 0; j <= k; ++j)
      nearest = std::min(nearest, s.distances[j][s.samples[k + 1]]);
    EXPECT_DOUBLE_EQ(nearest, s.covering_radii[k]);
  }
  // Voronoi areas partition the area; on a sphere they are all about 4pi/64.
  const double sum = std::accumulate(s.voronoi_areas.begin(), s.voronoi_areas.end(), 0.0);
  EXPECT_NEAR(sum, solver.total_area(), 1e-9 * sum);
  for (double a : s.voronoi_areas) {
    EXPECT_GT(a, 0.4 * sum / 64.0);
    EXPECT_LT(a, 2.0 * sum / 64.0);
  }
  for (std::size_t j = 0; j < s.samples.size(); ++j)
    EXPECT_EQ(s.nearest_sample[s.samples[j]], j);
  // Deterministic.
  const SAC::Geodesic_samples again = SAC::compute_farthest_point_samples(
    solver, SAC::parameters::number_of_samples(64, SAC::parameters::first_sample(start)));
  EXPECT_EQ(again.samples, s.samples);
  // Default start: vertex 0.
  const SAC::Geodesic_samples deflt =
    SAC::compute_farthest_point_samples(solver, SAC::parameters::number_of_samples(3));
  EXPECT_EQ(deflt.samples.front(), 0u);
}

// The former sequential farthest-point sampling: one single-source solve per sample.
SAC::Geodesic_samples sequential_farthest_point_samples(const Solver& solver, std::size_t count, std::size_t next)
{
  const std::size_t n = solver.number_of_vertices();
  SAC::Geodesic_samples result;
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  std::vector<char> chosen(n, 0);
  result.nearest_sample.assign(n, 0);
  while (result.samples.size() < count) {
    const std::size_t j = result.samples.size();
    result.samples.push_back(next);
    chosen[next] = 1;
    result.distances.push_back(solver.distances_from_index(next));
    const std::vector<double>& d = result.distances.back();
    double radius = 0.0;
    std::size_t farthest = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (d[i] < nearest[i]) {
        nearest[i] = d[i];
        result.nearest_sample[i] = j;
      }
      if (chosen[i])
        nearest[i] = 0.0;
      if (nearest[i] > radius)
        radius = nearest[i];
      if (!chosen[i] && (farthest == n || nearest[i] > nearest[farthest]))
        farthest = i;
    }
    for (std::size_t k = 0; k <= j; ++k)
      result.nearest_sample[result.samples[k]] = k;
    result.covering_radii.push_back(radius);
    if (farthest == n)
      break;
    next = farthest;
  }
  result.voronoi_areas.assign(result.samples.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i)
    result.voronoi_areas[result.nearest_sample[i]] += solver.vertex_areas()[i];
  return result;
}

// The speculative sampling returns exactly the sequential one, on 1 and 2 threads.
void check_speculative_sampling_is_sequential(const Mesh& m, std::size_t count, std::size_t first)
{
  const Solver solver(m);
  const SAC::Geodesic_samples expected = sequential_farthest_point_samples(solver, count, first);
  for (int threads : {1, 2}) {
    SAC::Geodesic_samples s;
    tbb::task_arena arena(threads);
    arena.execute([&] {
      s = SAC::compute_farthest_point_samples(
        solver, SAC::parameters::number_of_samples(count, SAC::parameters::first_sample(solver.vertex(first))));
    });
    ASSERT_EQ(s.samples, expected.samples);
    EXPECT_EQ(s.covering_radii, expected.covering_radii);
    EXPECT_EQ(s.nearest_sample, expected.nearest_sample);
    EXPECT_EQ(s.voronoi_areas, expected.voronoi_areas);
    ASSERT_EQ(s.distances.size(), expected.distances.size());
    for (std::size_t j = 0; j < s.distances.size(); ++j)
      EXPECT_TRUE(bit_identical(s.distances[j], expected.distances[j])) << "sample " << j;
    EXPECT_GE(s.number_of_solved_fields, s.samples.size());
    EXPECT_LE(s.number_of_predicted_samples, s.samples.size() - 1);
    std::cout << "[ figure ] " << m.number_of_vertices() << " vertices, " << s.samples.size()
              << " samples, " << threads << " thread(s): " << s.number_of_predicted_samples
              << " predicted (hit rate " << 100.0 * double(s.number_of_predicted_samples) / double(s.samples.size())
              << " %), " << s.number_of_solved_fields << " fields solved" << std::endl;
  }
}

TEST(FarthestPointSampling, SpeculativeEqualsSequential)
{
  check_speculative_sampling_is_sequential(bumpy_sphere(4), 96, 42);
  const symaxis_test::Four_legged_shape legs = symaxis_test::four_legged_shape(4);
  check_speculative_sampling_is_sequential(legs.mesh, 128, 0);
  // Fewer vertices than samples: every vertex is chosen, the speculation runs out of candidates.
  const Mesh small = symaxis_test::icosphere(1);
  const Solver solver(small);
  const SAC::Geodesic_samples all = SAC::compute_farthest_point_samples(solver);
  EXPECT_EQ(all.samples.size(), small.number_of_vertices());
  EXPECT_EQ(all.samples, sequential_farthest_point_samples(solver, 256, 0).samples);
}

TEST(FarthestPointSampling, SpeculativeEqualsSequentialOnScape)
{
  SYMAXIS_REQUIRE_DATA(path, "klf11/SCAPE/Meshes/mesh000.off");
  Mesh m;
  SAC::read_input(path.string(), m);
  check_speculative_sampling_is_sequential(m, 256, 0);
}

TEST(Agd, ConstantOnSphereAndScaleInvariant)
{
  Mesh m = symaxis_test::icosphere(4);
  const Solver solver(m);
  const SAC::Geodesic_features f = SAC::compute_geodesic_features(solver, SAC::parameters::number_of_samples(64));
  // On a unit sphere the mean geodesic distance is pi/2, i.e. (pi/2)/sqrt(4 pi) in sqrt(area).
  const double expected = (std::acos(-1.0) / 2.0) / std::sqrt(4.0 * std::acos(-1.0));
  for (double a : f.agd)
    EXPECT_NEAR(a, expected, 0.03 * expected);

  // Scaling the mesh by 5 leaves the AGD unchanged (on an asymmetric bumpy sphere, so that the
  // farthest-point choices have no near-ties).
  for (Vertex v : m.vertices()) {
    const Point& q = m.point(v);
    const double r = 1.0 + 0.15 * std::sin(3.0 * q.x() + 1.0) * std::cos(2.0 * q.y() - 0.5) + 0.05 * q.z();
    m.point(v) = CGAL::ORIGIN + r * (q - CGAL::ORIGIN);
  }
  auto scaled = m.add_property_map<Vertex, Point>("v:scaled").first;
  for (Vertex v : m.vertices())
    scaled[v] = CGAL::ORIGIN + 5.0 * (m.point(v) - CGAL::ORIGIN);
  std::vector<double> agd1(m.number_of_vertices()), agd5(m.number_of_vertices());
  const Vertex low1 = SAC::average_geodesic_distance(m, CGAL::make_property_map(agd1),
                                                     SAC::parameters::number_of_samples(32));
  const Vertex low5 = SAC::average_geodesic_distance(
    m, CGAL::make_property_map(agd5), SAC::parameters::number_of_samples(32).vertex_point_map(scaled));
  for (std::size_t i = 0; i < agd1.size(); ++i)
    EXPECT_NEAR(agd5[i], agd1[i], 1e-7 * agd1[i]);
  EXPECT_EQ(low1, low5);
  EXPECT_EQ(low1.idx(), SAC::agd_minimum(agd1));
  EXPECT_LT(*std::min_element(agd1.begin(), agd1.end()), 0.97 * *std::max_element(agd1.begin(), agd1.end()));
}

TEST(Agd, FourLeggedShapeIsAValidClosedGenusZeroManifold)
{
  const symaxis_test::Four_legged_shape s = symaxis_test::four_legged_shape(4);
  const Mesh& m = s.mesh;
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  const long chi = long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces());
  EXPECT_EQ(chi, 2);
  EXPECT_FALSE(CGAL::Polygon_mesh_processing::does_self_intersect(m));
  for (int k = 0; k < 4; ++k)
    EXPECT_GT(std::sqrt((s.leg_tips[k] - CGAL::ORIGIN).squared_length()), 1.5);
}

TEST(Agd, MaximaOfFourLeggedShapeAreAtTheLegTips)
{
  const symaxis_test::Four_legged_shape s = symaxis_test::four_legged_shape(4);
  const Mesh& m = s.mesh;
  const Solver solver(m);
  const SAC::Geodesic_features f =
    SAC::compute_geodesic_features(solver, SAC::parameters::number_of_samples(128));
  const double scale = std::sqrt(solver.total_area());
  ASSERT_GE(f.features.size(), 4u);
  EXPECT_LE(f.features.size(), 10u);
  for (std::size_t k = 1; k < f.features.size(); ++k)
    EXPECT_GE(f.agd[f.features[k - 1]], f.agd[f.features[k]]);
  std::set<int> legs;
  for (std::size_t k = 0; k < 4; ++k) {
    const Point& q = m.point(Vertex(static_cast<Mesh::size_type>(f.features[k])));
    int best = 0;
    for (int l = 1; l < 4; ++l)
      if (distance(q, s.leg_tips[l]) < distance(q, s.leg_tips[best]))
        best = l;
    std::cout << "[ figure ] feature " << k << ": AGD " << f.agd[f.features[k]] << ", "
              << distance(q, s.leg_tips[best]) / scale << " sqrt(area) from leg tip " << best << std::endl;
    EXPECT_LT(distance(q, s.leg_tips[best]), 0.05 * scale);
    legs.insert(best);
  }
  EXPECT_EQ(legs.size(), 4u);
  // The minimum of the AGD is on the body, far from every leg tip, and above the legs.
  const Point& low = m.point(Vertex(static_cast<Mesh::size_type>(f.minimum)));
  for (int l = 0; l < 4; ++l)
    EXPECT_GT(distance(low, s.leg_tips[l]), 0.3 * scale);
  EXPECT_LT(f.agd[f.minimum], 0.8 * f.agd[f.features[3]]);

  // The one-shot function agrees with the class.
  std::vector<Vertex> one_shot;
  SAC::agd_feature_points(m, std::back_inserter(one_shot), SAC::parameters::number_of_samples(128));
  ASSERT_EQ(one_shot.size(), f.features.size());
  for (std::size_t k = 0; k < one_shot.size(); ++k)
    EXPECT_EQ(one_shot[k].idx(), f.features[k]);
  // A radius so large that one point dominates everything leaves a single feature.
  const std::vector<std::size_t> single =
    SAC::compute_agd_feature_points(solver, f.agd, SAC::parameters::feature_radius(100.0));
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single[0], std::size_t(std::max_element(f.agd.begin(), f.agd.end()) - f.agd.begin()));
}
