// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_LOCATE_ON_WORK_MESH_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_LOCATE_ON_WORK_MESH_H

// Points near a work mesh located on it: how a blend of points becomes a map between the work
// meshes, and how a map between the inputs is carried to them (`work_mesh_map()`).

#include <CGAL/Symmetry_axis_correspondence/Surface_map.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>

#include <tbb/parallel_for.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The map between the work meshes: each point of `points` (one per vertex of `source`, near
// `target`) located at its closest point on `target`.
template <class TriangleMesh>
Surface_map<TriangleMesh> locate_on_work_mesh(const std::vector<std::array<double, 3>>& points, const TriangleMesh& source,
                                              const TriangleMesh& target)
{
  using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type;
  using Point = typename boost::property_traits<VPM>::value_type;
  using GT = typename CGAL::Kernel_traits<Point>::Kernel;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<GT, CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VPM>>>;
  Tree tree;
  CGAL::Polygon_mesh_processing::build_AABB_tree(target, tree);
  tree.accelerate_distance_queries(); // built now: the parallel queries are then read-only
  std::vector<typename Surface_map<TriangleMesh>::Face_location> images(points.size());
  tbb::parallel_for(std::size_t(0), points.size(), [&](std::size_t i) {
    images[i] = CGAL::Polygon_mesh_processing::locate_with_AABB_tree(
      Point(points[i][0], points[i][1], points[i][2]), tree, target);
  });
  return Surface_map<TriangleMesh>(source, target, std::move(images));
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_LOCATE_ON_WORK_MESH_H
