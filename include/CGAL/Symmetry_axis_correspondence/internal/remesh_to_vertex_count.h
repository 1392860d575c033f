// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_REMESH_TO_VERTEX_COUNT_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_REMESH_TO_VERTEX_COUNT_H

// The isotropic remeshing of a surface to about a given number of vertices: the search of the
// edge length, shared by the work mesh and the genus-zero wrap; and the cheap coarsening of a
// large surface before it.

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/property_map/property_map.hpp>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <optional>
#include <vector>
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
#include <iostream>
#endif

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The default bound of a remeshing pass's growth (`Vertex_count_search::maximum_growth`), for
// the work mesh (`Work_mesh_settings::maximum_remeshing_growth`) and the wrap alike.
constexpr double default_maximum_remeshing_growth = 10;

// How `remesh_to_vertex_count()` searches the edge length; by default one pass at the estimated
// length, projecting onto the surface remeshed.
struct Vertex_count_search
{
  std::size_t target = 0;                // vertices wanted
  double area = 0;                       // the area the first edge length is estimated from
  double length_factor = 1.0;            // scales that first estimate
  unsigned int number_of_passes = 1;     // remeshings at most
  double tolerance = 0;                  // a pass within this relative error of `target` ends the search
  unsigned int number_of_iterations = 1; // of each `isotropic_remeshing()`
  bool project = true;                   // `do_project` of each `isotropic_remeshing()`
  // A pass is stopped, as too fine, when its mesh grows past this many times the larger of the
  // vertex counts of `source` and `target` (0: no bound). It bounds the work and memory of a
  // pass: splitting the long edges of a needle makes edges back to its tip as long, and the
  // vertex count can grow with the square of the needle's length over the edge length.
  double maximum_growth = 0;
};

// Thrown by `Budgeted_point_map` when the mesh it writes into outgrows its bound.
struct Remeshing_budget_exceeded
{};

// The vertex point map of a mesh remeshed under a vertex budget: every write (a new vertex of an
// edge split, a relaxed or projected vertex) first checks the mesh's vertex count, throwing
// `Remeshing_budget_exceeded` beyond `limit`. `num_vertices()` is constant-time on CGAL's meshes.
template <class TriangleMesh, class VPM>
struct Budgeted_point_map
{
  using key_type = typename boost::property_traits<VPM>::key_type;
  using value_type = typename boost::property_traits<VPM>::value_type;
  using reference = typename boost::property_traits<VPM>::reference;
  using category = boost::read_write_property_map_tag;

  VPM vpm;
  const TriangleMesh* tm = nullptr;
  std::size_t limit = 0;

  friend reference get(const Budgeted_point_map& m, const key_type& v) { return get(m.vpm, v); }
  friend void put(const Budgeted_point_map& m, const key_type& v, const value_type& p)
  {
    if (std::size_t(num_vertices(*m.tm)) > m.limit)
      throw Remeshing_budget_exceeded();
    put(m.vpm, v, p);
  }
};

// Remeshes copies of `source` isotropically (each pass a copy `TriangleMesh trial = source`) and
// puts in `out` a compact copy of the pass whose vertex count is closest to `s.target` (the
// first of equal ones); returns the edge length of that pass, or 0 (and `out` untouched) when
// every pass was stopped by `s.maximum_growth`.
//
// The first edge length is that of equilateral triangles covering `s.area` with F = 2V:
// area = 2V (sqrt(3)/4) L^2; remeshed triangles come out about 15% more numerous than that
// estimate (measured on the CGAL and TOSCA meshes), so it is lengthened by 8% to hit the target
// in one pass most of the time. The vertex count is a step function of the edge length
// (remeshing thresholds at 4/5 and 4/3 of it), so the length is searched: scaled by
// sqrt(count/target) until the target is bracketed, then bisected geometrically.
template <class TriangleMesh>
double remesh_to_vertex_count(const TriangleMesh& source, const Vertex_count_search& s,
                              TriangleMesh& out)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const double estimate = 1.08 * std::sqrt(2.0 * s.area / (std::sqrt(3.0) * double(s.target)));
  double length = s.length_factor * estimate;
  double best_length = 0, best_error = -1, too_fine = 0, too_coarse = 0;
  using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type;
  const double source_size = double(std::distance(vertices(source).begin(), vertices(source).end()));
  const double limit = s.maximum_growth * (std::max)(source_size, double(s.target));
  for (unsigned int pass = 0; pass < s.number_of_passes; ++pass) {
    TriangleMesh trial = source;
    bool stopped = false;
    if (s.maximum_growth > 0) {
      const Budgeted_point_map<TriangleMesh, VPM> vpm{get(CGAL::vertex_point, trial), &trial,
                                                      std::size_t(limit)};
      try {
        PMP::isotropic_remeshing(faces(trial), length, trial,
                                 CGAL::parameters::number_of_iterations(s.number_of_iterations)
                                   .do_project(s.project)
                                   .vertex_point_map(vpm));
      } catch (const Remeshing_budget_exceeded&) {
        stopped = true;
      }
    } else {
      PMP::isotropic_remeshing(
        faces(trial), length, trial,
        CGAL::parameters::number_of_iterations(s.number_of_iterations).do_project(s.project));
    }
    // count by iteration: num_vertices() of a Surface_mesh includes removed vertices; a stopped
    // pass counts as the bound, too fine
    const double got =
      stopped ? limit : double(std::distance(vertices(trial).begin(), vertices(trial).end()));
    const double error = std::abs(got / double(s.target) - 1.0);
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    std::cerr << "remeshing pass " << pass << ": edge length " << length << " -> " << got
              << (stopped ? " vertices (stopped)\n" : " vertices\n");
#endif
    if (!stopped && (best_error < 0 || error < best_error)) {
      best_error = error;
      best_length = length;
      out = TriangleMesh();
      CGAL::copy_face_graph(trial, out); // a compact copy, without removed elements
    }
    if (!stopped && error < s.tolerance)
      break;
    if (stopped || got > double(s.target))
      too_fine = length;
    else
      too_coarse = length;
    const double scale = stopped ? (std::max)(2.0, std::sqrt(got / double(s.target)))
                                 : std::sqrt(got / double(s.target));
    length = (too_fine > 0 && too_coarse > 0) ? std::sqrt(too_fine * too_coarse) : length * scale;
  }
  return best_length;
}

// Coarsens the closed triangle mesh `tm` in place to about `number_of_vertices` vertices by
// edge collapses onto one of their two points, in rounds: each round sorts the edges shorter than the edge
// length L of `number_of_vertices` equilateral vertices over `area` and collapses them shortest
// first, each collapse locking its two vertices for the rest of the round (so that the edges
// still to come keep the lengths they were sorted by). A collapse is refused when it breaks the
// link condition (a change of topology), flips or flattens a face, or makes an edge longer than
// 4/3 L. Linear time: each round removes a large fraction of the vertices. Deterministic: edges
// are ordered by length, then by the indices of their vertices. Removed elements stay in `tm`
// until it is copied or garbage-collected.
template <class TriangleMesh>
void coarsen_by_edge_collapse(TriangleMesh& tm, std::size_t number_of_vertices, double area)
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type;
  using Point = typename boost::property_traits<VPM>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using Vector = typename K::Vector_3;
  VPM vpm = get(CGAL::vertex_point, tm);
  std::size_t count = std::size_t(std::distance(vertices(tm).begin(), vertices(tm).end()));
  double length = std::sqrt(2.0 * area / (std::sqrt(3.0) * double(number_of_vertices)));
  const unsigned int maximum_number_of_rounds = 100; // each removes a fraction of the vertices

  struct Candidate
  {
    double squared_length;
    std::size_t a, b; // vertex indices, a < b
    halfedge_descriptor h;
  };
  std::vector<Candidate> candidates;
  for (unsigned int round = 0; round < maximum_number_of_rounds && count > number_of_vertices; ++round) {
    const double high = 16.0 / 9.0 * length * length; // (4/3 L)^2
    auto vim = CGAL::get_initialized_vertex_index_map(tm);
    candidates.clear();
    for (auto e : edges(tm)) {
      const halfedge_descriptor h = halfedge(e, tm);
      const double l = CGAL::to_double(
        CGAL::squared_distance(get(vpm, source(h, tm)), get(vpm, target(h, tm))));
      if (l < length * length) {
        const std::size_t i = std::size_t(get(vim, source(h, tm))), j = std::size_t(get(vim, target(h, tm)));
        candidates.push_back({l, (std::min)(i, j), (std::max)(i, j), h});
      }
    }
    tbb::parallel_sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
      return x.squared_length != y.squared_length ? x.squared_length < y.squared_length
                                                  : (x.a != y.a ? x.a < y.a : x.b < y.b);
    });
    // every edge a collapse removes or changes has one of its two vertices: an edge of two
    // unlocked vertices is intact, its descriptor valid
    std::vector<char> locked(num_vertices(tm), 0);
    std::size_t collapsed = 0;
    for (const Candidate& c : candidates) {
      if (count <= number_of_vertices)
        break;
      if (locked[c.a] || locked[c.b])
        continue;
      const halfedge_descriptor h = c.h;
      const vertex_descriptor v0 = source(h, tm), v1 = target(h, tm);
      // whether the edge can collapse to the point m: the faces around v0 and v1 but those of the
      // edge keep their orientation and do not degenerate, no edge from m is longer than 4/3 L;
      // `longest` receives the squared length of the longest edge from m
      auto collapsible_to = [&](const Point& m, double& longest) {
        longest = 0;
        for (const vertex_descriptor v : {v0, v1}) {
          for (halfedge_descriptor g : CGAL::halfedges_around_target(v, tm)) {
            const vertex_descriptor w = source(g, tm);
            if (w != v0 && w != v1) {
              longest = (std::max)(longest, CGAL::to_double(CGAL::squared_distance(m, get(vpm, w))));
              if (longest > high)
                return false;
            }
            if (is_border(g, tm))
              continue;
            const vertex_descriptor p = target(next(g, tm), tm), q = w;
            if (p == v0 || p == v1 || q == v0 || q == v1)
              continue; // a face of the edge: removed
            const Point& a = get(vpm, p);
            const Point& b = get(vpm, q);
            const Vector before = CGAL::cross_product(a - get(vpm, v), b - get(vpm, v));
            const Vector after = CGAL::cross_product(a - m, b - m);
            const double dot = CGAL::to_double(before * after);
            if (!(dot > 0.25 * std::sqrt(CGAL::to_double(before.squared_length() * after.squared_length()))))
              return false;
          }
        }
        return true;
      };
      // the collapse keeps one of the two points (so that the coarse surface keeps points of the
      // input rather than drifting from it), the one making the shorter longest edge
      const Point p0 = get(vpm, v0), p1 = get(vpm, v1);
      double longest0 = 0, longest1 = 0;
      const bool to_p0 = collapsible_to(p0, longest0);
      const bool to_p1 = collapsible_to(p1, longest1);
      if ((!to_p0 && !to_p1) || !CGAL::Euler::does_satisfy_link_condition(edge(h, tm), tm))
        continue;
      const Point m = (to_p0 && (!to_p1 || longest0 <= longest1)) ? p0 : p1;
      locked[c.a] = locked[c.b] = 1;
      const vertex_descriptor kept = CGAL::Euler::collapse_edge(edge(h, tm), tm);
      put(vpm, kept, m);
      --count;
      ++collapsed;
    }
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    std::cerr << "coarsening round " << round << ": " << candidates.size() << " edges shorter than "
              << length << ", " << collapsed << " collapsed, " << count << " vertices left\n";
#endif
    if (collapsed == 0)
      length *= 1.25; // every short edge was refused: allow longer ones
  }
}

// The midpoint of an edge whose two faces are one triangle folded onto itself (the vertices
// opposite the edge at one point: coincident vertices that fold the surface), or nothing. The
// isotropic remeshing cannot take such a surface. Folds of real meshes, sharp but not exact,
// are left to it.
template <class TriangleMesh>
std::optional<typename boost::property_traits<
  typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type>
folded_edge_point(const TriangleMesh& tm)
{
  const auto vpm = get(CGAL::vertex_point, tm);
  for (auto e : edges(tm)) {
    const auto h = halfedge(e, tm), o = opposite(h, tm);
    if (is_border(h, tm) || is_border(o, tm))
      continue;
    if (get(vpm, target(next(h, tm), tm)) == get(vpm, target(next(o, tm), tm)))
      return CGAL::midpoint(get(vpm, source(h, tm)), get(vpm, target(h, tm)));
  }
  return std::nullopt;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_REMESH_TO_VERTEX_COUNT_H
