// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_MESH_COPY_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_MESH_COPY_H

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// Indexing of the vertices of a FaceListGraph through an initialized vertex index map, checked to
// be a bijection onto [0, n).
template <class TriangleMesh, class VertexIndexMap>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
geodesics_indexed_vertices(const TriangleMesh& tm, const VertexIndexMap& vim)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const std::size_t n = static_cast<std::size_t>(num_vertices(tm));
  std::vector<vertex_descriptor> by_index(n);
  std::vector<char> seen(n, 0);
  for (vertex_descriptor v : vertices(tm)) {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    if (i >= n || seen[i])
      throw std::invalid_argument(
        "Symmetry_axis_correspondence: the vertex indices are not a bijection onto [0, n) "
        "(a Surface_mesh with removed elements must be collect_garbage()d first)");
    seen[i] = 1;
    by_index[i] = v;
  }
  return by_index;
}

// A private Surface_mesh copy of `tm` whose vertex of index i (Surface_mesh index) is the input
// vertex of index i, and whose points are read through `vpm`. The heat-method solvers run on
// such copies, so that any input mesh type and any vertex point map can be used with both
// Heat_method_3 modes, and so that results are written straight into index-ordered arrays.
template <class Point_3, class TriangleMesh, class VertexPointMap, class VertexIndexMap>
CGAL::Surface_mesh<Point_3>
geodesics_surface_mesh_copy(const TriangleMesh& tm, const VertexPointMap& vpm,
                            const VertexIndexMap& vim,
                            const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& by_index)
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef CGAL::Surface_mesh<Point_3> SM;
  SM sm;
  sm.reserve(static_cast<typename SM::size_type>(by_index.size()),
             static_cast<typename SM::size_type>(num_edges(tm)),
             static_cast<typename SM::size_type>(num_faces(tm)));
  for (const vertex_descriptor& v : by_index) {
    const Point_3 p = get(vpm, v);
    if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
        !std::isfinite(CGAL::to_double(p.z())))
      throw std::invalid_argument("Symmetry_axis_correspondence: a vertex point is not finite");
    sm.add_vertex(p);
  }
  for (face_descriptor f : faces(tm)) {
    std::vector<typename SM::Vertex_index> corners;
    for (vertex_descriptor v : vertices_around_face(halfedge(f, tm), tm))
      corners.push_back(typename SM::Vertex_index(
        static_cast<typename SM::size_type>(get(vim, v))));
    if (corners.size() != 3)
      throw std::invalid_argument("Symmetry_axis_correspondence: the mesh is not a triangle mesh");
    if (sm.add_face(corners) == SM::null_face())
      throw std::invalid_argument(
        "Symmetry_axis_correspondence: the mesh is not an oriented 2-manifold");
  }
  return sm;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_MESH_COPY_H
