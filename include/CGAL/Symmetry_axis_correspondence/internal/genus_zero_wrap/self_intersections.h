// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SELF_INTERSECTIONS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SELF_INTERSECTIONS_H

// Part of wrap_genus_zero(): what keeps a wrap valid: the genus-zero check
// (`valid_genus_zero()`) and the self-intersections around moved vertices
// (`self_intersections_around()`).

#include <CGAL/Symmetry_axis_correspondence/Mesh_classification.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/box_intersection_d.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// whether `m` is a closed connected manifold of genus zero
template <class Mesh>
bool valid_genus_zero(const Mesh& m)
{
  return classify_mesh(m).is_closed_genus_zero_manifold();
}

// The pairs of faces of `m` that intersect (as `self_intersections()` reports them), when only
// the vertices flagged in `moved` have moved since a check that found no pair, or only pairs
// whose faces all have a flagged vertex. A pair of faces none of which has a flagged vertex was
// then clear and has not changed; so only the faces around the flagged vertices, with the
// faces their boxes meet, are checked: the same pairs as a check of the whole mesh.
template <class Mesh, class OutputIterator>
OutputIterator self_intersections_around(const Mesh& m, const std::vector<char>& moved,
                                         OutputIterator out)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Face = typename Mesh::Face_index;
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, Face>;
  std::vector<Box> changed, all;
  all.reserve(m.number_of_faces());
  std::vector<char> in_range(m.number_of_faces() + m.number_of_removed_faces(), 0);
  for (Face f : m.faces()) {
    CGAL::Bbox_3 b;
    bool c = false;
    for (auto v : vertices_around_face(m.halfedge(f), m)) {
      b += m.point(v).bbox();
      c = c || moved[v.idx()] != 0;
    }
    all.emplace_back(b, f);
    if (c) {
      changed.emplace_back(b, f);
      in_range[f.idx()] = 1;
    }
  }
  if (changed.empty())
    return out;
  if (2 * changed.size() > all.size()) // most faces: a check of all is cheaper
    return PMP::self_intersections<CGAL::Sequential_tag>(faces(m), m, out);
  CGAL::box_intersection_d(
    changed.begin(), changed.end(), all.begin(), all.end(),
    [&](const Box& a, const Box& b) { in_range[a.info().idx()] = in_range[b.info().idx()] = 1; },
    CGAL::Box_intersection_d::Box_traits_d<Box>(), std::ptrdiff_t(2000));
  std::vector<Face> range;
  for (Face f : m.faces())
    if (in_range[f.idx()])
      range.push_back(f);
  return PMP::self_intersections<CGAL::Sequential_tag>(range, m, out);
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SELF_INTERSECTIONS_H
