// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_SOUP_REPAIR_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_SOUP_REPAIR_H

// Turns a validated polygon soup into a clean triangle soup: polygons triangulated, duplicate
// boundary points merged (exact equality, keeping the map from input points), degenerate and
// duplicate triangles dropped.

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/utility.h>

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

struct Soup_repair_counts
{
  std::size_t merged_points = 0;
  std::size_t triangulated_polygons = 0;
  std::size_t degenerate_faces = 0;
  std::size_t duplicate_faces = 0;
};

// `point_map[i]` receives the index in `points_out` of input point i.
// \pre `points.size() < 2^32` (edges are keyed on 64 bits)
template <class Point, class Polygon>
Soup_repair_counts repair_soup(const std::vector<Point>& points, const std::vector<Polygon>& polygons,
                               std::vector<Point>& points_out,
                               std::vector<std::array<std::size_t, 3>>& triangles,
                               std::vector<std::size_t>& point_map)
{
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  Soup_repair_counts counts;

  // 1. triangulate on the file's own indices, dropping repeated consecutive vertices first
  const typename K::Collinear_3 collinear = K().collinear_3_object();
  std::vector<std::array<std::size_t, 3>> raw;
  raw.reserve(polygons.size());
  std::vector<std::size_t> p;
  for (const Polygon& poly : polygons) {
    p.clear();
    for (auto id : poly) {
      const std::size_t m = std::size_t(id);
      if (p.empty() || points[p.back()] != points[m])
        p.push_back(m);
    }
    while (p.size() > 1 && points[p.front()] == points[p.back()])
      p.pop_back();
    if (p.size() < 3) {
      ++counts.degenerate_faces;
      continue;
    }
    if (p.size() == 3) {
      raw.push_back({p[0], p[1], p[2]});
      continue;
    }
    ++counts.triangulated_polygons;
    if (p.size() == 4) { // split a quad along its shorter diagonal
      const double d02 = CGAL::to_double(CGAL::squared_distance(points[p[0]], points[p[2]]));
      const double d13 = CGAL::to_double(CGAL::squared_distance(points[p[1]], points[p[3]]));
      if (d02 <= d13) {
        raw.push_back({p[0], p[1], p[2]});
        raw.push_back({p[0], p[2], p[3]});
      } else {
        raw.push_back({p[0], p[1], p[3]});
        raw.push_back({p[1], p[2], p[3]});
      }
      continue;
    }
    // general polygon: minimum-area triangulation of its boundary (handles non-planar polygons).
    // Its search is restricted to the edges of the corners' 3D Delaunay triangulation, but takes
    // all diagonals when that triangulation is flat (a planar polygon) and all triangles when it
    // fails: cubic in the number of corners, hours for a few thousand. So larger polygons, and
    // polygons through the same point twice (not simple polygons), get the fan. (CGAL's planar
    // alternative, use_2d_constrained_delaunay_triangulation, dereferences a null pointer on
    // some degenerate polygons.)
    std::vector<Point> boundary;
    for (std::size_t id : p)
      boundary.push_back(points[id]);
    std::vector<CGAL::Triple<int, int, int>> tris;
    constexpr std::size_t max_corners_of_search = 100;
    if (p.size() <= max_corners_of_search &&
        std::set<Point>(boundary.begin(), boundary.end()).size() == boundary.size())
      CGAL::Polygon_mesh_processing::triangulate_hole_polyline(boundary, std::back_inserter(tris));
    if (tris.size() + 2 == p.size()) {
      for (const auto& t : tris)
        raw.push_back({p[std::size_t(t.first)], p[std::size_t(t.second)], p[std::size_t(t.third)]});
    } else { // fan as the last resort
      for (std::size_t k = 1; k + 1 < p.size(); ++k)
        raw.push_back({p[0], p[k], p[k + 1]});
    }
  }

  // 2. merge points of identical coordinates, as stitching does: only points on a boundary edge
  // of the unmerged soup (or used by no face). Coincident points inside a manifold surface are a
  // pinch the file means to keep; merging them would make a non-manifold vertex.
  // (the undirected edges, sorted as 64-bit keys: a run of length one is a boundary edge)
  std::vector<char> mergeable(points.size(), 1);
  {
    std::vector<std::uint64_t> edges;
    edges.reserve(3 * raw.size());
    for (const auto& t : raw)
      for (int k = 0; k < 3; ++k) {
        const std::uint64_t a = t[k], b = t[(k + 1) % 3];
        edges.push_back(a < b ? (a << 32 | b) : (b << 32 | a));
      }
    tbb::parallel_sort(edges.begin(), edges.end());
    for (const auto& t : raw)
      for (std::size_t id : t)
        mergeable[id] = 0;
    for (std::size_t i = 0, j = 0; i < edges.size(); i = j) {
      while (j < edges.size() && edges[j] == edges[i])
        ++j;
      if (j - i == 1)
        mergeable[std::size_t(edges[i] >> 32)] = mergeable[std::size_t(edges[i] & 0xffffffffu)] = 1;
    }
  }
  std::map<Point, std::size_t> seen; // first mergeable occurrence of each position
  point_map.resize(points.size());
  points_out.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (mergeable[i]) {
      auto it = seen.find(points[i]);
      if (it != seen.end()) {
        point_map[i] = it->second;
        ++counts.merged_points;
        continue;
      }
      seen.emplace(points[i], points_out.size());
    }
    point_map[i] = points_out.size();
    points_out.push_back(points[i]);
  }
  for (auto& t : raw)
    for (std::size_t& id : t)
      id = point_map[id];

  // 3. drop degenerate triangles (repeated or collinear vertices) and duplicates: of the
  // triangles on the same corners, the first in file order is kept (found by sorting the
  // triangles by their sorted corners, then their order)
  std::vector<char> keep(raw.size(), 1);
  std::vector<std::array<std::size_t, 4>> keys; // sorted corners, then the index in `raw`
  keys.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const auto& t = raw[i];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0] ||
        collinear(points_out[t[0]], points_out[t[1]], points_out[t[2]])) {
      ++counts.degenerate_faces;
      keep[i] = 0;
      continue;
    }
    std::array<std::size_t, 4> key = {t[0], t[1], t[2], i};
    std::sort(key.begin(), key.begin() + 3);
    keys.push_back(key);
  }
  tbb::parallel_sort(keys.begin(), keys.end());
  for (std::size_t k = 1; k < keys.size(); ++k)
    if (std::equal(keys[k].begin(), keys[k].begin() + 3, keys[k - 1].begin())) {
      keep[keys[k][3]] = 0;
      ++counts.duplicate_faces;
    }
  std::vector<std::array<std::size_t, 4>>().swap(keys);
  triangles.clear();
  triangles.reserve(raw.size() - counts.duplicate_faces);
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (keep[i])
      triangles.push_back(raw[i]);
  return counts;
}

// Whether no two triangles of `triangles` use an edge in the same direction: on a manifold soup,
// whether its faces are consistently oriented. (Directed edges sorted as 64-bit keys.)
// \pre every index is below 2^32
inline bool soup_is_consistently_oriented(const std::vector<std::array<std::size_t, 3>>& triangles)
{
  std::vector<std::uint64_t> directed;
  directed.reserve(3 * triangles.size());
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k)
      directed.push_back(std::uint64_t(t[k]) << 32 | std::uint64_t(t[(k + 1) % 3]));
  tbb::parallel_sort(directed.begin(), directed.end());
  return std::adjacent_find(directed.begin(), directed.end()) == directed.end();
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_SOUP_REPAIR_H
