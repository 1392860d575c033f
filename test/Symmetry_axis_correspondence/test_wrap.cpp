// Genus-zero wrap: wrap_genus_zero(), its internals, the Work_mesh wrap modes, and the wrap of the
// soups of the shared data folder.
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/extract_symmetry_axes.h>
#include <CGAL/wrap_genus_zero.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <set>

namespace {

namespace SAC = CGAL::Symmetry_axis_correspondence;
namespace PMP = CGAL::Polygon_mesh_processing;
using namespace symaxis_test;

// an axis-aligned box, 12 outward triangles, appended to the soup
void box_soup(double x0, double y0, double z0, double x1, double y1, double z1,
              std::vector<Point>& points, std::vector<Triangle>& triangles)
{
  const std::size_t o = points.size();
  for (int k = 0; k < 8; ++k)
    points.emplace_back((k & 1) ? x1 : x0, (k & 2) ? y1 : y0, (k & 4) ? z1 : z0);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    triangles.push_back({o + q[0], o + q[1], o + q[2]});
    triangles.push_back({o + q[0], o + q[2], o + q[3]});
  }
}

// a chair of overlapping boxes, mirror-symmetric about x = 0: seat, back, four legs and two side
// stretchers (each side's legs and stretcher close a loop, so the soup has handles)
void chair_soup(std::vector<Point>& p, std::vector<Triangle>& t)
{
  box_soup(-0.5, -0.5, 0.45, 0.5, 0.5, 0.55, p, t);  // seat
  box_soup(-0.5, 0.4, 0.5, 0.5, 0.5, 1.2, p, t);     // back
  for (double x : {-0.42, 0.42})
    for (double y : {-0.42, 0.42})
      box_soup(x - 0.04, y - 0.04, 0.0, x + 0.04, y + 0.04, 0.47, p, t); // legs
  for (double x : {-0.42, 0.42})
    box_soup(x - 0.03, -0.42, 0.15, x + 0.03, 0.42, 0.21, p, t); // stretchers
}

double diagonal_of(const Mesh& m)
{
  const CGAL::Bbox_3 b = PMP::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// the wrap is closed, connected, manifold, genus zero, and does not intersect itself
void expect_valid_wrap(const Mesh& wrap, const std::string& what)
{
  const SAC::Mesh_classification c = SAC::classify_mesh(wrap);
  EXPECT_TRUE(c.is_closed()) << what;
  EXPECT_TRUE(c.is_connected()) << what << ": " << c.number_of_components << " components";
  EXPECT_TRUE(c.is_manifold()) << what;
  EXPECT_EQ(c.euler_characteristic, 2) << what;
  EXPECT_EQ(c.genus, 0) << what;
  EXPECT_FALSE(PMP::does_self_intersect(wrap)) << what;
}

void print_report(const std::string& name, const SAC::Wrap_report& r)
{
  std::printf("[wrap] %-16s %-11s %6zu vertices  V-E+F %ld  genus %d  fit %.3f%% of the diagonal "
              "(%.3f%% outside the %.2f%% enclosed samples)  %.2f s\n",
              name.c_str(), SAC::to_string(r.method), r.number_of_vertices, r.euler_characteristic,
              r.genus, 100.0 * r.relative_distance(),
              100.0 * r.visible_distance / r.bounding_box_diagonal, 100.0 * r.enclosed_fraction,
              r.seconds);
  for (const auto& t : r.timings)
    std::printf("[wrap] %-16s   %-32s %.2f s\n", name.c_str(), t.first.c_str(), t.second);
  for (const auto& c : r.candidates)
    std::printf("[wrap] %-16s   candidate %-11s %6zu vertices  V-E+F %ld  genus %d  %s  fit %.3f%%  %.2f s\n",
                name.c_str(), SAC::to_string(c.method), c.number_of_vertices,
                c.euler_characteristic, c.genus, c.valid ? "valid  " : "invalid",
                100.0 * c.distance / r.bounding_box_diagonal, c.seconds);
  std::fflush(stdout);
}

TEST(Wrap, ChairOfOverlappingBoxes)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  chair_soup(p, t);
  Mesh wrap;
  const SAC::Wrap_report r =
    SAC::wrap_genus_zero(p, t, wrap, SAC::parameters::number_of_work_vertices(std::size_t(4000)));
  print_report("box chair", r);
  expect_valid_wrap(wrap, "box chair");
  EXPECT_EQ(r.genus, 0);
  // the boxes overlap: their parts inside other boxes are sealed, out of reach of any wrap
  EXPECT_GT(r.enclosed_fraction, 0.0);
  EXPECT_LT(r.visible_distance, 0.02 * r.bounding_box_diagonal);
  // both constructions were measured; CGAL's alpha wrap must bridge the stretcher loops to
  // reach genus zero, the shrink-wrap follows legs and stretchers
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.method, SAC::Wrap_method::shrink_wrap);
  for (const auto& c : r.candidates)
    if (c.valid)
      EXPECT_GE(c.distance, r.distance);
  EXPECT_NEAR(double(r.number_of_vertices), 4000.0, 2000.0);
}

TEST(Wrap, TorusGetsAMembrane)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  torus_soup(48, 24, 2.0, 0.5, p, t);
  Mesh wrap;
  const SAC::Wrap_report r = SAC::wrap_genus_zero(
    p, t, wrap,
    SAC::parameters::wrap_method(SAC::Wrap_method::shrink_wrap,
                                 SAC::parameters::number_of_work_vertices(std::size_t(3000))));
  print_report("torus", r);
  expect_valid_wrap(wrap, "torus");
  EXPECT_EQ(r.method, SAC::Wrap_method::shrink_wrap);
  EXPECT_LT(r.relative_distance(), 0.02);
}

TEST(Wrap, SphereWithHoles)
{
  Mesh sphere = icosphere(4);
  // remove two large caps and a band of faces: open, about a third of the area gone
  std::vector<Mesh::Face_index> gone;
  for (auto f : sphere.faces()) {
    const Point c = CGAL::centroid(sphere.point(sphere.target(sphere.halfedge(f))),
                                   sphere.point(sphere.target(sphere.next(sphere.halfedge(f)))),
                                   sphere.point(sphere.source(sphere.halfedge(f))));
    if (c.z() > 0.7 || c.z() < -0.8 || std::abs(c.x()) < 0.05)
      gone.push_back(f);
  }
  for (auto f : gone)
    CGAL::Euler::remove_face(sphere.halfedge(f), sphere);
  sphere.collect_garbage();
  const SAC::Mesh_classification before = SAC::classify_mesh(sphere);
  ASSERT_FALSE(before.is_closed());
  Mesh wrap;
  const SAC::Wrap_report r = SAC::wrap_genus_zero(sphere, wrap);
  print_report("holed sphere", r);
  expect_valid_wrap(wrap, "holed sphere");
  EXPECT_LT(r.relative_distance(), 0.02);
}

TEST(Wrap, DeterministicWhateverTheThreadCount)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  chair_soup(p, t);
  const auto np = SAC::parameters::wrap_method(
    SAC::Wrap_method::shrink_wrap, SAC::parameters::wrap_resolution(64,
      SAC::parameters::number_of_work_vertices(std::size_t(2000))));
  Mesh a, b;
  SAC::wrap_genus_zero(p, t, a, np);
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    SAC::wrap_genus_zero(p, t, b, np);
  }
  ASSERT_EQ(num_vertices(a), num_vertices(b));
  ASSERT_EQ(num_faces(a), num_faces(b));
  for (auto v : a.vertices())
    ASSERT_EQ(a.point(v), b.point(v)) << "vertex " << v.idx();
}

TEST(Wrap, RejectsInputWithoutArea)
{
  std::vector<Point> p = {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0)};
  std::vector<Triangle> t = {{0, 1, 2}};
  Mesh wrap;
  EXPECT_THROW(SAC::wrap_genus_zero(p, t, wrap), SAC::Input_error);
}

// The internals the wrap's speed rests on give what the slower, plainer computations give.
TEST(WrapInternals, BvhFindsTheClosestTriangle)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  torus_soup(24, 12, 2.0, 0.5, p, t);
  icosphere_soup(2, 0.7, Vector(1.5, 0.0, 0.3), p, t); // overlapping the torus
  std::vector<double> coords;
  std::vector<Kernel::Triangle_3> tris;
  for (const Triangle& f : t) {
    tris.emplace_back(p[f[0]], p[f[1]], p[f[2]]);
    for (std::size_t i : f)
      coords.insert(coords.end(), {p[i].x(), p[i].y(), p[i].z()});
  }
  SAC::internal::Triangle_bvh bvh;
  bvh.build(coords);
  CGAL::Random rng(7);
  for (int k = 0; k < 2000; ++k) {
    const double x[3] = {rng.get_double(-3.5, 3.5), rng.get_double(-3.5, 3.5), rng.get_double(-1.5, 1.5)};
    const Point px(x[0], x[1], x[2]);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& tr : tris)
      best = std::min(best, CGAL::squared_distance(px, tr));
    // with and without a start triangle
    const std::size_t hint = k % 2 == 0 ? SAC::internal::Triangle_bvh::none : std::size_t(k) % tris.size();
    double sq, q[3];
    const std::size_t found = bvh.closest(x, sq, q, hint);
    ASSERT_LT(found, tris.size());
    EXPECT_NEAR(sq, best, 1e-12 * (1.0 + best)) << "query " << k;
    const Point pq(q[0], q[1], q[2]);
    EXPECT_NEAR(CGAL::squared_distance(px, pq), sq, 1e-12 * (1.0 + sq)) << "query " << k;
    EXPECT_LT(CGAL::squared_distance(pq, tris[found]), 1e-20) << "query " << k;
  }
}

TEST(WrapInternals, FitEqualsTheDistanceOfEverySample)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  chair_soup(p, t);
  SAC::internal::Wrap_input<Kernel> in;
  in.points = p;
  for (const Triangle& f : t)
    in.faces.push_back({f[0], f[1], f[2]});
  in.build();
  const SAC::internal::Surface_samples<Kernel> samples = SAC::internal::surface_samples(in, 20000);
  std::vector<char> visible(samples.points.size());
  for (std::size_t i = 0; i < visible.size(); ++i)
    visible[i] = (i % 3 != 0) ? 1 : 0;
  // a sphere around the chair, and the chair's shrink-wrap
  Mesh sphere = icosphere(3, 0.9);
  for (auto v : sphere.vertices())
    sphere.point(v) = sphere.point(v) + Vector(0.0, 0.0, 0.6);
  Mesh wrap;
  SAC::wrap_genus_zero(p, t, wrap,
                       SAC::parameters::wrap_method(SAC::Wrap_method::shrink_wrap,
                         SAC::parameters::wrap_resolution(48,
                           SAC::parameters::number_of_work_vertices(std::size_t(2000)))));
  for (const Mesh* m : {&sphere, &wrap}) {
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
    Tree tree(faces(*m).first, faces(*m).second, *m);
    tree.accelerate_distance_queries();
    double all = 0, vis = 0;
    for (std::size_t i = 0; i < samples.points.size(); ++i) {
      const double d = std::sqrt(tree.squared_distance(samples.points[i]));
      all = std::max(all, d);
      if (visible[i])
        vis = std::max(vis, d);
    }
    const std::pair<double, double> fit = SAC::internal::sample_fit(in, samples, visible, *m);
    EXPECT_NEAR(fit.first, all, 1e-12 * in.diagonal);
    EXPECT_NEAR(fit.second, vis, 1e-12 * in.diagonal);
    EXPECT_GT(fit.first, 0.0);
  }
}

TEST(WrapInternals, SelfIntersectionsAroundMovedVertices)
{
  const Mesh clean = icosphere(3);
  using Face_pair = std::pair<Mesh::Face_index, Mesh::Face_index>;
  auto as_set = [](const std::vector<Face_pair>& pairs) {
    std::set<Face_pair> s;
    for (const auto& fp : pairs)
      s.insert(std::minmax(fp.first, fp.second));
    return s;
  };
  // a few vertices pushed through the sphere, then most of them
  for (std::size_t stride : {97u, 3u}) {
    Mesh m = clean;
    std::vector<char> moved(num_vertices(m), 0);
    for (auto v : m.vertices())
      if (v.idx() % stride == 0) {
        moved[v.idx()] = 1;
        const Point& q = m.point(v);
        m.point(v) = Point(-0.3 * q.x(), -0.3 * q.y(), -0.3 * q.z());
      }
    std::vector<Face_pair> all, around;
    PMP::self_intersections(faces(m), m, std::back_inserter(all));
    SAC::internal::self_intersections_around(m, moved, std::back_inserter(around));
    ASSERT_FALSE(all.empty());
    EXPECT_EQ(as_set(around), as_set(all)) << "stride " << stride;
  }
}

TEST(Wrap, SettingsOverloadMatchesNamedParameters)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  chair_soup(p, t);
  Mesh a, b;
  const SAC::Wrap_report ra = SAC::wrap_genus_zero(
    p, t, a,
    SAC::parameters::wrap_method(SAC::Wrap_method::shrink_wrap,
      SAC::parameters::wrap_resolution(48, SAC::parameters::number_of_work_vertices(std::size_t(2000)))));
  SAC::Wrap_settings s;
  EXPECT_EQ(s.wrap_method, SAC::Wrap_method::best);
  EXPECT_EQ(s.wrap_resolution, 96);
  EXPECT_EQ(s.number_of_work_vertices, std::size_t(10000));
  s.wrap_method = SAC::Wrap_method::shrink_wrap;
  s.wrap_resolution = 48;
  s.number_of_work_vertices = 2000;
  const SAC::Wrap_report rb = SAC::wrap_genus_zero(p, t, b, s);
  EXPECT_EQ(ra.distance, rb.distance);
  EXPECT_EQ(ra.enclosed_fraction, rb.enclosed_fraction);
  ASSERT_EQ(num_vertices(a), num_vertices(b));
  ASSERT_EQ(num_faces(a), num_faces(b));
  for (auto v : a.vertices())
    ASSERT_EQ(a.point(v), b.point(v)) << "vertex " << v.idx();
}

TEST(WrapInternals, RemeshToVertexCount)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const Mesh sphere = icosphere(3); // 642 vertices
  SAC::internal::Vertex_count_search search;
  search.target = 2000;
  search.area = PMP::area(sphere);
  search.number_of_iterations = 3;
  // one pass: the estimated edge length, scaled
  search.length_factor = 0.7;
  Mesh one;
  const double l1 = SAC::internal::remesh_to_vertex_count(sphere, search, one);
  EXPECT_EQ(l1, 0.7 * (1.08 * std::sqrt(2.0 * search.area / (std::sqrt(3.0) * 2000.0))));
  EXPECT_EQ(num_vertices(one), std::size_t(std::distance(one.vertices().begin(), one.vertices().end())));
  // the search: within 5% of the target, or the closest of 5 passes
  search.length_factor = 1.0;
  search.number_of_passes = 5;
  search.tolerance = 0.05;
  Mesh m;
  const double l = SAC::internal::remesh_to_vertex_count(sphere, search, m);
  EXPECT_GT(l, 0.0);
  EXPECT_NEAR(double(num_vertices(m)) / 2000.0, 1.0, 0.1) << num_vertices(m) << " vertices";
  EXPECT_TRUE(SAC::classify_mesh(m).is_closed_genus_zero_manifold());
  EXPECT_EQ(m.number_of_removed_vertices(), 0u);
}

TEST(WrapInternals, SmoothingOnlyMovesTheFlaggedVertices)
{
  Mesh m = icosphere(2);
  for (auto v : m.vertices()) // a bumpy sphere, so that smoothing moves every vertex
    m.point(v) = CGAL::ORIGIN + (1.0 + 0.1 * double(v.idx() % 3)) * (m.point(v) - CGAL::ORIGIN);
  const Mesh before = m;
  std::vector<char> flag(num_vertices(m), 0);
  for (auto v : m.vertices())
    flag[v.idx()] = v.idx() % 2 == 0 ? 1 : 0;
  SAC::internal::laplacian_smooth(m, 3, 0.5, &flag);
  std::size_t moved = 0;
  for (auto v : m.vertices()) {
    if (!flag[v.idx()])
      EXPECT_EQ(m.point(v), before.point(v)) << "vertex " << v.idx();
    else
      moved += m.point(v) != before.point(v) ? 1 : 0;
  }
  EXPECT_GT(moved, 0u);
}

TEST(WrapInternals, OutsideReachabilityOfAClosedBox)
{
  // a box with a smaller closed box inside: the outside reaches none of the inner box's voxels
  std::vector<Point> p;
  std::vector<Triangle> t;
  box_soup(-1, -1, -1, 1, 1, 1, p, t);
  box_soup(-0.4, -0.4, -0.4, 0.4, 0.4, 0.4, p, t);
  auto in = SAC::internal::wrap_input_from_soup<Kernel>(p, t);
  in.build();
  SAC::internal::Voxel_grid grid;
  ASSERT_TRUE(SAC::internal::voxel_distance_field(in, 32, grid));
  EXPECT_EQ(grid.distance.size(), grid.size());
  const SAC::internal::Reachability reach = SAC::internal::outside_reachability(grid);
  ASSERT_EQ(reach.reached.size(), grid.size());
  EXPECT_TRUE(reach.sees_outside(Point(1, 0.3, 0.2), in.tree));
  EXPECT_FALSE(reach.sees_outside(Point(0.4, 0.1, 0.2), in.tree));
  EXPECT_EQ(reach.reached[grid.index(grid.n[0] / 2, grid.n[1] / 2, grid.n[2] / 2)], 0);
  EXPECT_EQ(reach.reached[grid.index(0, 0, 0)], 1);
}

TEST(WrapWorkMesh, Modes)
{
  // a closed genus-zero sphere: automatic keeps the old behaviour, always wraps it
  const Mesh sphere = icosphere(3);
  const SAC::Work_mesh<Mesh> kept(sphere, SAC::parameters::number_of_work_vertices(num_vertices(sphere)));
  EXPECT_FALSE(kept.is_wrapped());
  EXPECT_FALSE(kept.is_remeshed());
  const SAC::Work_mesh<Mesh> wrapped(
    sphere, SAC::parameters::wrap_mode(SAC::Wrap_mode::always,
                                       SAC::parameters::number_of_work_vertices(std::size_t(1500))));
  EXPECT_TRUE(wrapped.is_wrapped());
  expect_valid_wrap(wrapped.mesh(), "wrapped sphere");
  EXPECT_LT(wrapped.deviation(), 0.02 * diagonal_of(sphere));

  // a torus: never refuses it, automatic wraps it and locates every input vertex on the wrap
  std::vector<Point> p;
  std::vector<Triangle> t;
  torus_soup(48, 24, 2.0, 0.5, p, t);
  const Mesh torus = mesh_from_soup(p, t);
  EXPECT_THROW(SAC::Work_mesh<Mesh>(torus, SAC::parameters::wrap_mode(SAC::Wrap_mode::never)),
               SAC::Input_error);
  const SAC::Work_mesh<Mesh> w(torus, SAC::parameters::number_of_work_vertices(std::size_t(3000)));
  ASSERT_TRUE(w.is_wrapped());
  EXPECT_EQ(w.genus(), 0);
  expect_valid_wrap(w.mesh(), "wrapped torus");
  const double diag = diagonal_of(torus);
  double worst = 0;
  for (auto v : torus.vertices()) {
    const Point q = w.point_on_work_mesh(w.input_vertex_location(v.idx()));
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(q, torus.point(v))));
  }
  EXPECT_LT(worst, 0.02 * diag);
  EXPECT_NEAR(worst, w.deviation(), 1e-12);
  // work vertices located on the input: within the wrap's fit except across the membrane
  std::size_t close = 0;
  for (auto v : w.mesh().vertices()) {
    const Point q = w.point_on_input_mesh(w.work_vertex_location(v.idx()));
    if (std::sqrt(CGAL::squared_distance(q, w.mesh().point(v))) < 0.02 * diag)
      ++close;
  }
  EXPECT_GT(double(close), 0.7 * double(num_vertices(w.mesh())));
}

TEST(WrapWorkMesh, SymmetricBoxChairGetsItsPlaneAndAnAxis)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  chair_soup(p, t);
  const Mesh chair = mesh_from_soup(p, t);
  const SAC::Work_mesh<Mesh> w(chair, SAC::parameters::number_of_work_vertices(std::size_t(5000)));
  ASSERT_TRUE(w.is_wrapped());
  std::vector<SAC::Symmetry_axis<Point>> axes;
  SAC::extract_symmetry_axes(w, std::back_inserter(axes));
  ASSERT_FALSE(axes.empty()) << "no symmetry found on the wrapped box chair";
  auto ext = std::find_if(axes.begin(), axes.end(), [](const SAC::Symmetry_axis<Point>& a) {
    return a.kind == SAC::Symmetry_kind::extrinsic && a.plane.has_value();
  });
  ASSERT_NE(ext, axes.end()) << "no symmetry plane found on the wrapped box chair";
  const auto& n = ext->plane->normal;
  EXPECT_GT(std::abs(n[0]), 0.999) << "plane normal " << n[0] << " " << n[1] << " " << n[2];
  EXPECT_LT(std::abs(ext->plane->offset), 0.01) << "plane offset " << ext->plane->offset;
  EXPECT_GT(ext->loop.size(), 10u);
  // reported on the input's own vertices: the mirror of each box corner is a box corner
  ASSERT_EQ(ext->input_map.size(), num_vertices(chair));
  std::size_t mirrored = 0;
  for (auto v : chair.vertices()) {
    const Point& a = chair.point(v);
    const Point& b = chair.point(Mesh::Vertex_index(Mesh::size_type(ext->input_map[v.idx()])));
    if (std::abs(a.x() + b.x()) < 1e-6 && std::abs(a.y() - b.y()) < 1e-6 && std::abs(a.z() - b.z()) < 1e-6)
      ++mirrored;
  }
  EXPECT_EQ(mirrored, num_vertices(chair));
}

TEST(WrapWorkMesh, InnerFacesAreCarriedBackSmoothly)
{
  // a box with a hidden horizontal panel inside: the panel's closest points on the wrap are on
  // the box's sides, top or bottom; values carried back to it are interpolated instead
  std::vector<Point> p;
  std::vector<Triangle> t;
  box_soup(-1, -1, -1, 1, 1, 1, p, t);
  const std::size_t first_panel_vertex = p.size();
  box_soup(-0.6, -0.6, -0.01, 0.6, 0.6, 0.01, p, t);
  const Mesh soup = mesh_from_soup(p, t);
  const SAC::Work_mesh<Mesh> w(soup, SAC::parameters::number_of_work_vertices(std::size_t(3000)));
  ASSERT_TRUE(w.is_wrapped());
  EXPECT_EQ(w.number_of_inner_input_vertices(0.2), 8u);
  // the identity of the wrap, carried back: the input's own positions where it is well defined
  std::vector<std::array<double, 3>> values;
  for (auto v : w.mesh().vertices())
    values.push_back({w.mesh().point(v).x(), w.mesh().point(v).y(), w.mesh().point(v).z()});
  const std::vector<std::array<double, 3>> carried = w.carry_to_input(values);
  ASSERT_EQ(carried.size(), num_vertices(soup));
  for (auto v : soup.vertices()) {
    const Point& x = soup.point(v);
    const Point c(carried[v.idx()][0], carried[v.idx()][1], carried[v.idx()][2]);
    const Point closest = w.point_on_work_mesh(w.input_vertex_location(v.idx()));
    if (v.idx() >= first_panel_vertex) {
      // closest points jump to the wrap, 0.4 away at least; the interpolation is linear-exact
      EXPECT_GT(std::sqrt(CGAL::squared_distance(closest, x)), 0.35) << "vertex " << v.idx();
      EXPECT_LT(std::sqrt(CGAL::squared_distance(c, x)), 0.05) << "vertex " << v.idx();
    } else {
      // elsewhere the value at the closest point on the wrap: the wrap's own point there
      EXPECT_LT(std::sqrt(CGAL::squared_distance(c, closest)), 1e-9) << "vertex " << v.idx();
    }
  }
  // one value per work vertex is required
  values.pop_back();
  EXPECT_THROW(w.carry_to_input(values), std::invalid_argument);
}

// The soups of the data folder and two CGAL models: valid wraps, the fit printed per model, and
// a symmetry plane with an axis for the symmetric ones. chair_0002 is not mirror-symmetric: its
// eight boxes are placed at random (two legs of different sections, a slab on one side only);
// on the input itself the best principal plane scores delta 0.015, on its wrap the best
// refined candidate 0.034, above the threshold 0.012.
TEST(WrapRealData, SoupsAndCgalModels)
{
  const std::vector<std::pair<std::string, bool>> models = {
    {"soups/modelnet10/chair_0001.off", true},          {"soups/modelnet10/chair_0002.off", false},
    {"soups/modelnet10/toilet_0001.off", true},         {"soups/modelnet10/toilet_0002.off", true},
    {"soups/modelnet40_airplane/airplane_0001.off", true}, {"soups/modelnet40_airplane/airplane_0002.off", true},
    {"soups/modelnet40_airplane/airplane_0004.off", true}, {"soups/modelnet40_airplane/airplane_0006.off", true},
    {"cgal/boeing.off", true},                          {"cgal/blobby_3cc.off", false}};
  SYMAXIS_REQUIRE_DATA(first, models.front().first);
  (void)first;
  for (const auto& m : models) {
    const std::filesystem::path file = data_dir() / m.first;
    if (!std::filesystem::exists(file)) {
      std::printf("[wrap] missing %s: skipped\n", file.string().c_str());
      continue;
    }
    Mesh input;
    SAC::read_input(file.string(), input);
    CGAL::Real_timer timer;
    timer.start();
    const SAC::Work_mesh<Mesh> w(input);
    const double seconds = timer.time();
    const std::string name = file.stem().string();
    ASSERT_TRUE(w.is_wrapped()) << name;
    print_report(name, w.wrap_report());
    std::printf("[wrap] %-16s work mesh with locations %.2f s\n", name.c_str(), seconds);
    expect_valid_wrap(w.mesh(), name);
    const SAC::Wrap_report& r = w.wrap_report();
    // inner parts sealed inside the input (faces hidden inside other parts, a closed cavity)
    // no wrap of the outside can reach: the 2% bound is on the rest of the surface
    EXPECT_LT(r.visible_distance, 0.02 * r.bounding_box_diagonal) << name;
    EXPECT_LT(r.enclosed_fraction, 0.25) << name;
    std::printf("[wrap] %-16s fit %.3f%%, outside sealed %.3f%% (bound 2%%), sealed %.2f%%\n",
                name.c_str(), 100.0 * r.relative_distance(),
                100.0 * r.visible_distance / r.bounding_box_diagonal, 100.0 * r.enclosed_fraction);
    std::vector<SAC::Symmetry_axis<Point>> axes;
    std::vector<SAC::Symmetry_plane> planes;
    if (!m.second) { // the best candidate plane, for the record
      SAC::extract_symmetry_axes(w, std::back_inserter(axes),
                                 SAC::parameters::symmetry_kind_selection(
                                   SAC::Symmetry_kind_selection::extrinsic,
                                   SAC::parameters::plane_candidates_output(std::back_inserter(planes))));
      if (!planes.empty())
        std::printf("[wrap] %-16s not symmetric: best plane (%.3f, %.3f, %.3f) delta %.4f, %s\n",
                    name.c_str(), planes.front().normal[0], planes.front().normal[1],
                    planes.front().normal[2], planes.front().delta,
                    planes.front().accepted ? "accepted" : "rejected");
      continue;
    }
    SAC::extract_symmetry_axes(w, std::back_inserter(axes));
    auto ext = std::find_if(axes.begin(), axes.end(), [](const SAC::Symmetry_axis<Point>& a) {
      return a.kind == SAC::Symmetry_kind::extrinsic && a.plane.has_value();
    });
    EXPECT_NE(ext, axes.end()) << name << ": no symmetry plane (" << axes.size() << " axes)";
    if (ext != axes.end()) {
      EXPECT_EQ(ext->input_map.size(), num_vertices(input)) << name;
      EXPECT_GT(ext->loop.size(), 10u) << name;
      std::printf("[wrap] %-16s plane (%.3f, %.3f, %.3f) delta %.4f, axis of %zu work vertices\n",
                  name.c_str(), ext->plane->normal[0], ext->plane->normal[1], ext->plane->normal[2],
                  ext->plane->delta, ext->loop.size());
    }
  }
}

} // namespace
