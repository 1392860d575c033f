// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SHRINK_WRAP_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SHRINK_WRAP_H

// Part of wrap_genus_zero(): the shrink-wrap (`shrink_wrap()`): the carving of the voxel grid,
// the boundary of the solid left, smoothed, remeshed and flowed onto the input.

#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/closest_point_flow.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/remesh_wrap.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/samples.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/self_intersections.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/smoothing.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/voxel_carving.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/voxel_grid.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Real_timer.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The shrink-wrap of `in` on `grid` (its voxel grid, `voxel_distance_field()`): the grid carved
// from a solid box inward down to the voxels that touch the input (`Voxel_carving`), the
// boundary of the solid left (a closed genus-zero manifold), Taubin-smoothed, remeshed to about
// `target` vertices (`remesh_wrap()`, `iterations` iterations) and flowed onto the input
// (`closest_point_flow()`). Appends the time of each step to `timings`; false when the boundary
// is not a valid genus-zero surface or the smoothing makes it intersect itself.
template <class K, class Mesh>
bool shrink_wrap(const Wrap_input<K>& in, const Voxel_grid& grid, std::size_t target,
                 unsigned int iterations, Mesh& out,
                 std::vector<std::pair<std::string, double>>& timings)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Point = typename K::Point_3;
  CGAL::Real_timer timer;
  timer.start();
  const double h = grid.h;
  const double* origin = grid.origin;
  Voxel_carving vc;
  for (int a = 0; a < 3; ++a)
    vc.n[a] = grid.n[a];
  vc.state.assign(grid.size(), 1);
  // voxels whose centre is within half a diagonal touch the input: they stay
  vc.carve(grid.distance, float(grid.d0));
  timings.emplace_back("shrink-wrap: carving", timer.time());
  timer.reset();

  // boundary quads of the solid, outward, two triangles each
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> tris;
  std::vector<std::int64_t> corner(std::size_t(vc.n[0] + 1) * std::size_t(vc.n[1] + 1) * std::size_t(vc.n[2] + 1), -1);
  auto corner_id = [&](int i, int j, int k) {
    const std::size_t c = (std::size_t(k) * std::size_t(vc.n[1] + 1) + std::size_t(j)) * std::size_t(vc.n[0] + 1) + std::size_t(i);
    if (corner[c] < 0) {
      corner[c] = std::int64_t(points.size());
      points.push_back(Point(origin[0] + i * h, origin[1] + j * h, origin[2] + k * h));
    }
    return std::size_t(corner[c]);
  };
  for (int k = 0; k < vc.n[2]; ++k)
    for (int j = 0; j < vc.n[1]; ++j)
      for (int i = 0; i < vc.n[0]; ++i) {
        if (!vc.solid(i, j, k))
          continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int dir = -1; dir <= 1; dir += 2) {
            int q[3] = {i, j, k};
            q[axis] += dir;
            if (vc.solid(q[0], q[1], q[2]))
              continue;
            // the face of the voxel at coordinate (dir > 0 ? +1 : 0) along `axis`
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            int base[3] = {i, j, k};
            if (dir > 0)
              base[axis] += 1;
            std::array<std::size_t, 4> c;
            const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
            for (int m = 0; m < 4; ++m) {
              int p[3] = {base[0], base[1], base[2]};
              p[u] += du[m];
              p[w] += dw[m];
              c[m] = corner_id(p[0], p[1], p[2]);
            }
            // (u, w, axis) is right-handed: counter-clockwise seen from +axis
            if (dir > 0) {
              tris.push_back({c[0], c[1], c[2]});
              tris.push_back({c[0], c[2], c[3]});
            } else {
              tris.push_back({c[0], c[2], c[1]});
              tris.push_back({c[0], c[3], c[2]});
            }
          }
      }
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, tris, m);
  timings.emplace_back("shrink-wrap: boundary", timer.time());
  timer.reset();
  if (!valid_genus_zero(m))
    return false;
  // smooth the staircase, then remesh to the target size and let it settle on the input
  taubin_smooth(m, 4);
  if (PMP::does_self_intersect<CGAL::Sequential_tag>(m))
    return false;
  remesh_wrap(m, target, iterations);
  timings.emplace_back("shrink-wrap: smooth and remesh", timer.time());
  timer.reset();
  closest_point_flow(m, in, 4.0 * h, 10);
  timings.emplace_back("shrink-wrap: flow", timer.time());
  timer.reset();
  out = std::move(m);
  return true;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SHRINK_WRAP_H
