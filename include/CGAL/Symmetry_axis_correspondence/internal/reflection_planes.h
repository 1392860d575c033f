// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_REFLECTION_PLANES_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_REFLECTION_PLANES_H

// Global reflective symmetry planes of a surface: PCA candidates and extra starting planes,
// scored by the mean distance delta between reflected surface samples and the surface, and
// refined by reflective ICP; the extrinsic axes are the axis curves of the accepted planes.

#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/axis_extraction.h>
#include <CGAL/Symmetry_axis_correspondence/internal/nearest_vertex.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Dense>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// Uniform samples of the surface by area, deterministic for a given mesh and seed (the mapping
// from the generator's integers to doubles is written out, so it does not depend on the
// standard library's distributions).
template <class TriangleMesh, class VPM>
std::vector<Eigen::Vector3d> uniform_surface_samples(const TriangleMesh& tm, VPM vpm,
                                                     std::size_t n, std::uint64_t seed)
{
  std::vector<std::array<Eigen::Vector3d, 3>> tri;
  std::vector<double> cdf;
  double total = 0;
  for (auto f : faces(tm)) {
    std::array<Eigen::Vector3d, 3> t;
    int k = 0;
    for (auto v : vertices_around_face(halfedge(f, tm), tm)) {
      const auto& p = get(vpm, v);
      t[k++] = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    }
    total += 0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm();
    tri.push_back(t);
    cdf.push_back(total);
  }
  std::mt19937_64 gen(seed);
  auto unit = [&gen]() { return double(gen() >> 11) * (1.0 / 9007199254740992.0); };
  std::vector<Eigen::Vector3d> samples;
  samples.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = unit() * total;
    std::size_t f = std::size_t(std::upper_bound(cdf.begin(), cdf.end(), r) - cdf.begin());
    f = std::min(f, tri.size() - 1);
    double a = unit(), b = unit();
    if (a + b > 1) {
      a = 1 - a;
      b = 1 - b;
    }
    const auto& t = tri[f];
    samples.push_back(t[0] + a * (t[1] - t[0]) + b * (t[2] - t[0]));
  }
  return samples;
}

inline Eigen::Vector3d reflect(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double d)
{
  return p - 2.0 * (n.dot(p) - d) * n;
}

template <class TriangleMesh, class VPM>
class Reflection_plane_finder
{
  using Point = typename boost::property_traits<VPM>::value_type;
  using Tree = Face_tree<TriangleMesh, VPM>;

public:
  Reflection_plane_finder(const Tree& tree, double area) : m_tree(tree), m_area(area) {}

  // distances |reflect(p_i) - surface| and the closest points, in parallel, in sample order.
  // With `use_hints`, `closest` holds the closest points for a nearby plane (the previous ICP
  // iteration): each starts the tree's search, which then visits far fewer boxes than from the
  // tree's own nearest-vertex hint. The point found is at the same (least) distance: the same
  // point unless two are exactly as close.
  void reflect_and_match(const std::vector<Eigen::Vector3d>& samples, const Eigen::Vector3d& n,
                         double d, std::vector<Eigen::Vector3d>& closest,
                         std::vector<double>& residual, bool use_hints = false) const
  {
    use_hints = use_hints && closest.size() == samples.size();
    closest.resize(samples.size());
    residual.resize(samples.size());
    tbb::parallel_for(std::size_t(0), samples.size(), [&](std::size_t i) {
      const Eigen::Vector3d r = reflect(samples[i], n, d);
      const Point q(r.x(), r.y(), r.z());
      const Point c = use_hints ? m_tree.closest_point(q, Point(closest[i].x(), closest[i].y(), closest[i].z()))
                                : m_tree.closest_point(q);
      closest[i] = Eigen::Vector3d(CGAL::to_double(c.x()), CGAL::to_double(c.y()), CGAL::to_double(c.z()));
      residual[i] = (closest[i] - r).norm();
    });
  }

  // mean reflection distance over sqrt(area)
  double delta(const std::vector<Eigen::Vector3d>& samples, const Eigen::Vector3d& n, double d) const
  {
    std::vector<Eigen::Vector3d> closest;
    std::vector<double> residual;
    reflect_and_match(samples, n, d, closest, residual);
    double sum = 0;
    for (double r : residual) // fixed order: identical for any thread count
      sum += r;
    return sum / double(samples.size()) / std::sqrt(m_area);
  }

  // Reflective ICP: reflect, match closest points, refit the plane to the pairs (p_i, q_i):
  // the normal is the main direction of the differences p_i - q_i, the offset the mean of the
  // midpoints along it. Pairs with large residuals are trimmed.
  // Stops early when the plane is hopeless: after a few iterations its mean residual is still
  // above `give_up` (over sqrt(area)).
  void refine(const std::vector<Eigen::Vector3d>& samples, Eigen::Vector3d& n, double& d,
              int iterations, double give_up) const
  {
    std::vector<Eigen::Vector3d> closest;
    std::vector<double> residual;
    for (int it = 0; it < iterations; ++it) {
      reflect_and_match(samples, n, d, closest, residual, it > 0);
      if (it >= 3) {
        double mean = 0;
        for (double r : residual)
          mean += r;
        if (mean / double(residual.size()) / std::sqrt(m_area) > give_up)
          return;
      }
      std::vector<double> sorted = residual;
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      const double cut = 2.5 * sorted[sorted.size() / 2] + 1e-12 * std::sqrt(m_area);
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      for (std::size_t i = 0; i < samples.size(); ++i) {
        if (residual[i] > cut)
          continue;
        const Eigen::Vector3d v = samples[i] - closest[i];
        C += v * v.transpose();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
      Eigen::Vector3d n_new = es.eigenvectors().col(2).normalized();
      if (n_new.dot(n) < 0)
        n_new = -n_new;
      double sum = 0, count = 0;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        if (residual[i] > cut)
          continue;
        sum += n_new.dot(0.5 * (samples[i] + closest[i]));
        count += 1;
      }
      if (count == 0)
        return;
      const double d_new = sum / count;
      const double change = std::acos(std::min(1.0, std::abs(n_new.dot(n)))) +
                            std::abs(d_new - d) / std::sqrt(m_area);
      n = n_new;
      d = d_new;
      if (change < 1e-5)
        return;
    }
  }

private:
  const Tree& m_tree;
  double m_area;
};

struct Plane_search_settings
{
  double threshold;          // accept delta below this (over sqrt(area))...
  double relative_threshold; // ...and below this times the best plane's delta
  std::size_t icp_samples;   // samples for ICP and the first scoring
  std::size_t score_samples; // samples for the final delta
  int icp_iterations = 20;

  explicit Plane_search_settings(const Symmetry_axes_settings& s)
    : threshold(s.symmetry_threshold), relative_threshold(s.relative_symmetry_threshold),
      icp_samples(s.number_of_symmetry_samples), score_samples(3 * s.number_of_symmetry_samples)
  {}
};

// Candidate planes, refined, deduplicated, sorted by delta (accepted ones first).
template <class TriangleMesh, class VPM>
std::vector<Symmetry_plane> find_reflection_planes(const TriangleMesh& tm, VPM vpm,
                                                   const Face_tree<TriangleMesh, VPM>& tree,
                                                   double area, const Plane_search_settings& s)
{
  Reflection_plane_finder<TriangleMesh, VPM> finder(tree, area);
  const std::vector<Eigen::Vector3d> icp = uniform_surface_samples(tm, vpm, s.icp_samples, 1);
  const std::vector<Eigen::Vector3d> score = uniform_surface_samples(tm, vpm, s.score_samples, 2);

  // centre and principal axes of the (area-uniform) samples
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : score)
    c += p;
  c /= double(score.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& p : score)
    C += (p - c) * (p - c).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  const Eigen::Matrix3d E = es.eigenvectors(); // columns: axes, by increasing variance

  struct Start { Eigen::Vector3d n; bool pca; };
  std::vector<Start> starts;
  for (int k = 2; k >= 0; --k)
    starts.push_back({E.col(k), true});
  // extra starts for degenerate or misaligned principal axes: the 45-degree bisectors
  const double h = 1.0 / std::sqrt(2.0), t = 1.0 / std::sqrt(3.0);
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      for (double sg : {1.0, -1.0})
        starts.push_back({(h * (E.col(a) + sg * E.col(b))).normalized(), false});
  for (double s1 : {1.0, -1.0})
    for (double s2 : {1.0, -1.0})
      starts.push_back({(t * (E.col(0) + s1 * E.col(1) + s2 * E.col(2))).normalized(), false});

  // Score every start; refine those that could pass (and always the best two: ICP can bring a
  // poor start onto the true plane).
  std::vector<std::pair<double, std::size_t>> ranked;
  for (std::size_t i = 0; i < starts.size(); ++i)
    ranked.emplace_back(finder.delta(icp, starts[i].n, starts[i].n.dot(c)), i);
  std::stable_sort(ranked.begin(), ranked.end());

  std::vector<Symmetry_plane> planes;
  for (std::size_t k = 0; k < ranked.size(); ++k) {
    if (k >= 2 && ranked[k].first > s.threshold)
      break;
    Eigen::Vector3d n = starts[ranked[k].second].n;
    double d = n.dot(c);
    Symmetry_plane pl;
    pl.delta_before_refinement = finder.delta(score, n, d);
    Eigen::Vector3d n0 = n;
    const double d0 = d;
    finder.refine(icp, n, d, s.icp_iterations, 1.5 * s.threshold);
    pl.delta = finder.delta(score, n, d);
    if (pl.delta > pl.delta_before_refinement) { // ICP is biased near perfect symmetry
      n = n0;
      d = d0;
      pl.delta = pl.delta_before_refinement;
    }
    // a canonical sign: the largest component of the normal positive
    int big = 0;
    for (int j = 1; j < 3; ++j)
      if (std::abs(n[j]) > std::abs(n[big]) + 1e-12)
        big = j;
    if (n[big] < 0) {
      n = -n;
      d = -d;
    }
    pl.normal = {n.x(), n.y(), n.z()};
    pl.offset = d;
    planes.push_back(pl);
  }
  std::stable_sort(planes.begin(), planes.end(),
                   [](const Symmetry_plane& a, const Symmetry_plane& b) { return a.delta < b.delta; });
  // the same plane reached from several starts is kept once (the best)
  std::vector<Symmetry_plane> unique;
  for (const Symmetry_plane& p : planes) {
    bool dup = false;
    for (const Symmetry_plane& q : unique) {
      const double cosang = std::abs(p.normal[0] * q.normal[0] + p.normal[1] * q.normal[1] +
                                     p.normal[2] * q.normal[2]);
      const double sgn = (p.normal[0] * q.normal[0] + p.normal[1] * q.normal[1] +
                          p.normal[2] * q.normal[2]) < 0 ? -1.0 : 1.0;
      if (cosang > std::cos(3.0 * 3.14159265358979323846 / 180.0) &&
          std::abs(p.offset - sgn * q.offset) < 0.02 * std::sqrt(area))
        dup = true;
    }
    if (!dup)
      unique.push_back(p);
  }
  // the relative test guards against wrong planes of imperfect shapes; planes well below the
  // threshold (an ellipsoid's three) pass whatever the best one scores
  for (Symmetry_plane& p : unique)
    p.accepted = p.delta < s.threshold &&
                 (p.delta <= s.relative_threshold * unique.front().delta || p.delta < 0.4 * s.threshold);
  return unique;
}

// The extrinsic axes of the work mesh (see extract_symmetry_axes()): every candidate plane goes
// to `candidates_out`, the seconds of each step to `timings_out`; `count` receives the number of
// axes written.
template <class TriangleMesh, class OutputIterator, class PlaneOutputIterator, class TimingOutputIterator>
OutputIterator extrinsic_symmetry_axes(const Work_mesh<TriangleMesh>& work, OutputIterator out,
                                       const Symmetry_axes_settings& s, PlaneOutputIterator& candidates_out,
                                       TimingOutputIterator& timings_out, std::size_t& count)
{
  count = 0;
  using Point = typename Work_mesh<TriangleMesh>::Point;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type;

  const Plane_search_settings settings(s);

  CGAL::Real_timer timer;
  timer.start();
  auto lap = [&](const char* step) {
    *timings_out++ = std::make_pair(std::string(step), timer.time());
    timer.reset();
  };

  const TriangleMesh& tm = work.mesh();
  const TriangleMesh& input = work.input_mesh();
  VPM vpm = get(CGAL::vertex_point, tm);
  const double area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(tm));

  Face_tree<TriangleMesh, VPM> tree;
  build_face_tree(tm, vpm, tree);
  const std::vector<Symmetry_plane> planes = find_reflection_planes(tm, vpm, tree, area, settings);
  for (const Symmetry_plane& p : planes)
    *candidates_out++ = p;
  lap("planes");

  std::vector<Point> positions, input_positions;
  for (auto v : vertices(tm))
    positions.push_back(get(vpm, v));
  for (auto v : vertices(input))
    input_positions.push_back(get(CGAL::vertex_point, input, v));
  bool any = false;
  for (const Symmetry_plane& p : planes)
    any = any || p.accepted;
  if (!any)
    return out;
  const Nearest_point_index<K> work_index(positions);
  const Nearest_point_index<K> input_index(input_positions);
  lap("spatial indices");

  for (const Symmetry_plane& p : planes) {
    if (!p.accepted)
      continue;
    const Eigen::Vector3d n(p.normal[0], p.normal[1], p.normal[2]);
    auto reflected = [&](const Point& x) {
      const Eigen::Vector3d r = reflect(
        Eigen::Vector3d(CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z())), n, p.offset);
      return Point(r.x(), r.y(), r.z());
    };
    Symmetry_axis<Point> axis;
    axis.kind = Symmetry_kind::extrinsic;
    axis.plane = p;
    axis.work_map.resize(positions.size());
    axis.image_distance.resize(positions.size());
    axis.input_map.resize(input_positions.size());
    tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t v) {
      axis.work_map[v] = work_index.nearest(reflected(positions[v]));
      axis.image_distance[v] =
        std::sqrt(CGAL::to_double(CGAL::squared_distance(positions[v], positions[axis.work_map[v]])));
    });
    // on the input: the extrinsic map is defined in space, so reflect the input vertices
    // directly (exact, rather than through the work-mesh locations)
    tbb::parallel_for(std::size_t(0), input_positions.size(), [&](std::size_t i) {
      axis.input_map[i] = input_index.nearest(reflected(input_positions[i]));
    });
    lap("symmetry map");
    if (extract_axis_curve(tm, positions, tree, axis)) {
      // an extrinsic axis lies where the plane cuts the surface: alternate projections onto
      // the plane and the surface bring the smoothed polyline there
      for (int it = 0; it < 3; ++it)
        for (Point& x : axis.polyline) {
          const double sd = p.signed_distance(CGAL::to_double(x.x()), CGAL::to_double(x.y()),
                                              CGAL::to_double(x.z()));
          x = tree.closest_point(Point(x.x() - sd * n.x(), x.y() - sd * n.y(), x.z() - sd * n.z()));
        }
      axis.length = closed_length(axis.polyline);
      axis.quality = axis.length / std::sqrt(area);
      *out++ = std::move(axis);
      ++count;
    }
    lap("axis curve");
  }
  return out;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_REFLECTION_PLANES_H
