// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_FEATURES_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_FEATURES_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// Strict total order "a is higher than b" on values with ties broken by the smaller index, so that
// maxima are unique and independent of any iteration order.
inline bool geodesics_higher(const std::vector<double>& value, std::size_t a, std::size_t b)
{
  return value[a] > value[b] || (value[a] == value[b] && a < b);
}

// Whether vertex c is the highest of `value` among the vertices u with distance[u] < radius
// (`distance`: the geodesic field from c): the test a feature point of the AGD passes.
inline bool geodesics_dominates(const std::vector<double>& value, const std::vector<double>& distance,
                                std::size_t c, double radius)
{
  for (std::size_t u = 0; u < value.size(); ++u)
    if (distance[u] < radius && u != c && geodesics_higher(value, u, c))
      return false;
  return true;
}

// Vertex adjacency (by vertex index) of the edges of a face graph, sorted and without duplicates.
template <class Solver>
std::vector<std::vector<std::size_t>> geodesics_vertex_adjacency(const Solver& solver)
{
  typedef typename Solver::Triangle_mesh TM;
  const TM& tm = solver.triangle_mesh();
  std::vector<std::vector<std::size_t>> adj(solver.number_of_vertices());
  for (typename boost::graph_traits<TM>::halfedge_descriptor h : halfedges(tm)) {
    const std::size_t a = solver.index(source(h, tm)), b = solver.index(target(h, tm));
    adj[a].push_back(b);
  }
  for (std::vector<std::size_t>& n : adj) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  return adj;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_FEATURES_H
