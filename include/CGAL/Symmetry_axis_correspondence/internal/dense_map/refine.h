// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_REFINE_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_REFINE_H

// Refinement of a dense map by geodesic landmarks. A blend of conformal maps is right at the
// scale of limbs but a few percent of sqrt(area) off where the blended maps disagree and where
// the conformal factor is large. Each source vertex moves, from its image, to the target point
// whose geodesic distances to the images of landmarks (farthest-point samples of the source)
// best match its own distances to the landmarks, nearby landmarks weighted most. The search is
// a descent over the target's vertices from the current image, then the best point of the faces
// around the vertex reached: a limb mapped onto the wrong limb stays there, a smeared map is
// sharpened.

#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/covering_set.h>
#include <CGAL/Symmetry_axis_correspondence/internal/vertex_neighbours.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The target's connectivity by index, as the refinement walks it.
struct Indexed_triangle_mesh
{
  std::vector<std::array<std::size_t, 3>> face_corners;  // corners of each face
  std::vector<std::vector<std::size_t>> neighbours;      // vertices adjacent to each vertex
  std::vector<std::vector<std::size_t>> incident_faces;  // faces around each vertex

  template <class TriangleMesh>
  explicit Indexed_triangle_mesh(const TriangleMesh& tm) : neighbours(vertex_neighbours(tm))
  {
    const auto vim = CGAL::get_initialized_vertex_index_map(tm);
    incident_faces.resize(neighbours.size());
    for (auto f : faces(tm)) {
      const auto h = halfedge(f, tm);
      const std::array<std::size_t, 3> c{{get(vim, source(h, tm)), get(vim, target(h, tm)),
                                          get(vim, target(next(h, tm), tm))}};
      for (std::size_t v : c)
        incident_faces[v].push_back(face_corners.size());
      face_corners.push_back(c);
    }
  }
};

// A refined image: the best point of a face around the target vertex the descent reached
// (barycentric weights of the corners `face_corners[face]`).
struct Refined_image
{
  std::size_t face = 0;
  std::array<double, 3> weights{{1.0, 0.0, 0.0}};
};

// The landmarks seen from one source vertex: its normalised distances and weights, landmarks of
// negligible weight left out.
class Landmark_cost
{
public:
  // `fields[k][t]` times `scale`: normalised distance from landmark k's image to target vertex t;
  // `stiffness`: see `best_scale()`
  Landmark_cost(const std::vector<std::vector<double>>& fields, double scale, double stiffness)
    : m_fields(fields), m_scale(scale), m_stiffness(stiffness)
  {}

  void set_source(std::vector<std::size_t> landmarks, std::vector<double> distances, std::vector<double> weights)
  {
    m_k = std::move(landmarks);
    m_x = std::move(distances);
    m_w = std::move(weights);
  }

  // The cost at target vertex t, the target's distances multiplied by the scale that best fits
  // them (`best_scale()`).
  double at_vertex(std::size_t t) const
  {
    if (std::isinf(m_stiffness)) {
      double c = 0.0;
      for (std::size_t i = 0; i < m_k.size(); ++i) {
        const double r = m_x[i] - m_scale * m_fields[m_k[i]][t];
        c += m_w[i] * r * r;
      }
      return c;
    }
    const Moments m = moments(t);
    const double s = scale_of(m);
    return m.xx - 2.0 * s * m.xd + s * s * m.dd + m_stiffness * (s - 1.0) * (s - 1.0) * m.xx;
  }

  // The factor s of the target's distances at vertex t minimising
  // sum_i w_i (x_i - s d_i)^2 + stiffness (s - 1)^2 sum_i w_i x_i^2: shapes of different
  // proportions (a lion and a cat) differ by a local scale, which a stiffness of infinity (an
  // isometry) does not allow.
  double best_scale(std::size_t t) const { return std::isinf(m_stiffness) ? 1.0 : scale_of(moments(t)); }

  // The best point of triangle t with distances interpolated linearly over it: weighted least
  // squares over the barycentric coordinates, on the triangle's edges when the free optimum is
  // outside it. Returns the cost; `b` receives the weights of t[0], t[1], t[2].
  double in_triangle(const std::array<std::size_t, 3>& t, std::array<double, 3>& b, double factor = 1.0) const
  {
    const double scale = m_scale * factor; // the target's distances scaled by `factor` too
    // residual r_i(b1, b2) = (x_i - D0) - b1 (D1 - D0) - b2 (D2 - D0)
    double a11 = 0.0, a12 = 0.0, a22 = 0.0, r1 = 0.0, r2 = 0.0;
    for (std::size_t i = 0; i < m_k.size(); ++i) {
      const std::vector<double>& f = m_fields[m_k[i]];
      const double d0 = scale * f[t[0]];
      const double e1 = scale * f[t[1]] - d0, e2 = scale * f[t[2]] - d0, r = m_x[i] - d0;
      a11 += m_w[i] * e1 * e1;
      a12 += m_w[i] * e1 * e2;
      a22 += m_w[i] * e2 * e2;
      r1 += m_w[i] * e1 * r;
      r2 += m_w[i] * e2 * r;
    }
    const double det = a11 * a22 - a12 * a12;
    if (det > 1e-12 * a11 * a22) {
      const double b1 = (a22 * r1 - a12 * r2) / det, b2 = (a11 * r2 - a12 * r1) / det;
      if (b1 >= 0.0 && b2 >= 0.0 && b1 + b2 <= 1.0) {
        b = {{1.0 - b1 - b2, b1, b2}};
        return cost_at(t, b, scale);
      }
    }
    double best = std::numeric_limits<double>::infinity();
    auto clamp01 = [](double s) { return (std::min)(1.0, (std::max)(0.0, s)); };
    auto try_weights = [&](const std::array<double, 3>& w) {
      const double c = cost_at(t, w, scale);
      if (c < best) {
        best = c;
        b = w;
      }
    };
    try_weights({{1.0, 0.0, 0.0}});
    if (a11 > 0.0) { // edge t0-t1
      const double s = clamp01(r1 / a11);
      try_weights({{1.0 - s, s, 0.0}});
    }
    if (a22 > 0.0) { // edge t0-t2
      const double s = clamp01(r2 / a22);
      try_weights({{1.0 - s, 0.0, s}});
    }
    // edge t1-t2: b1 = s, b2 = 1 - s, r = (x - D2) - s (D1 - D2)
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < m_k.size(); ++i) {
      const std::vector<double>& f = m_fields[m_k[i]];
      const double e = scale * (f[t[1]] - f[t[2]]);
      num += m_w[i] * e * (m_x[i] - scale * f[t[2]]);
      den += m_w[i] * e * e;
    }
    if (den > 0.0) {
      const double s = clamp01(num / den);
      try_weights({{0.0, s, 1.0 - s}});
    }
    return best;
  }

private:
  // weighted sums of x^2, x d and d^2 over the landmarks at target vertex t
  struct Moments
  {
    double xx = 0.0, xd = 0.0, dd = 0.0;
  };
  Moments moments(std::size_t t) const
  {
    Moments m;
    for (std::size_t i = 0; i < m_k.size(); ++i) {
      const double d = m_scale * m_fields[m_k[i]][t];
      m.xx += m_w[i] * m_x[i] * m_x[i];
      m.xd += m_w[i] * m_x[i] * d;
      m.dd += m_w[i] * d * d;
    }
    return m;
  }

  double scale_of(const Moments& m) const
  {
    const double den = m.dd + m_stiffness * m.xx;
    return den > 0.0 ? (m.xd + m_stiffness * m.xx) / den : 1.0;
  }

  double cost_at(const std::array<std::size_t, 3>& t, const std::array<double, 3>& b, double scale) const
  {
    double c = 0.0;
    for (std::size_t i = 0; i < m_k.size(); ++i) {
      const std::vector<double>& f = m_fields[m_k[i]];
      const double d = scale * (b[0] * f[t[0]] + b[1] * f[t[1]] + b[2] * f[t[2]]);
      c += m_w[i] * (m_x[i] - d) * (m_x[i] - d);
    }
    return c;
  }

  const std::vector<std::vector<double>>& m_fields;
  double m_scale, m_stiffness;
  std::vector<std::size_t> m_k;
  std::vector<double> m_x, m_w;
};

// The landmarks that one source vertex sees: landmark k weighs exp(-x^2 / (2 radius^2)) at
// normalised distance x from it, and those below 1e-4 of the vertex's largest weight are left out.
struct Seen_landmarks
{
  std::vector<std::size_t> landmarks;
  std::vector<double> distances, weights;
};

inline Seen_landmarks landmarks_seen_from(std::size_t v, std::size_t number_of_landmarks,
                                          const std::vector<std::vector<double>>& source_fields, double source_scale,
                                          double radius)
{
  std::vector<double> all_w(number_of_landmarks);
  double top = 0.0;
  for (std::size_t k = 0; k < number_of_landmarks; ++k) {
    const double x = source_scale * source_fields[k][v];
    all_w[k] = std::exp(-x * x / (2.0 * radius * radius));
    top = (std::max)(top, all_w[k]);
  }
  Seen_landmarks out;
  for (std::size_t k = 0; k < number_of_landmarks; ++k)
    if (all_w[k] > 1e-4 * top) {
      out.landmarks.push_back(k);
      out.distances.push_back(source_scale * source_fields[k][v]);
      out.weights.push_back(all_w[k]);
    }
  return out;
}

// The local scale of a map at each source vertex, for shapes of different proportions (a lion
// and a cat): at each vertex, the factor of the target's distances from its image to the
// landmarks' images that best fits its own distances to the landmarks (`Landmark_cost::best_scale()`
// with no stiffness); its logarithm averaged around each landmark with Gaussian weights of
// normalised radius `averaging_radius`, and those averages interpolated back to the vertices with
// the same weights. Where a map is shifted rather than stretched, distances grow on one side and
// shrink on the other, so that the fitted factor stays near 1 there and the averaging removes
// what is left; a true difference of proportions is alike over a whole part, and stays. The
// arguments are those of `refine_by_landmarks()`; `images` is not changed. Each value is a sum
// in a fixed order: the result does not depend on the number of threads.
inline std::vector<double>
local_map_scales(std::size_t number_of_landmarks, const std::vector<std::vector<double>>& source_fields,
                 double source_scale, const std::vector<std::vector<double>>& target_fields, double target_scale,
                 double radius, double averaging_radius, const std::vector<std::size_t>& images)
{
  const std::size_t nk = number_of_landmarks, nv = images.size();
  std::vector<double> log_scale(nv, 0.0);
  tbb::parallel_for(std::size_t(0), nv, [&](std::size_t v) {
    Seen_landmarks seen = landmarks_seen_from(v, nk, source_fields, source_scale, radius);
    if (seen.landmarks.size() < 3)
      return;
    Landmark_cost cost(target_fields, target_scale, 0.0);
    cost.set_source(std::move(seen.landmarks), std::move(seen.distances), std::move(seen.weights));
    log_scale[v] = std::log((std::max)(1e-3, cost.best_scale(images[v])));
  });
  // the Gaussian-weighted mean of `values` (over the landmarks if `over_landmarks`, else over
  // the vertices) seen from vertex or landmark i; 0 if no weight
  auto weighted_mean = [&](std::size_t i, bool over_landmarks, const std::vector<double>& values) {
    double sum = 0.0, weight = 0.0;
    for (std::size_t j = 0; j < values.size(); ++j) {
      const double x = source_scale * (over_landmarks ? source_fields[j][i] : source_fields[i][j]);
      const double g = std::exp(-x * x / (2.0 * averaging_radius * averaging_radius));
      sum += g * values[j];
      weight += g;
    }
    return weight > 0.0 ? sum / weight : 0.0;
  };
  std::vector<double> around_landmark(nk);
  tbb::parallel_for(std::size_t(0), nk,
                    [&](std::size_t k) { around_landmark[k] = weighted_mean(k, false, log_scale); });
  std::vector<double> out(nv);
  tbb::parallel_for(std::size_t(0), nv,
                    [&](std::size_t v) { out[v] = std::exp(weighted_mean(v, true, around_landmark)); });
  return out;
}

// One round of refinement, with the first `number_of_landmarks` fields of each set as the
// landmarks. `source_fields[k]` is the distance field of source landmark k over the source's
// vertices, `target_fields[k]` that of its image over the target's; `source_scale` and
// `target_scale` normalise them (1 / sqrt(area)). Landmark k weighs exp(-x^2 / (2 radius^2)) at
// a source vertex at normalised distance x from it (`landmarks_seen_from()`); the target's
// distances at source vertex v are multiplied by `factors[v]` (1 if `factors` is empty; see
// `local_map_scales()`) and scaled further per target vertex (`Landmark_cost::best_scale()` with
// `scale_stiffness`). `images` holds one target vertex per source vertex, the start of each
// descent, and receives the vertex reached. Each vertex is refined independently: the result
// does not depend on the number of threads.
inline std::vector<Refined_image>
refine_by_landmarks(std::size_t number_of_landmarks, const std::vector<std::vector<double>>& source_fields,
                    double source_scale, const std::vector<std::vector<double>>& target_fields, double target_scale,
                    const Indexed_triangle_mesh& target, double radius, double scale_stiffness,
                    std::vector<std::size_t>& images, const std::vector<double>& factors = {})
{
  const std::size_t nk = number_of_landmarks;
  const std::size_t nv = images.size();
  std::vector<Refined_image> out(nv);
  tbb::parallel_for(std::size_t(0), nv, [&](std::size_t v) {
    Seen_landmarks seen = landmarks_seen_from(v, nk, source_fields, source_scale, radius);
    Refined_image r;
    if (seen.landmarks.size() < 3) { // too few landmarks to place the point: keep the image
      r.face = target.incident_faces[images[v]].front();
      const auto& f = target.face_corners[r.face];
      for (int c = 0; c < 3; ++c)
        r.weights[c] = f[c] == images[v] ? 1.0 : 0.0;
      out[v] = r;
      return;
    }
    Landmark_cost cost(target_fields, target_scale * (factors.empty() ? 1.0 : factors[v]), scale_stiffness);
    cost.set_source(std::move(seen.landmarks), std::move(seen.distances), std::move(seen.weights));
    std::size_t t = images[v];
    double c = cost.at_vertex(t);
    for (;;) { // the cost strictly decreases: the descent ends
      std::size_t best = t;
      for (std::size_t u : target.neighbours[t]) {
        const double cu = cost.at_vertex(u);
        if (cu < c) {
          c = cu;
          best = u;
        }
      }
      if (best == t)
        break;
      t = best;
    }
    images[v] = t;
    double best = std::numeric_limits<double>::infinity();
    const double factor = cost.best_scale(t); // the faces around t at the scale fitted at t
    for (std::size_t f : target.incident_faces[t]) {
      std::array<double, 3> b;
      const double cf = cost.in_triangle(target.face_corners[f], b, factor);
      if (cf < best) {
        best = cf;
        r.face = f;
        r.weights = b;
      }
    }
    out[v] = r;
  });
  return out;
}

// Refines the blended points of the source's work vertices (on or near the target's work
// mesh) by geodesic landmarks (`refine_by_landmarks()`). The landmarks are the first
// farthest-point samples of the source, whose distance fields the conformal analysis holds;
// their images are those of the map being refined, so each round moves them too.
template <class TriangleMesh>
void refine_blended_points(const Conformal_surface<TriangleMesh>& sa, const Work_mesh<TriangleMesh>& b,
                           const Conformal_surface<TriangleMesh>& sb, const Indexed_triangle_mesh& connectivity,
                           const Dense_map_settings& settings, std::vector<Point3>& blended)
{
  using Point = typename Work_mesh<TriangleMesh>::Point;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  const std::size_t iterations = settings.number_of_refinement_iterations;
  const double radius = settings.refinement_radius;
  const Geodesic_samples& samples = sa.features().samples;
  const std::size_t nk = (std::min)(settings.number_of_refinement_landmarks, samples.samples.size());
  if (iterations == 0 || nk < 3)
    return;
  if (!(radius > 0.0))
    throw std::invalid_argument("refinement_radius must be positive");
  const double stiffness = settings.refinement_scale_stiffness;
  if (!(stiffness >= 0.0))
    throw std::invalid_argument("refinement_scale_stiffness must be non-negative");
  const double scale_radius = settings.refinement_scale_radius;
  if (!(scale_radius >= 0.0))
    throw std::invalid_argument("refinement_scale_radius must be non-negative");
  const TriangleMesh& wb = b.mesh(); // `connectivity` is that of wb
  const auto vim = CGAL::get_initialized_vertex_index_map(wb);
  std::vector<Point> points(connectivity.neighbours.size());
  for (auto v : vertices(wb))
    points[get(vim, v)] = get(CGAL::vertex_point, wb, v);
  // each descent starts at the corner nearest to the blended point's projection onto the
  // target: the nearest vertex of a point averaged off the surface may be across a thin part
  std::vector<std::size_t> images(blended.size());
  {
    using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type;
    CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VPM>>> tree;
    CGAL::Polygon_mesh_processing::build_AABB_tree(wb, tree);
    tree.accelerate_distance_queries(); // built now: the parallel queries only read it
    tbb::parallel_for(std::size_t(0), blended.size(), [&](std::size_t v) {
      images[v] = get(vim, nearest_corner(CGAL::Polygon_mesh_processing::locate_with_AABB_tree(
                                            Point(blended[v][0], blended[v][1], blended[v][2]), tree, wb),
                                          wb));
    });
  }
  const double source_scale = 1.0 / std::sqrt(sa.area()), target_scale = 1.0 / std::sqrt(sb.area());
  std::vector<Refined_image> refined;
  // A landmark whose image did not move in the last round keeps its field: a field depends on
  // its source vertex only (the blocked solves are bit-identical to single ones), and after the
  // first round most images stay (154 of 256 on SCAPE mesh000 -> mesh001, 222 in the third).
  std::vector<std::size_t> landmark_images(nk, std::numeric_limits<std::size_t>::max());
  std::vector<std::vector<double>> fields(nk);
  std::vector<double> factors; // the map's local scale, fitted on the blend (empty: 1)
  for (std::size_t it = 0; it < iterations; ++it) {
    std::vector<std::size_t> moved, moved_images;
    for (std::size_t k = 0; k < nk; ++k)
      if (images[samples.samples[k]] != landmark_images[k]) {
        landmark_images[k] = images[samples.samples[k]];
        moved.push_back(k);
        moved_images.push_back(landmark_images[k]);
      }
    std::vector<std::vector<double>> solved = sb.solver().distances_from_many_indices(moved_images);
    for (std::size_t m = 0; m < moved.size(); ++m)
      fields[moved[m]] = std::move(solved[m]);
    if (it == 0 && scale_radius > 0.0)
      factors = local_map_scales(nk, samples.distances, source_scale, fields, target_scale, radius, scale_radius,
                                 images);
    refined = refine_by_landmarks(nk, samples.distances, source_scale, fields, target_scale, connectivity, radius,
                                  stiffness, images, factors);
  }
  for (std::size_t v = 0; v < blended.size(); ++v) {
    Point3 p{{0.0, 0.0, 0.0}};
    const std::array<std::size_t, 3>& f = connectivity.face_corners[refined[v].face];
    for (int c = 0; c < 3; ++c) {
      const Point& q = points[f[c]];
      p[0] += refined[v].weights[c] * CGAL::to_double(q.x());
      p[1] += refined[v].weights[c] * CGAL::to_double(q.y());
      p[2] += refined[v].weights[c] * CGAL::to_double(q.z());
    }
    blended[v] = p;
  }
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_REFINE_H
