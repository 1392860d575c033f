// Symmetry axis alignment: descriptors and cyclic dynamic time warping.
#include "symmetric_shapes.h"
#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Axis_descriptors.h>
#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>
#include <CGAL/Symmetry_axis_correspondence/internal/cyclic_dtw.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/align_symmetry_axes.h>
#include <CGAL/extract_symmetry_axes.h>

#include <CGAL/Real_timer.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace SAC = CGAL::Symmetry_axis_correspondence;
using namespace symaxis_test;

namespace {

using Axis = SAC::Symmetry_axis<Point>;
using Descriptors = SAC::Axis_descriptors<Point>;
constexpr std::size_t Dim = Descriptors::dimension;

// A synthetic sampled axis: i.i.d. random descriptors (distance between two samples about 1.4,
// far above the gap cost, so that an exact match is the only cheap alignment).
SAC::Sampled_axis<Point> random_axis(std::size_t n, std::mt19937& gen)
{
  std::normal_distribution<double> g(0.0, 1.0 / std::sqrt(double(Dim)));
  SAC::Sampled_axis<Point> a;
  a.quality = 1;
  a.length = 1;
  for (std::size_t k = 0; k < n; ++k) {
    a.points.emplace_back(double(k), 0, 0);
    a.nearest_vertex.push_back(k);
    for (std::size_t d = 0; d < Dim; ++d)
      a.descriptors.push_back(g(gen));
  }
  return a;
}

// The axis whose sample j is sample origin[j] of `a`, plus Gaussian noise of deviation `noise`
// per feature.
SAC::Sampled_axis<Point> remapped(const SAC::Sampled_axis<Point>& a, const std::vector<std::size_t>& origin,
                                  double noise, std::mt19937& gen)
{
  std::normal_distribution<double> g(0.0, noise / std::sqrt(double(Dim)));
  SAC::Sampled_axis<Point> b;
  b.quality = a.quality;
  b.length = a.length;
  for (std::size_t j = 0; j < origin.size(); ++j) {
    b.points.push_back(a.points[origin[j]]);
    b.nearest_vertex.push_back(1000 + j);
    for (std::size_t d = 0; d < Dim; ++d)
      b.descriptors.push_back(a.descriptors[origin[j] * Dim + d] + (noise > 0 ? g(gen) : 0.0));
  }
  return b;
}

Descriptors one_axis(const SAC::Sampled_axis<Point>& a)
{
  Descriptors d;
  d.axes.push_back(a);
  return d;
}

// Straightforward Eq. 5 (three separate candidates), for comparison with the lane kernel.
double reference_dtw(const std::vector<double>& g, std::size_t na, std::size_t nb, double gap)
{
  std::vector<std::vector<double>> d(na + 1, std::vector<double>(nb + 1));
  for (std::size_t i = 0; i <= na; ++i)
    d[i][0] = double(i) * gap;
  for (std::size_t j = 0; j <= nb; ++j)
    d[0][j] = double(j) * gap;
  for (std::size_t i = 1; i <= na; ++i)
    for (std::size_t j = 1; j <= nb; ++j) {
      const double c = g[(i - 1) * nb + (j - 1)];
      d[i][j] = std::min({d[i - 1][j - 1] + c, d[i - 1][j] + std::min(c, gap), d[i][j - 1] + std::min(c, gap)});
    }
  return d[na][nb];
}

// Two alignments of the same descriptors by the two searches of the start points: the same
// choice, path and cost, and the same best start and cost for every candidate.
void expect_same_alignment(const SAC::Axis_alignment& x, const SAC::Axis_alignment& y)
{
  EXPECT_EQ(x.cost, y.cost);
  EXPECT_EQ(x.start, y.start);
  EXPECT_EQ(x.sample_pairs, y.sample_pairs);
  ASSERT_EQ(x.candidates.size(), y.candidates.size());
  for (std::size_t k = 0; k < x.candidates.size(); ++k) {
    EXPECT_EQ(x.candidates[k].cost, y.candidates[k].cost);
    EXPECT_EQ(x.candidates[k].start, y.candidates[k].start);
  }
}

} // namespace

TEST(AlignmentDtw, LaneKernelAgreesWithPlainRecurrence)
{
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(0.0, 1.2);
  for (const auto& size : std::vector<std::pair<std::size_t, std::size_t>>{{13, 19}, {30, 30}, {41, 27}}) {
    const std::size_t na = size.first, nb = size.second;
    SAC::internal::Doubled_costs c(na, nb);
    std::vector<double> base(na * nb);
    for (std::size_t i = 0; i < na; ++i)
      for (std::size_t m = 0; m < nb; ++m) {
        c.values[i * c.width + m] = float(u(gen));
        base[i * nb + m] = c.values[i * c.width + m];
      }
    c.wrap();
    std::vector<float> buffer;
    std::vector<double> lanes(SAC::internal::dtw_lanes);
    for (std::size_t s0 = 0; s0 < nb; s0 += SAC::internal::dtw_lanes) {
      SAC::internal::dtw_lane_block(c, s0, 0.5, lanes.data(), buffer);
      for (std::size_t k = 0; k < SAC::internal::dtw_lanes && s0 + k < nb; ++k) {
        const std::size_t s = s0 + k;
        std::vector<double> rotated(na * nb);
        for (std::size_t i = 0; i < na; ++i)
          for (std::size_t j = 0; j < nb; ++j)
            rotated[i * nb + j] = base[i * nb + (j + s) % nb];
        const double expected = reference_dtw(rotated, na, nb, 0.5);
        EXPECT_NEAR(lanes[k], expected, 1e-5 * expected) << na << "x" << nb << " start " << s;
        // the traceback reproduces the same value, and its path costs exactly that
        std::vector<SAC::internal::Dtw_step> path;
        const double traced = SAC::internal::dtw_traceback(c, s, 0.5, path);
        EXPECT_EQ(traced, lanes[k]);
        double sum = 0;
        for (const auto& st : path)
          sum += st.match ? c.at(st.i, st.j, s) : 0.5;
        EXPECT_NEAR(sum, traced, 1e-5 * traced);
        EXPECT_EQ(path.back().i + 1, na);
        EXPECT_EQ(path.back().j + 1, nb);
      }
    }
  }
}

// Maes' divide and conquer gives every rotation's cost, bit for bit that of the lane kernel:
// random costs (unstructured), the distances between two smooth periodic descriptor strings
// (the real case: long valleys of nearly equal cost), and constant costs (every path ties).
TEST(AlignmentDtw, DivideAndConquerEqualsEveryRotation)
{
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(0.0, 1.2);
  std::size_t compared = 0;
  for (int kind = 0; kind < 3; ++kind)
    for (const auto& size : std::vector<std::pair<std::size_t, std::size_t>>{
           {1, 1}, {1, 7}, {7, 1}, {13, 19}, {30, 30}, {41, 27}, {64, 100}, {200, 200}})
      for (double gap : {0.25, 0.5, 1.5}) {
        const std::size_t na = size.first, nb = size.second;
        SAC::internal::Doubled_costs c(na, nb);
        const double pa = u(gen) * 6.28, pb = u(gen) * 6.28;
        for (std::size_t i = 0; i < na; ++i)
          for (std::size_t m = 0; m < nb; ++m) {
            double v = 0.7;
            if (kind == 0)
              v = u(gen);
            else if (kind == 1) {
              // |x_i - y_m| for 2-D descriptors on closed curves of different phase
              const double ta = 6.283185307 * double(i) / double(na) + pa;
              const double tb = 6.283185307 * double(m) / double(nb) + pb;
              v = std::hypot(std::cos(ta) - std::cos(tb), std::sin(2 * ta) - 0.9 * std::sin(2 * tb));
            }
            c.values[i * c.width + m] = float(v);
          }
        c.wrap();
        std::vector<double> totals;
        SAC::internal::dtw_all_rotations(c, gap, totals);
        ASSERT_EQ(totals.size(), nb);
        std::vector<float> buffer;
        std::vector<double> lanes(SAC::internal::dtw_lanes);
        for (std::size_t s0 = 0; s0 < nb; s0 += SAC::internal::dtw_lanes) {
          SAC::internal::dtw_lane_block(c, s0, gap, lanes.data(), buffer);
          for (std::size_t k = 0; k < SAC::internal::dtw_lanes && s0 + k < nb; ++k) {
            EXPECT_EQ(totals[s0 + k], lanes[k]) << "kind " << kind << ", " << na << "x" << nb << ", gap " << gap
                                                << ", rotation " << s0 + k;
            ++compared;
          }
        }
      }
  EXPECT_GT(compared, 1000u);
}

TEST(AlignmentDtw, RecoversShiftAndReversalExactly)
{
  std::mt19937 gen(5);
  const std::size_t n = 120;
  const SAC::Sampled_axis<Point> a = random_axis(n, gen);
  for (bool reversed : {false, true})
    for (std::size_t shift : {std::size_t(0), std::size_t(17), std::size_t(101)}) {
      SCOPED_TRACE(std::string(reversed ? "reversed" : "forwards") + " shift " + std::to_string(shift));
      // b_j = a_{(j - shift) mod n} forwards, a_{(shift - j) mod n} backwards: a_0 = b_shift
      std::vector<std::size_t> origin(n);
      for (std::size_t j = 0; j < n; ++j)
        origin[j] = reversed ? (shift + n - j) % n : (j + n - shift) % n;
      const SAC::Axis_alignment al = SAC::align_symmetry_axes(one_axis(a), one_axis(remapped(a, origin, 0.02, gen)));
      EXPECT_EQ(al.reversed, reversed);
      EXPECT_EQ(al.start, shift);
      ASSERT_EQ(al.sample_pairs.size(), n);
      for (const auto& p : al.sample_pairs)
        EXPECT_EQ(origin[p.second], p.first);
      EXPECT_EQ(al.work_vertex_pairs.size(), n);
      EXPECT_LT(al.cost, 0.1 * double(n));
    }
}

TEST(AlignmentDtw, RemovedStretchLeavesTheRestMatched)
{
  std::mt19937 gen(9);
  const std::size_t n = 150, removed = 25, shift = 40;
  const SAC::Sampled_axis<Point> a = random_axis(n, gen);
  for (bool reversed : {false, true}) {
    SCOPED_TRACE(reversed ? "reversed" : "forwards");
    // the samples of a except a_60 .. a_84, rotated (and reversed)
    std::vector<std::size_t> kept;
    for (std::size_t k = 0; k < n; ++k)
      if (k < 60 || k >= 60 + removed)
        kept.push_back(k);
    const std::size_t m = kept.size();
    std::vector<std::size_t> origin(m);
    for (std::size_t j = 0; j < m; ++j)
      origin[j] = kept[reversed ? (shift + m - j) % m : (j + m - shift) % m];
    const SAC::Axis_alignment al = SAC::align_symmetry_axes(one_axis(a), one_axis(remapped(a, origin, 0.02, gen)));
    EXPECT_EQ(al.reversed, reversed);
    EXPECT_EQ(al.sample_pairs.size(), m);
    for (const auto& p : al.sample_pairs)
      EXPECT_EQ(origin[p.second], p.first);
    // the removed stretch costs its gaps
    EXPECT_GE(al.cost, 0.5 * double(removed));
    EXPECT_LT(al.cost, 0.5 * double(removed) + 0.1 * double(m));
  }
}

TEST(AlignmentDtw, ChoosesTheBestPairOfAxesAndIsThreadIndependent)
{
  std::mt19937 gen(21);
  const std::size_t n = 90;
  Descriptors d1, d2;
  for (int k = 0; k < 3; ++k)
    d1.axes.push_back(random_axis(n, gen));
  std::vector<std::size_t> origin(n);
  for (std::size_t j = 0; j < n; ++j)
    origin[j] = (j + n - 7) % n;
  d2.axes.push_back(random_axis(n, gen));
  d2.axes.push_back(remapped(d1.axes[2], origin, 0.05, gen));
  SAC::Axis_alignment one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = SAC::align_symmetry_axes(d1, d2);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = SAC::align_symmetry_axes(d1, d2);
  }
  EXPECT_EQ(one.axis_1, 2u);
  EXPECT_EQ(one.axis_2, 1u);
  EXPECT_FALSE(one.reversed);
  EXPECT_EQ(one.start, 7u);
  EXPECT_EQ(one.candidates.size(), 3u * 2u * 2u);
  EXPECT_EQ(one.cost, two.cost);
  EXPECT_EQ(one.sample_pairs, two.sample_pairs);
  ASSERT_EQ(one.candidates.size(), two.candidates.size());
  for (std::size_t k = 0; k < one.candidates.size(); ++k)
    EXPECT_EQ(one.candidates[k].cost, two.candidates[k].cost);
  // the vectorised search of every start gives the same alignment as the divide and conquer
  expect_same_alignment(
    SAC::align_symmetry_axes(d1, d2, SAC::parameters::cyclic_alignment(SAC::Cyclic_alignment::every_start)), one);
}

// Q = (QAxis QAxis)^a / (D + eps): a second-mesh axis of large QAxis and a poor match against
// one of QAxis 1 and a close match. Its QAxis q is set between the cost ratio r = D0/D1 and r^2,
// so that the paper's a = 1 prefers it and the default a = 1/2 prefers the close match.
TEST(AlignmentDtw, QualityExponentWeighsTheAxesAgainstTheCost)
{
  std::mt19937 gen(5);
  const std::size_t n = 80;
  Descriptors d1, d2;
  d1.axes.push_back(random_axis(n, gen));
  std::vector<std::size_t> origin(n);
  for (std::size_t j = 0; j < n; ++j)
    origin[j] = (j + 11) % n;
  d2.axes.push_back(remapped(d1.axes[0], origin, 0.6, gen)); // the poor match
  d2.axes.push_back(remapped(d1.axes[0], origin, 0.1, gen)); // the close match
  const SAC::Axis_alignment costs = SAC::align_symmetry_axes(d1, d2);
  double best_cost[2] = {1e300, 1e300}; // the best cost of each axis of d2, over directions
  for (const auto& c : costs.candidates)
    best_cost[c.axis_2] = std::min(best_cost[c.axis_2], c.cost);
  const double c0 = best_cost[0], c1 = best_cost[1];
  ASSERT_GT(c0, 1.2 * c1) << "the noisier copy must cost more";
  const double r = c0 / c1;
  d2.axes[0].quality = std::pow(r, 1.5);
  const SAC::Axis_alignment paper = SAC::align_symmetry_axes(d1, d2, SAC::parameters::axis_quality_exponent(1.0));
  const SAC::Axis_alignment mean = SAC::align_symmetry_axes(d1, d2);
  const SAC::Axis_alignment half = SAC::align_symmetry_axes(d1, d2, SAC::parameters::axis_quality_exponent(0.5));
  EXPECT_EQ(paper.axis_2, 0u);
  EXPECT_EQ(mean.axis_2, 1u);
  EXPECT_EQ(half.axis_2, 1u);
  EXPECT_EQ(mean.start, n - 11); // B's sample j is A's j + 11: A's 0 is B's n - 11
  EXPECT_NEAR(paper.score, d2.axes[0].quality / (paper.cost + 1e-9), 1e-12 * paper.score);
  EXPECT_NEAR(mean.score, 1.0 / (mean.cost + 1e-9), 1e-12 * mean.score);
  // the cost alone (a = 0) also takes the close match; a negative exponent is refused
  EXPECT_EQ(SAC::align_symmetry_axes(d1, d2, SAC::parameters::axis_quality_exponent(0.0)).axis_2, 1u);
  EXPECT_THROW(SAC::align_symmetry_axes(d1, d2, SAC::parameters::axis_quality_exponent(-1.0)), std::invalid_argument);
  // a negative QAxis counts as 0 (score 0, not NaN): the other axis is chosen
  d2.axes[0].quality = -2.0;
  d2.axes[1].quality = 1e-3;
  const SAC::Axis_alignment negative = SAC::align_symmetry_axes(d1, d2);
  EXPECT_EQ(negative.axis_2, 1u);
  for (const auto& c : negative.candidates)
    EXPECT_TRUE(c.score >= 0.0) << "score " << c.score;
}

TEST(AlignmentDtw, CurvatureProfilesTurnTheDirection)
{
  // B's distance histograms are those of A traversed backwards, its curvature profiles those of
  // A forwards with a shift: the whole descriptors prefer the backwards direction, the curvature
  // profiles alone the forwards one by far, and they decide unless the margin forbids it
  std::mt19937 gen(9);
  const std::size_t n = 90, shift = 23, first = Descriptors::histogram_bins;
  const SAC::Sampled_axis<Point> a = random_axis(n, gen);
  std::vector<std::size_t> forwards(n), backwards(n);
  for (std::size_t j = 0; j < n; ++j) {
    forwards[j] = (j + n - shift) % n;
    backwards[j] = (shift + n - j) % n;
  }
  const SAC::Sampled_axis<Point> f = remapped(a, forwards, 0.02, gen);
  SAC::Sampled_axis<Point> b = remapped(a, backwards, 0.02, gen);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t d = first; d < Dim; ++d)
      b.descriptors[j * Dim + d] = f.descriptors[j * Dim + d];
  const SAC::Axis_alignment whole =
    SAC::align_symmetry_axes(one_axis(a), one_axis(b), SAC::parameters::curvature_direction_margin(1.0));
  EXPECT_TRUE(whole.reversed);
  EXPECT_FALSE(whole.turned_by_curvature);
  const SAC::Axis_alignment turned = SAC::align_symmetry_axes(one_axis(a), one_axis(b));
  EXPECT_FALSE(turned.reversed);
  EXPECT_TRUE(turned.turned_by_curvature);
  EXPECT_EQ(turned.start, shift);
  ASSERT_EQ(turned.candidates.size(), 2u);
  EXPECT_EQ(turned.cost, turned.candidates[0].cost); // the forwards candidate, kept as it is
  EXPECT_EQ(turned.score, turned.candidates[0].score);
  EXPECT_GT(turned.cost, whole.cost);
  // a copy whose every block agrees is never turned; a negative margin is refused
  const SAC::Axis_alignment plain = SAC::align_symmetry_axes(one_axis(a), one_axis(f));
  EXPECT_FALSE(plain.reversed);
  EXPECT_FALSE(plain.turned_by_curvature);
  EXPECT_THROW(SAC::align_symmetry_axes(one_axis(a), one_axis(b), SAC::parameters::curvature_direction_margin(-0.1)),
               std::invalid_argument);
}

TEST(AlignmentDescriptors, EquatorOfASphere)
{
  // the equator of a sphere as an axis (a polyline near the surface; its loop is left to the
  // nearest vertices): every curvature feature is the same all along it, and positive (convex)
  const Mesh mesh = icosphere(4);
  const SAC::Geodesic_distance_solver<Mesh> solver(mesh);
  const SAC::Geodesic_samples samples = SAC::compute_farthest_point_samples(solver, SAC::parameters::number_of_samples(64));
  Axis axis;
  const double pi = std::acos(-1.0);
  for (int k = 0; k < 100; ++k)
    axis.polyline.emplace_back(std::cos(2 * pi * k / 100), std::sin(2 * pi * k / 100), 0.0);
  axis.quality = 1;
  const std::size_t n = 40;
  const Descriptors d = SAC::compute_axis_descriptors(mesh, std::vector<Axis>{axis}, samples,
                                                      SAC::parameters::number_of_axis_samples(n));
  ASSERT_EQ(d.axes.size(), 1u);
  ASSERT_EQ(d.axes[0].descriptors.size(), n * Dim);
  for (double x : d.axes[0].descriptors)
    ASSERT_TRUE(std::isfinite(x));
  // on a sphere every curvature feature is the same along the equator, and positive (convex)
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t s = 0; s < 20; ++s) {
      EXPECT_NEAR(d.axes[0].descriptors[k * Dim + 32 + s], d.axes[0].descriptors[32 + s], 0.06);
      EXPECT_GT(d.axes[0].descriptors[k * Dim + 32 + s], 0.0);
    }
  // each histogram bin has zero mean over the axis
  for (std::size_t b = 0; b < 32; ++b) {
    double mean = 0;
    for (std::size_t k = 0; k < n; ++k)
      mean += d.axes[0].descriptors[k * Dim + b];
    EXPECT_NEAR(mean / double(n), 0.0, 1e-9);
  }
}

namespace {

Mesh mirror_shape(int levels)
{
  std::mt19937 gen(8);
  return bumpy_icosphere(levels, mirror_bumps(gen, 3, 1));
}

} // namespace

TEST(AlignmentMesh, MirrorShapeAlignsWithAMovedRetessellatedCopy)
{
  // the same shape at two tessellations (10242 vertices untouched; 2562 remeshed to ~10000),
  // the second moved: the aligned axis pairs must be the same surface points
  const Mesh a = mirror_shape(5);
  std::mt19937 gen(4);
  const Rigid_motion motion = random_rigid_motion(gen, 3.0);
  const Mesh b = moved(mirror_shape(4), motion);
  const SAC::Work_mesh<Mesh> wa(a), wb(b);
  std::vector<Axis> axa, axb;
  SAC::extract_symmetry_axes(wa, std::back_inserter(axa));
  SAC::extract_symmetry_axes(wb, std::back_inserter(axb));
  ASSERT_EQ(axa.size(), 1u);
  ASSERT_EQ(axb.size(), 1u);
  const SAC::Axis_alignment al = SAC::align_symmetry_axes(wa, axa, wb, axb);
  const double s = std::sqrt(wa.input_area());
  // about one pair per axis vertex (200 samples, fewer loop vertices: duplicates removed)
  ASSERT_GT(al.work_vertex_pairs.size(), std::min(axa[0].loop.size(), axb[0].loop.size()) / 2);
  double worst = 0, sum = 0;
  for (const auto& p : al.work_vertex_pairs) {
    const Point pa = motion(wa.mesh().point(Mesh::Vertex_index(Mesh::size_type(p.first))));
    const Point pb = wb.mesh().point(Mesh::Vertex_index(Mesh::size_type(p.second)));
    const double d = std::sqrt(CGAL::squared_distance(pa, pb)) / s;
    worst = std::max(worst, d);
    sum += d;
  }
  std::cout << "mirror shape vs moved retessellated copy: " << al.work_vertex_pairs.size()
            << " vertex pairs, cost " << al.cost << (al.reversed ? " reversed" : " forwards")
            << ", mean distance " << sum / double(al.work_vertex_pairs.size()) << ", max " << worst
            << " sqrt(area)\n";
  EXPECT_LT(sum / double(al.work_vertex_pairs.size()), 0.02);
  EXPECT_LT(worst, 0.06);
  // input pairs: the work meshes of a are the input itself
  ASSERT_FALSE(al.vertex_pairs.empty());
  for (const auto& p : al.vertex_pairs) {
    EXPECT_LT(p.first, num_vertices(a));
    EXPECT_LT(p.second, num_vertices(b));
  }
}

// ---------------------------------------------------------------------------------------------
// Real data

namespace {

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
  for (const auto& r : read_index_lines(f))
    ids.push_back(r.front());
  return ids;
}

// Everything the alignment needs of one mesh, computed once.
struct Prepared
{
  Mesh input;
  SAC::Input_report report;
  std::unique_ptr<SAC::Work_mesh<Mesh>> work;
  std::vector<Axis> axes;
  std::unique_ptr<SAC::Geodesic_distance_solver<Mesh>> solver;
  SAC::Geodesic_samples samples;
  Descriptors descriptors;
  double seconds = 0, descriptor_seconds = 0;
  bool intrinsic = false; // no plane: intrinsic axes
  bool relaxed = false;   // neither: planes of the paper's threshold 0.03
};

std::unique_ptr<Prepared> prepare(const std::filesystem::path& file)
{
  auto p = std::make_unique<Prepared>();
  CGAL::Real_timer t;
  t.start();
  p->report = SAC::read_input(file.string(), p->input);
  p->work = std::make_unique<SAC::Work_mesh<Mesh>>(p->input, SAC::parameters::allow_higher_genus(true));
  // the method's own axes: extrinsic ones, else intrinsic ones (posed shapes); a mesh with
  // neither is still aligned on the planes of the paper's relaxed threshold 0.03
  const auto extrinsic = SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::extrinsic);
  SAC::extract_symmetry_axes(*p->work, std::back_inserter(p->axes), extrinsic);
  if (p->axes.empty()) {
    SAC::extract_symmetry_axes(*p->work, std::back_inserter(p->axes),
                               SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::intrinsic));
    p->intrinsic = !p->axes.empty();
  }
  if (p->axes.empty()) {
    SAC::extract_symmetry_axes(*p->work, std::back_inserter(p->axes), SAC::parameters::symmetry_threshold(0.03, extrinsic));
    p->relaxed = true;
  }
  p->solver = std::make_unique<SAC::Geodesic_distance_solver<Mesh>>(p->work->mesh());
  p->samples = SAC::compute_farthest_point_samples(*p->solver);
  p->seconds = t.time();
  t.reset();
  if (!p->axes.empty())
    p->descriptors = SAC::compute_axis_descriptors(p->work->mesh(), p->axes, p->samples);
  p->descriptor_seconds = t.time();
  return p;
}

// Fractional sample index of the point of the closed sample polyline nearest to q.
double axis_parameter(const std::vector<Point>& s, const Point& q, double* distance = nullptr)
{
  double best = 1e300, t = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Vector e = s[(k + 1) % s.size()] - s[k];
    const double l2 = e.squared_length();
    const double f = l2 > 0 ? std::clamp((q - s[k]) * e / l2, 0.0, 1.0) : 0.0;
    const double d = CGAL::squared_distance(q, s[k] + f * e);
    if (d < best) {
      best = d;
      t = double(k) + f;
    }
  }
  if (distance)
    *distance = std::sqrt(best);
  return t;
}

Point axis_point(const std::vector<Point>& s, double t)
{
  const std::size_t n = s.size();
  t = std::fmod(std::fmod(t, double(n)) + double(n), double(n));
  const std::size_t k = std::size_t(t) % n;
  const double f = t - std::floor(t);
  return s[k] + f * (s[(k + 1) % n] - s[k]);
}

// The image of parameter t1 of the first axis: linear interpolation between the two aligned
// sample pairs around it, cyclically, in the alignment's direction.
double map_parameter(const SAC::Axis_alignment& al, double t1)
{
  const auto& p = al.sample_pairs;
  if (p.empty())
    return 0;
  const double n1 = double(al.number_of_samples_1), n2 = double(al.number_of_samples_2);
  std::size_t k = p.size() - 1; // the pair at or before t1 (cyclically)
  for (std::size_t q = 0; q < p.size(); ++q)
    if (double(p[q].first) <= t1)
      k = q;
  const auto& a = p[k];
  const auto& b = p[(k + 1) % p.size()];
  double di = double(b.first) - double(a.first);
  if (di <= 0)
    di += n1;
  double ti = t1 - double(a.first);
  if (ti < 0)
    ti += n1;
  double dj = double(b.second) - double(a.second);
  if (al.reversed) {
    dj = -dj;
    if (dj < 0)
      dj += n2;
    dj = -dj;
  } else if (dj < 0)
    dj += n2;
  return double(a.second) + (ti / di) * dj;
}

struct Real_pair
{
  std::string a, b;      // mesh files under the data folder
  std::string features;  // .pid
  std::string symmetry;  // .sym.info
  bool held_out = false; // not one of the 14 asserted pairs: counted, not asserted one by one
};

} // namespace

TEST(AlignmentRealData, OnAxisGroundTruthFeatures)
{
  const std::filesystem::path dir = data_dir();
  if (dir.empty())
    GTEST_SKIP() << "shared data folder absent (set SYMAXIS_DATA_DIR): skipping the real-data alignment";
  std::vector<Real_pair> pairs;
  for (int k = 1; k <= 9; ++k)
    pairs.push_back({"klf11/SCAPE/Meshes/mesh000.off", "klf11/SCAPE/Meshes/mesh00" + std::to_string(k) + ".off",
                     "klf11/SCAPE/Corrs/1.pid", "klf11/SCAPE/Corrs/1.sym.info"});
  const std::string t = "klf11/TOSCA/";
  for (const auto& c : std::vector<std::array<std::string, 3>>{{"cat", "0", "1"}, {"cat", "0", "2"}, {"dog", "0", "1"},
                                                               {"horse", "0", "5"}, {"wolf", "0", "1"}, {"centaur", "0", "1"}})
    pairs.push_back({t + "Meshes/" + c[0] + c[1] + ".off", t + "Meshes/" + c[0] + c[2] + ".off",
                     t + "Corrs/" + c[0] + ".pid", t + "Corrs/" + c[0] + ".sym.info"});
  // Held-out pairs, not used to choose any setting: other sources for SCAPE, the other TOSCA
  // classes and pairs, and some of the 14 asserted pairs the other way round. A setting tuned on
  // the 14 pairs alone can win there and lose elsewhere ("What was tried" in benchmark/README.md).
  for (const std::string& src : {std::string("1"), std::string("5")})
    for (int k = 0; k <= 9; ++k)
      if (k != 4 && std::to_string(k) != src)
        pairs.push_back({"klf11/SCAPE/Meshes/mesh00" + src + ".off", "klf11/SCAPE/Meshes/mesh00" + std::to_string(k) + ".off",
                         "klf11/SCAPE/Corrs/1.pid", "klf11/SCAPE/Corrs/1.sym.info", true});
  for (const auto& c : std::vector<std::array<std::string, 3>>{
         {"cat", "1", "2"}, {"cat", "2", "1"}, {"david", "0", "1"}, {"gorilla", "1", "5"}, {"michael", "0", "1"},
         {"victoria", "0", "1"}, {"wolf", "0", "2"}, {"wolf", "1", "2"}, {"horse", "5", "0"}, {"centaur", "1", "0"},
         {"dog", "1", "0"}})
    pairs.push_back({t + "Meshes/" + c[0] + c[1] + ".off", t + "Meshes/" + c[0] + c[2] + ".off",
                     t + "Corrs/" + c[0] + ".pid", t + "Corrs/" + c[0] + ".sym.info", true});

  std::map<std::string, std::unique_ptr<Prepared>> cache;
  std::size_t evaluated = 0, not_evaluated = 0, held_out = 0, held_out_passed = 0;
  auto get = [&](const std::string& f) -> Prepared& {
    auto it = cache.find(f);
    if (it == cache.end())
      it = cache.emplace(f, prepare(dir / f)).first;
    return *it->second;
  };
  std::ostringstream table;
  table << std::fixed << std::setprecision(4);
  table << std::left << std::setw(22) << "pair" << std::right << std::setw(6) << "axes" << std::setw(7) << "chosen"
        << std::setw(5) << "dir" << std::setw(9) << "cost" << std::setw(7) << "pairs" << std::setw(4) << "on"
        << std::setw(9) << "off A" << std::setw(9) << "off B" << std::setw(9) << "mean" << std::setw(9) << "max" << std::setw(9) << "reach" << std::setw(8)
        << "winding" << std::setw(8) << "desc s" << std::setw(8) << "align s"
        << "   (geodesic over sqrt(area); off A/B: largest distance of a feature to the chosen axis;\n"
        << "   reach: the largest geodesic distance of a true partner from B's chosen axis, the least\n"
        << "   largest error that any alignment onto that axis can have;\n"
        << "   i: a mesh with intrinsic axes; *: a mesh with neither kind at the calibrated threshold,\n"
        << "   aligned on its planes of the paper's threshold 0.03)\n";
  for (const Real_pair& rp : pairs) {
    const std::string name = std::filesystem::path(rp.a).stem().string() + "->" + std::filesystem::path(rp.b).stem().string();
    SCOPED_TRACE(name);
    if (!std::filesystem::exists(dir / rp.a) || !std::filesystem::exists(dir / rp.b)) {
      table << std::left << std::setw(22) << name << " missing files\n";
      continue;
    }
    Prepared& A = get(rp.a);
    Prepared& B = get(rp.b);
    if (A.axes.empty() || B.axes.empty()) {
      // not an alignment failure: no axis of any kind (the pair is reported, not evaluated)
      table << std::left << std::setw(22) << name << " not evaluated: no symmetry axis on "
            << (A.axes.empty() ? rp.a : rp.b) << "\n";
      ++not_evaluated;
      continue;
    }
    evaluated += !rp.held_out;
    CGAL::Real_timer timer;
    timer.start();
    const SAC::Axis_alignment al = SAC::align_symmetry_axes(A.descriptors, B.descriptors);
    const double align_seconds = timer.time();
    // on real descriptors too, both searches of the start points give every candidate's cost
    expect_same_alignment(SAC::align_symmetry_axes(A.descriptors, B.descriptors,
                                                   SAC::parameters::cyclic_alignment(SAC::Cyclic_alignment::every_start)),
                          al);
    // diagnostics of a failure: the largest feature error of the best alignment of each pair of
    // axes and direction alone (was another choice right?)
    auto worst_error = [&](const SAC::Axis_alignment& x, const Descriptors& da, const Descriptors& db) {
      double w = 0;
      const std::vector<std::size_t> fid = read_feature_ids(dir / rp.features);
      for (const auto& row : read_index_lines(dir / rp.symmetry)) {
        if (row.size() != 1)
          continue;
        const std::size_t id = fid.at(row[0]);
        const Point q1 = A.work->point_on_work_mesh(A.work->input_vertex_location(A.report.input_vertex_to_mesh_vertex.at(id)));
        const Point q2 = B.work->point_on_work_mesh(B.work->input_vertex_location(B.report.input_vertex_to_mesh_vertex.at(id)));
        const Point im = axis_point(db.axes[x.axis_2].points, map_parameter(x, axis_parameter(da.axes[x.axis_1].points, q1)));
        w = std::max(w, B.solver->distances_from_index(nearest_vertex(B.work->mesh(), q2))[nearest_vertex(B.work->mesh(), im)] /
                          std::sqrt(db.area));
      }
      return w;
    };
    const std::vector<Point>& sa = A.descriptors.axes[al.axis_1].points;
    const std::vector<Point>& sb = B.descriptors.axes[al.axis_2].points;
    const std::vector<std::size_t> ids = read_feature_ids(dir / rp.features);
    const double sqrt_area = std::sqrt(B.descriptors.area);
    double worst = 0, sum = 0, off_axis = 0, off_axis_b = 0, winding_sum = 0, reach = 0;
    std::size_t on = 0;
    std::vector<std::pair<double, double>> t1_pos; // (t1, aligned position of the true partner)
    std::ostringstream details;
    for (const auto& row : read_index_lines(dir / rp.symmetry)) {
      if (row.size() != 1)
        continue;
      ASSERT_LT(row[0], ids.size());
      const std::size_t id = ids[row[0]];
      const std::size_t v1 = A.report.input_vertex_to_mesh_vertex.at(id);
      const std::size_t v2 = B.report.input_vertex_to_mesh_vertex.at(id);
      ASSERT_NE(v1, SAC::Input_report::no_vertex);
      ASSERT_NE(v2, SAC::Input_report::no_vertex);
      const Point p1 = A.work->point_on_work_mesh(A.work->input_vertex_location(v1));
      const Point p2 = B.work->point_on_work_mesh(B.work->input_vertex_location(v2));
      double d1 = 0;
      const double t1 = axis_parameter(sa, p1, &d1);
      off_axis = std::max(off_axis, d1 / std::sqrt(A.descriptors.area));
      const Point image = axis_point(sb, map_parameter(al, t1));
      const std::size_t truth = nearest_vertex(B.work->mesh(), p2);
      const std::size_t got = nearest_vertex(B.work->mesh(), image);
      const std::vector<double> from_truth = B.solver->distances_from_index(truth);
      const double g = from_truth[got] / sqrt_area;
      // the least error of any alignment onto this axis (up to the spacing of its samples): the
      // true partner's distance from it
      double nearest_sample = std::numeric_limits<double>::infinity();
      for (std::size_t v : B.descriptors.axes[al.axis_2].nearest_vertex)
        nearest_sample = std::min(nearest_sample, from_truth[v] / sqrt_area);
      reach = std::max(reach, nearest_sample);
      if (g > 0.05)
        details << "  feature " << row[0] << " (vertex " << id << "): " << g << " sqrt(area)\n";
      worst = std::max(worst, g);
      sum += g;
      ++on;
      double d2 = 0;
      const double t2 = axis_parameter(sb, p2, &d2);
      off_axis_b = std::max(off_axis_b, d2 / sqrt_area);
      const double n2 = double(al.number_of_samples_2);
      double pos = al.reversed ? double(al.start) - t2 : t2 - double(al.start);
      pos = std::fmod(std::fmod(pos, n2) + n2, n2);
      t1_pos.emplace_back(t1, pos);
    }
    ASSERT_GT(on, 0u);
    // the true partners, in the order of the features along axis 1, must go once around axis 2
    // in the alignment's direction (-1: the alignment runs backwards)
    std::sort(t1_pos.begin(), t1_pos.end());
    const double n2 = double(al.number_of_samples_2);
    for (std::size_t k = 0; k < t1_pos.size(); ++k) {
      double step = t1_pos[(k + 1) % t1_pos.size()].second - t1_pos[k].second;
      step = std::fmod(std::fmod(step, n2) + n2, n2);
      if (step > n2 / 2)
        step -= n2;
      winding_sum += step;
    }
    const long winding = std::lround(winding_sum / n2);
    if (worst > 0.05 || winding != 1)
      for (std::size_t i = 0; i < A.axes.size(); ++i)
        for (std::size_t j = 0; j < B.axes.size(); ++j) {
          Descriptors da, db;
          da.axes.push_back(A.descriptors.axes[i]);
          da.area = A.descriptors.area;
          db.axes.push_back(B.descriptors.axes[j]);
          db.area = B.descriptors.area;
          const SAC::Axis_alignment x = SAC::align_symmetry_axes(da, db);
          details << "  alone: axes " << i << "," << j << " (QAxis " << A.axes[i].quality << ", " << B.axes[j].quality
                  << ") best " << (x.reversed ? "rev" : "fwd") << " cost " << x.cost << " score " << x.score
                  << ": largest feature error " << worst_error(x, da, db) << "\n";
        }
    // Pairs above the 0.05 floor, with their measured largest errors. All but dog0->dog1 have
    // intrinsic axes on their second mesh; dog0->dog1 misses by one feature (the middle of the
    // belly); cat2's and centaur1's axes cut across the base of the tail.
    // All five are failures of the alignment, not of the axes: every true partner lies within
    // 0.013 (mesh007) to 0.048 (mesh006) sqrt(area) of B's chosen axis (the table's reach).
    // Their measured errors are regression ceilings; every
    // other pair must meet the floor, and all must run forwards.
    static const std::map<std::string, double> known_shortfalls = {
      {"mesh000->mesh006", 0.053}, {"mesh000->mesh007", 0.130}, {"cat0->cat2", 0.348},
      {"dog0->dog1", 0.068},       {"centaur0->centaur1", 0.147}};
    const auto known = known_shortfalls.find(name);
    // the axes themselves allow the floor on every one of the 14 pairs: their failures are
    // the alignment's
    if (!rp.held_out)
      EXPECT_LE(reach, 0.05) << "B's chosen axis passes farther than 0.05 sqrt(area) from a true partner";
    if (rp.held_out) {
      ++held_out;
      held_out_passed += worst <= 0.05 && winding == 1;
    } else if (known == known_shortfalls.end()) {
      EXPECT_LE(worst, 0.05) << details.str();
      EXPECT_EQ(winding, 1) << "the alignment runs backwards";
    } else {
      EXPECT_LE(worst, known->second + 0.02) << "regression on a pair below the floor\n" << details.str();
      EXPECT_EQ(winding, 1) << "the alignment runs backwards";
    }
    table << std::left << std::setw(22) << (name + (A.relaxed || B.relaxed ? " *" : (A.intrinsic || B.intrinsic ? " i" : ""))) << std::right
          << std::setw(3) << A.axes.size() << "x"
          << std::setw(2) << B.axes.size() << std::setw(4) << al.axis_1 << "," << al.axis_2 << std::setw(5)
          << (al.reversed ? "rev" : "fwd") << std::setw(9) << std::setprecision(2) << al.cost
          << std::setprecision(4) << std::setw(7) << al.work_vertex_pairs.size() << std::setw(4) << on
          << std::setw(9) << off_axis << std::setw(9) << off_axis_b << std::setw(9) << sum / double(on) << std::setw(9) << worst << std::setw(9) << reach
          << std::setw(8) << winding << std::setw(8) << std::setprecision(3)
          << A.descriptor_seconds + B.descriptor_seconds << std::setw(8) << align_seconds << std::setprecision(4)
          << (worst > 0.05 || winding != 1 ? (rp.held_out ? "  miss (held out)" : "  FAIL") : "") << "\n"
          << details.str();
  }
  table << evaluated << " of the 14 pairs evaluated, " << not_evaluated << " without an axis on one side; "
        << held_out_passed << " of the " << held_out << " held-out pairs within 0.05 and forwards\n";
  std::cout << table.str();
  EXPECT_GT(evaluated, 0u);
  // measured: 12 of 27 (10 with the paper's Q, which picks mesh003's wrong axis);
  // asserted when every held-out pair could be evaluated
  const std::size_t listed = std::size_t(std::count_if(pairs.begin(), pairs.end(), [](const Real_pair& p) { return p.held_out; }));
  if (held_out == listed) {
    EXPECT_GE(held_out_passed, 12u) << "fewer held-out pairs aligned";
  }
}
