// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_CANONICAL_MESH_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_CANONICAL_MESH_H

// A mesh's canonical soup (its points in vertex order, its triangles in face order, each from
// its smallest vertex index on), which identifies a mesh whatever its halfedges (the hash of the
// input of a saved analysis); and a mesh's halfedge structure, recorded by index and rebuilt
// element by element, so that a loaded work mesh has the vertices, edges, halfedges and faces of
// the saved one in the same order: every later step then sums in the same order and gives the
// same bits.

#include <CGAL/boost/graph/Euler_operations.h>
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

// The connectivity of a mesh by element index: per vertex its point and halfedge, per edge its
// two halfedges, per halfedge its target, next and face (`no_face` on a border), per face its
// halfedge.
struct Halfedge_structure
{
  static constexpr std::size_t no_face = std::size_t(-1);
  std::vector<std::array<double, 3>> points;
  std::vector<std::size_t> vertex_halfedge;
  std::vector<std::array<std::size_t, 2>> edge_halfedges;
  std::vector<std::array<std::size_t, 3>> halfedges; // target, next, face
  std::vector<std::size_t> face_halfedge;
};

template <class TriangleMesh>
Halfedge_structure halfedge_structure(const TriangleMesh& tm)
{
  Halfedge_structure s;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm);
  const auto fim = CGAL::get_initialized_face_index_map(tm);
  const auto vpm = get(CGAL::vertex_point, tm);
  s.points.resize(num_vertices(tm));
  s.vertex_halfedge.resize(num_vertices(tm));
  for (auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    s.points[get(vim, v)] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    s.vertex_halfedge[get(vim, v)] = get(him, halfedge(v, tm));
  }
  for (auto e : edges(tm))
    s.edge_halfedges.push_back({get(him, halfedge(e, tm)), get(him, opposite(halfedge(e, tm), tm))});
  s.halfedges.resize(num_halfedges(tm));
  for (auto h : halfedges(tm)) {
    const auto f = face(h, tm);
    s.halfedges[get(him, h)] = {get(vim, target(h, tm)), get(him, next(h, tm)),
                                f == boost::graph_traits<TriangleMesh>::null_face() ? Halfedge_structure::no_face
                                                                                    : std::size_t(get(fim, f))};
  }
  s.face_halfedge.resize(num_faces(tm));
  for (auto f : faces(tm))
    s.face_halfedge[get(fim, f)] = get(him, halfedge(f, tm));
  return s;
}

// `out` (emptied) rebuilt from `s`, its elements created in index order; false when an index is
// out of range (the structure is then not a mesh, and `out` must not be used)
template <class TriangleMesh>
bool mesh_from_halfedge_structure(const Halfedge_structure& s, TriangleMesh& out)
{
  using GT = boost::graph_traits<TriangleMesh>;
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;
  const std::size_t nv = s.points.size(), nh = s.halfedges.size(), nf = s.face_halfedge.size();
  if (s.vertex_halfedge.size() != nv || 2 * s.edge_halfedges.size() != nh)
    return false;
  std::vector<char> is_next(nh, 0); // `next` a permutation: every walk around a face comes back
  for (const auto& h : s.halfedges) {
    if (h[1] >= nh || is_next[h[1]])
      return false;
    is_next[h[1]] = 1;
  }
  out = TriangleMesh();
  auto vpm = get(CGAL::vertex_point, out);
  std::vector<typename GT::vertex_descriptor> V;
  V.reserve(nv);
  for (const auto& p : s.points) {
    V.push_back(add_vertex(out));
    put(vpm, V.back(), Point(p[0], p[1], p[2]));
  }
  std::vector<typename GT::halfedge_descriptor> H(nh, GT::null_halfedge());
  for (const auto& e : s.edge_halfedges) {
    if (e[0] >= nh || e[1] >= nh || H[e[0]] != GT::null_halfedge() || H[e[1]] != GT::null_halfedge() || e[0] == e[1])
      return false;
    const auto h = halfedge(add_edge(out), out);
    H[e[0]] = h;
    H[e[1]] = opposite(h, out);
  }
  std::vector<typename GT::face_descriptor> F;
  F.reserve(nf);
  for (std::size_t k = 0; k < nf; ++k)
    F.push_back(add_face(out));
  for (std::size_t k = 0; k < nh; ++k) {
    const auto& h = s.halfedges[k];
    if (h[0] >= nv || h[1] >= nh || (h[2] != Halfedge_structure::no_face && h[2] >= nf))
      return false;
    set_target(H[k], V[h[0]], out);
    set_next(H[k], H[h[1]], out);
    set_face(H[k], h[2] == Halfedge_structure::no_face ? GT::null_face() : F[h[2]], out);
  }
  for (std::size_t k = 0; k < nv; ++k) {
    if (s.vertex_halfedge[k] >= nh)
      return false;
    set_halfedge(V[k], H[s.vertex_halfedge[k]], out);
  }
  for (std::size_t k = 0; k < nf; ++k) {
    if (s.face_halfedge[k] >= nh)
      return false;
    set_halfedge(F[k], H[s.face_halfedge[k]], out);
  }
  return true;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_CANONICAL_MESH_H
