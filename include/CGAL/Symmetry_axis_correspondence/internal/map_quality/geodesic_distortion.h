// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_GEODESIC_DISTORTION_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_GEODESIC_DISTORTION_H

// Geodesic distortion of a map from the distance fields of a few source samples p_k and of their
// images f(p_k): per source vertex v, e(v) = mean_k |d_A(p_k, v) / sqrt(area_A) -
// d_B(f(p_k), f(v)) / sqrt(area_B)|, and the consistency with a reverse map g, the mean of
// d_A(p_k, g(f(p_k))) / sqrt(area_A). Every field is indexed by the vertex indices of
// `Surface_map` (the source fields reordered to them by the caller).

#include <CGAL/Symmetry_axis_correspondence/internal/geodesics_location.h>
#include <CGAL/Symmetry_axis_correspondence/internal/map_quality/indexed_surface.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The corner of an image whose weight is exactly 1 (the image is that vertex), or 3.
inline int quality_vertex_corner(const Quality_image& im)
{
  for (int k = 0; k < 3; ++k)
    if (im.weights[k] == 1.0)
      return k;
  return 3;
}

// The target's distance field of each image location `images[k]`: the fields of the corners of
// the image faces are solved once per distinct corner, in one batch (the solver's blocks and
// threads), then combined as `Geodesic_distance_solver::distances_from_location()` does; an
// image at a vertex takes that vertex's field exactly.
template <class Solver>
std::vector<std::vector<double>> image_distance_fields(const Solver& target_solver, const Quality_surface& target,
                                                       const std::vector<Quality_image>& images)
{
  std::vector<std::size_t> corners;
  for (const Quality_image& im : images) {
    const int at = quality_vertex_corner(im);
    for (int k = 0; k < 3; ++k)
      if (at == 3 || at == k)
        corners.push_back(im.corners[k]);
  }
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  const std::vector<std::vector<double>> fields = target_solver.distances_from_many_indices(corners);
  auto field_of = [&](std::size_t c) -> const std::vector<double>& {
    return fields[std::size_t(std::lower_bound(corners.begin(), corners.end(), c) - corners.begin())];
  };
  std::vector<std::vector<double>> out(images.size());
  tbb::parallel_for(std::size_t(0), images.size(), [&](std::size_t k) {
    const Quality_image& im = images[k];
    const int at = quality_vertex_corner(im);
    if (at < 3) {
      out[k] = field_of(im.corners[at]);
      return;
    }
    std::array<double, 3> e;
    for (int c = 0; c < 3; ++c) {
      const Quality_point& q = target.points[im.corners[c]];
      e[c] = quality_norm({{q[0] - im.point[0], q[1] - im.point[1], q[2] - im.point[2]}});
    }
    geodesics_combine_corner_fields(im.weights, e,
                                    {{&field_of(im.corners[0]), &field_of(im.corners[1]), &field_of(im.corners[2])}},
                                    out[k]);
  });
  return out;
}

// A field's value at an image: the barycentric interpolation over the image's face.
inline double quality_interpolate(const std::vector<double>& field, const Quality_image& im)
{
  return im.weights[0] * field[im.corners[0]] + im.weights[1] * field[im.corners[1]] +
         im.weights[2] * field[im.corners[2]];
}

// e(v) for every source vertex v; `source_fields[k]` by source vertex, `target_fields[k]` by
// target vertex, `images[v]` the image of v. Each value is a sum in the order of k: the same
// whatever the threads.
inline std::vector<double> vertex_distortions(const std::vector<std::vector<double>>& source_fields,
                                              const std::vector<std::vector<double>>& target_fields,
                                              const std::vector<Quality_image>& images,
                                              double source_sqrt_area, double target_sqrt_area)
{
  const std::size_t n = images.size(), m = source_fields.size();
  std::vector<double> out(n, 0.0);
  if (m == 0)
    return out;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      double sum = 0.0;
      for (std::size_t k = 0; k < m; ++k)
        sum += std::abs(source_fields[k][v] / source_sqrt_area -
                        quality_interpolate(target_fields[k], images[v]) / target_sqrt_area);
      out[v] = sum / double(m);
    }
  });
  return out;
}

// The mean over the samples of d_A(p_k, g(f(p_k))) / sqrt(area_A): `returned[k]` is the image by
// the reverse map of the target vertex nearest to f(p_k), a location on the source.
inline double reverse_distance(const std::vector<std::vector<double>>& source_fields,
                               const std::vector<Quality_image>& returned, double source_sqrt_area)
{
  if (source_fields.empty())
    return 0.0;
  double sum = 0.0;
  for (std::size_t k = 0; k < source_fields.size(); ++k)
    sum += (std::max)(0.0, quality_interpolate(source_fields[k], returned[k]));
  return sum / double(source_fields.size()) / source_sqrt_area;
}

// The mean of d_B(f(a_j), b_j) over at most `maximum` landmark pairs (a_j, b_j), evenly chosen:
// the fields of the b_j solved in one batch, read at the images of the a_j.
template <class Solver>
double landmark_distance(const Solver& target_solver, const std::vector<Quality_image>& images,
                         const std::vector<std::pair<std::size_t, std::size_t>>& landmarks, std::size_t maximum)
{
  const std::size_t n = landmarks.size(), m = (std::min)(n, (std::max)(std::size_t(1), maximum));
  std::vector<std::size_t> chosen, targets;
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t k = m == 1 ? 0 : std::size_t(std::llround(double(j) * double(n - 1) / double(m - 1)));
    if (landmarks[k].first >= images.size() || landmarks[k].second >= target_solver.number_of_vertices())
      throw std::invalid_argument("map quality: a landmark is not a vertex of its mesh");
    chosen.push_back(k);
    targets.push_back(landmarks[k].second);
  }
  const std::vector<std::vector<double>> fields = target_solver.distances_from_many_indices(targets);
  double sum = 0.0;
  for (std::size_t j = 0; j < m; ++j)
    sum += (std::max)(0.0, quality_interpolate(fields[j], images[landmarks[chosen[j]].first]));
  return sum / double(m);
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_GEODESIC_DISTORTION_H
