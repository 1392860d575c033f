// Quality of a map without ground truth (Map_quality.h): the measures on maps whose quality is
// known by construction (the identity, a collapse, a reflection, a scaled target, a scrambled
// region, a reverse map), their named parameters, precomputed solvers and samples, a map read
// from a file, the independence from the thread count, and the cost on a 10k-vertex pair.
#include "four_legged_shape.h"
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Map_quality.h>
#include <CGAL/Symmetry_axis_correspondence/Pair_plausibility.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <CGAL/Real_timer.h>

#include <tbb/task_arena.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>

namespace SAC = CGAL::Symmetry_axis_correspondence;
using symaxis_test::Mesh;
using symaxis_test::Point;
using symaxis_test::nearest_vertex;
using Map = SAC::Surface_map<Mesh>;

namespace {

// the map that sends source vertex i to target vertex image[i]
Map vertex_map(const Mesh& source, const Mesh& target, const std::vector<std::size_t>& image)
{
  Map map(source, target);
  for (std::size_t i = 0; i < image.size(); ++i)
    map.set_image(i, map.vertex_location(image[i]));
  return map;
}

// `map` with every image moved a fifth of the way to the centroid of its face
Map inside_faces(Map map)
{
  for (std::size_t i = 0; i < map.size(); ++i) {
    Map::Face_location loc = map.image(i);
    for (int k = 0; k < 3; ++k)
      loc.second[k] = 0.8 * loc.second[k] + 0.2 / 3.0;
    map.set_image(i, loc);
  }
  return map;
}

std::vector<std::size_t> identity_indices(const Mesh& m)
{
  std::vector<std::size_t> id(m.number_of_vertices());
  for (std::size_t i = 0; i < id.size(); ++i)
    id[i] = i;
  return id;
}

// for every vertex of `source`, the vertex of `target` nearest to `f(point)`
template <class F>
std::vector<std::size_t> nearest_images(const Mesh& source, const Mesh& target, F f)
{
  std::vector<std::size_t> out;
  for (auto v : source.vertices())
    out.push_back(nearest_vertex(target, f(source.point(v))));
  return out;
}

Mesh scaled(const Mesh& m, double s)
{
  Mesh r = m;
  for (auto v : r.vertices())
    r.point(v) = CGAL::ORIGIN + s * (r.point(v) - CGAL::ORIGIN);
  return r;
}

// the mirror image of `m` in the plane z = 0, with its faces reversed so that it is oriented
// outwards as `m` is: vertex i of the copy is the reflection of vertex i of `m`
Mesh reflected_outward(const Mesh& m)
{
  std::vector<Point> points;
  for (auto v : m.vertices())
    points.emplace_back(m.point(v).x(), m.point(v).y(), -m.point(v).z());
  std::vector<symaxis_test::Triangle> triangles;
  for (auto f : m.faces()) {
    std::vector<std::size_t> c;
    for (auto v : m.vertices_around_face(m.halfedge(f)))
      c.push_back(v.idx());
    triangles.push_back({c[0], c[2], c[1]});
  }
  return symaxis_test::mesh_from_soup(points, triangles);
}

// The four-legged shape's identity map with the vertices within 0.7 of the tip of leg 0 sent to
// random vertices: the scrambled region, and the map's images.
struct Scrambled
{
  std::vector<std::size_t> images;
  std::vector<bool> in_region;
};

Scrambled scramble_leg(const symaxis_test::Four_legged_shape& s)
{
  Scrambled out;
  out.images = identity_indices(s.mesh);
  out.in_region.assign(out.images.size(), false);
  std::mt19937 gen(7);
  std::uniform_int_distribution<std::size_t> any(0, out.images.size() - 1);
  for (auto v : s.mesh.vertices())
    if (CGAL::squared_distance(s.mesh.point(v), s.leg_tips[0]) < 0.49) {
      out.images[v.idx()] = any(gen);
      out.in_region[v.idx()] = true;
    }
  return out;
}

double mean_of(const std::vector<double>& x, const std::vector<bool>& mask, bool value)
{
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (mask[i] == value) {
      s += x[i];
      ++n;
    }
  return n == 0 ? 0.0 : s / double(n);
}

// one line of the measures, in the test log
void report(const char* what, const SAC::Map_quality& q)
{
  std::cout << what << ": distortion " << q.distortion << ", coverage " << q.coverage << ", flipped "
            << q.flipped_fraction << ", area ratio " << q.maximum_area_ratio << ", reverse "
            << (q.reverse_distance ? *q.reverse_distance : -1.0) << ", score " << q.score << "\n";
}

void expect_same(const SAC::Map_quality& a, const SAC::Map_quality& b)
{
  EXPECT_EQ(a.distortion, b.distortion);
  EXPECT_EQ(a.coverage, b.coverage);
  EXPECT_EQ(a.maximum_area_ratio, b.maximum_area_ratio);
  EXPECT_EQ(a.flipped_fraction, b.flipped_fraction);
  EXPECT_EQ(a.reverse_distance, b.reverse_distance);
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.vertex_distortion, b.vertex_distortion);
  EXPECT_EQ(a.vertex_flipped_fraction, b.vertex_flipped_fraction);
  EXPECT_EQ(a.vertex_quality, b.vertex_quality);
}

} // namespace

TEST(MapQuality, IdentityIsPerfect)
{
  const Mesh m = symaxis_test::icosphere(4);
  const Mesh copy = m;
  for (const Mesh* target : {&m, &copy}) {
    const Map map = vertex_map(m, *target, identity_indices(m));
    const SAC::Map_quality q = SAC::evaluate_map_quality(map);
    report(target == &m ? "identity" : "identity onto a copy", q);
    EXPECT_EQ(q.number_of_samples, 48u);
    EXPECT_LT(q.distortion, 1e-12);
    EXPECT_LT(*std::max_element(q.vertex_distortion.begin(), q.vertex_distortion.end()), 1e-12);
    EXPECT_GT(q.coverage, 1.0 - 1e-9);
    EXPECT_EQ(q.flipped_fraction, 0.0);
    EXPECT_NEAR(q.maximum_area_ratio, 1.0, 1e-9);
    EXPECT_FALSE(q.reverse_distance.has_value());
    EXPECT_GT(q.score, 1.0 - 1e-9);
    ASSERT_EQ(q.vertex_quality.size(), m.number_of_vertices());
    EXPECT_GT(*std::min_element(q.vertex_quality.begin(), q.vertex_quality.end()), 1.0 - 1e-9);
    EXPECT_EQ(q.verdict, SAC::Map_verdict::good);
    EXPECT_TRUE(q.reasons.empty());
  }
}

// true when one of `reasons` contains `text`
bool has_reason(const std::vector<std::string>& reasons, const std::string& text)
{
  return std::any_of(reasons.begin(), reasons.end(), [&](const std::string& r) { return r.find(text) != std::string::npos; });
}

TEST(MapQuality, CollapseOntoAPatchHasLowCoverageAndScore)
{
  const Mesh m = symaxis_test::icosphere(4);
  // every point radially projected from the sphere moved by 3 along z: all images within 19.5
  // degrees of the pole, a cap of 3% of the area
  const Map map = vertex_map(m, m, nearest_images(m, m, [](const Point& p) {
    const double x = p.x(), y = p.y(), z = p.z() + 3.0, n = std::sqrt(x * x + y * y + z * z);
    return Point(x / n, y / n, z / n);
  }));
  const SAC::Map_quality q = SAC::evaluate_map_quality(map);
  report("collapse", q);
  EXPECT_LT(q.coverage, 0.1);
  EXPECT_GT(q.distortion, 0.1);
  EXPECT_LT(q.maximum_area_ratio, 0.5);
  EXPECT_LT(q.score, 0.05);
  EXPECT_EQ(q.verdict, SAC::Map_verdict::failed);
  EXPECT_TRUE(has_reason(q.reasons, "of the target is not reached")) << q.reasons.front();
}

TEST(MapQuality, ReflectionsTurnTheMapOver)
{
  // the left/right swap of a mirror-symmetric sphere: an isometry onto the whole target that
  // turns every triangle over
  const Mesh m = symaxis_test::icosphere(4);
  const Map mirror = vertex_map(m, m, nearest_images(m, m, [](const Point& p) { return Point(-p.x(), p.y(), p.z()); }));
  const SAC::Map_quality q = SAC::evaluate_map_quality(mirror);
  report("mirror self-map", q);
  EXPECT_GT(q.flipped_fraction, 0.99);
  EXPECT_GT(*std::min_element(q.vertex_flipped_fraction.begin(), q.vertex_flipped_fraction.end()), 0.99);
  EXPECT_LT(q.distortion, 0.02);
  EXPECT_GT(q.coverage, 0.99);
  EXPECT_LT(q.score, 0.02);
  EXPECT_LT(*std::max_element(q.vertex_quality.begin(), q.vertex_quality.end()), 0.02);
  EXPECT_EQ(q.verdict, SAC::Map_verdict::failed);
  EXPECT_TRUE(has_reason(q.reasons, "turned over"));
  EXPECT_FALSE(has_reason(q.reasons, "not reached"));

  // a shape without that symmetry mapped vertex to vertex onto its mirror image
  const symaxis_test::Four_legged_shape s = symaxis_test::four_legged_shape(4);
  const Mesh mirrored = reflected_outward(s.mesh);
  const SAC::Map_quality r = SAC::evaluate_map_quality(vertex_map(s.mesh, mirrored, identity_indices(s.mesh)));
  report("onto the mirror image", r);
  EXPECT_GT(r.flipped_fraction, 0.99);
  EXPECT_LT(r.distortion, 1e-3);
  EXPECT_GT(r.coverage, 0.99);
  EXPECT_LT(r.score, 0.02);
}

TEST(MapQuality, ScaleIsFactoredOut)
{
  const symaxis_test::Four_legged_shape s = symaxis_test::four_legged_shape(4);
  const Mesh original = s.mesh, large = scaled(s.mesh, 2.5);
  // a distorting map: each point to the target vertex nearest to it turned by 40 degrees about z
  const double c = std::cos(0.7), sn = std::sin(0.7);
  const std::vector<std::size_t> images = nearest_images(s.mesh, original, [&](const Point& p) {
    return Point(c * p.x() - sn * p.y(), sn * p.x() + c * p.y(), p.z());
  });
  const SAC::Map_quality q = SAC::evaluate_map_quality(vertex_map(s.mesh, original, images));
  const SAC::Map_quality ql = SAC::evaluate_map_quality(vertex_map(s.mesh, large, images));
  report("turned", q);
  report("turned, onto a scaled copy", ql);
  EXPECT_GT(q.distortion, 0.02);
  // the heat method scales with the mesh up to rounding and its regularisation
  EXPECT_NEAR(ql.distortion, q.distortion, 1e-4 * q.distortion);
  EXPECT_NEAR(ql.coverage, q.coverage, 1e-3);
  EXPECT_NEAR(ql.flipped_fraction, q.flipped_fraction, 1e-6);
  EXPECT_NEAR(ql.maximum_area_ratio, q.maximum_area_ratio, 1e-6 * q.maximum_area_ratio);
  EXPECT_NEAR(ql.score, q.score, 1e-3);
  for (std::size_t i = 0; i < q.vertex_distortion.size(); ++i)
    ASSERT_NEAR(ql.vertex_distortion[i], q.vertex_distortion[i], 1e-4) << "vertex " << i;
}

TEST(MapQuality, ScrambledRegionHasLowVertexQuality)
{
  const symaxis_test::Four_legged_shape s = symaxis_test::four_legged_shape(4);
  const Scrambled sc = scramble_leg(s);
  const std::size_t region = std::size_t(std::count(sc.in_region.begin(), sc.in_region.end(), true));
  ASSERT_GT(region, 20u);
  ASSERT_LT(region, s.mesh.number_of_vertices() / 5);
  const SAC::Map_quality id = SAC::evaluate_map_quality(vertex_map(s.mesh, s.mesh, identity_indices(s.mesh)));
  const SAC::Map_quality q = SAC::evaluate_map_quality(vertex_map(s.mesh, s.mesh, sc.images));
  report("scrambled leg", q);
  const double inside = mean_of(q.vertex_quality, sc.in_region, true);
  const double outside = mean_of(q.vertex_quality, sc.in_region, false);
  std::cout << "vertex quality in the scrambled region " << inside << ", elsewhere " << outside << "\n";
  EXPECT_LT(inside, 0.3);
  EXPECT_GT(outside, 0.6);
  EXPECT_GT(mean_of(q.vertex_distortion, sc.in_region, true), 3 * mean_of(q.vertex_distortion, sc.in_region, false));
  // the images of neighbouring vertices far apart: a few cells spread over the target
  EXPECT_GT(q.maximum_area_ratio, 3.0);
  EXPECT_LT(q.score, id.score - 0.05);
}

TEST(MapQuality, ReverseMapConsistency)
{
  const Mesh m = symaxis_test::icosphere(4);
  const Map identity = vertex_map(m, m, identity_indices(m));
  const Map mirror = vertex_map(m, m, nearest_images(m, m, [](const Point& p) { return Point(-p.x(), p.y(), p.z()); }));
  const SAC::Map_quality same = SAC::evaluate_map_quality(identity, identity);
  ASSERT_TRUE(same.reverse_distance.has_value());
  EXPECT_LT(*same.reverse_distance, 1e-12);
  EXPECT_GT(same.score, 1.0 - 1e-9);
  // g(f(p)) is the mirror image of p: on average far from p
  const SAC::Map_quality swapped = SAC::evaluate_map_quality(identity, mirror);
  report("reverse: mirror", swapped);
  ASSERT_TRUE(swapped.reverse_distance.has_value());
  EXPECT_GT(*swapped.reverse_distance, 0.1);
  EXPECT_LT(swapped.score, 0.5);
  EXPECT_EQ(swapped.distortion, same.distortion);

  const Mesh other = symaxis_test::icosphere(3);
  EXPECT_THROW(SAC::evaluate_map_quality(identity, vertex_map(other, m, identity_indices(other))),
               std::invalid_argument);
}

TEST(MapQuality, NamedParametersAreRead)
{
  const Mesh m = symaxis_test::icosphere(3);
  const Map identity = vertex_map(m, m, identity_indices(m));
  EXPECT_EQ(SAC::evaluate_map_quality(identity, SAC::parameters::number_of_quality_samples(16)).number_of_samples, 16u);
  // a vertex receiving exactly its fair share is not reached when twice that is asked for
  EXPECT_LT(SAC::evaluate_map_quality(identity, SAC::parameters::coverage_share(2.0)).coverage, 1e-9);
  // a distorting map: the sphere radially projected from a point 0.8 off its centre
  const Map squeezed = vertex_map(m, m, nearest_images(m, m, [](const Point& p) {
    const double x = p.x(), y = p.y(), z = p.z() + 0.8, n = std::sqrt(x * x + y * y + z * z);
    return Point(x / n, y / n, z / n);
  }));
  const double strict = SAC::evaluate_map_quality(squeezed, SAC::parameters::quality_distortion_scale(0.05)).score;
  const double lenient = SAC::evaluate_map_quality(squeezed, SAC::parameters::quality_distortion_scale(0.2)).score;
  std::cout << "squeezed: score " << strict << " (scale 0.05), " << lenient << " (scale 0.2)\n";
  EXPECT_LT(strict, lenient - 0.05);
}

TEST(MapQuality, GivenSolversAndSamplesGiveTheSameMeasures)
{
  const symaxis_test::Four_legged_shape s = symaxis_test::four_legged_shape(4);
  const Mesh target = scaled(s.mesh, 1.5);
  const Map map = vertex_map(s.mesh, target, scramble_leg(s).images);
  const SAC::Map_quality_evaluator<Mesh> own(s.mesh, target);
  const SAC::Geodesic_distance_solver<Mesh> a(s.mesh), b(target);
  const SAC::Map_quality_evaluator<Mesh> given(a, b);
  // the pipeline's 256 samples: the quality takes their first 48, the same farthest points
  const SAC::Geodesic_samples samples =
    SAC::compute_farthest_point_samples(a, SAC::parameters::number_of_samples(std::size_t(256)));
  const SAC::Map_quality_evaluator<Mesh> prefix(a, samples, b);
  EXPECT_EQ(own.samples(), given.samples());
  EXPECT_EQ(own.samples(), prefix.samples());
  const SAC::Map_quality q = own.evaluate(map);
  expect_same(q, given.evaluate(map));
  expect_same(q, prefix.evaluate(map));
  expect_same(q, SAC::evaluate_map_quality(map));
  EXPECT_THROW(own.evaluate(vertex_map(s.mesh, s.mesh, identity_indices(s.mesh))), std::invalid_argument);
}

TEST(MapQuality, MapReadFromAFile)
{
  const symaxis_test::Four_legged_shape s = symaxis_test::four_legged_shape(4);
  const Mesh target = s.mesh;
  // images inside faces: the weights survive the text format to its 9 digits
  const Map map = inside_faces(vertex_map(s.mesh, target, identity_indices(s.mesh)));
  std::stringstream text;
  map.write(text);
  const Map read = Map::read(text, s.mesh, target);
  const SAC::Map_quality q = SAC::evaluate_map_quality(map), r = SAC::evaluate_map_quality(read);
  report("inside faces", q);
  EXPECT_GT(q.distortion, 0.0);
  EXPECT_LT(q.distortion, 0.01);
  EXPECT_NEAR(r.distortion, q.distortion, 1e-7);
  EXPECT_NEAR(r.coverage, q.coverage, 1e-7);
  EXPECT_NEAR(r.score, q.score, 1e-6);
  EXPECT_EQ(r.flipped_fraction, q.flipped_fraction);
}

TEST(MapQuality, OneThreadAndAllThreadsGiveIdenticalResults)
{
  const symaxis_test::Four_legged_shape s = symaxis_test::four_legged_shape(4);
  const Mesh target = scaled(s.mesh, 0.5);
  const Map map = vertex_map(s.mesh, target, scramble_leg(s).images);
  const Map back = vertex_map(target, s.mesh, identity_indices(target));
  SAC::Map_quality one;
  tbb::task_arena(1).execute([&] { one = SAC::evaluate_map_quality(map, back); });
  const SAC::Map_quality all = SAC::evaluate_map_quality(map, back);
  ASSERT_TRUE(one.reverse_distance.has_value());
  EXPECT_GT(*one.reverse_distance, 0.0);
  expect_same(one, all);
}

TEST(MapQuality, CostOnATenThousandVertexPair)
{
  // two four-legged shapes of 10,242 vertices with legs of different lengths, vertex i to a point
  // inside a face next to vertex i (as the images of a map usually are: three corner fields for
  // the image of each sample)
  const symaxis_test::Four_legged_shape a = symaxis_test::four_legged_shape(5, 1.1);
  const symaxis_test::Four_legged_shape b = symaxis_test::four_legged_shape(5, 1.25);
  const Map map = inside_faces(vertex_map(a.mesh, b.mesh, identity_indices(a.mesh)));
  CGAL::Real_timer timer;
  timer.start();
  const SAC::Geodesic_distance_solver<Mesh> sa(a.mesh), sb(b.mesh);
  const double factorisations = timer.time();
  timer.reset();
  const SAC::Map_quality_evaluator<Mesh> evaluator(sa, sb);
  const double samples = timer.time();
  const SAC::Map_quality q = evaluator.evaluate(map);
  std::cout << "map quality, " << a.mesh.number_of_vertices() << " -> " << b.mesh.number_of_vertices()
            << " vertices: two factorisations " << factorisations << " s, " << q.number_of_samples
            << " source samples " << samples << " s, evaluation " << q.evaluation_seconds << " s\n";
  RecordProperty("factorisation_seconds", std::to_string(factorisations));
  RecordProperty("samples_seconds", std::to_string(samples));
  RecordProperty("evaluation_seconds", std::to_string(q.evaluation_seconds));
  report("10k pair", q);
  // longer legs: a near-isometric map onto all of the target, not turned over
  EXPECT_GT(q.coverage, 0.95);
  EXPECT_LT(q.flipped_fraction, 0.01);
  EXPECT_GT(q.distortion, 0.0);
  EXPECT_LT(q.distortion, 0.08);
  EXPECT_GT(q.score, 0.4);
}

// --- real data -------------------------------------------------------------------------------

// SCAPE mesh000 -> mesh001 (12,500 vertices, vertex i <-> vertex i): the true map measures better
// than the map to the nearest point in space, which tears the limbs that moved; and the cost.
TEST(MapQualityRealData, ScapeTrueMapAgainstNearestPointMap)
{
  SYMAXIS_REQUIRE_DATA(file_a, "klf11/SCAPE/Meshes/mesh000.off");
  SYMAXIS_REQUIRE_DATA(file_b, "klf11/SCAPE/Meshes/mesh001.off");
  Mesh a, b;
  const SAC::Input_report ra = SAC::read_input(file_a.string(), a);
  const SAC::Input_report rb = SAC::read_input(file_b.string(), b);
  ASSERT_EQ(ra.input_vertex_to_mesh_vertex.size(), rb.input_vertex_to_mesh_vertex.size());
  std::vector<std::size_t> true_images(a.number_of_vertices(), 0);
  for (std::size_t i = 0; i < ra.input_vertex_to_mesh_vertex.size(); ++i)
    if (ra.input_vertex_to_mesh_vertex[i] < true_images.size() && rb.input_vertex_to_mesh_vertex[i] < b.number_of_vertices())
      true_images[ra.input_vertex_to_mesh_vertex[i]] = rb.input_vertex_to_mesh_vertex[i];
  const Map truth = inside_faces(vertex_map(a, b, true_images));
  std::vector<Point> points;
  for (auto v : b.vertices())
    points.push_back(b.point(v));
  const SAC::internal::Nearest_point_index<symaxis_test::Kernel> index(points);
  std::vector<std::size_t> near;
  for (auto v : a.vertices())
    near.push_back(index.nearest(a.point(v)));
  const Map nearest = vertex_map(a, b, near);

  CGAL::Real_timer timer;
  timer.start();
  const SAC::Geodesic_distance_solver<Mesh> sa(a), sb(b);
  const double factorisations = timer.time();
  const SAC::Map_quality_evaluator<Mesh> evaluator(sa, sb);
  const SAC::Map_quality qt = evaluator.evaluate(truth), qn = evaluator.evaluate(nearest);
  std::cout << "SCAPE mesh000 -> mesh001: two factorisations " << factorisations << " s, "
            << qt.number_of_samples << " source samples " << qt.preparation_seconds << " s, evaluation "
            << qt.evaluation_seconds << " s\n"
            << "  true map:      distortion " << qt.distortion << ", coverage " << qt.coverage
            << ", flipped " << qt.flipped_fraction << ", area ratio " << qt.maximum_area_ratio << ", score "
            << qt.score << "\n"
            << "  nearest point: distortion " << qn.distortion << ", coverage " << qn.coverage
            << ", flipped " << qn.flipped_fraction << ", area ratio " << qn.maximum_area_ratio << ", score "
            << qn.score << "\n";
  RecordProperty("evaluation_seconds", std::to_string(qt.evaluation_seconds));
  EXPECT_GT(qt.coverage, 0.95);
  EXPECT_LT(qt.flipped_fraction, 0.02);
  EXPECT_LT(qt.distortion, qn.distortion);
  EXPECT_GT(qt.score, qn.score);
}

TEST(MapQuality, ReportKeepsTheWorstReasonsFirst)
{
  SAC::Map_quality q;
  q.report(SAC::Map_verdict::good, "not a reason");
  EXPECT_EQ(q.verdict, SAC::Map_verdict::good);
  EXPECT_TRUE(q.reasons.empty());
  q.report(SAC::Map_verdict::doubtful, "d1");
  EXPECT_EQ(q.verdict, SAC::Map_verdict::doubtful);
  q.report(SAC::Map_verdict::failed, "f1");
  q.report(SAC::Map_verdict::doubtful, "d2");
  q.report(SAC::Map_verdict::failed, "f2");
  EXPECT_EQ(q.verdict, SAC::Map_verdict::failed);
  EXPECT_EQ(q.reasons, (std::vector<std::string>{"f1", "f2", "d1", "d2"}));
  EXPECT_STREQ(SAC::map_verdict_name(q.verdict), "failed");
}

TEST(MapQuality, VerdictFollowsTheThresholds)
{
  // one map, judged under settings that put each measure just below or above its bound
  const Mesh m = symaxis_test::icosphere(3);
  const Map mirror = vertex_map(m, m, nearest_images(m, m, [](const Point& p) { return Point(-p.x(), p.y(), p.z()); }));
  SAC::Map_quality_settings lenient;
  lenient.failed_flipped_fraction = lenient.doubtful_flipped_fraction = 1.0;
  lenient.good_score = lenient.failed_score = 0.0;
  const SAC::Map_quality a = SAC::Map_quality_evaluator<Mesh>(m, m, lenient).evaluate(mirror);
  EXPECT_EQ(a.verdict, SAC::Map_verdict::good) << (a.reasons.empty() ? "" : a.reasons.front());
  SAC::Map_quality_settings doubtful = lenient;
  doubtful.doubtful_flipped_fraction = 0.5;
  const SAC::Map_quality b = SAC::Map_quality_evaluator<Mesh>(m, m, doubtful).evaluate(mirror);
  EXPECT_EQ(b.verdict, SAC::Map_verdict::doubtful);
  ASSERT_EQ(b.reasons.size(), 1u);
  EXPECT_NE(b.reasons[0].find("% of the source is turned over"), std::string::npos);
}

// The pair's checks: a sphere and a scaled copy have one distribution of normalised geodesic
// distances, a sphere and a four-legged shape do not; the judge turns a distance beyond its
// bound into a failed verdict with the reason.
TEST(PairPlausibility, ShapeDistanceTellsShapesApart)
{
  const Mesh sphere = symaxis_test::icosphere(4);
  Mesh large = sphere;
  for (auto v : large.vertices())
    large.point(v) = Point(3 * large.point(v).x(), 3 * large.point(v).y(), 3 * large.point(v).z());
  const Mesh legs = symaxis_test::four_legged_shape(4).mesh;
  const auto np = SAC::parameters::number_of_work_vertices(std::size_t(2500));
  const SAC::Work_mesh<Mesh> w_sphere(sphere, np), w_large(large, np), w_legs(legs, np);
  const SAC::Conformal_surface<Mesh> c_sphere(w_sphere.mesh()), c_large(w_large.mesh()), c_legs(w_legs.mesh());
  const SAC::Pair_plausibility same = SAC::measure_pair_plausibility(w_sphere, c_sphere, w_large, c_large);
  const SAC::Pair_plausibility other = SAC::measure_pair_plausibility(w_sphere, c_sphere, w_legs, c_legs);
  std::cout << "  shape distance: sphere / scaled sphere " << same.shape_distance << ", sphere / four legs "
            << other.shape_distance << "\n";
  EXPECT_LT(same.shape_distance, 0.01);
  EXPECT_GT(other.shape_distance, 5 * same.shape_distance);
  EXPECT_LT(same.work_mesh_deviation[0], 0.01);

  SAC::Map_quality q;
  SAC::judge_pair_plausibility(same, q);
  EXPECT_EQ(q.verdict, SAC::Map_verdict::good);
  SAC::Pair_plausibility_settings strict;
  strict.doubtful_shape_distance = strict.failed_shape_distance = 0.5 * other.shape_distance;
  SAC::judge_pair_plausibility(other, q, strict);
  EXPECT_EQ(q.verdict, SAC::Map_verdict::failed);
  ASSERT_EQ(q.reasons.size(), 1u);
  EXPECT_NE(q.reasons[0].find("unlikely to be of one class"), std::string::npos) << q.reasons[0];
  SAC::Pair_plausibility unpaired = same;
  unpaired.paired_feature_fraction = 0.0;
  SAC::Map_quality r;
  SAC::judge_pair_plausibility(unpaired, r);
  EXPECT_EQ(r.verdict, SAC::Map_verdict::failed);
  EXPECT_NE(r.reasons.at(0).find("0% of their features pair"), std::string::npos) << r.reasons.at(0);
}

// A map between two inputs carried to their work meshes (`work_mesh_map()`, how `symaxis quality`
// measures another program's map): the identity of a sphere onto a copy stays the identity on
// two different work meshes, good; the same with the map scattered, failed.
TEST(MapQuality, MapBetweenInputsMeasuredOnTheWorkMeshes)
{
  const Mesh a = symaxis_test::icosphere(3), b = symaxis_test::icosphere(3);
  const SAC::Work_mesh<Mesh> wa(a, SAC::parameters::number_of_work_vertices(std::size_t(1500)));
  const SAC::Work_mesh<Mesh> wb(b, SAC::parameters::number_of_work_vertices(std::size_t(1000)));
  ASSERT_TRUE(wa.is_remeshed() && wb.is_remeshed());
  const Map identity = vertex_map(a, b, identity_indices(a));
  const Map on_work = SAC::work_mesh_map(identity, wa, wb);
  EXPECT_EQ(&on_work.source_mesh(), &wa.mesh());
  EXPECT_EQ(&on_work.target_mesh(), &wb.mesh());
  const SAC::Map_quality q = SAC::evaluate_map_quality(on_work);
  EXPECT_LT(q.distortion, 0.02);
  EXPECT_EQ(q.verdict, SAC::Map_verdict::good);
  std::vector<std::size_t> scattered = identity_indices(a);
  for (std::size_t i = 0; i < scattered.size(); ++i)
    scattered[i] = (i * 7919 + 13) % scattered.size();
  const SAC::Map_quality r = SAC::evaluate_map_quality(SAC::work_mesh_map(vertex_map(a, b, scattered), wa, wb));
  EXPECT_EQ(r.verdict, SAC::Map_verdict::failed);
  EXPECT_THROW(SAC::work_mesh_map(identity, wb, wa), std::invalid_argument);
}
