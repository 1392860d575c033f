// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_EDGE_GRAPH_DISTANCES_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_EDGE_GRAPH_DISTANCES_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The edge graph of a mesh in compressed rows (vertex indices 0..n-1, Euclidean edge lengths),
// with a Dijkstra that stops as soon as the vertices it is asked about are settled: evaluating a
// map needs the distance from q at a few corners near the image, not the whole field.
class Edge_graph
{
public:
  // edges: (a, b) index pairs, each undirected edge once or twice; points: xyz per vertex
  Edge_graph(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& edges,
             const std::vector<std::array<double, 3>>& points)
    : m_offsets(n + 1, 0)
  {
    std::vector<std::pair<std::size_t, std::size_t>> both;
    both.reserve(2 * edges.size());
    for (const auto& e : edges) {
      both.emplace_back(e.first, e.second);
      both.emplace_back(e.second, e.first);
    }
    std::sort(both.begin(), both.end());
    both.erase(std::unique(both.begin(), both.end()), both.end());
    for (const auto& e : both)
      ++m_offsets[e.first + 1];
    for (std::size_t i = 0; i < n; ++i)
      m_offsets[i + 1] += m_offsets[i];
    m_neighbours.reserve(both.size());
    m_lengths.reserve(both.size());
    for (const auto& e : both) {
      const auto& p = points[e.first];
      const auto& q = points[e.second];
      m_neighbours.push_back(e.second);
      m_lengths.push_back(std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                    (p[2] - q[2]) * (p[2] - q[2])));
    }
  }

  std::size_t size() const { return m_offsets.size() - 1; }

  // Reusable per-thread buffers: distances stay +inf except at the vertices of the last run,
  // which are reset at the start of the next, so a short run costs only what it touches.
  struct Workspace
  {
    std::vector<double> distance;
    std::vector<unsigned> wanted_stamp;
    std::vector<std::size_t> touched;
    unsigned stamp = 0;
  };

  // Runs Dijkstra from `source` until every vertex of `wanted` is settled (or the component is
  // exhausted); afterwards ws.distance[v] is exact for the wanted vertices.
  void run(std::size_t source, const std::vector<std::size_t>& wanted, Workspace& ws) const
  {
    const double inf = std::numeric_limits<double>::infinity();
    if (ws.distance.size() != size()) {
      ws.distance.assign(size(), inf);
      ws.wanted_stamp.assign(size(), 0);
      ws.touched.clear();
    }
    for (std::size_t v : ws.touched)
      ws.distance[v] = inf;
    ws.touched.clear();
    if (++ws.stamp == 0) { // wrapped around: clear the stamps
      std::fill(ws.wanted_stamp.begin(), ws.wanted_stamp.end(), 0u);
      ws.stamp = 1;
    }
    std::size_t remaining = 0;
    for (std::size_t v : wanted)
      if (ws.wanted_stamp[v] != ws.stamp) {
        ws.wanted_stamp[v] = ws.stamp;
        ++remaining;
      }
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
    ws.distance[source] = 0.0;
    ws.touched.push_back(source);
    heap.emplace(0.0, source);
    while (!heap.empty() && remaining > 0) {
      const Entry top = heap.top();
      heap.pop();
      const std::size_t u = top.second;
      if (top.first > ws.distance[u])
        continue; // stale entry
      if (ws.wanted_stamp[u] == ws.stamp) {
        ws.wanted_stamp[u] = 0; // settled once
        --remaining;
      }
      for (std::size_t k = m_offsets[u]; k < m_offsets[u + 1]; ++k) {
        const std::size_t w = m_neighbours[k];
        const double d = top.first + m_lengths[k];
        if (d < ws.distance[w]) {
          if (ws.distance[w] == inf)
            ws.touched.push_back(w);
          ws.distance[w] = d;
          heap.emplace(d, w);
        }
      }
    }
  }

private:
  std::vector<std::size_t> m_offsets;
  std::vector<std::size_t> m_neighbours;
  std::vector<double> m_lengths;
};

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_EDGE_GRAPH_DISTANCES_H
