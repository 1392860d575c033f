// The symmetry-axis method end to end: generated pairs with known ground
// truth, determinism, errors, and the baseline pairs of ../shared/baselines.
#include "four_legged_shape.h"
#include "symmetric_shapes.h"
#include "baseline_pairs.h"
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>
#include <CGAL/Symmetry_axis_correspondence/evaluate_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/blended_intrinsic_map.h>
#include <CGAL/find_surface_correspondence.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Real_timer.h>

#include <tbb/global_control.h>

#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>

namespace {

using namespace symaxis_test;
namespace SAC = CGAL::Symmetry_axis_correspondence;
namespace PMP = CGAL::Polygon_mesh_processing;
using Analysis = SAC::Surface_analysis<Mesh>;

// ---- generated pairs -------------------------------------------------------------------------------

// The four-legged shape made front-back asymmetric (a smooth warp along x), so that its only
// reflective symmetry is y -> -y.
Mesh asymmetric_animal(int levels)
{
  Mesh m = four_legged_shape(levels).mesh;
  for (auto v : m.vertices()) {
    const Point& p = m.point(v);
    m.point(v) = Point(p.x() + 0.12 * p.x() * p.x(), p.y(), p.z());
  }
  return m;
}

// A smooth deformation that keeps the y -> -y symmetry: the body bent in its symmetry plane and
// the legs stretched downwards.
Point deformed(const Point& p)
{
  const double stretch = p.z() < -0.5 ? 0.25 * (p.z() + 0.5) * (p.z() + 0.5) : 0.0;
  return Point(p.x(), p.y(), p.z() + 0.12 * p.x() * p.x() - stretch);
}

// The deformed copy of `m` (same vertices and faces: vertex i corresponds to vertex i).
Mesh deformed_copy(const Mesh& m)
{
  Mesh b = m;
  for (auto v : b.vertices())
    b.point(v) = deformed(b.point(v));
  return b;
}

struct Errors
{
  double mean = 0, max = 0;
};

// |image - truth(vertex)| / sqrt(target area) over the source vertices
template <class Truth>
Errors euclidean_errors(const SAC::Surface_map<Mesh>& map, const Mesh& source, Truth truth)
{
  const double scale = std::sqrt(PMP::area(map.target_mesh()));
  Errors e;
  for (auto v : source.vertices()) {
    const double d = std::sqrt(CGAL::squared_distance(map.image_point(v.idx()), truth(v)));
    e.mean += d;
    e.max = std::max(e.max, d);
  }
  e.mean /= double(source.number_of_vertices()) * scale;
  e.max /= scale;
  return e;
}

TEST(SurfaceCorrespondence, DeformedAndRemeshedCopyWithKnownTruth)
{
  const Mesh a = asymmetric_animal(4);
  Mesh b = deformed_copy(a);
  PMP::isotropic_remeshing(faces(b), 0.8 * std::sqrt(4.0 * PMP::area(b) / (std::sqrt(3.0) * b.number_of_faces())), b);
  b.collect_garbage();
  const auto np = SAC::parameters::number_of_work_vertices(std::size_t(2600));
  const Analysis sa(a, np), sb(b, np);
  ASSERT_EQ(sa.axes().size(), 1u) << "the warped shape should have one symmetry plane";
  ASSERT_EQ(sb.axes().size(), 1u);
  // the symmetry-axis method itself, without the fallback to the Blended Intrinsic Maps
  const SAC::Surface_correspondence<Mesh> r =
    SAC::find_surface_correspondence(sa, sb, SAC::parameters::blended_intrinsic_map_fallback(false));
  EXPECT_EQ(r.method, SAC::Correspondence_method::symmetry_axes);
  EXPECT_EQ(r.blended_intrinsic_map_confidence, -1.0);
  const Errors e = euclidean_errors(r.map, a, [&](Mesh::Vertex_index v) { return deformed(a.point(v)); });
  // the mirror-image map would be as good on an exactly symmetric pair: the orientation rule
  // must pick the true one
  const Errors flipped = euclidean_errors(r.map, a, [&](Mesh::Vertex_index v) {
    const Point& p = a.point(v);
    return deformed(Point(p.x(), -p.y(), p.z()));
  });
  std::cout << "  " << a.number_of_vertices() << " -> " << b.number_of_vertices() << " vertices: "
            << r.alignment.work_vertex_pairs.size() << " axis pairs, features " << r.features_1.size() << "/"
            << r.features_2.size() << ", " << r.feature_pairs.size() << " feature pairs, " << r.number_of_triplets
            << " triplets, " << r.blended_work_triplets.size() << " blended; error mean " << e.mean << " max " << e.max
            << " (against the mirror image: " << flipped.mean << ")\n";
  EXPECT_LT(e.mean, 0.03);
  EXPECT_GT(flipped.mean, 3.0 * e.mean);
  EXPECT_GE(r.feature_pairs.size(), 4u); // the four legs
  EXPECT_GT(r.confidence, 0.5);
}

// The pair costs of cF on hand-made features: a finger bump (persistence 0.054) beside the tip
// of the left hand (0.57), on its side of the loop, whose profile is closer to the target's left
// hand (0.53) than the tip's own, and the right hands. Profiles: two axis correspondences, each
// feature at distance 0 from the first, x from the second (the profile cost of a pair is
// |x1 - x2| / 2).
TEST(SurfaceCorrespondence, FeaturePairCostsWeighThePersistenceRatio)
{
  using F = SAC::Axis_feature;
  const std::vector<F> source = {{10, 0.69, 0.57, -1, 0.59}, {11, 0.68, 0.55, +1, 0.60}, {12, 0.67, 0.054, -1, 0.60}};
  const std::vector<F> target = {{20, 0.64, 0.53, -1, 0.20}, {21, 0.62, 0.49, +1, 0.15}};
  const std::vector<std::vector<double>> d1 = {{0.0, 1.00}, {0.0, 3.00}, {0.0, 1.01}};
  const std::vector<std::vector<double>> d2 = {{0.0, 1.08}, {0.0, 3.064}};
  const std::vector<std::pair<std::size_t, std::size_t>> cc = {{0, 0}, {1, 1}};
  const double unmatched = 0.5 * 0.15; // half the default maximum_feature_pair_cost
  const double inf = std::numeric_limits<double>::infinity();
  using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

  // the distance profiles alone: the bump takes the left hand's partner
  const std::vector<double> alone = SAC::internal::feature_pair_costs(source, target, d1, d2, cc, 1.0, 1.0, false, 0.05, 0.0);
  EXPECT_NEAR(alone[0 * 2 + 0], 0.040, 1e-12);
  EXPECT_NEAR(alone[2 * 2 + 0], 0.035, 1e-12);
  EXPECT_EQ(alone[0 * 2 + 1], inf); // across sides, neither on the plane
  EXPECT_EQ(SAC::internal::assignment_with_unmatched(alone, 3, 2, unmatched), (Pairs{{1, 1}, {2, 0}}));

  // with the default weight: each hand with its own, the bump unmatched
  const std::vector<double> cost = SAC::internal::feature_pair_costs(source, target, d1, d2, cc, 1.0, 1.0, false, 0.05, 0.01);
  EXPECT_NEAR(cost[0 * 2 + 0], 0.040 + 0.01 * std::log(0.57 / 0.53), 1e-12);
  EXPECT_NEAR(cost[2 * 2 + 0], 0.035 + 0.01 * std::log(0.53 / 0.054), 1e-12);
  EXPECT_EQ(SAC::internal::assignment_with_unmatched(cost, 3, 2, unmatched), (Pairs{{0, 0}, {1, 1}}));

  // the alignment reversed swaps the sides: the source's left hand may now pair only with the
  // target's right hand
  const std::vector<double> rev = SAC::internal::feature_pair_costs(source, target, d1, d2, cc, 1.0, 1.0, true, 0.05, 0.01);
  EXPECT_EQ(rev[0 * 2 + 0], inf);
  EXPECT_LT(rev[0 * 2 + 1], inf);

  // given features have no persistence: the profiles alone
  std::vector<F> given_source = source, given_target = target;
  for (F& f : given_source)
    f.persistence = 0.0;
  for (F& f : given_target)
    f.persistence = 0.0;
  EXPECT_EQ(SAC::internal::feature_pair_costs(given_source, given_target, d1, d2, cc, 1.0, 1.0, false, 0.05, 0.01),
            alone);
}

// Hands held near the symmetry plane (FAUST tr_reg_006): within 0.05 of their mirror images,
// but their part joins the body at 0.12 from the axis (axis distance less persistence), so they
// keep the sides of their arms, though here the profiles favour the swap; a tail, which joins at
// the loop, may pair across.
TEST(SurfaceCorrespondence, AHandNearThePlaneKeepsItsSide)
{
  using F = SAC::Axis_feature;
  std::vector<F> source = {{10, 0.643, 0.526, +1, 0.012}, {11, 0.643, 0.522, -1, 0.024}};
  const std::vector<F> target = {{20, 0.676, 0.550, +1, 1.36}, {21, 0.671, 0.548, -1, 1.36}};
  const std::vector<std::vector<double>> d1 = {{0.0, 1.0}, {0.0, 1.1}};
  const std::vector<std::vector<double>> d2 = {{0.0, 1.14}, {0.0, 1.0}};
  const std::vector<std::pair<std::size_t, std::size_t>> cc = {{0, 0}, {1, 1}};
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> c = SAC::internal::feature_pair_costs(source, target, d1, d2, cc, 1.0, 1.0, false, 0.05, 0.01);
  EXPECT_EQ(c[0 * 2 + 1], inf);
  EXPECT_EQ(c[1 * 2 + 0], inf);
  EXPECT_EQ(SAC::internal::assignment_with_unmatched(c, 2, 2, 0.075),
            (std::vector<std::pair<std::size_t, std::size_t>>{{0, 0}, {1, 1}}));
  // the same features joining at the loop (persistence = axis distance: tails) may pair across,
  // and the cheaper swap wins
  for (F& f : source)
    f.persistence = f.axis_distance;
  const std::vector<double> t = SAC::internal::feature_pair_costs(source, target, d1, d2, cc, 1.0, 1.0, false, 0.05, 0.01);
  EXPECT_LT(t[0 * 2 + 1], inf);
  EXPECT_EQ(SAC::internal::assignment_with_unmatched(t, 2, 2, 0.075),
            (std::vector<std::pair<std::size_t, std::size_t>>{{0, 1}, {1, 0}}));
}

// Features on the axis (side 0: extremities of the surface on its loop, such as a tail tip the
// loop runs through) pair only with a feature of the other surface off its loop and on the
// plane (a tail whose loop passes its base), whatever the sides and the direction.
TEST(SurfaceCorrespondence, FeaturesOnTheAxisPairOnlyWithFeaturesOnThePlane)
{
  using F = SAC::Axis_feature;
  // source: a tail off the loop, on the plane (mirror 0.007), and a leg; target: a tail tip on
  // the loop, a head tip on the loop, and a leg
  const std::vector<F> source = {{10, 0.42, 0.42, +1, 0.007}, {11, 0.41, 0.41, -1, 0.30}};
  const std::vector<F> target = {{20, 0.0, 0.0, 0, 0.0}, {21, 0.0, 0.0, 0, 0.0}, {22, 0.36, 0.36, -1, 0.17}};
  const std::vector<std::vector<double>> d1 = {{0.0, 1.0}, {0.0, 2.0}};
  const std::vector<std::vector<double>> d2 = {{0.0, 1.02}, {0.0, 3.0}, {0.0, 2.04}};
  const std::vector<std::pair<std::size_t, std::size_t>> cc = {{0, 0}, {1, 1}};
  const double inf = std::numeric_limits<double>::infinity();
  for (bool reversed : {false, true}) {
    const std::vector<double> c = SAC::internal::feature_pair_costs(source, target, d1, d2, cc, 1.0, 1.0, reversed, 0.05, 0.01);
    EXPECT_NEAR(c[0 * 3 + 0], 0.01, 1e-12) << reversed; // the tail with the tail tip: profiles alone
    EXPECT_LT(c[0 * 3 + 1], inf) << reversed;           // with the head tip too: the cost tells them apart
    EXPECT_EQ(c[1 * 3 + 0], inf) << reversed;           // a leg off the plane never with the axis
    EXPECT_EQ(c[1 * 3 + 1], inf) << reversed;
  }
  EXPECT_EQ(SAC::internal::assignment_with_unmatched(
              SAC::internal::feature_pair_costs(source, target, d1, d2, cc, 1.0, 1.0, false, 0.05, 0.01), 2, 3, 0.075),
            (std::vector<std::pair<std::size_t, std::size_t>>{{0, 0}, {1, 2}}));
  // features on the axis are kept only against a surface with a feature off its loop on the
  // plane (their distance fields would be solved for nothing)
  std::vector<F> kept = target, dropped = target;
  SAC::internal::drop_unpairable_axis_features(kept, source, 0.05);
  EXPECT_EQ(kept.size(), 3u);
  SAC::internal::drop_unpairable_axis_features(dropped, std::vector<F>{source[1]}, 0.05); // the leg alone
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0].vertex, 22u);
  // two features on the axis are never paired
  const std::vector<double> both = SAC::internal::feature_pair_costs(target, target, d2, d2, {{0, 0}, {1, 1}}, 1.0, 1.0, false, 0.05, 0.01);
  EXPECT_EQ(both[0 * 3 + 0], inf);
  EXPECT_EQ(both[0 * 3 + 1], inf);
  EXPECT_NEAR(both[2 * 3 + 2], 0.0, 1e-12); // the leg with itself
}

TEST(SurfaceCorrespondence, FallbackKeepsTheMoreConfidentMap)
{
  // the pair mapped with and without the fallback, and by the Blended Intrinsic Maps alone: the
  // map kept is the one of higher confidence, unchanged
  const Mesh a = asymmetric_animal(3);
  const Mesh b = deformed_copy(a);
  const auto np = SAC::parameters::number_of_work_vertices(std::size_t(642));
  const Analysis sa(a, np), sb(b, np);
  const SAC::Surface_correspondence<Mesh> with = SAC::find_surface_correspondence(sa, sb);
  const SAC::Surface_correspondence<Mesh> without =
    SAC::find_surface_correspondence(sa, sb, SAC::parameters::blended_intrinsic_map_fallback(false));
  const SAC::Blended_map<Mesh> bim =
    SAC::blended_intrinsic_map(sa.work_mesh(), sa.conformal_surface(), sb.work_mesh(), sb.conformal_surface());
  EXPECT_THROW(SAC::find_surface_correspondence(sa, sb, SAC::parameters::feature_persistence_ratio_weight(-0.01)),
               std::invalid_argument);
  EXPECT_EQ(with.symmetry_axis_confidence, without.confidence);
  EXPECT_EQ(with.blended_intrinsic_map_confidence, bim.mean_confidence);
  EXPECT_EQ(with.confidence, std::max(without.confidence, bim.mean_confidence));
  const bool bim_kept = bim.mean_confidence > without.confidence;
  EXPECT_EQ(with.method, bim_kept ? SAC::Correspondence_method::blended_intrinsic_maps
                                  : SAC::Correspondence_method::symmetry_axes);
  std::ostringstream kept, expected;
  with.map.write(kept);
  (bim_kept ? bim.map : without.map).write(expected);
  EXPECT_EQ(kept.str(), expected.str());
  // two right maps lie close together; a disagreement bound below their distance keeps the
  // symmetry-axis map whatever the confidences, and a negative bound is refused
  EXPECT_GT(with.map_disagreement, 0.0);
  EXPECT_LT(with.map_disagreement, 0.05);
  EXPECT_EQ(without.map_disagreement, -1.0);
  // (the BIM map, a little more confident here, is the one kept, so that the bound changes the choice)
  EXPECT_EQ(with.method, SAC::Correspondence_method::blended_intrinsic_maps);
  const SAC::Surface_correspondence<Mesh> strict = SAC::find_surface_correspondence(
    sa, sb, SAC::parameters::fallback_disagreement(0.5 * with.map_disagreement));
  EXPECT_EQ(strict.method, SAC::Correspondence_method::symmetry_axes);
  EXPECT_EQ(strict.confidence, without.confidence);
  std::ostringstream strict_map, without_map;
  strict.map.write(strict_map);
  without.map.write(without_map);
  EXPECT_EQ(strict_map.str(), without_map.str());
  EXPECT_THROW(SAC::find_surface_correspondence(sa, sb, SAC::parameters::fallback_disagreement(-0.1)),
               std::invalid_argument);
  // whichever is kept, it is a good map of the pair
  const Errors e = euclidean_errors(with.map, a, [&](Mesh::Vertex_index v) { return deformed(a.point(v)); });
  EXPECT_LT(e.mean, 0.03);
  std::cout << "  confidence: symmetry axes " << without.confidence << ", Blended Intrinsic Maps "
            << bim.mean_confidence << "; the kept map's mean error " << e.mean << "\n";
}

// Two octahedra sharing a vertex have two extremities: the Blended Intrinsic Maps, which need
// three feature points, refuse the pair with an input error, and the fallback skips them.
TEST(SurfaceCorrespondence, FallbackSkipsBlendedIntrinsicMapsOnTwoFeatures)
{
  const std::string off = "OFF\n11 16 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n3 0 0\n2 1 0\n"
                          "2 -1 0\n2 0 1\n2 0 -1\n3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n"
                          "3 3 1 5\n3 0 3 5\n3 6 7 9\n3 7 0 9\n3 0 8 9\n3 8 6 9\n3 7 6 10\n3 0 7 10\n"
                          "3 8 0 10\n3 6 8 10\n";
  const std::filesystem::path file = scratch_dir("two_octahedra") / "two_octahedra.off";
  std::ofstream(file) << off;
  Mesh m;
  SAC::read_input(file.string(), m);
  const auto np = SAC::parameters::number_of_work_vertices(1500);
  const SAC::Surface_analysis<Mesh> a(m, np);
  ASSERT_LT(a.conformal_surface().feature_points().size(), 3u);
  const SAC::Surface_correspondence<Mesh> r = SAC::find_surface_correspondence(a, a);
  EXPECT_EQ(r.method, SAC::Correspondence_method::symmetry_axes);
  EXPECT_EQ(r.blended_intrinsic_map_confidence, -1);
  EXPECT_EQ(r.map.size(), num_vertices(m));
  try {
    SAC::blended_intrinsic_map(m, m, np);
    ADD_FAILURE() << "Blended Intrinsic Maps with two feature points did not throw";
  } catch (const SAC::Input_error& e) {
    EXPECT_EQ(e.problem(), SAC::Input_problem::unsupported_surface);
    EXPECT_NE(std::string(e.what()).find("at least 3 feature points"), std::string::npos) << e.what();
  }
}

TEST(SurfaceCorrespondence, GivenAxisLandmarksAndFeaturePairsReplaceTheirStages)
{
  // the stages started from the truth (the stage ablation): a few true pairs of points on the
  // axis give the alignment, the true leg tips replace cF
  const Mesh a = asymmetric_animal(3);
  Mesh b = deformed_copy(a);
  PMP::isotropic_remeshing(faces(b), 0.8 * std::sqrt(4.0 * PMP::area(b) / (std::sqrt(3.0) * b.number_of_faces())), b);
  b.collect_garbage();
  // the true image of a vertex of `a`: the vertex of `b` nearest its deformed position
  auto image = [&](std::size_t v) {
    const Point p = deformed(a.point(Mesh::Vertex_index(Mesh::size_type(v))));
    std::size_t best = 0;
    for (auto u : b.vertices())
      if (CGAL::squared_distance(b.point(u), p) < CGAL::squared_distance(b.point(Mesh::Vertex_index(Mesh::size_type(best))), p))
        best = u.idx();
    return best;
  };
  const auto np = SAC::parameters::number_of_work_vertices(std::size_t(1000));
  const Analysis sa(a, np), sb(b, np);
  ASSERT_EQ(sa.axes().size(), 1u);
  ASSERT_EQ(sb.axes().size(), 1u);
  const std::vector<std::size_t>& loop = sa.axes()[0].loop;
  auto loop_input_vertex = [&](double t) {
    return sa.work_mesh().input_vertex(loop[std::size_t(t * double(loop.size()))]);
  };
  std::vector<std::pair<std::size_t, std::size_t>> landmarks;
  for (double t : {0.0, 0.3, 0.55, 0.8})
    landmarks.emplace_back(loop_input_vertex(t), image(loop_input_vertex(t)));
  const SAC::Axis_alignment al_good = SAC::align_symmetry_axes_through_landmarks(sa, sb, landmarks);
  // a wrong pair that breaks the cyclic order: left out
  landmarks.emplace_back(loop_input_vertex(0.12), image(loop_input_vertex(0.65)));
  const SAC::Axis_alignment al = SAC::align_symmetry_axes_through_landmarks(sa, sb, landmarks);
  EXPECT_EQ(al.work_vertex_pairs, al_good.work_vertex_pairs);
  const SAC::Axis_alignment by_descriptors = SAC::align_symmetry_axes(sa.axis_descriptors(), sb.axis_descriptors());
  EXPECT_EQ(al.reversed, by_descriptors.reversed);
  ASSERT_GT(al.vertex_pairs.size(), loop.size() / 2);
  const double scale = std::sqrt(PMP::area(b));
  double mean = 0, max = 0;
  for (const auto& p : al.vertex_pairs) {
    const double d = std::sqrt(CGAL::squared_distance(deformed(a.point(Mesh::Vertex_index(Mesh::size_type(p.first)))),
                                                      b.point(Mesh::Vertex_index(Mesh::size_type(p.second))))) / scale;
    mean += d / double(al.vertex_pairs.size());
    max = std::max(max, d);
  }
  // between landmarks the positions are interpolated by arc length, which the bend of the body
  // stretches unevenly
  EXPECT_LT(mean, 0.05);
  EXPECT_LT(max, 0.12);
  EXPECT_LT(al.cost, 0.01); // the landmarks lie on the axes

  // the four leg tips: the lowest vertex of each quadrant
  std::vector<std::pair<std::size_t, std::size_t>> tips;
  for (int qx : {-1, 1})
    for (int qy : {-1, 1}) {
      std::size_t best = 0;
      double bz = std::numeric_limits<double>::infinity();
      for (auto v : a.vertices()) {
        const Point& p = a.point(v);
        if (p.x() * qx > 0 && p.y() * qy > 0 && p.z() < bz) {
          bz = p.z();
          best = v.idx();
        }
      }
      tips.emplace_back(best, image(best));
    }
  const SAC::Surface_correspondence<Mesh> r = SAC::find_surface_correspondence(
    sa, sb,
    SAC::parameters::blended_intrinsic_map_fallback(
      false, SAC::parameters::axis_landmarks(landmarks, SAC::parameters::given_feature_pairs(tips))));
  ASSERT_EQ(r.feature_pairs.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(r.feature_pairs[k], std::make_pair(k, k));
    EXPECT_NE(r.features_1[k].side, 0);
  }
  EXPECT_EQ(r.alignment.work_vertex_pairs, al.work_vertex_pairs);
  const Errors e = euclidean_errors(r.map, a, [&](Mesh::Vertex_index v) { return deformed(a.point(v)); });
  const Errors flipped = euclidean_errors(r.map, a, [&](Mesh::Vertex_index v) {
    const Point& p = a.point(v);
    return deformed(Point(p.x(), -p.y(), p.z()));
  });
  std::cout << "  alignment through " << landmarks.size() << " landmarks: " << al.vertex_pairs.size()
            << " pairs, error mean " << mean << " max " << max << "; map from them and the leg tips: error mean "
            << e.mean << " (against the mirror image " << flipped.mean << ")\n";
  EXPECT_LT(e.mean, 0.03);
  EXPECT_GT(flipped.mean, 3.0 * e.mean);

  // bad landmarks and feature pairs are reported
  const std::vector<std::pair<std::size_t, std::size_t>> two(landmarks.begin(), landmarks.begin() + 2);
  EXPECT_THROW(SAC::align_symmetry_axes_through_landmarks(sa, sb, two), std::invalid_argument);
  auto out_of_range = landmarks;
  out_of_range[1].second = b.number_of_vertices();
  EXPECT_THROW(SAC::align_symmetry_axes_through_landmarks(sa, sb, out_of_range), std::invalid_argument);
  auto bad_tips = tips;
  bad_tips[0].first = a.number_of_vertices() + 7;
  EXPECT_THROW(SAC::extrapolate_correspondences(sa, sb, al, SAC::parameters::given_feature_pairs(bad_tips)),
               std::invalid_argument);
}

TEST(SurfaceCorrespondence, DeterministicAcrossThreadCounts)
{
  const Mesh a = asymmetric_animal(3);
  const Mesh b = deformed_copy(a);
  auto run = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const SAC::Surface_correspondence<Mesh> r =
      SAC::find_surface_correspondence(a, b, SAC::parameters::number_of_work_vertices(std::size_t(642)));
    std::ostringstream out;
    r.map.write(out);
    return out.str();
  };
  const std::string one = run(1), two = run(2);
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(one, two);
}

TEST(SurfaceCorrespondence, SurfaceWithoutSymmetryIsReported)
{
  // an asymmetric blob has no symmetry plane
  const Mesh blob = bumpy_icosphere(3,
                                    {{normalized3({1, 0.2, 0.1}), 0.9, 0.25},
                                     {normalized3({-0.3, 1, 0.2}), 0.6, 0.2},
                                     {normalized3({-0.2, -0.5, -1}), 0.4, 0.3}},
                                    {1.0, 0.8, 0.7});
  const Mesh animal = asymmetric_animal(3);
  // planes only: the blob has none, whatever the intrinsic search would make of it
  const auto np = SAC::parameters::number_of_work_vertices(
    std::size_t(642), SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::extrinsic));
  const Analysis sa(animal, np), sb(blob, np);
  ASSERT_FALSE(sa.axes().empty());
  ASSERT_TRUE(sb.axes().empty()) << "the asymmetric blob got a symmetry plane";
  try {
    SAC::find_surface_correspondence(sa, sb);
    FAIL() << "no error";
  } catch (const SAC::No_symmetry_error& e) {
    EXPECT_EQ(e.surface(), 1);
    EXPECT_NE(std::string(e.what()).find("target"), std::string::npos) << e.what();
  }
}

TEST(SurfaceCorrespondence, AnalysisIsReusedAcrossPairs)
{
  // one analysis against two targets gives the same map as analysing the pair afresh
  const Mesh a = asymmetric_animal(3);
  const Mesh b = deformed_copy(a);
  const auto np = SAC::parameters::number_of_work_vertices(std::size_t(642));
  const Analysis sa(a, np), sb(b, np);
  std::ostringstream first, second, fresh;
  SAC::find_surface_correspondence(sa, sb).map.write(first);
  SAC::find_surface_correspondence(sa, sb).map.write(second);
  SAC::find_surface_correspondence(a, b, np).map.write(fresh);
  EXPECT_EQ(first.str(), second.str());
  EXPECT_EQ(first.str(), fresh.str());
}

TEST(SurfaceCorrespondence, BadSurfacesReportTheSourceFirst)
{
  // The one-call entry points analyse both surfaces at once; when both are unusable, the error
  // is about the source (as when they are analysed one after the other), whichever fails first.
  std::vector<Point> pa, pb;
  std::vector<Triangle> ta, tb;
  icosphere_soup(2, 1.0, Vector(0, 0, 0), pa, ta); // two spheres: 2 components
  icosphere_soup(2, 1.0, Vector(3, 0, 0), pa, ta);
  for (int k = 0; k < 3; ++k) // three spheres
    icosphere_soup(1, 0.5, Vector(0, 2.0 * k, 0), pb, tb);
  const Mesh a = mesh_from_soup(pa, ta), b = mesh_from_soup(pb, tb);
  const auto np =
    SAC::parameters::number_of_work_vertices(std::size_t(642), SAC::parameters::wrap_mode(SAC::Wrap_mode::never));
  for (int run = 0; run < 2; ++run) {
    for (int entry = 0; entry < 2; ++entry) {
      try {
        if (entry == 0)
          SAC::find_surface_correspondence(a, b, np);
        else
          SAC::blended_intrinsic_map(a, b, np);
        FAIL() << "no error";
      } catch (const SAC::Input_error& e) {
        EXPECT_NE(std::string(e.what()).find("2 components"), std::string::npos) << e.what();
      }
      try { // the target alone is reported when the source is fine
        if (entry == 0)
          SAC::find_surface_correspondence(icosphere(2), b, np);
        else
          SAC::blended_intrinsic_map(icosphere(2), b, np);
        FAIL() << "no error";
      } catch (const SAC::Input_error& e) {
        EXPECT_NE(std::string(e.what()).find("3 components"), std::string::npos) << e.what();
      }
    }
  }
}

// ---- the baseline pairs ----------------------------------------------------------------------------

TEST(SurfaceCorrespondenceRealData, BaselinePairs)
{
  SYMAXIS_REQUIRE_DATA(pairs_file, "../baselines/pairs.tsv");
  const std::filesystem::path data = data_dir();
  // Pairs where the method is below the original program (none), with the figures measured
  // here, asserted as regression floors 0.02 below. Without the Blended Intrinsic Maps fallback,
  // the pairs with an intrinsic axis (000_005, 002_007, cat0_cat2, centaur0_centaur1,
  // shrec07_human_1_5) depend on its quality.
  const std::map<std::string, Pair_figures> below = {};
  // The method is also no lower than the package's own BIM mode (blended_intrinsic_map() on
  // the same work meshes and analyses, `symaxis map --method bim`) on every pair, within the
  // tolerance of the floors above. Where the fallback keeps the BIM map the two must be the
  // same map (asserted exactly); where it keeps the symmetry-axis map on a near tie of the
  // confidences, the BIM map can be the better one. Pairs where the method is below its BIM mode, with the figures measured,
  // asserted as regression floors 0.02 below: on shrec07_human_1_5 the
  // symmetry-axis map is kept on confidence 0.68996 against 0.68932, and is 0.444 within 0.05
  // where the BIM map is 0.472.
  const std::map<std::string, Pair_figures> below_bim_mode = {{"shrec07_human_1_5", {0.444, 1.0}}};
  const std::vector<Baseline_pair> pairs = read_baseline_pairs(pairs_file);
  std::size_t mapped = 0;
  for (const Baseline_pair& p : pairs) {
    Mesh a, b;
    const SAC::Input_report ra = SAC::read_input((data / p.source).string(), a);
    const SAC::Input_report rb = SAC::read_input((data / p.target).string(), b);
    CGAL::Real_timer timer;
    timer.start();
    std::optional<Analysis> sa, sb;
    try {
      sa.emplace(a);
      sb.emplace(b);
    } catch (const SAC::Input_error& e) {
      std::cout << "  " << p.name << ": not mapped, " << e.what() << "\n";
      continue;
    }
    if (sa->axes().empty() || sb->axes().empty()) {
      std::cout << "  " << p.name << ": not mapped, no symmetry axis on "
                << (sa->axes().empty() ? p.source : p.target) << "\n";
      continue;
    }
    const SAC::Surface_correspondence<Mesh> r = SAC::find_surface_correspondence(*sa, *sb);
    const double seconds = timer.time();
    ++mapped;
    const SAC::Ground_truth gt = protocol_ground_truth(p, data, ra, rb);
    const SAC::Error_summary s =
      SAC::summarize_errors(SAC::correspondence_errors(r.map, gt, SAC::Edge_graph_dijkstra()).errors);
    expect_baseline_figures(p, s, below,
                            std::to_string(seconds) + " s, " + std::to_string(r.feature_pairs.size()) +
                              " feature pairs, confidence " + std::to_string(r.symmetry_axis_confidence) +
                              " (BIM " + std::to_string(r.blended_intrinsic_map_confidence) + "): " +
                              (r.method == SAC::Correspondence_method::symmetry_axes ? "symmetry-axis map" : "BIM map"));
    expect_no_left_right_flip(p, data, ra, rb, r.map);
    // the package's BIM mode on the same analyses
    const SAC::Blended_map<Mesh> bim =
      SAC::blended_intrinsic_map(sa->work_mesh(), sa->conformal_surface(), sb->work_mesh(), sb->conformal_surface());
    const SAC::Error_summary sbim =
      SAC::summarize_errors(SAC::correspondence_errors(bim.map, gt, SAC::Edge_graph_dijkstra()).errors);
    std::cout << "    BIM mode: <=0.05 " << sbim.fraction_below(0.05) << "  <=0.25 " << sbim.fraction_below(0.25)
              << "  mean " << sbim.mean;
    const auto known = below_bim_mode.find(p.name);
    if (r.method == SAC::Correspondence_method::blended_intrinsic_maps) {
      // the fallback's BIM map must be the BIM mode's map
      std::cout << "\n";
      EXPECT_EQ(s.fraction_below(0.05), sbim.fraction_below(0.05)) << p.name << ": fallback differs from the BIM mode";
      EXPECT_EQ(s.mean, sbim.mean) << p.name << ": fallback differs from the BIM mode";
    } else if (known == below_bim_mode.end()) {
      std::cout << "\n";
      EXPECT_GE(s.fraction_below(0.05), sbim.fraction_below(0.05) - 0.01) << p.name << ": below the BIM mode";
      EXPECT_GE(s.fraction_below(0.25), sbim.fraction_below(0.25) - 0.01) << p.name << ": below the BIM mode";
    } else {
      std::cout << "  (the method is below its BIM mode here: regression floor only)\n";
      EXPECT_GE(s.fraction_below(0.05), known->second.below_005 - 0.02) << p.name;
      EXPECT_GE(s.fraction_below(0.25), known->second.below_025 - 0.02) << p.name;
    }
  }
  std::cout << "  " << mapped << " of " << pairs.size() << " pairs mapped\n";
  EXPECT_EQ(mapped, pairs.size()); // every surface has an axis (extrinsic or intrinsic) and a work mesh
}

// The pairs of a gorilla and a person (../shared/baselines/pairs_nonisometric.tsv, 1-based rows
// of the BCICP dataset), with BCICP's published figures beside. The method is below BCICP within
// 0.05 on every pair, so the figures measured here are asserted as regression floors 0.02 below;
// the maps right as a whole (at least 0.9 within 0.25) must also keep their left and right, which
// the flip-tolerant errors of the dataset's mirror rows (`.sym.vts`) show.
TEST(SurfaceCorrespondenceRealData, NonisometricPairs)
{
  SYMAXIS_REQUIRE_DATA(pairs_file, "../baselines/pairs_nonisometric.tsv");
  const std::filesystem::path data = data_dir();
  const std::map<std::string, Pair_figures> measured = {
    {"tosca_noniso_gorilla_01_man_01", {0.212, 0.990}},   {"tosca_noniso_gorilla_01_woman_01", {0.200, 0.975}},
    {"tosca_noniso_gorilla_03_man_05", {0.168, 0.978}},   {"tosca_noniso_gorilla_02_woman_07", {0.180, 0.955}},
    {"tosca_noniso_man_01_gorilla_01", {0.343, 1.000}},   {"tosca_noniso_woman_01_gorilla_01", {0.297, 1.000}}};
  const std::vector<Baseline_pair> pairs = read_baseline_pairs(pairs_file, true);
  ASSERT_EQ(pairs.size(), measured.size());
  for (const Baseline_pair& p : pairs) {
    Mesh a, b;
    const SAC::Input_report ra = SAC::read_input((data / p.source).string(), a);
    const SAC::Input_report rb = SAC::read_input((data / p.target).string(), b);
    const Analysis sa(a), sb(b);
    const SAC::Surface_correspondence<Mesh> r = SAC::find_surface_correspondence(sa, sb);
    // the protocol's 400 rows, each with the mirror of its target point (the target's .sym.vts)
    ASSERT_EQ(p.kind, "rows_1based") << p.name;
    SAC::Ground_truth rows = SAC::read_row_ground_truth((data / p.file_1).string(), (data / p.file_2).string(),
                                                        ra.input_points.size(), rb.input_points.size(), 1);
    const std::string mirrors = (data / p.file_2).replace_extension(".sym.vts").string();
    const SAC::Ground_truth mirror_rows =
      SAC::read_row_ground_truth(mirrors, mirrors, rb.input_points.size(), rb.input_points.size(), 1);
    ASSERT_EQ(mirror_rows.size(), rows.size()) << mirrors;
    for (std::size_t k = 0; k < rows.size(); ++k)
      rows.pairs[k].mirror = mirror_rows.pairs[k].target;
    const SAC::Ground_truth gt = SAC::to_mesh_vertices(SAC::evenly_chosen_pairs(rows), ra.input_vertex_to_mesh_vertex,
                                                       rb.input_vertex_to_mesh_vertex);
    ASSERT_TRUE(gt.has_symmetry()) << p.name << ": no mirror read"; // else the flip check could not fail
    const SAC::Correspondence_errors e = SAC::correspondence_errors(r.map, gt, SAC::Edge_graph_dijkstra());
    const SAC::Error_summary s = SAC::summarize_errors(e.errors);
    std::cout << "  " << p.name << ": <=0.05 " << s.fraction_below(0.05) << " (BCICP " << p.original.below_005
              << ")  <=0.25 " << s.fraction_below(0.25) << " (" << p.original.below_025 << ")  mean " << s.mean
              << ", " << (r.method == SAC::Correspondence_method::symmetry_axes ? "symmetry-axis map" : "BIM map")
              << (r.alignment.turned_by_curvature ? ", direction by the curvature profiles" : "")
              << ", maps " << r.map_disagreement << " apart\n";
    const Pair_figures& floor = measured.at(p.name);
    EXPECT_GE(s.fraction_below(0.05), floor.below_005 - 0.02) << p.name;
    EXPECT_GE(s.fraction_below(0.25), floor.below_025 - 0.02) << p.name;
    if (s.fraction_below(0.25) >= 0.9) { // right as a whole: left and right kept too
      const double plain = s.mean;
      const double tolerant = SAC::summarize_errors(e.flip_tolerant_errors).mean;
      std::cout << "    mean error " << plain << ", flip-tolerant " << tolerant << "\n";
      EXPECT_LT(plain, 2.0 * tolerant) << p.name << ": left and right swapped";
    }
  }
}

// FAUST pairs with hands held near the symmetry plane, by the symmetry-axis map alone.
// tr_reg_000 -> tr_reg_001: the target holds its hands together in front of the body; without
// the persistence ratio in the feature pair costs a finger bump takes a hand's partner (0.79
// within 0.05, 0.87 within 0.25 under `symaxis eval --geodesics dijkstra`). tr_reg_006 ->
// tr_reg_008: the source holds its hands near the plane; if features within
// on_plane_feature_distance of their mirror images could pair across sides the hands would be
// swapped (0.58 and 0.67). With both (this test's Dijkstra geodesics): 0.92 and 1, 0.88 and
// 0.99.
TEST(SurfaceCorrespondenceRealData, HandsTogetherKeepTheirFeaturePairs)
{
  SYMAXIS_REQUIRE_DATA(faust, "faust/tr_reg_000.ply");
  struct Case
  {
    const char *source, *target;
    double below_005, below_025;
  };
  for (const Case& c : {Case{"tr_reg_000.ply", "tr_reg_001.ply", 0.90, 0.99}, Case{"tr_reg_006.ply", "tr_reg_008.ply", 0.85, 0.98}}) {
    Mesh a, b;
    const SAC::Input_report ra = SAC::read_input((faust.parent_path() / c.source).string(), a);
    const SAC::Input_report rb = SAC::read_input((faust.parent_path() / c.target).string(), b);
    const Analysis sa(a), sb(b);
    ASSERT_FALSE(sa.axes().empty());
    ASSERT_FALSE(sb.axes().empty());
    const SAC::Surface_correspondence<Mesh> r =
      SAC::find_surface_correspondence(sa, sb, SAC::parameters::blended_intrinsic_map_fallback(false));
    Baseline_pair p; // for the protocol's 400 pairs of the identity ground truth
    p.kind = "identity";
    const SAC::Error_summary s = SAC::summarize_errors(
      SAC::correspondence_errors(r.map, protocol_ground_truth(p, faust.parent_path(), ra, rb), SAC::Edge_graph_dijkstra())
        .errors);
    std::cout << "  faust " << c.source << " -> " << c.target << ", symmetry-axis map: <=0.05 " << s.fraction_below(0.05)
              << "  <=0.25 " << s.fraction_below(0.25) << "  mean " << s.mean << ", " << r.feature_pairs.size()
              << " feature pairs\n";
    // no tail here: every pair off the axis keeps the sides of the aligned loops
    for (const auto& f : r.feature_pairs) {
      const int s1 = r.features_1[f.first].side, s2 = r.features_2[f.second].side;
      if (s1 != 0 && s2 != 0)
        EXPECT_EQ(r.alignment.reversed ? -s1 : s1, s2) << c.source << ": a pair across sides";
    }
    EXPECT_GE(s.fraction_below(0.05), c.below_005) << c.source;
    EXPECT_GE(s.fraction_below(0.25), c.below_025) << c.source;
  }
}

// lion -> cat (sumner data, a semantic vertex map as ground truth) by the symmetry-axis map
// alone: the cat's loop runs along its tail, the lion's passes the tail's base, so the lion's
// tail tip is a feature on the plane and the cat's an extremity on its loop. Without the
// features on the axis the lion's tail goes 1.0 sqrt(area) astray (0.965 within 0.25, 0.780
// within 0.05 under `symaxis eval --geodesics dijkstra`); with them (this test): 0.795 and 1.
TEST(SurfaceCorrespondenceRealData, TailAlongOneLoopOnly)
{
  SYMAXIS_REQUIRE_DATA(source_file, "sumner/lion-00.off");
  const std::filesystem::path data = data_dir();
  Baseline_pair p;
  p.name = "lion_cat";
  p.source = "sumner/lion-00.off";
  p.target = "sumner/cat-00.off";
  p.kind = "vertex_map";
  p.file_1 = "sumner/lion2cat";
  Mesh a, b;
  const SAC::Input_report ra = SAC::read_input((data / p.source).string(), a);
  const SAC::Input_report rb = SAC::read_input((data / p.target).string(), b);
  const Analysis sa(a), sb(b);
  ASSERT_FALSE(sa.axes().empty());
  ASSERT_FALSE(sb.axes().empty());
  const SAC::Surface_correspondence<Mesh> r =
    SAC::find_surface_correspondence(sa, sb, SAC::parameters::blended_intrinsic_map_fallback(false));
  const SAC::Error_summary s = SAC::summarize_errors(
    SAC::correspondence_errors(r.map, protocol_ground_truth(p, data, ra, rb), SAC::Edge_graph_dijkstra()).errors);
  std::size_t tail_pairs = 0; // a feature off the loop with an extremity on the other loop
  for (const auto& f : r.feature_pairs)
    if (r.features_1[f.first].side != 0 && r.features_2[f.second].side == 0)
      ++tail_pairs;
  std::cout << "  lion -> cat, symmetry-axis map: <=0.05 " << s.fraction_below(0.05) << "  <=0.25 "
            << s.fraction_below(0.25) << "  mean " << s.mean << ", " << r.feature_pairs.size() << " feature pairs, "
            << tail_pairs << " with a feature on the cat's axis\n";
  EXPECT_EQ(tail_pairs, 1u);
  EXPECT_GE(s.fraction_below(0.25), 0.99);
  EXPECT_GE(s.fraction_below(0.05), 0.77);
}

} // namespace
