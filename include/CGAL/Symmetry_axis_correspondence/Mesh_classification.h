// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MESH_CLASSIFICATION_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MESH_CLASSIFICATION_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <unordered_map>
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
/// \pre every index is below `number_of_points`, and no triangle repeats an index.
/// \param number_of_points the number of points the indices refer to
/// \param triangles the triangles
/// \returns the classification
template <class TriangleRange>
Mesh_classification classify_triangle_soup(std::size_t number_of_points,
                                           const TriangleRange& triangles)
{
  Mesh_classification c;
  std::vector<char> used(number_of_points, 0);
  std::unordered_map<std::uint64_t, std::size_t> edge_faces;
  internal::Union_find components(number_of_points);
  // Incidences vertex -> (face, the two other vertices) to examine vertex links.
  std::vector<std::vector<std::array<std::size_t, 2>>> link(number_of_points);

  for (const auto& t : triangles) {
    const std::size_t a = t[0], b = t[1], cc = t[2];
    ++c.number_of_faces;
    used[a] = used[b] = used[cc] = 1;
    ++edge_faces[internal::edge_key(a, b)];
    ++edge_faces[internal::edge_key(b, cc)];
    ++edge_faces[internal::edge_key(cc, a)];
    components.unite(a, b);
    components.unite(a, cc);
    link[a].push_back({b, cc});
    link[b].push_back({cc, a});
    link[cc].push_back({a, b});
  }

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
  c.number_of_edges = edge_faces.size();
  for (const auto& e : edge_faces) {
    if (e.second == 1) {
      ++c.number_of_boundary_edges;
      const std::size_t a = std::size_t(e.first >> 32), b = std::size_t(e.first & 0xffffffffu);
      on_boundary[a] = on_boundary[b] = 1;
      boundary.unite(a, b);
    } else if (e.second > 2) {
      ++c.number_of_non_manifold_edges;
    }
  }
  std::vector<char> loop_seen(number_of_points, 0);
  for (std::size_t v = 0; v < number_of_points; ++v)
    if (on_boundary[v] && !loop_seen[boundary.find(v)]) {
      loop_seen[boundary.find(v)] = 1;
      ++c.number_of_boundary_loops;
    }

  // A vertex is manifold when the faces around it are connected through edges at that vertex:
  // its link (one edge b-c per incident face) is then connected.
  std::unordered_map<std::size_t, std::size_t> local;
  for (std::size_t v = 0; v < number_of_points; ++v) {
    if (link[v].size() < 2)
      continue;
    local.clear();
    for (const auto& bc : link[v])
      for (std::size_t w : bc)
        local.emplace(w, local.size());
    internal::Union_find uf(local.size());
    std::size_t groups = local.size();
    for (const auto& bc : link[v])
      if (uf.unite(local[bc[0]], local[bc[1]]))
        --groups;
    if (groups > 1)
      ++c.number_of_non_manifold_vertices;
  }

  c.euler_characteristic =
    long(c.number_of_vertices) - long(c.number_of_edges) + long(c.number_of_faces);
  if (c.number_of_components == 1 && c.is_manifold()) {
    const long twice_genus = 2 - c.euler_characteristic - long(c.number_of_boundary_loops);
    if (twice_genus >= 0 && twice_genus % 2 == 0)
      c.genus = int(twice_genus / 2);
  }
  return c;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief classifies the triangle mesh `tm`.
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles.
/// \param tm the triangle mesh
/// \returns the classification
template <class TriangleMesh>
Mesh_classification classify_mesh(const TriangleMesh& tm)
{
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
