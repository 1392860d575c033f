// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_CLOSEST_POINT_FLOW_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_CLOSEST_POINT_FLOW_H

// Part of wrap_genus_zero(): the closest-point flow that settles a wrap on the input
// (`closest_point_flow()`).

#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/bvh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/samples.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/self_intersections.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/smoothing.h>

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/squared_distance_3.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
#include <CGAL/Real_timer.h>
#endif

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
#include <iostream>
#endif

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The closest-point flow: vertices within `capture` of the input move toward their closest
// point, every vertex is smoothed a little; a step that would make the surface intersect itself
// is undone and ends the flow. Returns the number of steps kept.
template <class K, class Mesh>
int closest_point_flow(Mesh& m, const Wrap_input<K>& in, double capture, int steps)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Point = typename K::Point_3;
  const std::vector<typename Mesh::Vertex_index> vs(m.vertices().begin(), m.vertices().end());
  // the input's corners, which closest points alone never reach (a rounded convex corner
  // projects onto the faces around it): each pulls the wrap vertex nearest to it
  std::vector<Point> corners;
  {
    std::vector<char> used(in.points.size(), 0);
    for (const auto& f : in.faces)
      for (std::size_t i : f)
        used[i] = 1;
    for (std::size_t i = 0; i < in.points.size(); ++i)
      if (used[i])
        corners.push_back(in.points[i]);
  }
  // the triangle of the wrap each corner was closest to at the step before: a start for the next
  // search (the faces stay, their vertices move by little)
  std::vector<std::size_t> hint(corners.size(), Triangle_bvh::none);
  // likewise the input triangle each wrap vertex was closest to
  std::vector<std::size_t> on_input(m.number_of_vertices(), Triangle_bvh::none);
  const std::vector<typename Mesh::Face_index> fs(m.faces().begin(), m.faces().end());
  int kept = 0;
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
  double tc = 0, tm = 0, ts = 0, ti = 0;
  CGAL::Real_timer pt;
  pt.start();
#endif
  for (int s = 0; s < steps; ++s) {
    const std::vector<Point> before(m.points().begin(), m.points().end());
    // attraction: vertex -> (distance, corner), the farthest corner wins (ties: lower index)
    std::vector<std::pair<double, std::size_t>> pull(m.number_of_vertices(), {-1.0, 0});
    {
      Triangle_bvh wt;
      build_bvh(m, fs, wt);
      std::vector<std::pair<double, std::size_t>> nearest(corners.size(), {-1.0, 0});
      tbb::parallel_for(std::size_t(0), corners.size(), [&](std::size_t c) {
        const double x[3] = {CGAL::to_double(corners[c].x()), CGAL::to_double(corners[c].y()),
                             CGAL::to_double(corners[c].z())};
        double sq, q[3];
        const std::size_t t = wt.closest(x, sq, q, hint[c]);
        hint[c] = t;
        const double d = std::sqrt(sq);
        if (d > capture || d < 1e-3 * capture)
          return;
        double best = -1;
        std::size_t bv = 0;
        for (auto v : vertices_around_face(m.halfedge(fs[t]), m)) {
          const double dv = CGAL::to_double(CGAL::squared_distance(corners[c], m.point(v)));
          if (best < 0 || dv < best) {
            best = dv;
            bv = v.idx();
          }
        }
        nearest[c] = {d, bv};
      });
      for (std::size_t c = 0; c < corners.size(); ++c)
        if (nearest[c].first > 0 && nearest[c].first > pull[nearest[c].second].first)
          pull[nearest[c].second] = {nearest[c].first, c};
    }
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    tc += pt.time(); pt.reset();
#endif
    // largest move: half the mean incident edge length (the curvature bound of a step)
    std::vector<Point> moved(before);
    tbb::parallel_for(std::size_t(0), vs.size(), [&](std::size_t k) {
      const auto v = vs[k];
      const Point& p = m.point(v);
      double len = 0;
      int deg = 0;
      for (auto w : vertices_around_target(m.halfedge(v), m)) {
        len += std::sqrt(CGAL::to_double(CGAL::squared_distance(p, m.point(w))));
        ++deg;
      }
      len = deg > 0 ? len / deg : 0;
      Point q;
      if (pull[v.idx()].first > 0)
        q = corners[pull[v.idx()].second];
      else
        on_input[v.idx()] = in.tree.closest_point(p, q, on_input[v.idx()]);
      const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q)));
      if (d > capture || d == 0)
        return;
      const double t = (std::min)(1.0, 0.5 * len / d);
      moved[v.idx()] = p + t * (q - p);
    });
    for (auto v : vs)
      m.point(v) = moved[v.idx()];
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    tm += pt.time(); pt.reset();
#endif
    if (s + 1 < steps) // the last step lands on the input
      laplacian_smooth(m, 1, 0.2);
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    ts += pt.time(); pt.reset();
#endif
    // where the step made the surface intersect itself, undo it (the faces involved and their
    // neighbours), a few times; if that is not enough, undo the whole step and stop
    bool clean = false;
    std::vector<char> undo;
    for (int attempt = 0; attempt < 4 && !clean; ++attempt) {
      std::vector<std::pair<typename Mesh::Face_index, typename Mesh::Face_index>> pairs;
      if (attempt == 0)
        PMP::self_intersections<CGAL::Sequential_tag>(faces(m), m, std::back_inserter(pairs));
      else // only the vertices put back moved
        self_intersections_around(m, undo, std::back_inserter(pairs));
      if (pairs.empty()) {
        clean = true;
        break;
      }
      undo.assign(m.number_of_vertices(), 0);
      for (const auto& fp : pairs)
        for (auto f : {fp.first, fp.second})
          for (auto v : vertices_around_face(m.halfedge(f), m)) {
            undo[v.idx()] = 1;
            for (auto w : vertices_around_target(m.halfedge(v), m))
              undo[w.idx()] = 1;
          }
      for (auto v : vs)
        if (undo[v.idx()])
          m.point(v) = before[v.idx()];
    }
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    ti += pt.time(); pt.reset();
#endif
    if (!clean) {
      for (auto v : vs)
        m.point(v) = before[v.idx()];
      break;
    }
    ++kept;
  }
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
  std::cerr << "flow: corners " << tc << " s, moves " << tm << " s, smoothing " << ts
            << " s, self-intersections " << ti << " s (" << corners.size() << " corners, "
            << vs.size() << " vertices)\n";
#endif
  return kept;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_CLOSEST_POINT_FLOW_H
