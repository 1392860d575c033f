// Extrinsic reflective symmetry planes, symmetry maps and axis curves.
#include "symmetric_shapes.h"
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/extract_symmetry_axes.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Real_timer.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace SAC = CGAL::Symmetry_axis_correspondence;
using namespace symaxis_test;

namespace {

using Axis = SAC::Symmetry_axis<Point>;

struct Extraction
{
  std::vector<Axis> axes;
  std::vector<SAC::Symmetry_plane> candidates;
  std::size_t work_vertices = 0;
  double area = 0;  // of the input
  Mesh work_mesh;   // a copy, for adjacency checks
};

// the extrinsic axes only (the intrinsic ones have their own suite)
Extraction extract(const Mesh& input)
{
  Extraction e;
  const SAC::Work_mesh<Mesh> work(input, SAC::parameters::allow_higher_genus(true));
  SAC::extract_symmetry_axes(work, std::back_inserter(e.axes),
                             SAC::parameters::plane_candidates_output(
                               std::back_inserter(e.candidates),
                               SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::extrinsic)));
  e.work_vertices = num_vertices(work.mesh());
  e.area = CGAL::Polygon_mesh_processing::area(input);
  e.work_mesh = work.mesh();
  return e;
}

double best_candidate_delta(const std::vector<SAC::Symmetry_plane>& c)
{
  double best = 1e300;
  for (const SAC::Symmetry_plane& p : c)
    best = std::min(best, p.delta);
  return best;
}

std::string describe_candidates(const std::vector<SAC::Symmetry_plane>& c)
{
  std::ostringstream s;
  s << std::setprecision(4);
  for (const SAC::Symmetry_plane& p : c)
    s << "  n=(" << p.normal[0] << ", " << p.normal[1] << ", " << p.normal[2] << ") d=" << p.offset
      << " delta=" << p.delta << " (before ICP " << p.delta_before_refinement << ")"
      << (p.accepted ? " accepted" : "") << "\n";
  return s.str();
}

double distance_to_closed_polyline(const Point& p, const std::vector<Point>& poly)
{
  double best = 1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point& a = poly[i];
    const Point& b = poly[(i + 1) % poly.size()];
    const double d = a == b ? CGAL::squared_distance(p, a)
                            : CGAL::squared_distance(p, Kernel::Segment_3(a, b));
    best = std::min(best, d);
  }
  return std::sqrt(best);
}

// Largest distance from the axis polyline to the true plane n.x = d.
double max_polyline_distance_to_plane(const Axis& axis, const Vec3& n, double d)
{
  double worst = 0;
  for (const Point& q : axis.polyline)
    worst = std::max(worst, std::abs(n[0] * q.x() + n[1] * q.y() + n[2] * q.z() - d));
  return worst;
}

// The loop is a simple closed cycle of the work mesh.
void expect_simple_closed_loop(const Axis& axis, const Mesh& work)
{
  ASSERT_GE(axis.loop.size(), 3u);
  const std::set<std::size_t> distinct(axis.loop.begin(), axis.loop.end());
  EXPECT_EQ(distinct.size(), axis.loop.size()) << "the loop repeats a vertex";
  std::size_t not_adjacent = 0;
  for (std::size_t i = 0; i < axis.loop.size(); ++i) {
    const Mesh::Vertex_index a(Mesh::size_type(axis.loop[i]));
    const Mesh::Vertex_index b(Mesh::size_type(axis.loop[(i + 1) % axis.loop.size()]));
    if (!halfedge(a, b, work).second)
      ++not_adjacent;
  }
  EXPECT_EQ(not_adjacent, 0u) << "consecutive loop vertices that share no edge";
  EXPECT_EQ(axis.polyline.size(), axis.loop.size());
}

double involution_fraction(const std::vector<std::size_t>& map)
{
  std::size_t ok = 0;
  for (std::size_t v = 0; v < map.size(); ++v)
    if (map[v] < map.size() && map[map[v]] == v)
      ++ok;
  return double(ok) / double(map.size());
}

Vec3 normal_of(const SAC::Symmetry_plane& p) { return {p.normal[0], p.normal[1], p.normal[2]}; }

// The mirror-symmetric test shape (mirror plane x = 0 before the motion): three pairs of limbs
// and one limb on the plane (the seed gives a shape whose best other plane scores above the
// acceptance threshold: checked in RotatedIrregularMirrorShape).
Mesh mirror_shape(int levels)
{
  std::mt19937 gen(8);
  return bumpy_icosphere(levels, mirror_bumps(gen, 3, 1));
}

} // namespace

// An ellipsoid of three distinct radii, rotated and translated: its best plane is one of its
// three principal planes and the axis lies on it.
TEST(SymmetryAxes, RotatedEllipsoid)
{
  std::mt19937 gen(7);
  for (int trial = 0; trial < 3; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Rigid_motion motion = random_rigid_motion(gen, 5.0);
    const Mesh ellipsoid = moved(bumpy_icosphere(4, {}, {1.0, 0.6, 0.35}), motion);
    const Extraction e = extract(ellipsoid);
    ASSERT_FALSE(e.axes.empty()) << describe_candidates(e.candidates);
    const double s = std::sqrt(e.area);
    const std::array<Vec3, 3> truth = {motion.rotate({1, 0, 0}), motion.rotate({0, 1, 0}),
                                       motion.rotate({0, 0, 1})};
    std::set<int> matched;
    for (std::size_t k = 0; k < e.axes.size(); ++k) {
      const Axis& axis = e.axes[k];
      ASSERT_TRUE(axis.plane.has_value());
      double best_angle = 180;
      int which = -1;
      for (int i = 0; i < 3; ++i) {
        const double a = plane_angle_degrees(normal_of(*axis.plane), truth[i]);
        if (a < best_angle) {
          best_angle = a;
          which = i;
        }
      }
      // the true plane passes through the centre (the translation)
      const double off = max_polyline_distance_to_plane(axis, truth[which], dot3(truth[which], motion.t));
      std::cout << "ellipsoid trial " << trial << " axis " << k << ": delta " << axis.plane->delta
                << ", angle to true plane " << which << " " << best_angle << " deg, loop "
                << axis.loop.size() << ", polyline off the true plane " << off / s << " sqrt(area)\n";
      EXPECT_LT(best_angle, 1.0) << "axis " << k << "\n" << describe_candidates(e.candidates);
      matched.insert(which);
      EXPECT_LT(off, 0.01 * s);
      expect_simple_closed_loop(axis, e.work_mesh);
    }
    // three distinct radii: three planes, one axis each
    EXPECT_EQ(e.axes.size(), 3u) << describe_candidates(e.candidates);
    EXPECT_EQ(matched.size(), e.axes.size()) << "two axes on the same plane";
  }
}

// A mirror-symmetric irregular shape (bumps in mirror pairs plus bumps on the plane), moved at
// random: the one plane is recovered, the axis is a simple loop on it, the map an involution.
TEST(SymmetryAxes, RotatedIrregularMirrorShape)
{
  // level 5: 10242 vertices, used untouched as the work mesh, and exactly mirror-symmetric
  const Mesh shape = mirror_shape(5);
  // by construction: no other plane is a symmetry (the best plane 15 degrees or more away from
  // x = 0 scores above the acceptance threshold 0.04), while x = 0 scores ~0
  const Vec3 ex = {1, 0, 0};
  const Plane_scan_result other = scan_reflection_planes(shape, 1000, 400, &ex, 15.0);
  const Plane_scan_result best = scan_reflection_planes(shape, 1000, 400);
  std::cout << "mirror shape: best scanned plane " << plane_angle_degrees(best.normal, ex)
            << " deg from x=0, delta " << best.delta << "; best other plane delta " << other.delta << "\n";
  ASSERT_GT(other.delta, 0.04);
  ASSERT_LT(plane_angle_degrees(best.normal, ex), 1.0);

  std::mt19937 gen(11);
  for (int trial = 0; trial < 3; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Rigid_motion motion = random_rigid_motion(gen, 5.0);
    const Mesh m = moved(shape, motion);
    const Extraction e = extract(m);
    ASSERT_FALSE(e.axes.empty()) << describe_candidates(e.candidates);
    const double s = std::sqrt(e.area);
    const Axis& axis = e.axes.front();
    ASSERT_TRUE(axis.plane.has_value());
    const Vec3 n = motion.rotate(ex);
    const double angle = plane_angle_degrees(normal_of(*axis.plane), n);
    const double off = max_polyline_distance_to_plane(axis, n, dot3(n, motion.t));
    const double work_inv = involution_fraction(axis.work_map);
    const double input_inv = involution_fraction(axis.input_map);
    std::cout << "mirror shape trial " << trial << ": " << e.axes.size() << " axes, delta "
              << axis.plane->delta << ", angle " << angle << " deg, loop " << axis.loop.size()
              << ", polyline off the true plane " << off / s << " sqrt(area), involution " << work_inv << " (input " << input_inv << ")\n";
    EXPECT_LT(angle, 1.0) << describe_candidates(e.candidates);
    EXPECT_EQ(e.axes.size(), 1u) << describe_candidates(e.candidates);
    EXPECT_LT(off, 0.01 * s);
    expect_simple_closed_loop(axis, e.work_mesh);
    EXPECT_GT(work_inv, 0.95);
    EXPECT_GT(input_inv, 0.95);
    // the loop vertices are the ones nearest to the plane: f small along it
    ASSERT_EQ(axis.image_distance.size(), e.work_vertices);
    ASSERT_EQ(axis.work_map.size(), e.work_vertices);
    ASSERT_EQ(axis.input_map.size(), num_vertices(m));
  }
}

// Remeshed (the work mesh is not symmetric vertex to vertex): still the plane, an axis on it, and
// a map that is an involution up to about an edge length.
TEST(SymmetryAxes, RemeshedIrregularMirrorShape)
{
  std::mt19937 gen(13);
  const Rigid_motion motion = random_rigid_motion(gen, 5.0);
  const Mesh m = moved(mirror_shape(4), motion); // 2562 vertices, remeshed to ~10000
  const SAC::Work_mesh<Mesh> work(m, SAC::parameters::allow_higher_genus(true));
  ASSERT_TRUE(work.is_remeshed());
  std::vector<Axis> axes;
  std::vector<SAC::Symmetry_plane> candidates;
  SAC::extract_symmetry_axes(work, std::back_inserter(axes),
                             SAC::parameters::plane_candidates_output(std::back_inserter(candidates)));
  ASSERT_FALSE(axes.empty()) << describe_candidates(candidates);
  const Axis& axis = axes.front();
  const double s = std::sqrt(CGAL::Polygon_mesh_processing::area(m));
  const Vec3 n = motion.rotate({1, 0, 0});
  const double angle = plane_angle_degrees(normal_of(*axis.plane), n);
  const double off = max_polyline_distance_to_plane(axis, n, dot3(n, motion.t));
  const Mesh& w = work.mesh();
  std::size_t near = 0;
  for (std::size_t v = 0; v < axis.work_map.size(); ++v) {
    const Point& p = w.point(Mesh::Vertex_index(Mesh::size_type(v)));
    const Point& q = w.point(Mesh::Vertex_index(Mesh::size_type(axis.work_map[axis.work_map[v]])));
    if (std::sqrt(CGAL::squared_distance(p, q)) <= 1.5 * work.target_edge_length())
      ++near;
  }
  const double exact = involution_fraction(axis.work_map);
  std::cout << "remeshed mirror shape: " << num_vertices(w) << " work vertices, angle " << angle
            << " deg, delta " << axis.plane->delta << ", exact involution " << exact
            << ", r(r(v)) within 1.5 edges of v " << double(near) / double(axis.work_map.size())
            << ", polyline off the true plane " << off / s << " sqrt(area)\n";
  EXPECT_LT(angle, 1.0) << describe_candidates(candidates);
  EXPECT_LT(off, 0.01 * s);
  expect_simple_closed_loop(axis, w);
  EXPECT_GT(double(near) / double(axis.work_map.size()), 0.95);
}

// The same output for the shape moved and not moved. The work mesh is the untouched input (same
// vertices in the same order), and the surface samples are drawn per face, so they move with the
// shape: the planes agree up to rounding (1e-6 on the normal) and the loops are the same.
TEST(SymmetryAxes, InvariantUnderRigidMotion)
{
  const Mesh shape = mirror_shape(5);
  const Extraction still = extract(shape);
  ASSERT_FALSE(still.axes.empty());
  std::mt19937 gen(17);
  for (int trial = 0; trial < 3; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Rigid_motion motion = random_rigid_motion(gen, 5.0);
    const Extraction e = extract(moved(shape, motion));
    ASSERT_EQ(e.axes.size(), still.axes.size());
    for (std::size_t k = 0; k < e.axes.size(); ++k) {
      const SAC::Symmetry_plane& a = *still.axes[k].plane;
      const SAC::Symmetry_plane& b = *e.axes[k].plane;
      Vec3 n;
      double d;
      motion.plane_back(normal_of(b), b.offset, n, d);
      if (dot3(n, normal_of(a)) < 0) {
        n = {-n[0], -n[1], -n[2]};
        d = -d;
      }
      const double dn = std::max({std::abs(n[0] - a.normal[0]), std::abs(n[1] - a.normal[1]),
                                  std::abs(n[2] - a.normal[2])});
      std::cout << "motion trial " << trial << " axis " << k << ": normal difference " << dn
                << ", offset difference " << std::abs(d - a.offset) << ", delta " << a.delta
                << " vs " << b.delta << ", loop " << still.axes[k].loop.size() << " vs "
                << e.axes[k].loop.size() << "\n";
      EXPECT_LT(dn, 1e-6);
      EXPECT_LT(std::abs(d - a.offset), 1e-6 * std::sqrt(still.area));
      EXPECT_NEAR(a.delta, b.delta, 1e-6);
      EXPECT_EQ(still.axes[k].loop.size(), e.axes[k].loop.size());
      EXPECT_EQ(std::set<std::size_t>(still.axes[k].loop.begin(), still.axes[k].loop.end()),
                std::set<std::size_t>(e.axes[k].loop.begin(), e.axes[k].loop.end()));
    }
  }
}

// 1 and 2 threads give bit-identical results, remeshing included.
TEST(SymmetryAxes, DeterministicAcrossThreadCounts)
{
  std::mt19937 gen(19);
  const Mesh m = moved(mirror_shape(4), random_rigid_motion(gen, 5.0));
  auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    return extract(m);
  };
  const Extraction ref = run(1);
  ASSERT_FALSE(ref.axes.empty());
  for (int threads : {1, 2, 2}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    const Extraction e = run(threads);
    ASSERT_EQ(e.work_vertices, ref.work_vertices);
    ASSERT_EQ(e.candidates.size(), ref.candidates.size());
    for (std::size_t k = 0; k < e.candidates.size(); ++k) {
      EXPECT_EQ(e.candidates[k].normal, ref.candidates[k].normal);
      EXPECT_EQ(e.candidates[k].offset, ref.candidates[k].offset);
      EXPECT_EQ(e.candidates[k].delta, ref.candidates[k].delta);
    }
    ASSERT_EQ(e.axes.size(), ref.axes.size());
    for (std::size_t k = 0; k < e.axes.size(); ++k) {
      EXPECT_EQ(e.axes[k].plane->normal, ref.axes[k].plane->normal);
      EXPECT_EQ(e.axes[k].plane->offset, ref.axes[k].plane->offset);
      EXPECT_EQ(e.axes[k].loop, ref.axes[k].loop);
      EXPECT_EQ(e.axes[k].work_map, ref.axes[k].work_map);
      EXPECT_EQ(e.axes[k].input_map, ref.axes[k].input_map);
      EXPECT_EQ(e.axes[k].image_distance, ref.axes[k].image_distance);
      EXPECT_TRUE(e.axes[k].polyline == ref.axes[k].polyline);
      EXPECT_EQ(e.axes[k].length, ref.axes[k].length);
    }
  }
}

// A tube around two turns of a helix is chiral, so it has no reflective symmetry: no axis, and
// every candidate scores above the acceptance threshold. (Star-shaped potatoes with random bumps
// would not do: their best plane scores only 0.01-0.035, below the threshold 0.04, because
// delta forgives reflected points that slide along the surface.)
TEST(SymmetryAxes, NoSymmetryNoAxis)
{
  std::mt19937 gen(23);
  for (int trial = 0; trial < 2; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Mesh helix = moved(helix_tube(2.0, 4.0, 0.15, 300, 14), random_rigid_motion(gen, 5.0));
    // by construction: no plane through the centroid comes near the threshold
    const Plane_scan_result best = scan_reflection_planes(helix, 1000, 400);
    std::cout << "helix trial " << trial << ": best scanned plane delta " << best.delta << "\n";
    ASSERT_GT(best.delta, 0.06);
    const Extraction e = extract(helix);
    std::cout << "helix trial " << trial << ": best candidate delta "
              << best_candidate_delta(e.candidates) << ", " << e.axes.size() << " axes\n";
    EXPECT_TRUE(e.axes.empty()) << describe_candidates(e.candidates);
    ASSERT_FALSE(e.candidates.empty());
    EXPECT_GT(best_candidate_delta(e.candidates), 0.04) << describe_candidates(e.candidates);
  }
}

// Intrinsic self-maps exist on genus zero only: asked for on a torus, they are searched on its
// genus-zero wrap, or refused with an input error when the wrap is refused too.
TEST(SymmetryAxes, IntrinsicAxesOfATorusAreSearchedOnItsWrap)
{
  std::vector<Point> p;
  std::vector<Triangle> t;
  torus_soup(32, 12, 2.0, 0.6, p, t);
  const Mesh torus = mesh_from_soup(p, t);
  const auto np = SAC::parameters::number_of_work_vertices(
    1500, SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::intrinsic));
  const SAC::Surface_symmetry_axes<Mesh> found = SAC::extract_surface_symmetry_axes(torus, np);
  EXPECT_EQ(found.surface_genus, 1);
  EXPECT_TRUE(found.searched_on_wrap);
  ASSERT_TRUE(found.work_mesh);
  EXPECT_EQ(found.work_mesh->genus(), 0);
  for (const auto& axis : found.axes)
    EXPECT_EQ(axis.kind, SAC::Symmetry_kind::intrinsic);
  try {
    SAC::extract_surface_symmetry_axes(torus, SAC::parameters::wrap_mode(SAC::Wrap_mode::never, np));
    ADD_FAILURE() << "intrinsic axes of a torus without its wrap did not throw";
  } catch (const SAC::Input_error& e) {
    EXPECT_EQ(e.problem(), SAC::Input_problem::unsupported_surface);
    EXPECT_NE(std::string(e.what()).find("genus 1"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// Real data

namespace {

struct Real_case
{
  std::string name;
  std::string file;     // under the data folder
  std::string features; // .pid or .vts file (first column: 0-based vertex id), or empty
  std::string symmetry; // .sym.info file, or empty
  // false for a surface whose symmetry is not extrinsic enough for a plane to be accepted: CGAL's
  // elephant walks with its trunk curled to one side, and its best plane scores delta 0.029,
  // above wrong planes of people (0.018) and a scalene tetrahedron (0.019). It is a closed
  // surface of genus 3, so its axis is an intrinsic one found on its genus-zero wrap (the
  // overload of extract_symmetry_axes() on the mesh itself).
  bool extrinsic = true;
};

std::vector<std::vector<std::size_t>> read_index_lines(const std::filesystem::path& f)
{
  std::vector<std::vector<std::size_t>> rows;
  std::ifstream in(f);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<std::size_t> r;
    long long x;
    while (s >> x)
      r.push_back(std::size_t(x));
    if (!r.empty())
      rows.push_back(r);
  }
  return rows;
}

std::vector<std::size_t> read_feature_ids(const std::filesystem::path& f)
{
  std::vector<std::size_t> ids;
  std::ifstream in(f);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    long long id;
    if (s >> id)
      ids.push_back(std::size_t(id));
  }
  return ids;
}

} // namespace

TEST(SymmetryAxesRealData, AxesAndMirrorGroundTruth)
{
  const std::filesystem::path dir = data_dir();
  if (dir.empty())
    GTEST_SKIP() << "shared data folder absent (set SYMAXIS_DATA_DIR)";
  const std::string tc = "klf11/TOSCA/Corrs/";
  const std::vector<Real_case> cases = {
    {"camel", "cgal/camel.off", "", ""},
    {"cow", "cgal/cow.off", "", ""},
    {"elk", "cgal/elk.off", "", ""},
    {"elephant", "cgal/elephant.off", "", "", false},
    {"spot", "odedstein/spot/spot.obj", "", ""},
    {"penguin", "odedstein/penguin/penguin.obj", "", ""},
    {"koala", "odedstein/koala/koala_low_resolution.obj", "", ""},
    {"plane", "odedstein/plane/plane.obj", "", ""},
    {"human_man", "odedstein/human/human_man.obj", "", ""},
    {"cat0", "klf11/TOSCA/Meshes/cat0.off", tc + "cat.pid", tc + "cat.sym.info"},
    {"dog0", "klf11/TOSCA/Meshes/dog0.off", tc + "dog.pid", tc + "dog.sym.info"},
    {"horse0", "klf11/TOSCA/Meshes/horse0.off", tc + "horse.pid", tc + "horse.sym.info"},
    {"wolf0", "klf11/TOSCA/Meshes/wolf0.off", tc + "wolf.pid", tc + "wolf.sym.info"},
    {"centaur0", "klf11/TOSCA/Meshes/centaur0.off", tc + "centaur.pid", tc + "centaur.sym.info"},
    {"david0", "klf11/TOSCA/Meshes/david0.off", tc + "david.pid", tc + "david.sym.info"},
    {"mesh000", "klf11/SCAPE/Meshes/mesh000.off", "klf11/SCAPE/Corrs/1.pid", "klf11/SCAPE/Corrs/1.sym.info"},
    {"shrec07_1", "klf11/SHREC07/Meshes/1.off", "klf11/SHREC07/Corrs/1.vts", "klf11/SHREC07/Corrs/1.sym.info"},
  };
  std::ostringstream table;
  table << std::fixed << std::setprecision(4);
  table << std::left << std::setw(11) << "mesh" << std::right << std::setw(7) << "work v" << std::setw(6)
        << "axes" << std::setw(9) << "delta" << std::setw(9) << "QAxis" << std::setw(6) << "pairs"
        << std::setw(9) << "max mir" << std::setw(9) << "mean mir" << std::setw(5) << "on" << std::setw(9)
        << "max on" << std::setw(8) << "time s" << "   (distances over sqrt(area))\n";
  for (const Real_case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::filesystem::path file = dir / c.file;
    if (!std::filesystem::exists(file)) {
      table << std::left << std::setw(11) << c.name << " missing " << file.string() << "\n";
      continue;
    }
    CGAL::Real_timer timer;
    timer.start();
    Mesh input;
    std::vector<Axis> axes;
    std::vector<SAC::Symmetry_plane> candidates;
    SAC::Input_report report;
    std::size_t work_vertices = 0;
    try {
      report = SAC::read_input(file.string(), input);
      if (c.extrinsic) {
        const SAC::Work_mesh<Mesh> work(input, SAC::parameters::allow_higher_genus(true));
        work_vertices = num_vertices(work.mesh());
        SAC::extract_symmetry_axes(work, std::back_inserter(axes),
                                   SAC::parameters::plane_candidates_output(std::back_inserter(candidates)));
      } else {
        SAC::extract_symmetry_axes(input, std::back_inserter(axes),
                                   SAC::parameters::plane_candidates_output(std::back_inserter(candidates)));
        if (!axes.empty())
          EXPECT_EQ(axes.front().kind, SAC::Symmetry_kind::intrinsic) << c.name;
      }
    } catch (const std::exception& ex) {
      ADD_FAILURE() << c.name << ": " << ex.what();
      table << std::left << std::setw(11) << c.name << " error: " << ex.what() << "\n";
      continue;
    }
    const double seconds = timer.time();
    const double s = std::sqrt(report.area);
    const double best_delta = best_candidate_delta(candidates);
    EXPECT_FALSE(axes.empty()) << c.name << ": no axis\n" << describe_candidates(candidates);
    table << std::left << std::setw(11) << c.name << std::right << std::setw(7) << work_vertices
          << std::setw(6) << axes.size() << std::setw(9) << best_delta << std::setw(9)
          << (axes.empty() ? 0.0 : axes.front().quality);
    bool failed = axes.empty();
    if (!axes.empty() && !c.features.empty()) {
      const Axis& axis = axes.front();
      const std::vector<std::size_t> ids = read_feature_ids(dir / c.features);
      const auto sym = read_index_lines(dir / c.symmetry);
      ASSERT_FALSE(ids.empty());
      ASSERT_FALSE(sym.empty());
      auto vertex_of = [&](std::size_t row) {
        EXPECT_LT(row, ids.size());
        const std::size_t id = ids.at(row);
        EXPECT_LT(id, report.input_vertex_to_mesh_vertex.size());
        const std::size_t v = report.input_vertex_to_mesh_vertex.at(id);
        EXPECT_NE(v, SAC::Input_report::no_vertex) << "feature vertex " << id << " is in no face";
        return v;
      };
      auto point_of = [&](std::size_t v) { return input.point(Mesh::Vertex_index(Mesh::size_type(v))); };
      double max_mirror = 0, sum_mirror = 0, max_on = 0;
      std::size_t pairs = 0, on = 0;
      std::ostringstream details;
      for (const auto& row : sym) {
        if (row.size() == 2) {
          const std::size_t vi = vertex_of(row[0]), vj = vertex_of(row[1]);
          const double d = std::sqrt(CGAL::squared_distance(point_of(axis.input_map.at(vi)), point_of(vj))) / s;
          if (d > 0.15)
            details << "  pair " << row[0] << " " << row[1] << ": " << d << "\n";
          max_mirror = std::max(max_mirror, d);
          sum_mirror += d;
          ++pairs;
        } else if (row.size() == 1) {
          const double d = distance_to_closed_polyline(point_of(vertex_of(row[0])), axis.polyline) / s;
          if (d > 0.03)
            details << "  on-axis feature " << row[0] << ": " << d << "\n";
          max_on = std::max(max_on, d);
          ++on;
        }
      }
      const double mean_mirror = pairs > 0 ? sum_mirror / double(pairs) : 0.0;
      EXPECT_LE(max_mirror, 0.15) << details.str() << describe_candidates(candidates);
      EXPECT_LE(mean_mirror, 0.05) << describe_candidates(candidates);
      EXPECT_LE(max_on, 0.03) << details.str() << describe_candidates(candidates);
      failed = failed || max_mirror > 0.15 || mean_mirror > 0.05 || max_on > 0.03;
      table << std::setw(6) << pairs << std::setw(9) << max_mirror << std::setw(9) << mean_mirror
            << std::setw(5) << on << std::setw(9) << max_on;
    } else {
      table << std::setw(6) << "-" << std::setw(9) << "-" << std::setw(9) << "-" << std::setw(5) << "-"
            << std::setw(9) << "-";
    }
    table << std::setw(8) << std::setprecision(2) << seconds << std::setprecision(4)
          << (failed ? "  FAIL" : "") << (c.extrinsic ? "" : "  (intrinsic, on its genus-zero wrap)") << "\n";
    if (failed)
      table << describe_candidates(candidates);
  }
  std::cout << table.str();
}
