// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_VERTEX_NEIGHBOURS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_VERTEX_NEIGHBOURS_H

// The vertices adjacent to each vertex of a mesh, by vertex index.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// Per-vertex neighbours of a mesh, by vertex index.
template <class TriangleMesh>
std::vector<std::vector<std::size_t>> vertex_neighbours(const TriangleMesh& tm)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<std::vector<std::size_t>> adj(static_cast<std::size_t>(std::distance(vertices(tm).begin(), vertices(tm).end())));
  for (auto h : halfedges(tm))
    adj[get(vim, source(h, tm))].push_back(get(vim, target(h, tm)));
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_VERTEX_NEIGHBOURS_H
