// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_NEAREST_VERTEX_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_NEAREST_VERTEX_H

// The package's one rule from a point of a face to a vertex (`nearest_corner()`), and
// nearest-vertex queries over a fixed point set (CGAL kd-tree of indices; const queries, safe in
// parallel).

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The vertex of a face location (a face and barycentric weights in CGAL's `Face_location`
// order: source, target and next target of the face's halfedge): the corner of largest weight,
// the first of equal ones. Every conversion of a point on a surface to one of its vertices
// uses it (work mesh to input, map images to target vertices).
template <class TriangleMesh, class Location>
typename boost::graph_traits<TriangleMesh>::vertex_descriptor nearest_corner(const Location& loc, const TriangleMesh& tm)
{
  const int c = int(std::max_element(loc.second.begin(), loc.second.end()) - loc.second.begin());
  const auto h = halfedge(loc.first, tm);
  return c == 0 ? source(h, tm) : (c == 1 ? target(h, tm) : target(next(h, tm), tm));
}

template <class K>
class Nearest_point_index
{
  using Point = typename K::Point_3;
  using Point_map = CGAL::Pointer_property_map<Point>;
  using Traits = CGAL::Search_traits_adapter<std::size_t, typename Point_map::type,
                                             CGAL::Search_traits_3<K>>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  using Tree = typename Search::Tree;
  using Distance = typename Search::Distance;

public:
  explicit Nearest_point_index(std::vector<Point> points)
    : m_points(std::move(points)),
      m_map(CGAL::make_property_map(m_points)),
      m_tree(boost::counting_iterator<std::size_t>(0),
             boost::counting_iterator<std::size_t>(m_points.size()), typename Tree::Splitter(),
             Traits(m_map))
  {
    m_tree.build();
  }

  // index of the nearest point (ties: as the kd-tree finds them, deterministic for a set)
  std::size_t nearest(const Point& q) const
  {
    Distance dist(m_map);
    Search search(m_tree, q, 1, 0, true, dist);
    return search.begin()->first;
  }

  const Point& point(std::size_t i) const { return m_points[i]; }
  std::size_t size() const { return m_points.size(); }

private:
  std::vector<Point> m_points;
  typename Point_map::type m_map;
  Tree m_tree;
};

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_NEAREST_VERTEX_H
