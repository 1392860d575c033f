// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_FEATURES_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_FEATURES_H

// The pieces of the extrapolation stage that know nothing about conformal maps: the two sides
// of an axis loop, persistent maxima of a function on the vertex graph, and a linear assignment
// solver.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// Sides of a closed vertex loop on a genus-zero surface: +1 for the vertices of the region on
// the left of the loop walked in its order (seen from outside, faces counterclockwise), -1 for
// the other region, 0 on the loop. The regions are the connected components of the vertex
// graph without the loop; the left one is the one holding the third corners of the faces on the
// left of the loop's edges (a majority over the edges; components that touch no such corner
// and are not the largest other one are left at 0).
template <class TriangleMesh>
std::vector<int> axis_loop_sides(const TriangleMesh& tm, const std::vector<std::vector<std::size_t>>& neighbours,
                                 const std::vector<std::size_t>& loop)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> by_index(num_vertices(tm));
  for (auto v : vertices(tm))
    by_index[get(vim, v)] = v;
  const std::size_t n = neighbours.size();
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> component(n, none);
  for (std::size_t v : loop)
    component[v] = none - 1;
  std::vector<std::size_t> sizes;
  std::vector<std::size_t> stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (component[s] != none)
      continue;
    const std::size_t c = sizes.size();
    sizes.push_back(0);
    component[s] = c;
    stack.assign(1, s);
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      ++sizes[c];
      for (std::size_t u : neighbours[v])
        if (component[u] == none) {
          component[u] = c;
          stack.push_back(u);
        }
    }
  }
  std::vector<int> side(n, 0);
  if (sizes.empty())
    return side;
  // votes of the loop edges for the component on their left and on their right
  std::vector<long> left_votes(sizes.size(), 0), right_votes(sizes.size(), 0);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto u = by_index[loop[i]], w = by_index[loop[(i + 1) % loop.size()]];
    const auto he = halfedge(u, w, tm);
    if (!he.second)
      continue;
    for (int k = 0; k < 2; ++k) {
      const auto h = k == 0 ? he.first : opposite(he.first, tm);
      if (is_border(h, tm))
        continue;
      const std::size_t third = get(vim, target(next(h, tm), tm));
      if (component[third] < sizes.size())
        (k == 0 ? left_votes : right_votes)[component[third]] += 1;
    }
  }
  std::size_t left = 0;
  for (std::size_t c = 1; c < sizes.size(); ++c)
    if (left_votes[c] - right_votes[c] > left_votes[left] - right_votes[left])
      left = c;
  std::size_t right = none;
  for (std::size_t c = 0; c < sizes.size(); ++c)
    if (c != left && (right == none || right_votes[c] - left_votes[c] > right_votes[right] - left_votes[right] ||
                      (right_votes[c] - left_votes[c] == right_votes[right] - left_votes[right] && sizes[c] > sizes[right])))
      right = c;
  for (std::size_t v = 0; v < n; ++v) {
    if (component[v] == left)
      side[v] = 1;
    else if (component[v] == right)
      side[v] = -1;
  }
  return side;
}

// Local maxima of f (over the vertex graph) whose persistence in the superlevel-set filtration
// is at least `threshold`, by decreasing persistence (ties: larger f, then smaller index). The
// global maximum has persistence max f - min f.
inline std::vector<std::pair<std::size_t, double>>
persistent_maxima(const std::vector<std::vector<std::size_t>>& neighbours, const std::vector<double>& f, double threshold)
{
  const std::size_t n = f.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f[a] > f[b] || (f[a] == f[b] && a < b); });
  std::vector<std::size_t> parent(n, std::numeric_limits<std::size_t>::max());
  std::vector<std::size_t> peak(n); // peak of the component rooted here
  auto find = [&](std::size_t v) {
    std::size_t r = v;
    while (parent[r] != r)
      r = parent[r];
    while (parent[v] != r) {
      const std::size_t next = parent[v];
      parent[v] = r;
      v = next;
    }
    return r;
  };
  // the order of a vertex in the filtration: earlier is higher
  std::vector<std::size_t> rank(n);
  for (std::size_t k = 0; k < n; ++k)
    rank[order[k]] = k;
  std::vector<std::pair<std::size_t, double>> out;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t v = order[k];
    parent[v] = v;
    peak[v] = v;
    for (std::size_t u : neighbours[v]) {
      if (parent[u] == std::numeric_limits<std::size_t>::max())
        continue;
      std::size_t ru = find(u), rv = find(v);
      if (ru == rv)
        continue;
      // the component of the lower peak dies here
      if (rank[peak[ru]] > rank[peak[rv]])
        std::swap(ru, rv);
      const std::size_t dying = peak[rv];
      if (dying != v) {
        const double persistence = f[dying] - f[v];
        if (persistence >= threshold)
          out.emplace_back(dying, persistence);
      }
      parent[rv] = ru;
    }
  }
  if (n > 0) {
    const double range = f[order.front()] - f[order.back()];
    if (range >= threshold)
      out.emplace_back(order.front(), range);
  }
  std::sort(out.begin(), out.end(), [&](const std::pair<std::size_t, double>& a, const std::pair<std::size_t, double>& b) {
    if (a.second != b.second)
      return a.second > b.second;
    return rank[a.first] < rank[b.first];
  });
  return out;
}

// Minimum-cost perfect assignment of a square cost matrix (row-major, n x n) by the Hungarian
// method with potentials (O(n^3)); returns the column of each row. Deterministic: ties go to the
// smallest column.
inline std::vector<std::size_t> linear_assignment(const std::vector<double>& cost, std::size_t n)
{
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based arrays of the classical formulation; column 0 is the virtual start
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<std::size_t> p(n + 1, 0), way(n + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    p[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = p[j0];
      double delta = inf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= n; ++j) {
        if (used[j])
          continue;
        const double cur = cost[(i0 - 1) * n + (j - 1)] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<std::size_t> row_to_col(n, 0);
  for (std::size_t j = 1; j <= n; ++j)
    if (p[j] != 0)
      row_to_col[p[j] - 1] = j - 1;
  return row_to_col;
}

// Assignment of rows to columns of a rectangular cost matrix (na x nb, row-major) in which a
// row or column may stay unmatched at cost `unmatched_cost` each (so a pair costing more than
// twice that is never chosen); infinite costs forbid a pair. Returns the (row, column) pairs
// by increasing row.
inline std::vector<std::pair<std::size_t, std::size_t>>
assignment_with_unmatched(const std::vector<double>& cost, std::size_t na, std::size_t nb, double unmatched_cost)
{
  const std::size_t n = na + nb;
  const double forbidden = 1e12;
  std::vector<double> c(n * n, forbidden);
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t j = 0; j < nb; ++j) {
      const double x = cost[i * nb + j];
      c[i * n + j] = x < forbidden ? x : forbidden;
    }
  for (std::size_t i = 0; i < na; ++i)
    c[i * n + nb + i] = unmatched_cost; // row i left out
  for (std::size_t j = 0; j < nb; ++j)
    c[(na + j) * n + j] = unmatched_cost; // column j left out
  for (std::size_t i = na; i < n; ++i)
    for (std::size_t j = nb; j < n; ++j)
      c[i * n + j] = 0.0;
  const std::vector<std::size_t> a = linear_assignment(c, n);
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < na; ++i)
    if (a[i] < nb && cost[i * nb + a[i]] < forbidden && cost[i * nb + a[i]] <= 2.0 * unmatched_cost)
      out.emplace_back(i, a[i]);
  return out;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_FEATURES_H
