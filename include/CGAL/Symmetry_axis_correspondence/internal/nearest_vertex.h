// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_NEAREST_VERTEX_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_NEAREST_VERTEX_H

// Nearest-vertex queries over a fixed point set (CGAL kd-tree of indices). Queries are const
// and may run in parallel.

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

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
