// Blended conformal maps: interpolation of known correspondences and the automatic BIM mode.
#include "symmetric_shapes.h"
#include "baseline_pairs.h"
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>
#include <CGAL/Symmetry_axis_correspondence/evaluate_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/blended_intrinsic_map.h>
#include <CGAL/interpolate_correspondences.h>
#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/extremity_refit.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/refine.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Real_timer.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <limits>
#include <random>
#include <optional>
#include <sstream>

namespace {

using namespace symaxis_test;
namespace SAC = CGAL::Symmetry_axis_correspondence;
namespace PMP = CGAL::Polygon_mesh_processing;
using Work = SAC::Work_mesh<Mesh>;
using Surface = SAC::Conformal_surface<Mesh>;

// an asymmetric blob: three bumps of different sizes, no isometry but the identity
Mesh asymmetric_blob(int levels)
{
  return bumpy_icosphere(levels,
                         {{normalized3({1, 0.2, 0.1}), 0.9, 0.25},
                          {normalized3({-0.3, 1, 0.2}), 0.6, 0.2},
                          {normalized3({-0.2, -0.5, -1}), 0.4, 0.3},
                          {normalized3({-1, -0.4, 0.5}), 0.25, 0.35}},
                         {1.0, 0.8, 0.7});
}

// mean and max over source vertices of |image - truth(vertex)| / sqrt(area)
template <class Truth>
std::pair<double, double> euclidean_errors(const SAC::Surface_map<Mesh>& map, const Mesh& source, Truth truth)
{
  const double scale = std::sqrt(PMP::area(map.target_mesh()));
  double sum = 0.0, worst = 0.0;
  for (auto v : source.vertices()) {
    const double d = std::sqrt(CGAL::squared_distance(map.image_point(v.idx()), truth(v)));
    sum += d;
    worst = std::max(worst, d);
  }
  return {sum / source.number_of_vertices() / scale, worst / scale};
}

// the work-mesh vertex of input vertex i (the corner of largest weight of its location; the
// work mesh of an input that is not remeshed has the same vertices, possibly in another order)
std::size_t work_vertex(const Work& w, std::size_t i)
{
  const auto& loc = w.input_vertex_location(i);
  const int k = int(std::max_element(loc.second.begin(), loc.second.end()) - loc.second.begin());
  auto h = halfedge(loc.first, w.mesh());
  for (int j = 0; j < k; ++j)
    h = next(h, w.mesh());
  return source(h, w.mesh()).idx();
}

auto work_parameters() { return SAC::parameters::number_of_work_vertices(std::size_t(2562)); }

TEST(BlendedMaps, InterpolationOfTrueCorrespondencesOnARigidCopy)
{
  const Mesh a = asymmetric_blob(4);
  std::mt19937 gen(11);
  const Rigid_motion motion = random_rigid_motion(gen, 3.0);
  const Mesh b = moved(a, motion);
  const Work wa(a, work_parameters()), wb(b, work_parameters());
  ASSERT_FALSE(wa.is_remeshed());
  const Surface sa(wa.mesh()), sb(wb.mesh());
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < 8; ++i) // same connectivity: vertex i <-> vertex i
    pairs.emplace_back(work_vertex(wa, i * 311), work_vertex(wb, i * 311));
  const SAC::Blended_map<Mesh> r = SAC::interpolate_correspondences(wa, sa, wb, sb, pairs);
  const auto e = euclidean_errors(r.map, a, [&](Mesh::Vertex_index v) { return b.point(v); });
  std::cout << "  rigid copy: mean " << e.first << " max " << e.second << " (" << r.blended_work_triplets.size()
            << " maps, confidence " << r.mean_confidence << ")\n";
  EXPECT_LT(e.first, 0.01);
  EXPECT_GT(r.mean_confidence, 0.9);
}

TEST(BlendedMaps, InterpolationOfTrueCorrespondencesOnARemeshedCopy)
{
  const Mesh a = asymmetric_blob(4);
  Mesh b = a;
  PMP::isotropic_remeshing(faces(b), 0.9 * std::sqrt(4.0 * PMP::area(a) / (std::sqrt(3.0) * a.number_of_faces())), b);
  b.collect_garbage();
  const Work wa(a, work_parameters()), wb(b, SAC::parameters::number_of_work_vertices(b.number_of_vertices()));
  const Surface sa(wa.mesh()), sb(wb.mesh());
  // correspondences: vertices of a and the nearest vertices of b
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < 8; ++i) {
    const Point& p = a.point(Mesh::Vertex_index(Mesh::size_type(i * 311)));
    std::size_t best = 0;
    double bd = 1e300;
    for (auto v : wb.mesh().vertices())
      if (CGAL::squared_distance(wb.mesh().point(v), p) < bd) {
        bd = CGAL::squared_distance(wb.mesh().point(v), p);
        best = v.idx();
      }
    pairs.emplace_back(work_vertex(wa, i * 311), best);
  }
  const SAC::Blended_map<Mesh> r = SAC::interpolate_correspondences(wa, sa, wb, sb, pairs);
  // the same surface: the image of a vertex should be the vertex itself
  const auto e = euclidean_errors(r.map, a, [&](Mesh::Vertex_index v) { return a.point(v); });
  const SAC::Blended_map<Mesh> unrefined = SAC::interpolate_correspondences(
    wa, sa, wb, sb, pairs, SAC::parameters::number_of_refinement_iterations(std::size_t(0)));
  const auto e0 = euclidean_errors(unrefined.map, a, [&](Mesh::Vertex_index v) { return a.point(v); });
  std::cout << "  remeshed copy (" << b.number_of_vertices() << " vertices): mean " << e.first << " max "
            << e.second << " (unrefined blend: mean " << e0.first << " max " << e0.second
            << "); flattening fold-overs " << sb.flattening().number_of_fold_overs() << ", residual "
            << sb.flattening().conjugate_residual() << ", confidence " << r.mean_confidence << "\n";
  EXPECT_LT(e.first, 0.01);
  // the blend of true triplets is already exact to 0.001 sqrt(area); the refinement keeps it so,
  // within the heat method's differences between two tessellations of one surface
  EXPECT_LT(e.first, e0.first + 0.001);
  EXPECT_LT(e.second, e0.second + 0.005);
}

// The refinement by geodesic landmarks (internal/map_refinement.h) on a self-map: the identity
// is a fixed point, and a map whose images are scattered a few rings away from the truth
// (random walks over the mesh) is pulled back close to the identity; with the default, infinite
// scale stiffness (an isometry) and with 0.3 (a local scale of distances fitted).
class RefinementByLandmarks : public ::testing::TestWithParam<double>
{};

INSTANTIATE_TEST_SUITE_P(BlendedMaps, RefinementByLandmarks,
                         ::testing::Values(0.3, std::numeric_limits<double>::infinity()));

TEST_P(RefinementByLandmarks, SharpensAScatteredMap)
{
  const double stiffness = GetParam();
  const Mesh a = asymmetric_blob(4);
  const Work wa(a, work_parameters());
  const Surface sa(wa.mesh());
  const Mesh& m = wa.mesh();
  const SAC::internal::Indexed_triangle_mesh connectivity(m);
  const SAC::Geodesic_samples& samples = sa.features().samples;
  const std::size_t nk = samples.samples.size();
  const double scale = 1.0 / std::sqrt(sa.area());
  auto refine = [&](std::vector<std::size_t>& images) {
    std::vector<SAC::internal::Refined_image> r;
    for (int round = 0; round < 2; ++round) {
      std::vector<std::size_t> landmark_images(nk);
      for (std::size_t k = 0; k < nk; ++k)
        landmark_images[k] = images[samples.samples[k]];
      const auto fields = sa.solver().distances_from_many_indices(landmark_images);
      r = SAC::internal::refine_by_landmarks(nk, samples.distances, scale, fields, scale, connectivity, 0.07, stiffness,
                                             images);
    }
    return r;
  };
  auto point_of = [&](const SAC::internal::Refined_image& r) {
    const auto& f = connectivity.face_corners[r.face];
    Vector p(0, 0, 0);
    for (int c = 0; c < 3; ++c)
      p = p + r.weights[c] * (m.point(Mesh::Vertex_index(Mesh::size_type(f[c]))) - CGAL::ORIGIN);
    return CGAL::ORIGIN + p;
  };
  auto mean_error = [&](auto&& image_point) {
    double sum = 0.0;
    for (auto v : m.vertices())
      sum += std::sqrt(CGAL::squared_distance(image_point(v.idx()), m.point(v)));
    return sum * scale / m.number_of_vertices();
  };

  std::vector<std::size_t> identity(m.number_of_vertices());
  std::iota(identity.begin(), identity.end(), std::size_t(0));
  std::vector<std::size_t> images = identity;
  const std::vector<SAC::internal::Refined_image> fixed = refine(images);
  EXPECT_EQ(images, identity);
  EXPECT_LT(mean_error([&](std::size_t v) { return point_of(fixed[v]); }), 1e-9);

  std::mt19937 gen(7);
  for (auto v : m.vertices()) { // three random steps away
    std::size_t t = v.idx();
    for (int step = 0; step < 3; ++step) {
      const auto& n = connectivity.neighbours[t];
      t = n[std::uniform_int_distribution<std::size_t>(0, n.size() - 1)(gen)];
    }
    images[v.idx()] = t;
  }
  const double before =
    mean_error([&](std::size_t v) { return m.point(Mesh::Vertex_index(Mesh::size_type(images[v]))); });
  const std::vector<SAC::internal::Refined_image> refined = refine(images);
  const double after = mean_error([&](std::size_t v) { return point_of(refined[v]); });
  std::cout << "  scattered self-map, scale stiffness " << stiffness << ": mean error " << before << " -> " << after
            << " (" << nk << " landmarks)\n";
  EXPECT_GT(before, 0.02);
  EXPECT_LT(after, 0.3 * before);
}

// The map's local scale (internal::local_map_scales()): exactly 1 on the identity, near 1 on a
// map shifted coherently (the surface turned a little about an axis: some distances grow, others
// shrink), and smaller on the enlarged side of a copy stretched on one side (the factor
// multiplies the target's distances). With that scale, the refinement of the stretched copy's
// true map stays nearer the truth than the isometric refinement, which pulls it towards
// matching distances (not at the truth: across the transition the stretch is anisotropic, which
// one factor per vertex does not describe). Measured: 0.010 for the turn (a map scattered at
// random instead, each image three random steps off, gives 0.15: its distances are all longer);
// 0.51 for the stretch; 0.0188 -> 0.0113 for the refinement.
TEST(RefinementByLandmarks, LocalScaleOfAStretchedCopy)
{
  const Mesh a = asymmetric_blob(4);
  const Work wa(a, work_parameters());
  const Mesh& m = wa.mesh();
  const Surface sa(m);
  const SAC::Geodesic_samples& samples = sa.features().samples;
  const std::size_t nk = samples.samples.size();
  const double radius = 0.07, scale_radius = 0.07;
  // enlarged smoothly towards +x: by 1 at x <= -0.3, by 2.2 at x >= 0.3
  const double stretch = 1.2;
  Mesh stretched = m;
  for (auto v : stretched.vertices()) {
    const Point& p = stretched.point(v);
    const double t = std::clamp((p.x() + 0.3) / 0.6, 0.0, 1.0);
    const double s = 1.0 + stretch * t * t * (3.0 - 2.0 * t);
    stretched.point(v) = Point(s * p.x(), s * p.y(), s * p.z());
  }
  const Surface sb(stretched);
  const SAC::internal::Indexed_triangle_mesh connectivity(stretched);
  const double source_scale = 1.0 / std::sqrt(sa.area()), target_scale = 1.0 / std::sqrt(sb.area());
  std::vector<std::size_t> identity(m.number_of_vertices());
  std::iota(identity.begin(), identity.end(), std::size_t(0));
  auto landmark_fields = [&](const Surface& s, const std::vector<std::size_t>& images) {
    std::vector<std::size_t> landmark_images(nk);
    for (std::size_t k = 0; k < nk; ++k)
      landmark_images[k] = images[samples.samples[k]];
    return s.solver().distances_from_many_indices(landmark_images);
  };
  auto median_abs_log = [](const std::vector<double>& f) {
    std::vector<double> l;
    for (double x : f)
      l.push_back(std::abs(std::log(x)));
    std::nth_element(l.begin(), l.begin() + l.size() / 2, l.end());
    return l[l.size() / 2];
  };

  // the identity of the unstretched surface: a factor of exactly 1
  const std::vector<double> on_identity = SAC::internal::local_map_scales(
    nk, samples.distances, source_scale, landmark_fields(sa, identity), source_scale, radius, scale_radius, identity);
  for (double f : on_identity)
    ASSERT_EQ(f, 1.0);

  // turned by 0.1 radian about the z axis (each vertex to the vertex nearest its turned position)
  std::vector<std::size_t> turned(m.number_of_vertices());
  double shift = 0.0;
  for (auto v : m.vertices()) {
    const Point& p = m.point(v);
    const Point q(std::cos(0.1) * p.x() - std::sin(0.1) * p.y(), std::sin(0.1) * p.x() + std::cos(0.1) * p.y(), p.z());
    double best = std::numeric_limits<double>::infinity();
    for (auto u : m.vertices())
      if (CGAL::squared_distance(m.point(u), q) < best) {
        best = CGAL::squared_distance(m.point(u), q);
        turned[v.idx()] = u.idx();
      }
    shift += std::sqrt(CGAL::squared_distance(m.point(Mesh::Vertex_index(Mesh::size_type(turned[v.idx()]))), p));
  }
  shift *= source_scale / m.number_of_vertices();
  const double turned_log = median_abs_log(SAC::internal::local_map_scales(
    nk, samples.distances, source_scale, landmark_fields(sa, turned), source_scale, radius, scale_radius, turned));

  // the true map onto the stretched copy: the factor follows the stretch
  const std::vector<double> on_stretch = SAC::internal::local_map_scales(
    nk, samples.distances, source_scale, landmark_fields(sb, identity), target_scale, radius, scale_radius, identity);
  double low = 0.0, high = 0.0;
  std::size_t n_low = 0, n_high = 0;
  for (auto v : m.vertices()) {
    const double x = m.point(v).x();
    if (x < -0.4) {
      low += std::log(on_stretch[v.idx()]);
      ++n_low;
    } else if (x > 0.4) {
      high += std::log(on_stretch[v.idx()]);
      ++n_high;
    }
  }
  ASSERT_GT(n_low, 0u);
  ASSERT_GT(n_high, 0u);
  const double ratio = std::exp(high / n_high - low / n_low);

  // two rounds of refinement from the true map, with the landmarks' images refined too
  auto refined_error = [&](bool with_scale) {
    std::vector<std::size_t> images = identity;
    std::vector<double> factors;
    std::vector<SAC::internal::Refined_image> r;
    for (int round = 0; round < 2; ++round) {
      const auto fields = landmark_fields(sb, images);
      if (round == 0 && with_scale)
        factors = SAC::internal::local_map_scales(nk, samples.distances, source_scale, fields, target_scale, radius,
                                                  scale_radius, images);
      r = SAC::internal::refine_by_landmarks(nk, samples.distances, source_scale, fields, target_scale, connectivity,
                                             radius, std::numeric_limits<double>::infinity(), images, factors);
    }
    double sum = 0.0;
    for (auto v : stretched.vertices()) {
      const auto& f = connectivity.face_corners[r[v.idx()].face];
      Vector p(0, 0, 0);
      for (int c = 0; c < 3; ++c)
        p = p + r[v.idx()].weights[c] * (stretched.point(Mesh::Vertex_index(Mesh::size_type(f[c]))) - CGAL::ORIGIN);
      sum += std::sqrt(CGAL::squared_distance(CGAL::ORIGIN + p, stretched.point(v)));
    }
    return sum * target_scale / stretched.number_of_vertices();
  };
  const double isometric = refined_error(false), scaled = refined_error(true);
  std::cout << "  local scale: median |log| on the self-map turned by " << shift << " sqrt(area): " << turned_log
            << "; stretched copy, factor of the enlarged side over the other " << ratio
            << "; refined true map's mean error " << isometric << " (isometric) -> " << scaled
            << " (with the local scale)\n";
  EXPECT_LT(turned_log, 0.03);
  EXPECT_LT(ratio, 0.7); // the enlarged side is 2.2 times as large, the other as it was
  EXPECT_GT(isometric, 0.01);
  EXPECT_LT(scaled, 0.75 * isometric);
}

// A limb with a thumb beside its tip, mapped onto a rigidly moved copy by a map that is right
// except that the tip's disk is turned about the limb (by 120 degrees at the tip, fading to none
// at the rim, as the blends of SCAPE's hands): the refit restores the disk, and leaves a right
// map, and the turned map of a round limb without a thumb (no turn to tell), as they are.
TEST(ExtremityRefit, RestoresATurnedTipAndKeepsARightOne)
{
  using SAC::internal::Point3;
  const Vec3 limb = {1, 0, 0};
  auto shape = [&](bool thumb) {
    std::vector<Bump> bumps = {{limb, 1.2, 0.25}, {normalized3({-0.4, 1, 0.3}), 0.5, 0.3}};
    if (thumb)
      bumps.push_back({normalized3({0.95, 0, 0.31}), 0.45, 0.07});
    return bumpy_icosphere(5, bumps, thumb ? Vec3{1.0, 0.9, 0.8} : Vec3{1.0, 1.0, 1.0});
  };
  std::mt19937 gen(11);
  const symaxis_test::Rigid_motion motion = random_rigid_motion(gen, 1.5);
  for (const bool thumb : {true, false}) {
    const Mesh a = shape(thumb), b = moved(a, motion);
    const SAC::Geodesic_distance_solver<Mesh> solver(a);
    const double sa = std::sqrt(solver.total_area());
    std::size_t tip = 0; // the vertex farthest along the limb
    double farthest = -std::numeric_limits<double>::infinity();
    for (auto v : a.vertices()) {
      const double h = dot3({a.point(v).x(), a.point(v).y(), a.point(v).z()}, limb);
      if (h > farthest) {
        farthest = h;
        tip = v.idx();
      }
    }
    const std::vector<std::vector<double>> fields = {solver.distances_from_index(tip)};
    auto points = [](const Mesh& m) {
      std::vector<Point3> out;
      for (auto v : m.vertices())
        out.push_back({{m.point(v).x(), m.point(v).y(), m.point(v).z()}});
      return out;
    };
    const std::vector<Point3> pa = points(a), pb = points(b);
    SAC::internal::Extremity_refit_settings settings;
    settings.radius = 0.2; // the whole hand, thumb included
    const double rho = settings.radius * sa;
    // the true map, and the map turned about the limb's axis (through the disk's centroid)
    Vec3 c = {0, 0, 0};
    std::size_t n = 0;
    for (std::size_t v = 0; v < pa.size(); ++v)
      if (fields[0][v] < rho) {
        for (int d = 0; d < 3; ++d)
          c[d] += pa[v][d];
        ++n;
      }
    for (int d = 0; d < 3; ++d)
      c[d] /= double(n);
    const Eigen::Vector3d centre(c[0], c[1], c[2]);
    const Eigen::Vector3d axis = (Eigen::Vector3d(pa[tip][0], pa[tip][1], pa[tip][2]) - centre).normalized();
    std::vector<Point3> truth = pb, turned = pb;
    for (std::size_t v = 0; v < pa.size(); ++v) {
      if (fields[0][v] >= rho)
        continue;
      const double angle = (2.0 * CGAL_PI / 3.0) * (1.0 - fields[0][v] / rho);
      const Eigen::Vector3d x =
        centre + Eigen::AngleAxisd(angle, axis) * (Eigen::Vector3d(pa[v][0], pa[v][1], pa[v][2]) - centre);
      const Point q = motion(Point(x[0], x[1], x[2]));
      turned[v] = {{q.x(), q.y(), q.z()}};
    }
    const SAC::internal::Indexed_triangle_mesh target(b);
    auto disk_error = [&](const std::vector<Point3>& images) { // mean, over sqrt(area)
      double sum = 0.0;
      std::size_t inside = 0;
      for (std::size_t v = 0; v < pa.size(); ++v)
        if (fields[0][v] < 0.7 * rho) { // inside the rim, where the refit replaces the images fully
          sum += std::sqrt(SAC::internal::squared_distance3(images[v], truth[v]));
          ++inside;
        }
      return sum / (double(inside) * sa);
    };
    auto refit = [&](std::vector<Point3>& images) {
      return SAC::internal::refit_extremities(pa, {tip}, fields, sa, pb, target, std::sqrt(PMP::area(b)), {tip},
                                              settings, images);
    };
    std::vector<Point3> images = turned;
    const double before = disk_error(images);
    const std::vector<SAC::internal::Extremity_refit> r = refit(images);
    ASSERT_EQ(r.size(), 1u);
    const double after = disk_error(images);
    std::cout << "  " << (thumb ? "limb with a thumb" : "limb without a thumb") << ": disk of " << r[0].disk.size()
              << " vertices, ICP residual from the blend " << r[0].blend_residual << ", best " << r[0].best_residual
              << " (turn " << r[0].best_turn << ")" << (r[0].accepted ? ", refitted" : "") << "; mean error in the disk "
              << before << " -> " << after << "\n";
    EXPECT_GT(r[0].disk.size(), 100u);
    if (thumb) {
      EXPECT_TRUE(r[0].accepted);
      EXPECT_GT(before, 0.05);
      EXPECT_LT(after, 0.01);
    } else { // a round limb fits at every turn: nothing is refitted
      EXPECT_FALSE(r[0].accepted);
      EXPECT_EQ(after, before);
    }
    std::vector<Point3> right = truth; // a right map stays
    EXPECT_FALSE(refit(right)[0].accepted);
    EXPECT_EQ(disk_error(right), 0.0);
  }
}

TEST(BlendedMaps, AutomaticMapOfAnAsymmetricShapeIsTheIdentity)
{
  const Mesh a = asymmetric_blob(4);
  std::mt19937 gen(5);
  const Mesh b = moved(a, random_rigid_motion(gen, 2.0));
  const Work wa(a, work_parameters()), wb(b, work_parameters());
  const Surface sa(wa.mesh()), sb(wb.mesh());
  ASSERT_GE(sa.feature_points().size(), 3u);
  const SAC::Blended_map<Mesh> r = SAC::blended_intrinsic_map(wa, sa, wb, sb);
  const auto e = euclidean_errors(r.map, a, [&](Mesh::Vertex_index v) { return b.point(v); });
  std::cout << "  automatic: " << sa.feature_points().size() << " features, " << r.number_of_evaluated_maps
            << " maps evaluated, " << r.blended_work_triplets.size() << " blended; mean error " << e.first
            << " max " << e.second << "\n";
  EXPECT_LT(e.first, 0.01);
  EXPECT_LT(e.second, 0.1);
}

TEST(BlendedMaps, DeterministicAcrossThreadCounts)
{
  const Mesh a = asymmetric_blob(3);
  std::mt19937 gen(3);
  const Mesh b = moved(a, random_rigid_motion(gen, 1.0));
  auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const Work wa(a, SAC::parameters::number_of_work_vertices(std::size_t(642))),
      wb(b, SAC::parameters::number_of_work_vertices(std::size_t(642)));
    const Surface sa(wa.mesh()), sb(wb.mesh());
    const SAC::Blended_map<Mesh> r = SAC::blended_intrinsic_map(wa, sa, wb, sb);
    std::ostringstream out;
    r.map.write(out);
    return out.str();
  };
  const std::string one = run(1), two = run(2);
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(one, two);
}

TEST(BlendedMaps, MapFileRoundTrip)
{
  const Mesh a = asymmetric_blob(3);
  const Work wa(a, SAC::parameters::number_of_work_vertices(std::size_t(642)));
  const Surface sa(wa.mesh());
  const SAC::Blended_map<Mesh> r =
    SAC::interpolate_correspondences(wa, sa, wa, sa, {{0, 0}, {100, 100}, {300, 300}, {500, 500}});
  std::stringstream file;
  r.map.write(file);
  const SAC::Surface_map<Mesh> back = SAC::Surface_map<Mesh>::read(file, a, a, "round trip");
  for (std::size_t i = 0; i < back.size(); ++i)
    ASSERT_LT(std::sqrt(CGAL::squared_distance(back.image_point(i), r.map.image_point(i))), 1e-6);
  std::istringstream bad("0 0 0.5 0.5\n");
  EXPECT_THROW(SAC::Surface_map<Mesh>::read(bad, a, a, "bad.map"), SAC::Input_error);
}

// --- real data -------------------------------------------------------------------------------

// Triplets of ground-truth feature points (SCAPE's .pid, vertex i <-> vertex i) give maps that
// bring every feature point close to its true image.
TEST(BlendedMapsRealData, GroundTruthTripletsOnScape)
{
  SYMAXIS_REQUIRE_DATA(file_a, "klf11/SCAPE/Meshes/mesh000.off");
  SYMAXIS_REQUIRE_DATA(file_b, "klf11/SCAPE/Meshes/mesh001.off");
  SYMAXIS_REQUIRE_DATA(pid, "klf11/SCAPE/Corrs/1.pid");
  Mesh a, b;
  const SAC::Input_report ra = SAC::read_input(file_a.string(), a);
  const SAC::Input_report rb = SAC::read_input(file_b.string(), b);
  const Work wa(a), wb(b);
  const Surface sa(wa.mesh()), sb(wb.mesh());
  const SAC::Ground_truth features = SAC::to_mesh_vertices(
    SAC::read_row_ground_truth(pid.string(), pid.string(), ra.input_points.size(), rb.input_points.size()),
    ra.input_vertex_to_mesh_vertex, rb.input_vertex_to_mesh_vertex);
  ASSERT_GE(features.size(), 6u);
  // six features spread by farthest-point selection (Euclidean, on the source) make 20 triplets
  std::vector<std::size_t> chosen{0};
  while (chosen.size() < 6) {
    std::size_t best = 0;
    double best_d = -1.0;
    for (std::size_t k = 0; k < features.size(); ++k) {
      double d = 1e300;
      for (std::size_t c : chosen)
        d = std::min(d, CGAL::squared_distance(a.point(Mesh::Vertex_index(Mesh::size_type(features.pairs[k].source))),
                                               a.point(Mesh::Vertex_index(Mesh::size_type(features.pairs[c].source)))));
      if (d > best_d) {
        best_d = d;
        best = k;
      }
    }
    chosen.push_back(best);
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t k : chosen)
    pairs.emplace_back(work_vertex(wa, features.pairs[k].source), work_vertex(wb, features.pairs[k].target));
  const SAC::Blended_map<Mesh> r = SAC::interpolate_correspondences(wa, sa, wb, sb, pairs);
  const SAC::Correspondence_errors e = SAC::correspondence_errors(r.map, features);
  const SAC::Error_summary s = SAC::summarize_errors(e.errors);
  std::cout << "  " << features.size() << " features: mean " << s.mean << " max " << s.sorted_errors.back()
            << " <=0.05 " << s.fraction_below(0.05) << "\n";
  // measured 0.033 / 0.944: a hand lands on the wrong side of the wrist on one feature
  EXPECT_LT(s.mean, 0.04);
  EXPECT_GE(s.fraction_below(0.05), 0.9);
}

// The pairs of ../shared/baselines/pairs.tsv against the original BIM program's figures.
TEST(BlendedMapsRealData, AutomaticBimOnTheBaselinePairs)
{
  SYMAXIS_REQUIRE_DATA(pairs_file, "../baselines/pairs.tsv");
  const std::filesystem::path data = data_dir();
  // Pairs where this implementation is below the original program (none): measured <=0.05 /
  // <=0.25 fractions, asserted as regression floors 0.02 below. Measured with the benchmark's
  // metric (edge-graph Dijkstra, 400 pairs); the map shipped with the benchmark for
  // scape_000_001 scores 0.950 with it (test_evaluation.cpp), not 0.963.
  const std::map<std::string, Pair_figures> below = {};
  const std::vector<Baseline_pair> pairs = read_baseline_pairs(pairs_file);
  std::size_t mapped = 0;
  for (const Baseline_pair& p : pairs) {
    Mesh a, b;
    const SAC::Input_report ra = SAC::read_input((data / p.source).string(), a);
    const SAC::Input_report rb = SAC::read_input((data / p.target).string(), b);
    CGAL::Real_timer timer;
    timer.start();
    const Work wa(a), wb(b); // soups and scans of higher genus go through the genus-zero wrap
    const Surface sa(wa.mesh()), sb(wb.mesh());
    const SAC::Blended_map<Mesh> r = SAC::blended_intrinsic_map(wa, sa, wb, sb);
    const double seconds = timer.time();
    ++mapped;
    const SAC::Ground_truth gt = protocol_ground_truth(p, data, ra, rb);
    const SAC::Error_summary s =
      SAC::summarize_errors(SAC::correspondence_errors(r.map, gt, SAC::Edge_graph_dijkstra()).errors);
    expect_baseline_figures(p, s, below, std::to_string(seconds) + " s");
    expect_no_left_right_flip(p, data, ra, rb, r.map);
  }
  EXPECT_EQ(mapped, pairs.size());
}

} // namespace
