// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_VOXEL_GRID_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_VOXEL_GRID_H

// Part of wrap_genus_zero(): the voxel grid of the shrink-wrap and its distance field
// (`Voxel_grid`, `voxel_distance_field()`), and which of its voxels the outside reaches
// (`Reachability`, `outside_reachability()`).

#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/bvh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/samples.h>

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/squared_distance_3.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The voxel grid of the shrink-wrap: `resolution` voxels along the longest side of the input's
// bounding box and three more on every side, centred on the box (so that a mirror-symmetric
// input gets a mirror-symmetric grid), with the distance of every voxel's centre to the input.
struct Voxel_grid
{
  int n[3] = {0, 0, 0};         // voxels along each axis
  double origin[3] = {0, 0, 0}; // the corner of voxel (0, 0, 0)
  double h = 0;                 // the side of a voxel
  double d0 = 0;                // 0.87 h, about half a diagonal: voxels whose centre is nearer
                                // to the input touch it
  // of every voxel's centre to the input; in blocks of 4^3 voxels far from the input, to the
  // block's closest input point (it only orders the carving there)
  std::vector<float> distance;

  std::size_t size() const { return std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]); }
  std::size_t index(int i, int j, int k) const
  {
    return (std::size_t(k) * std::size_t(n[1]) + std::size_t(j)) * std::size_t(n[0]) + std::size_t(i);
  }
};

// The voxel grid of `in` at `resolution`, with its distance field; false (and no grid) when
// the input's bounding box is flat.
template <class K>
bool voxel_distance_field(const Wrap_input<K>& in, int resolution, Voxel_grid& g)
{
  using Point = typename K::Point_3;
  const double side[3] = {in.bbox.xmax() - in.bbox.xmin(), in.bbox.ymax() - in.bbox.ymin(),
                          in.bbox.zmax() - in.bbox.zmin()};
  const double longest = (std::max)({side[0], side[1], side[2]});
  if (!(longest > 0))
    return false;
  const double h = longest / double(resolution);
  const int pad = 3;
  const double lo[3] = {in.bbox.xmin(), in.bbox.ymin(), in.bbox.zmin()};
  g.h = h;
  for (int a = 0; a < 3; ++a) {
    g.n[a] = int(std::ceil(side[a] / h)) + 2 * pad;
    g.origin[a] = lo[a] + 0.5 * side[a] - 0.5 * g.n[a] * h;
  }
  const double* origin = g.origin;
  g.distance.assign(g.size(), 0.0f);
  // blocks of 4^3 voxels: far from the input, the distance to the block's closest input point
  // stands for the distance; near it, exact distances
  const int B = 4;
  const int nb[3] = {(g.n[0] + B - 1) / B, (g.n[1] + B - 1) / B, (g.n[2] + B - 1) / B};
  const double d0 = 0.87 * h;
  g.d0 = d0;
  tbb::parallel_for(0, nb[0] * nb[1] * nb[2], [&](int b) {
    const int bi = b % nb[0], bj = (b / nb[0]) % nb[1], bk = b / (nb[0] * nb[1]);
    const Point cb(origin[0] + (bi + 0.5) * B * h, origin[1] + (bj + 0.5) * B * h,
                   origin[2] + (bk + 0.5) * B * h);
    Point qb;
    const std::size_t tb = in.tree.closest_point(cb, qb);
    const double db = std::sqrt(CGAL::to_double(CGAL::squared_distance(cb, qb)));
    const bool far = db > 0.5 * std::sqrt(3.0) * B * h + 2.0 * d0;
    std::size_t hint = tb; // the triangle closest to the voxel before
    for (int k = bk * B; k < (std::min)(g.n[2], (bk + 1) * B); ++k)
      for (int j = bj * B; j < (std::min)(g.n[1], (bj + 1) * B); ++j)
        for (int i = bi * B; i < (std::min)(g.n[0], (bi + 1) * B); ++i) {
          const Point c(origin[0] + (i + 0.5) * h, origin[1] + (j + 0.5) * h, origin[2] + (k + 0.5) * h);
          double sq;
          if (far)
            sq = CGAL::to_double(CGAL::squared_distance(c, qb));
          else {
            const double x[3] = {CGAL::to_double(c.x()), CGAL::to_double(c.y()), CGAL::to_double(c.z())};
            double r[3];
            hint = in.tree.closest(x, sq, r, hint);
          }
          g.distance[g.index(i, j, k)] = float(std::sqrt(sq));
        }
  });
  return true;
}

// Which voxels the outside reaches through voxels clear of the input (distance >= d0),
// whatever the topology: samples of the input with no such voxel near them are sealed inside it
// (or behind gaps narrower than a voxel), where no wrap of the outside can go.
struct Reachability
{
  double origin[3] = {0, 0, 0};
  double h = 0;
  int n[3] = {0, 0, 0};
  std::vector<char> reached; // empty when no grid was built

  // marks in `reached` the voxels reached from the grid's border
  void flood(const std::vector<float>& distance, float d0)
  {
    const std::size_t total = reached.size();
    std::vector<std::size_t> stack;
    auto idx = [&](int i, int j, int k) {
      return (std::size_t(k) * std::size_t(n[1]) + std::size_t(j)) * std::size_t(n[0]) + std::size_t(i);
    };
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          if (i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1) {
            const std::size_t v = idx(i, j, k);
            if (distance[v] >= d0 && !reached[v]) {
              reached[v] = 1;
              stack.push_back(v);
            }
          }
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      const int i = int(v % std::size_t(n[0])), j = int((v / std::size_t(n[0])) % std::size_t(n[1])),
                k = int(v / (std::size_t(n[0]) * std::size_t(n[1])));
      const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      for (const auto& e : d) {
        const int a = i + e[0], b = j + e[1], c = k + e[2];
        if (a < 0 || b < 0 || c < 0 || a >= n[0] || b >= n[1] || c >= n[2])
          continue;
        const std::size_t w = idx(a, b, c);
        if (w < total && !reached[w] && distance[w] >= d0) {
          reached[w] = 1;
          stack.push_back(w);
        }
      }
    }
  }

  // whether a reached voxel within two voxels of p, a point of the input `tree`, is in sight of
  // p: no triangle of the input between them. Without the sight line a sample just inside a
  // closed part (toilet_0001: the bowl's walls poking into the tank, a voxel above its floor)
  // would count as reached from across that zero-thickness floor.
  template <class Point>
  bool sees_outside(const Point& p, const Triangle_bvh& tree) const
  {
    const double x[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = int(std::floor((x[a] - origin[a]) / h));
    std::vector<std::pair<double, std::array<double, 3>>> seen; // reached centres, nearest first
    for (int dk = -2; dk <= 2; ++dk)
      for (int dj = -2; dj <= 2; ++dj)
        for (int di = -2; di <= 2; ++di) {
          const int i = c[0] + di, j = c[1] + dj, k = c[2] + dk;
          if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2])
            return true; // outside the grid is outside
          if (!reached[(std::size_t(k) * std::size_t(n[1]) + std::size_t(j)) * std::size_t(n[0]) + std::size_t(i)])
            continue;
          const std::array<double, 3> q{{origin[0] + (i + 0.5) * h, origin[1] + (j + 0.5) * h,
                                         origin[2] + (k + 0.5) * h}};
          seen.emplace_back((q[0] - x[0]) * (q[0] - x[0]) + (q[1] - x[1]) * (q[1] - x[1]) +
                              (q[2] - x[2]) * (q[2] - x[2]), q);
        }
    std::sort(seen.begin(), seen.end());
    // p lies on the input: crossings within a quarter voxel of p (its own triangles, layers of
    // a soup doubled within that distance, which the fit does not resolve) do not hide it
    std::size_t blocker = Triangle_bvh::none;
    for (const auto& s : seen)
      if (!tree.segment_hits(x, s.second.data(), 0.25 * h / std::sqrt(s.first), &blocker))
        return true;
    return false;
  }
};

// The voxels of `grid` the outside reaches.
inline Reachability outside_reachability(const Voxel_grid& grid)
{
  Reachability r;
  for (int a = 0; a < 3; ++a) {
    r.origin[a] = grid.origin[a];
    r.n[a] = grid.n[a];
  }
  r.h = grid.h;
  r.reached.assign(grid.size(), 0);
  r.flood(grid.distance, float(grid.d0));
  return r;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_VOXEL_GRID_H
