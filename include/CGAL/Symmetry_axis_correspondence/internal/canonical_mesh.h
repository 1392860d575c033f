// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_CANONICAL_MESH_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_CANONICAL_MESH_H

// A mesh's canonical soup (its points in vertex order, its triangles in face order, each from
// its smallest vertex index on) and the mesh built from a soup. The work mesh is rebuilt from its
// canonical soup, so that a saved analysis, which stores the soup, is loaded onto a mesh of the
// same vertices, faces and halfedges: every later step then sums in the same order and gives
// the same bits.

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

struct Triangle_soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

template <class TriangleMesh>
Triangle_soup canonical_soup(const TriangleMesh& tm)
{
  Triangle_soup soup;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto vpm = get(CGAL::vertex_point, tm);
  soup.points.resize(num_vertices(tm));
  for (auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    soup.points[get(vim, v)] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
  soup.triangles.reserve(num_faces(tm));
  for (auto f : faces(tm)) {
    std::array<std::size_t, 3> t{};
    int k = 0;
    for (auto v : vertices_around_face(halfedge(f, tm), tm))
      if (k < 3)
        t[k++] = get(vim, v);
    int first = 0; // the orientation kept, the smallest index first
    for (int j = 1; j < 3; ++j)
      if (t[j] < t[first])
        first = j;
    soup.triangles.push_back({t[first], t[(first + 1) % 3], t[(first + 2) % 3]});
  }
  return soup;
}

// `out` (emptied) built from `soup`: vertex k is the k-th point, face k the k-th triangle
template <class TriangleMesh>
void mesh_from_soup(const Triangle_soup& soup, TriangleMesh& out)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for (const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  out = TriangleMesh();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.triangles, out);
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_CANONICAL_MESH_H
