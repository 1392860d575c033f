// Intrinsic reflective symmetry: blended conformal self-maps and their axis curves.
#include "symmetric_shapes.h"
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/evaluate_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/internal/antisymmetric_field.h>
#include <CGAL/Symmetry_axis_correspondence/internal/nearest_vertex.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/extract_symmetry_axes.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Real_timer.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <map>
#include <cctype>
#include <sstream>
#include <string>
#include <vector>

namespace SAC = CGAL::Symmetry_axis_correspondence;
using namespace symaxis_test;

namespace {

using Axis = SAC::Symmetry_axis<Point>;

// A mirror-symmetric bumpy sphere (about x = 0, vertex to vertex) bent out of its plane: every
// vertex rotated about the y axis (which lies in the symmetry plane) by an angle growing
// smoothly with y from 0 to `degrees`. A rotation about an in-plane axis is conjugated into
// its inverse by the mirror, so the bent shape has no symmetry plane, while the twist keeps
// the mirror correspondence nearly isometric. `mirror[i]` is the mirror vertex of vertex i.
struct Bent_shape
{
  Mesh mesh;
  std::vector<std::size_t> mirror;
  std::vector<double> side; // x of vertex i before the bend: its signed distance to the plane
};

Bent_shape bent_mirror_shape(int levels, double degrees)
{
  std::mt19937 gen(8);
  Bent_shape s;
  const Mesh straight = bumpy_icosphere(levels, mirror_bumps(gen, 3, 1));
  std::vector<Point> p;
  for (auto v : straight.vertices())
    p.push_back(straight.point(v));
  const SAC::internal::Nearest_point_index<Kernel> index(p);
  for (const Point& q : p) {
    s.mirror.push_back(index.nearest(Point(-q.x(), q.y(), q.z())));
    s.side.push_back(q.x());
  }
  double ymin = 1e300, ymax = -1e300;
  for (const Point& q : p) {
    ymin = std::min(ymin, q.y());
    ymax = std::max(ymax, q.y());
  }
  s.mesh = straight;
  const double alpha = degrees * std::acos(-1.0) / 180.0;
  for (auto v : s.mesh.vertices()) {
    const Point q = s.mesh.point(v);
    const double t = (q.y() - ymin) / (ymax - ymin);
    const double a = alpha * t * t * (3 - 2 * t);
    s.mesh.point(v) = Point(std::cos(a) * q.x() + std::sin(a) * q.z(), q.y(), -std::sin(a) * q.x() + std::cos(a) * q.z());
  }
  return s;
}

std::vector<Axis> intrinsic_axes(const SAC::Work_mesh<Mesh>& work, std::vector<std::pair<std::string, double>>* t = nullptr)
{
  std::vector<Axis> axes;
  std::vector<std::pair<std::string, double>> timings;
  SAC::extract_symmetry_axes(work, std::back_inserter(axes),
                             SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::intrinsic,
                               SAC::parameters::timings_output(std::back_inserter(timings))));
  if (t != nullptr)
    *t = timings;
  return axes;
}

// Geodesic errors over sqrt(area) of `map` (input vertex -> input vertex) against `truth` at
// every `stride`-th vertex, on the input mesh.
std::vector<double> map_errors(const Mesh& m, const std::vector<std::size_t>& map, const std::vector<std::size_t>& truth,
                               std::size_t stride)
{
  const SAC::Geodesic_distance_solver<Mesh> solver(m);
  std::vector<std::size_t> probes, targets;
  for (std::size_t i = 0; i < map.size(); i += stride) {
    probes.push_back(i);
    targets.push_back(truth[i]);
  }
  const std::vector<std::vector<double>> d = solver.distances_from_many_indices(targets);
  const double s = std::sqrt(solver.total_area());
  std::vector<double> e;
  for (std::size_t k = 0; k < probes.size(); ++k)
    e.push_back(d[k][map[probes[k]]] / s);
  return e;
}

} // namespace

// The bent shape: no plane is accepted, the default (automatic) search returns intrinsic axes,
// and the best intrinsic map sends every vertex near its true mirror.
TEST(IntrinsicSymmetry, BentMirrorShape)
{
  // 12 degrees: the best plane scores delta 0.023, twice the acceptance threshold, while the
  // true mirror correspondence stays within 0.02 sqrt(area) of an isometry (at 30 degrees the
  // twist itself distorts geodesic distances by up to 0.06 sqrt(area), more than the tolerance)
  const Bent_shape shape = bent_mirror_shape(5, 12.0);
  const SAC::Work_mesh<Mesh> work(shape.mesh);
  std::vector<Axis> extrinsic;
  SAC::extract_symmetry_axes(work, std::back_inserter(extrinsic),
                             SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::extrinsic));
  EXPECT_TRUE(extrinsic.empty()) << "the bent shape should have no symmetry plane";

  CGAL::Real_timer timer;
  timer.start();
  std::vector<std::pair<std::string, double>> timings;
  const std::vector<Axis> axes = intrinsic_axes(work, &timings);
  const double seconds = timer.time();
  for (const auto& t : timings)
    std::cout << "  " << t.first << ": " << t.second << " s\n";
  ASSERT_FALSE(axes.empty());
  const Axis& best = axes.front();
  EXPECT_EQ(best.kind, SAC::Symmetry_kind::intrinsic);
  EXPECT_FALSE(best.plane.has_value());
  ASSERT_EQ(best.work_map.size(), num_vertices(work.mesh()));
  ASSERT_EQ(best.image_distance.size(), num_vertices(work.mesh()));
  ASSERT_EQ(best.input_map.size(), num_vertices(shape.mesh));
  EXPECT_GE(best.loop.size(), 3u);
  EXPECT_GT(best.quality, 0.0);
  for (std::size_t k = 0; k < axes.size(); ++k) {
    EXPECT_GE(axes[k].quality, 0.0); // negative QAxis is dropped
    EXPECT_EQ(axes[k].kind, SAC::Symmetry_kind::intrinsic);
    if (k > 0)
      EXPECT_GE(axes[k - 1].quality, axes[k].quality) << "the axes come by decreasing QAxis";
  }
  const std::vector<double> e = map_errors(shape.mesh, best.input_map, shape.mirror, 50);
  std::vector<double> sorted = e;
  std::sort(sorted.begin(), sorted.end());
  double mean = 0;
  for (double x : e)
    mean += x;
  mean /= double(e.size());
  std::cout << "bent shape: " << axes.size() << " intrinsic axes, best quality " << best.quality << ", length "
            << best.length << ", " << seconds << " s; error to the true mirror over sqrt(area): mean " << mean
            << ", median " << sorted[sorted.size() / 2] << ", max " << sorted.back() << " (" << e.size() << " vertices)\n";
  EXPECT_LT(sorted.back(), 0.03);

  // the automatic order: no plane, so the same intrinsic axes
  std::vector<Axis> automatic;
  SAC::extract_symmetry_axes(work, std::back_inserter(automatic));
  ASSERT_EQ(automatic.size(), axes.size());
  EXPECT_EQ(automatic.front().work_map, best.work_map);
  EXPECT_EQ(automatic.front().kind, SAC::Symmetry_kind::intrinsic);
}

// The sides of a reflection from its lowest antisymmetric eigenfunction (the intrinsic axis
// curves are its zero set): of one sign on each side of the bent shape with its true mirror map,
// still so away from where the map is made wrong (a band along the plane mapped to itself, where
// d(v, r(v)) dips to zero across the axis, and a limb tip mapped at random), and the identity,
// which is no reflection, fails the antisymmetry test.
TEST(IntrinsicSymmetry, AntisymmetricFieldGivesTheSides)
{
  const Bent_shape shape = bent_mirror_shape(4, 12.0);
  std::vector<Point> p;
  for (auto v : shape.mesh.vertices())
    p.push_back(shape.mesh.point(v));
  const std::size_t n = p.size();
  const double limit = SAC::internal::Intrinsic_symmetry_settings().maximum_antisymmetry;
  // the fraction of the vertices with |side| above `margin`, outside `skip`, on the wrong side
  auto wrong_sides = [&](const std::vector<double>& g, double margin, const std::vector<char>& skip) {
    std::size_t plus = 0, minus = 0, counted = 0;
    for (std::size_t v = 0; v < n; ++v) {
      if (std::abs(shape.side[v]) <= margin || (!skip.empty() && skip[v]))
        continue;
      ++counted;
      (g[v] * shape.side[v] > 0 ? plus : minus) += 1;
    }
    return double(std::min(plus, minus)) / double(counted);
  };

  const SAC::Geodesic_distance_solver<Mesh> solver(shape.mesh);
  const SAC::internal::Antisymmetric_field_solver<Mesh> fields(solver);
  const SAC::internal::Antisymmetric_field exact = fields.field(shape.mirror);
  std::cout << "  true mirror: antisymmetry " << exact.antisymmetry << "\n";
  EXPECT_LT(exact.antisymmetry, 0.1 * limit);
  EXPECT_EQ(wrong_sides(exact.values, 0.05, {}), 0.0);

  std::mt19937 gen(3);
  std::vector<std::size_t> noisy = shape.mirror;
  std::vector<char> patch(n, 0);
  const Point centre = p[std::size_t(std::max_element(shape.side.begin(), shape.side.end()) - shape.side.begin())];
  std::uniform_int_distribution<std::size_t> any(0, n - 1);
  std::size_t band = 0, scattered = 0;
  for (std::size_t v = 0; v < n; ++v) {
    if (std::abs(shape.side[v]) < 0.25) {
      noisy[v] = v;
      ++band;
    } else if (CGAL::squared_distance(p[v], centre) < 1.0) {
      noisy[v] = any(gen);
      patch[v] = 1;
      ++scattered;
    }
  }
  const SAC::internal::Antisymmetric_field f = fields.field(noisy);
  const double wrong = wrong_sides(f.values, 0.35, patch);
  std::cout << "  " << band << " vertices of the band mapped to themselves, " << scattered << " of a tip at random (of "
            << n << "): antisymmetry " << f.antisymmetry << ", wrong sides " << wrong << " beyond the band\n";
  // the images of the scattered patch are anywhere: the penalty pulls a few of them to zero
  EXPECT_LT(wrong, 0.005);
  EXPECT_LT(f.antisymmetry, limit);

  std::vector<std::size_t> identity(n);
  for (std::size_t v = 0; v < n; ++v)
    identity[v] = v;
  const SAC::internal::Antisymmetric_field none = fields.field(identity);
  std::cout << "  identity: antisymmetry " << none.antisymmetry << "\n";
  EXPECT_GT(none.antisymmetry, limit);
}

// The straight (mirror-symmetric) shape: the automatic order gives the extrinsic axis only;
// forced intrinsic search finds the same reflection.
TEST(IntrinsicSymmetry, ExtrinsicFirstThenForcedIntrinsic)
{
  const Bent_shape shape = bent_mirror_shape(5, 0.0);
  const SAC::Work_mesh<Mesh> work(shape.mesh);
  std::vector<Axis> automatic;
  SAC::extract_symmetry_axes(work, std::back_inserter(automatic));
  ASSERT_FALSE(automatic.empty());
  for (const Axis& a : automatic)
    EXPECT_EQ(a.kind, SAC::Symmetry_kind::extrinsic);
  // with a precomputed conformal analysis
  const SAC::Conformal_surface<Mesh> surface(work.mesh());
  std::vector<Axis> intrinsic;
  SAC::extract_symmetry_axes(work, surface, std::back_inserter(intrinsic),
                             SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::intrinsic));
  ASSERT_FALSE(intrinsic.empty());
  const std::vector<double> e = map_errors(shape.mesh, intrinsic.front().input_map, shape.mirror, 50);
  const double worst = *std::max_element(e.begin(), e.end());
  std::cout << "straight shape: forced intrinsic map, largest error to the mirror " << worst << " sqrt(area)\n";
  EXPECT_LT(worst, 0.03);
  // the same as without the precomputed surface
  const std::vector<Axis> again = intrinsic_axes(work);
  ASSERT_EQ(again.size(), intrinsic.size());
  EXPECT_EQ(again.front().work_map, intrinsic.front().work_map);
  // a surface of another mesh is refused
  const Mesh other = shape.mesh;
  const SAC::Conformal_surface<Mesh> wrong(other);
  std::vector<Axis> none;
  EXPECT_THROW(SAC::extract_symmetry_axes(work, wrong, std::back_inserter(none)), std::invalid_argument);
}

// The work of the search is bounded by a count, maximum_number_of_symmetry_maps: with a budget
// of 6 self-triplet maps at most 6 are evaluated and every candidate blends only those; with 0
// none is, and the outcome is "no intrinsic axis", not an open-ended search.
TEST(IntrinsicSymmetry, SearchStopsAtItsBudgetOfSelfMaps)
{
  const Bent_shape shape = bent_mirror_shape(4, 12.0);
  const SAC::Work_mesh<Mesh> work(shape.mesh);
  const SAC::Conformal_surface<Mesh> surface(work.mesh());
  std::vector<Point> positions;
  for (auto v : vertices(work.mesh()))
    positions.push_back(work.mesh().point(v));
  std::vector<std::pair<std::string, double>> steps;
  std::size_t unbounded = 0;
  SAC::internal::intrinsic_symmetry_candidates(surface, positions, SAC::internal::Intrinsic_symmetry_settings(),
                                               steps, &unbounded);
  ASSERT_GT(unbounded, 6u) << "the default budget must leave more than 6 self-triplet maps here";
  SAC::Symmetry_axes_settings tiny;
  tiny.maximum_number_of_symmetry_maps = 6;
  std::size_t evaluated = 0;
  const std::vector<SAC::internal::Intrinsic_symmetry_candidate> candidates =
    SAC::internal::intrinsic_symmetry_candidates(surface, positions, SAC::internal::Intrinsic_symmetry_settings(tiny),
                                                 steps, &evaluated);
  EXPECT_EQ(evaluated, 6u);
  for (const auto& c : candidates)
    for (std::size_t m : c.members)
      EXPECT_LT(m, 6u) << "a candidate blends a map beyond the budget";

  std::vector<Axis> none;
  SAC::extract_symmetry_axes(work, surface, std::back_inserter(none),
                             SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::intrinsic,
                               SAC::parameters::maximum_number_of_symmetry_maps(std::size_t(0))));
  EXPECT_TRUE(none.empty());
}

// The same output with one thread and with all.
TEST(IntrinsicSymmetry, DeterministicAcrossThreadCounts)
{
  const Bent_shape shape = bent_mirror_shape(4, 70.0);
  const SAC::Work_mesh<Mesh> work(shape.mesh, SAC::parameters::number_of_work_vertices(std::size_t(2562)));
  std::vector<Axis> one, many;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = intrinsic_axes(work);
  }
  many = intrinsic_axes(work);
  ASSERT_EQ(one.size(), many.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(one[k].work_map, many[k].work_map);
    EXPECT_EQ(one[k].input_map, many[k].input_map);
    EXPECT_EQ(one[k].loop, many[k].loop);
    EXPECT_EQ(one[k].quality, many[k].quality);
  }
}

// ---------------------------------------------------------------------------------------------
// Real data: SCAPE, TOSCA and SHREC'07 humans with --kind intrinsic forced, against the mirror
// ground truth of the benchmark (.sym.info over the feature rows).

namespace {

struct Real_mesh
{
  std::string set, mesh, rows, symmetry; // under the data folder; rows: .pid or .vts
};

std::vector<Real_mesh> real_meshes()
{
  std::vector<Real_mesh> m;
  for (int k = 0; k < 10; ++k)
    m.push_back({"SCAPE", "klf11/SCAPE/Meshes/mesh00" + std::to_string(k) + ".off", "klf11/SCAPE/Corrs/1.pid",
                 "klf11/SCAPE/Corrs/1.sym.info"});
  for (const char* name : {"cat0", "cat1", "cat2", "centaur0", "centaur1", "david0", "david1", "dog0", "dog1",
                           "gorilla1", "gorilla5", "horse0", "horse5", "michael0", "michael1", "victoria0",
                           "victoria1", "wolf0", "wolf1", "wolf2"}) {
    std::string cls(name);
    while (!cls.empty() && std::isdigit(static_cast<unsigned char>(cls.back())))
      cls.pop_back();
    m.push_back({"TOSCA", std::string("klf11/TOSCA/Meshes/") + name + ".off", "klf11/TOSCA/Corrs/" + cls + ".pid",
                 "klf11/TOSCA/Corrs/" + cls + ".sym.info"});
  }
  for (int k = 1; k <= 20; ++k)
    m.push_back({"SHREC07", "klf11/SHREC07/Meshes/" + std::to_string(k) + ".off",
                 "klf11/SHREC07/Corrs/" + std::to_string(k) + ".vts", "klf11/SHREC07/Corrs/1.sym.info"});
  return m;
}

} // namespace

TEST(IntrinsicSymmetryRealData, MirrorGroundTruth)
{
  const std::filesystem::path dir = data_dir();
  if (dir.empty())
    GTEST_SKIP() << "shared data folder absent (set SYMAXIS_DATA_DIR): skipping the real-data intrinsic symmetry";
  struct Totals
  {
    std::size_t pairs = 0, good_pairs = 0, meshes = 0, good_meshes = 0, axis_meshes = 0, good_axis_meshes = 0;
  };
  std::map<std::string, Totals> totals;
  std::vector<double> seconds;
  std::ostringstream table;
  table << std::fixed << std::setprecision(3);
  table << std::left << std::setw(12) << "mesh" << std::right << std::setw(7) << "work v" << std::setw(6) << "axes"
        << std::setw(9) << "quality" << std::setw(8) << "pairs" << std::setw(6) << "ok" << std::setw(9) << "mean"
        << std::setw(9) << "worst" << std::setw(6) << "mesh" << std::setw(10) << "on-axis" << std::setw(8)
        << "axes s"
        << "   (errors: geodesic over sqrt(area); on-axis: largest distance of an on-axis feature to the axis)\n";
  for (const Real_mesh& rm : real_meshes()) {
    SCOPED_TRACE(rm.mesh);
    const std::string name = std::filesystem::path(rm.mesh).stem().string();
    if (!std::filesystem::exists(dir / rm.mesh)) {
      table << std::left << std::setw(12) << name << " missing file\n";
      continue;
    }
    Mesh input;
    const SAC::Input_report report = SAC::read_input((dir / rm.mesh).string(), input);
    const SAC::Work_mesh<Mesh> work(input);
    const SAC::Conformal_surface<Mesh> surface(work.mesh());
    CGAL::Real_timer timer;
    timer.start();
    std::vector<Axis> axes;
    SAC::extract_symmetry_axes(work, surface, std::back_inserter(axes),
                               SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::intrinsic));
    seconds.push_back(timer.time());
    SAC::Ground_truth gt = SAC::read_row_ground_truth((dir / rm.rows).string(), (dir / rm.rows).string(),
                                                      report.input_points.size(), report.input_points.size());
    SAC::read_symmetry_ground_truth((dir / rm.symmetry).string(), gt);
    gt = SAC::to_mesh_vertices(gt, report.input_vertex_to_mesh_vertex, report.input_vertex_to_mesh_vertex);
    Totals& t = totals[rm.set];
    ++t.meshes;
    ++t.axis_meshes;
    table << std::left << std::setw(12) << name << std::right << std::setw(7) << num_vertices(work.mesh())
          << std::setw(6) << axes.size();
    if (axes.empty()) {
      std::size_t n = 0;
      for (const auto& p : gt.pairs)
        n += p.mirror != SAC::Ground_truth_pair::no_vertex && p.mirror != p.target;
      t.pairs += n;
      table << "  no intrinsic axis: " << n << " pairs counted as failures\n";
      std::cout << table.str() << std::flush;
      table.str("");
      continue;
    }
    for (std::size_t k = 1; k < axes.size(); ++k)
      EXPECT_GE(axes[k - 1].quality, axes[k].quality) << "the axes come by decreasing QAxis";
    const Axis& best = axes.front();
    const SAC::Symmetry_evaluation e =
      SAC::evaluate_symmetry(work, surface.solver(), best.input_map, best.loop, gt);
    double mean = 0, worst = 0;
    for (double x : e.pair_errors) {
      mean += x;
      worst = std::max(worst, x);
    }
    mean /= double(std::max<std::size_t>(1, e.pair_errors.size()));
    t.pairs += e.pair_errors.size();
    t.good_pairs += e.acceptable_pairs;
    t.good_meshes += e.acceptable_mesh;
    const bool axis_ok = e.largest_on_axis_distance <= 0.05;
    t.good_axis_meshes += axis_ok;
    table << std::setw(9) << best.quality << std::setw(8) << e.pair_errors.size() << std::setw(6) << e.acceptable_pairs
          << std::setw(9) << mean << std::setw(9) << worst << std::setw(6) << (e.acceptable_mesh ? "yes" : "no")
          << std::setw(10) << e.largest_on_axis_distance << (axis_ok ? " " : "*") << std::setw(7) << seconds.back()
          << "\n";
    std::cout << table.str() << std::flush;
    table.str("");
  }
  Totals all;
  table << "per set: correspondence rate (pairs below 0.15), mesh rate (75% of pairs), on-axis features within 0.05\n";
  for (const auto& [set, t] : totals) {
    table << "  " << std::left << std::setw(8) << set << std::right << " correspondences " << t.good_pairs << "/"
          << t.pairs << " = " << double(t.good_pairs) / double(std::max<std::size_t>(1, t.pairs)) << ", meshes "
          << t.good_meshes << "/" << t.meshes << " = " << double(t.good_meshes) / double(std::max<std::size_t>(1, t.meshes))
          << ", axis " << t.good_axis_meshes << "/" << t.axis_meshes << "\n";
    all.pairs += t.pairs;
    all.good_pairs += t.good_pairs;
    all.meshes += t.meshes;
    all.good_meshes += t.good_meshes;
    all.axis_meshes += t.axis_meshes;
    all.good_axis_meshes += t.good_axis_meshes;
  }
  const double corr = double(all.good_pairs) / double(std::max<std::size_t>(1, all.pairs));
  const double mesh_rate = double(all.good_meshes) / double(std::max<std::size_t>(1, all.meshes));
  const double axis_rate = double(all.good_axis_meshes) / double(std::max<std::size_t>(1, all.axis_meshes));
  std::sort(seconds.begin(), seconds.end());
  table << "  all      correspondences " << corr << ", meshes " << mesh_rate << ", axis " << axis_rate
        << "; intrinsic axes median " << (seconds.empty() ? 0.0 : seconds[seconds.size() / 2]) << " s, max "
        << (seconds.empty() ? 0.0 : seconds.back()) << " s\n";
  std::cout << table.str();
  ASSERT_GT(all.meshes, 0u) << "no benchmark mesh found under " << dir.string();
  // Measured on the 50 meshes: correspondences 0.923, meshes 0.88, on-axis 0.92 (the variants
  // behind these figures: "What was tried" in benchmark/README.md). The assertions are the
  // targets (the paper's 91% and 83%, on-axis features on 90% of meshes; the mesh rate at the
  // measured level less one mesh). The failures: wrong maps ranked first
  // (mesh003, david1, SHREC'07 4, 8, 14 for the pairs; SHREC'07 8 for the on-axis features),
  // none of positive QAxis (SCAPE mesh004), and maps off at one on-axis feature (wolf2's snout
  // tip, sent at least 0.10 sqrt(area) away; SHREC'07 19's crotch, 0.46).
  std::cout << "targets: correspondences >= 0.91 (" << (corr >= 0.91 ? "met" : "not met")
            << "), meshes >= 0.83 (" << (mesh_rate >= 0.83 ? "met" : "not met") << "), on-axis >= 0.90 ("
            << (axis_rate >= 0.90 ? "met" : "not met") << ")\n";
  EXPECT_GE(corr, 0.91);
  EXPECT_GE(mesh_rate, 0.86);
  EXPECT_GE(axis_rate, 0.90);
}

