// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MESH_CLASSIFICATION_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MESH_CLASSIFICATION_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <boost/graph/graph_traits.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief Topological classification of a triangle surface (a soup or a mesh).
///
/// Counts refer to the vertices used by faces. An edge is a boundary edge when one face uses it
/// and non-manifold when more than two do; a vertex is non-manifold when its incident faces form
/// more than one fan. The genus is given for connected manifold surfaces from
/// \f$\chi = V - E + F = 2 - 2g - b\f$, with \f$b\f$ the number of boundary loops.
struct Mesh_classification
{
  std::size_t number_of_vertices = 0;           ///< V, vertices used by at least one face
  std::size_t number_of_edges = 0;              ///< E, distinct undirected edges
  std::size_t number_of_faces = 0;              ///< F, triangles
  std::size_t number_of_components = 0;         ///< connected components (through shared vertices)
  std::size_t number_of_boundary_edges = 0;     ///< edges with one incident face
  std::size_t number_of_boundary_loops = 0;     ///< connected groups of boundary edges
  std::size_t number_of_non_manifold_edges = 0; ///< edges with more than two incident faces
  std::size_t number_of_non_manifold_vertices = 0; ///< vertices whose faces form several fans
  std::size_t number_of_isolated_vertices = 0;  ///< input points used by no face
  long euler_characteristic = 0;                ///< V - E + F
  int genus = -1;                               ///< genus, or -1 when not connected and manifold

  /// no boundary edge.
  /// \returns `true` if the surface has no boundary edge
  bool is_closed() const { return number_of_boundary_edges == 0; }
  /// one component.
  /// \returns `true` if the surface has one component
  bool is_connected() const { return number_of_components == 1; }
  /// no non-manifold edge or vertex.
  /// \returns `true` if the surface has no non-manifold edge or vertex
  bool is_manifold() const
  {
    return number_of_non_manifold_edges == 0 && number_of_non_manifold_vertices == 0;
  }
  /// closed, connected, manifold and of genus zero: usable as a work mesh without wrapping.
  /// \returns `true` if the surface is closed, connected, manifold and of genus zero
  bool is_closed_genus_zero_manifold() const
  {
    return number_of_faces > 0 && is_closed() && is_connected() && is_manifold() && genus == 0;
  }
};

namespace internal {

struct Union_find
{
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t x)
  {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if (a == b)
      return false;
    parent[std::max(a, b)] = std::min(a, b);
    return true;
  }
};

inline std::uint64_t edge_key(std::size_t a, std::size_t b)
{
  if (a > b)
    std::swap(a, b);
  return (std::uint64_t(a) << 32) | std::uint64_t(b);
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief classifies the triangle soup `triangles` over `number_of_points` points.
/// \tparam TriangleRange a range of triangles, each a random-access range of three indices.
/// \pre every index is below `number_of_points` and below \f$2^{32}\f$, and no triangle repeats
///   an index.
/// \param number_of_points the number of points the indices refer to
/// \param triangles the triangles
/// \returns the classification
template <class TriangleRange>
Mesh_classification classify_triangle_soup(std::size_t number_of_points,
                                           const TriangleRange& triangles)
{
  // Linear passes over the triangles, edges sorted as 64-bit keys (no hashing of millions of
  // edges) and the vertex links in one compressed array.
  Mesh_classification c;
  std::vector<char> used(number_of_points, 0);
  internal::Union_find components(number_of_points);
  std::vector<std::uint64_t> edges;
  std::vector<std::size_t> link_start(number_of_points + 1, 0);
  for (const auto& t : triangles) {
    const std::size_t a = t[0], b = t[1], cc = t[2];
    ++c.number_of_faces;
    used[a] = used[b] = used[cc] = 1;
    components.unite(a, b);
    components.unite(a, cc);
    ++link_start[a + 1];
    ++link_start[b + 1];
    ++link_start[cc + 1];
  }
  edges.reserve(3 * c.number_of_faces);
  for (std::size_t v = 0; v < number_of_points; ++v)
    link_start[v + 1] += link_start[v];
  // Incidences vertex -> the two other vertices of each of its faces, to examine vertex links.
  std::vector<std::array<std::size_t, 2>> link(link_start[number_of_points]);
  {
    std::vector<std::size_t> fill(link_start.begin(), link_start.end() - 1);
    for (const auto& t : triangles) {
      const std::size_t a = t[0], b = t[1], cc = t[2];
      edges.push_back(internal::edge_key(a, b));
      edges.push_back(internal::edge_key(b, cc));
      edges.push_back(internal::edge_key(cc, a));
      link[fill[a]++] = {b, cc};
      link[fill[b]++] = {cc, a};
      link[fill[cc]++] = {a, b};
    }
  }
  tbb::parallel_sort(edges.begin(), edges.end());

  std::vector<char> root_seen(number_of_points, 0);
  for (std::size_t v = 0; v < number_of_points; ++v) {
    if (!used[v]) {
      ++c.number_of_isolated_vertices;
      continue;
    }
    ++c.number_of_vertices;
    const std::size_t r = components.find(v);
    if (!root_seen[r]) {
      root_seen[r] = 1;
      ++c.number_of_components;
    }
  }

  internal::Union_find boundary(number_of_points);
  std::vector<char> on_boundary(number_of_points, 0);
  for (std::size_t i = 0, j = 0; i < edges.size(); i = j) {
    while (j < edges.size() && edges[j] == edges[i])
      ++j;
    ++c.number_of_edges;
    if (j - i == 1) {
      ++c.number_of_boundary_edges;
      const std::size_t a = std::size_t(edges[i] >> 32), b = std::size_t(edges[i] & 0xffffffffu);
      on_boundary[a] = on_boundary[b] = 1;
      boundary.unite(a, b);
    } else if (j - i > 2) {
      ++c.number_of_non_manifold_edges;
    }
  }
  std::vector<std::uint64_t>().swap(edges);
  std::vector<char> loop_seen(number_of_points, 0);
  for (std::size_t v = 0; v < number_of_points; ++v)
    if (on_boundary[v] && !loop_seen[boundary.find(v)]) {
      loop_seen[boundary.find(v)] = 1;
      ++c.number_of_boundary_loops;
    }

  // A vertex is manifold when the faces around it are connected through edges at that vertex:
  // its link (one edge b-c per incident face) is then connected. Its link vertices are numbered
  // locally by sorting (a vertex may have thousands of faces: the fan of a large polygon).
  // (in parallel over ranges of vertices: a sum of counts, the same at any thread count)
  c.number_of_non_manifold_vertices = tbb::parallel_reduce(
    tbb::blocked_range<std::size_t>(0, number_of_points), std::size_t(0),
    [&](const tbb::blocked_range<std::size_t>& range, std::size_t count) {
      std::vector<std::size_t> local;
      for (std::size_t v = range.begin(); v < range.end(); ++v) {
        const std::size_t begin = link_start[v], end = link_start[v + 1];
        if (end - begin < 2)
          continue;
        local.clear();
        for (std::size_t k = begin; k < end; ++k) {
          local.push_back(link[k][0]);
          local.push_back(link[k][1]);
        }
        std::sort(local.begin(), local.end());
        local.erase(std::unique(local.begin(), local.end()), local.end());
        auto id = [&](std::size_t w) {
          return std::size_t(std::lower_bound(local.begin(), local.end(), w) - local.begin());
        };
        internal::Union_find uf(local.size());
        std::size_t groups = local.size();
        for (std::size_t k = begin; k < end; ++k)
          if (uf.unite(id(link[k][0]), id(link[k][1])))
            --groups;
        if (groups > 1)
          ++count;
      }
      return count;
    },
    std::plus<std::size_t>());

  c.euler_characteristic =
    long(c.number_of_vertices) - long(c.number_of_edges) + long(c.number_of_faces);
  if (c.number_of_components == 1 && c.is_manifold()) {
    const long twice_genus = 2 - c.euler_characteristic - long(c.number_of_boundary_loops);
    if (twice_genus >= 0 && twice_genus % 2 == 0)
      c.genus = int(twice_genus / 2);
  }
  return c;
}

namespace internal {

// The classification of `tm` read from its halfedges in linear passes, when it is the one of its
// triangle soup: every face a triangle of three distinct vertices, every edge with a face, the
// halfedges around each vertex one cycle (one fan of faces) reaching distinct vertices (no two
// edges join the same vertices). Returns false, `c` unspecified, when `tm` is not such a mesh.
template <class TriangleMesh>
bool classify_halfedge_mesh(const TriangleMesh& tm, Mesh_classification& c)
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const std::size_t n = std::size_t(num_vertices(tm));
  c = Mesh_classification();
  for (auto f : faces(tm)) {
    const halfedge_descriptor h = halfedge(f, tm);
    if (next(next(next(h, tm), tm), tm) != h)
      return false;
    ++c.number_of_faces;
  }
  std::vector<std::size_t> incoming(n, 0);
  for (auto h : halfedges(tm))
    ++incoming[std::size_t(get(vim, target(h, tm)))];
  Union_find components(n);
  for (auto e : edges(tm)) {
    const halfedge_descriptor h = halfedge(e, tm), g = opposite(h, tm);
    const std::size_t a = std::size_t(get(vim, source(h, tm))), b = std::size_t(get(vim, target(h, tm)));
    if (a == b || (is_border(h, tm) && is_border(g, tm)))
      return false;
    ++c.number_of_edges;
    if (is_border(h, tm) || is_border(g, tm))
      ++c.number_of_boundary_edges;
    components.unite(a, b);
  }
  std::vector<std::size_t> neighbours;
  std::vector<char> root_seen(n, 0);
  for (auto v : vertices(tm)) {
    const std::size_t i = std::size_t(get(vim, v));
    if (halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge()) {
      ++c.number_of_isolated_vertices;
      continue;
    }
    neighbours.clear();
    for (halfedge_descriptor h : CGAL::halfedges_around_target(v, tm))
      neighbours.push_back(std::size_t(get(vim, source(h, tm))));
    if (neighbours.size() != incoming[i])
      return false; // several fans
    std::sort(neighbours.begin(), neighbours.end());
    if (std::adjacent_find(neighbours.begin(), neighbours.end()) != neighbours.end())
      return false; // two edges to one vertex
    ++c.number_of_vertices;
    const std::size_t r = components.find(i);
    if (!root_seen[r]) {
      root_seen[r] = 1;
      ++c.number_of_components;
    }
  }
  if (c.number_of_boundary_edges > 0) { // connected groups of boundary edges, as for the soup
    Union_find boundary(n);
    std::vector<char> on_boundary(n, 0), loop_seen(n, 0);
    for (auto h : halfedges(tm))
      if (is_border(h, tm)) {
        const std::size_t a = std::size_t(get(vim, source(h, tm))), b = std::size_t(get(vim, target(h, tm)));
        on_boundary[a] = on_boundary[b] = 1;
        boundary.unite(a, b);
      }
    for (std::size_t v = 0; v < n; ++v)
      if (on_boundary[v] && !loop_seen[boundary.find(v)]) {
        loop_seen[boundary.find(v)] = 1;
        ++c.number_of_boundary_loops;
      }
  }
  c.euler_characteristic =
    long(c.number_of_vertices) - long(c.number_of_edges) + long(c.number_of_faces);
  if (c.number_of_components == 1) {
    const long twice_genus = 2 - c.euler_characteristic - long(c.number_of_boundary_loops);
    if (twice_genus >= 0 && twice_genus % 2 == 0)
      c.genus = int(twice_genus / 2);
  }
  return true;
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief classifies the triangle mesh `tm`.
///
/// The classification of its triangle soup (`classify_triangle_soup()`), read from its halfedges
/// when each vertex has one fan of faces and no two edges join the same vertices (linear time).
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles.
/// \param tm the triangle mesh
/// \returns the classification
template <class TriangleMesh>
Mesh_classification classify_mesh(const TriangleMesh& tm)
{
  Mesh_classification halfedge_classification;
  if (internal::classify_halfedge_mesh(tm, halfedge_classification))
    return halfedge_classification;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(num_faces(tm));
  for (auto f : faces(tm)) {
    std::array<std::size_t, 3> t;
    int k = 0;
    for (vertex_descriptor v : vertices_around_face(halfedge(f, tm), tm))
      if (k < 3)
        t[k++] = std::size_t(get(vim, v));
    triangles.push_back(t);
  }
  return classify_triangle_soup(std::size_t(num_vertices(tm)), triangles);
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MESH_CLASSIFICATION_H
