// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_EXTREMITY_REFIT_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_EXTREMITY_REFIT_H

// Rigid refit of the extremities of a blended map. Near the tip of a limb the conformal factor
// is tiny: the blend puts the tip's disk in the right place but may turn it about the limb
// (SCAPE's hands, by 105 and 119 degrees on mesh000 -> mesh001), and the landmark refinement
// does not undo the turn, its cost hardly depending on it. The disk around a tip is nearly rigid
// on articulated shapes, and its shape tells the turn: the disk is fitted onto the target's
// surface by ICP from several turns about the limb's direction, and the best fit replaces the
// blend there when it fits clearly better than the fit started from the blend.

#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/covering_set.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/refine.h>
#include <CGAL/Symmetry_axis_correspondence/internal/nearest_vertex.h>

#include <CGAL/Simple_cartesian.h>

#include <Eigen/Dense>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

struct Extremity_refit_settings
{
  double radius = 0;           // of a tip's disk, geodesic, over sqrt(source area): `Dense_map_settings::extremity_refit_radius`
  std::size_t turns = 8;       // ICP starts, evenly spaced turns about the limb
  std::size_t iterations = 20; // ICP iterations from each start
  double acceptance = 0.75;    // a fit replaces the blend below this ratio of residuals
  std::size_t minimum_disk_size = 16; // vertices of a disk, and of a ball, worth a rigid fit
};

// A rigid motion x -> R x + t.
struct Rigid_motion
{
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const { return R * x + t; }
};

// The rotation and translation taking the points `p` closest to `q` in the least-squares sense
// (Kabsch; no reflection).
inline Rigid_motion fit_rigid_motion(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Vector3d>& q)
{
  Eigen::Vector3d cp = Eigen::Vector3d::Zero(), cq = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    cp += p[i];
    cq += q[i];
  }
  cp /= double(p.size());
  cq /= double(q.size());
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    h += (p[i] - cp) * (q[i] - cq).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0)
    d(2, 2) = -1.0;
  Rigid_motion m;
  m.R = svd.matrixV() * d * svd.matrixU().transpose();
  m.t = cq - m.R * cp;
  return m;
}

// The vertices within geodesic (edge-graph) distance `radius` of `seed`.
inline std::vector<std::size_t> edge_graph_ball(const std::vector<Point3>& points,
                                                const std::vector<std::vector<std::size_t>>& neighbours,
                                                std::size_t seed, double radius)
{
  std::vector<double> distance(points.size(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::vector<std::size_t> out;
  distance[seed] = 0.0;
  heap.emplace(0.0, seed);
  while (!heap.empty()) {
    const Entry top = heap.top();
    heap.pop();
    if (top.first > distance[top.second])
      continue;
    out.push_back(top.second);
    for (std::size_t w : neighbours[top.second]) {
      const double d = top.first + std::sqrt(squared_distance3(points[top.second], points[w]));
      if (d < radius && d < distance[w]) {
        distance[w] = d;
        heap.emplace(d, w);
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The result of the refit of one tip's disk.
struct Extremity_refit
{
  std::size_t tip = 0;
  bool accepted = false;
  double blend_residual = 0.0; // mean distance to the target of the ICP fit started from the blend, over sqrt(area)
  double best_residual = 0.0;  // that of the best start
  std::size_t best_turn = 0;
  Rigid_motion motion;         // of the source's points scaled by sqrt(target area / source area)
  std::vector<std::size_t> disk; // the source vertices of the disk
  std::vector<double> weights; // of the fit in the image of each, 1 inside, down to 0 at the rim
};

// Refits the disk of radius `settings.radius` around each tip (`tip_distances[k]`: the source's
// distance field of tip k) onto the target's ball of twice that radius around the tip's image
// (which may be off by about the disk's size). `blended[v]` is the image of source vertex v (on or
// near the target), `tip_images[k]` a target vertex near the image of tip k. Accepted refits
// replace the images in their disk, blended with the old ones over the outer 30% of the radius;
// the disks are refitted independently (in parallel) and applied in the order of the tips.
inline std::vector<Extremity_refit>
refit_extremities(const std::vector<Point3>& source_points, const std::vector<std::size_t>& tips,
                  const std::vector<std::vector<double>>& tip_distances, double source_sqrt_area,
                  const std::vector<Point3>& target_points, const Indexed_triangle_mesh& target,
                  double target_sqrt_area,
                  const std::vector<std::size_t>& tip_images, const Extremity_refit_settings& settings,
                  std::vector<Point3>& blended)
{
  const double scale = target_sqrt_area / source_sqrt_area;
  const double rho = settings.radius * source_sqrt_area;
  auto vec = [](const Point3& p) { return Eigen::Vector3d(p[0], p[1], p[2]); };
  std::vector<Extremity_refit> out(tips.size());
  tbb::parallel_for(std::size_t(0), tips.size(), [&](std::size_t k) {
    Extremity_refit& r = out[k];
    r.tip = tips[k];
    std::vector<Eigen::Vector3d> p, q;
    for (std::size_t v = 0; v < source_points.size(); ++v)
      if (tip_distances[k][v] < rho) {
        r.disk.push_back(v);
        r.weights.push_back((std::min)(1.0, (rho - tip_distances[k][v]) / (0.3 * rho)));
        p.push_back(scale * vec(source_points[v]));
        q.push_back(vec(blended[v]));
      }
    const std::vector<std::size_t> ball =
      edge_graph_ball(target_points, target.neighbours, tip_images[k], 2.0 * settings.radius * target_sqrt_area);
    if (p.size() < settings.minimum_disk_size || ball.size() < settings.minimum_disk_size)
      return;
    using SK = CGAL::Simple_cartesian<double>;
    std::vector<SK::Point_3> ball_points;
    for (std::size_t t : ball)
      ball_points.emplace_back(target_points[t][0], target_points[t][1], target_points[t][2]);
    const Nearest_point_index<SK> index(std::move(ball_points));
    const Rigid_motion start = fit_rigid_motion(p, q);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& x : p)
      c += x;
    c /= double(p.size());
    const Eigen::Vector3d to_tip = scale * vec(source_points[tips[k]]) - c;
    if (!(to_tip.norm() > 1e-9 * target_sqrt_area)) // a flat disk: no limb to turn about
      return;
    const Eigen::Vector3d axis = to_tip.normalized();
    std::vector<Eigen::Vector3d> matched(p.size());
    // the point of the target's surface nearest to x, among the faces around the nearest vertex
    // (CGAL's projection onto a triangle is its nearest point, as in the AABB tree's queries)
    const SK::Construct_projected_point_3 project;
    auto point = [&](std::size_t t) { return SK::Point_3(target_points[t][0], target_points[t][1], target_points[t][2]); };
    auto closest = [&](const Eigen::Vector3d& x) {
      const SK::Point_3 px(x[0], x[1], x[2]);
      const std::size_t u = ball[index.nearest(px)];
      Eigen::Vector3d best = vec(target_points[u]);
      double best_d = (best - x).squaredNorm();
      for (std::size_t f : target.incident_faces[u]) {
        const auto& corners = target.face_corners[f];
        const SK::Point_3 q = project(SK::Triangle_3(point(corners[0]), point(corners[1]), point(corners[2])), px);
        const Eigen::Vector3d e(q.x(), q.y(), q.z());
        const double d = (e - x).squaredNorm();
        if (d < best_d) {
          best_d = d;
          best = e;
        }
      }
      return best;
    };
    auto residual = [&](const Rigid_motion& m) {
      double s = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector3d x = m(p[i]);
        s += (closest(x) - x).norm();
      }
      return s / (double(p.size()) * target_sqrt_area);
    };
    r.best_residual = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < settings.turns; ++j) {
      Rigid_motion m;
      m.R = start.R * Eigen::AngleAxisd(2.0 * CGAL_PI * double(j) / double(settings.turns), axis).toRotationMatrix();
      m.t = start.R * c + start.t - m.R * c;
      for (std::size_t it = 0; it < settings.iterations; ++it) {
        for (std::size_t i = 0; i < p.size(); ++i)
          matched[i] = closest(m(p[i]));
        m = fit_rigid_motion(p, matched);
      }
      const double e = residual(m);
      if (j == 0)
        r.blend_residual = e;
      if (e < r.best_residual) {
        r.best_residual = e;
        r.best_turn = j;
        r.motion = m;
      }
    }
    r.accepted = r.best_turn != 0 && r.best_residual < settings.acceptance * r.blend_residual;
  });
  for (const Extremity_refit& r : out) {
    if (!r.accepted)
      continue;
    for (std::size_t i = 0; i < r.disk.size(); ++i) {
      const std::size_t v = r.disk[i];
      const Eigen::Vector3d x = r.motion(scale * vec(source_points[v]));
      for (int d = 0; d < 3; ++d)
        blended[v][d] = (1.0 - r.weights[i]) * blended[v][d] + r.weights[i] * x[d];
    }
  }
  return out;
}

// Refits the disks around the source's feature points in the blended points (on or near the
// target's work mesh) rigidly (`refit_extremities()`); returns the number of disks refitted.
template <class TriangleMesh>
std::size_t refit_blended_extremities(const Conformal_surface<TriangleMesh>& sa, const Conformal_surface<TriangleMesh>& sb,
                                      const Indexed_triangle_mesh& target, const Dense_map_settings& dense_map,
                                      std::vector<Point3>& blended)
{
  Extremity_refit_settings settings;
  settings.radius = dense_map.extremity_refit_radius;
  if (!(settings.radius >= 0.0))
    throw std::invalid_argument("extremity_refit_radius must be non-negative");
  if (settings.radius == 0.0 || sa.feature_points().empty())
    return 0;
  auto points_of = [](const TriangleMesh& tm) {
    const auto vim = CGAL::get_initialized_vertex_index_map(tm);
    std::vector<Point3> out(num_vertices(tm));
    for (auto v : vertices(tm)) {
      const auto& q = get(CGAL::vertex_point, tm, v);
      out[get(vim, v)] = {{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}};
    }
    return out;
  };
  const std::vector<Point3> source_points = points_of(sa.mesh()), target_points = points_of(sb.mesh());
  const std::vector<std::size_t>& tips = sa.feature_points();
  std::vector<std::size_t> tip_images(tips.size());
  for (std::size_t k = 0; k < tips.size(); ++k) { // the nearest target vertex: a few queries
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < target_points.size(); ++t) {
      const double d = squared_distance3(target_points[t], blended[tips[k]]);
      if (d < best) {
        best = d;
        tip_images[k] = t;
      }
    }
  }
  const std::vector<Extremity_refit> refits =
    refit_extremities(source_points, tips, sa.feature_distances(), std::sqrt(sa.area()), target_points, target,
                      std::sqrt(sb.area()), tip_images, settings, blended);
  return static_cast<std::size_t>(
    std::count_if(refits.begin(), refits.end(), [](const Extremity_refit& r) { return r.accepted; }));
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_EXTREMITY_REFIT_H
