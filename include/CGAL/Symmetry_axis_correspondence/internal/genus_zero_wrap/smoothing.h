// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SMOOTHING_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SMOOTHING_H

// Part of wrap_genus_zero(): Laplacian and Taubin smoothing of a wrap.

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// Uniform Laplacian smoothing, `iterations` times: each vertex moves to (1 - weight) times its
// position plus `weight` times the mean of its neighbours. With `only`, just the vertices
// flagged in it (by index) move.
template <class Mesh>
void laplacian_smooth(Mesh& m, int iterations, double weight,
                      const std::vector<char>* only = nullptr)
{
  using Point = typename Mesh::Point;
  std::vector<Point> next(m.number_of_vertices());
  for (int it = 0; it < iterations; ++it) {
    for (auto v : m.vertices()) {
      if (only != nullptr && !(*only)[v.idx()]) {
        next[v.idx()] = m.point(v);
        continue;
      }
      double s[3] = {0, 0, 0};
      int deg = 0;
      for (auto w : vertices_around_target(m.halfedge(v), m)) {
        const Point& p = m.point(w);
        s[0] += CGAL::to_double(p.x());
        s[1] += CGAL::to_double(p.y());
        s[2] += CGAL::to_double(p.z());
        ++deg;
      }
      const Point& p = m.point(v);
      if (deg == 0) {
        next[v.idx()] = p;
        continue;
      }
      next[v.idx()] = Point((1 - weight) * CGAL::to_double(p.x()) + weight * s[0] / deg,
                            (1 - weight) * CGAL::to_double(p.y()) + weight * s[1] / deg,
                            (1 - weight) * CGAL::to_double(p.z()) + weight * s[2] / deg);
    }
    for (auto v : m.vertices())
      m.point(v) = next[v.idx()];
  }
}

// Taubin's non-shrinking smoothing: `pairs` pairs of steps of weights 0.5 and -0.53.
template <class Mesh>
void taubin_smooth(Mesh& m, int pairs)
{
  for (int i = 0; i < pairs; ++i) {
    laplacian_smooth(m, 1, 0.5);
    laplacian_smooth(m, 1, -0.53);
  }
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SMOOTHING_H
