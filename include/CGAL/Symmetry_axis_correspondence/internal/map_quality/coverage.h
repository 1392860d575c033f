// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_COVERAGE_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_COVERAGE_H

// Coverage of the target by a map, and the largest stretch of a source patch.
//
// Coverage: each source vertex carries its share of the source's area, a_v / area_A, and splats
// it onto the corners of its image with the barycentric weights. A target vertex's fair share is
// its own share of the target's area, b_j / area_B. Both are averaged over rings of neighbours
// (the same averaging for both, so that their ratio is a local density of images: exactly 1
// everywhere for a map onto an identical mesh), over more rings when the target has more vertices
// than the source (1 + floor(sqrt(n_B / n_A)) rings, so that a ring holds a few images); a
// target vertex is reached when it receives at least `share` times its fair share. The coverage
// is the area fraction of the target reached.
//
// Stretch: over the geodesic Voronoi cells of the source samples, the largest ratio of the
// area of the cell's image (the straight triangles through the images, a third of each face's
// to each corner's cell) to the cell's area, both as fractions of their surface's area.

#include <CGAL/Symmetry_axis_correspondence/internal/map_quality/indexed_surface.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// x_j <- (x_j + sum of x over the neighbours of j) / (1 + number of neighbours)
inline void average_over_rings(const std::vector<std::vector<std::size_t>>& neighbours, std::size_t rounds,
                               std::vector<double>& x)
{
  std::vector<double> y(x.size());
  for (std::size_t r = 0; r < rounds; ++r) {
    for (std::size_t j = 0; j < x.size(); ++j) {
      double s = x[j];
      for (std::size_t i : neighbours[j])
        s += x[i];
      y[j] = s / double(1 + neighbours[j].size());
    }
    x.swap(y);
  }
}

inline double target_coverage(const Quality_surface& source, const Quality_surface& target,
                              const std::vector<Quality_image>& images, double share)
{
  const std::size_t nb = target.number_of_vertices();
  std::vector<double> received(nb, 0.0), fair(nb, 0.0);
  for (std::size_t v = 0; v < images.size(); ++v)
    for (int k = 0; k < 3; ++k)
      received[images[v].corners[k]] += source.vertex_areas[v] / source.area * images[v].weights[k];
  for (std::size_t j = 0; j < nb; ++j)
    fair[j] = target.vertex_areas[j] / target.area;
  const std::size_t rounds =
    1 + static_cast<std::size_t>(std::floor(std::sqrt(double(nb) / double((std::max)(std::size_t(1), images.size())))));
  average_over_rings(target.neighbours, rounds, received);
  average_over_rings(target.neighbours, rounds, fair);
  double covered = 0.0;
  for (std::size_t j = 0; j < nb; ++j)
    if (received[j] >= share * fair[j])
      covered += target.vertex_areas[j];
  return (std::min)(1.0, covered / target.area); // the sums of vertex and face areas differ by rounding
}

// `cell[v]`: the sample cell of source vertex v, below `number_of_cells`.
inline double maximum_area_ratio(const Quality_surface& source, const std::vector<double>& image_face_areas,
                                 double target_area, const std::vector<std::size_t>& cell,
                                 std::size_t number_of_cells)
{
  std::vector<double> area(number_of_cells, 0.0), image(number_of_cells, 0.0);
  for (std::size_t t = 0; t < source.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      area[cell[source.triangles[t][k]]] += source.face_areas[t] / 3.0;
      image[cell[source.triangles[t][k]]] += image_face_areas[t] / 3.0;
    }
  double best = 0.0;
  for (std::size_t k = 0; k < number_of_cells; ++k)
    if (area[k] > 0.0)
      best = (std::max)(best, (image[k] / target_area) / (area[k] / source.area));
  return best;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_COVERAGE_H
