// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_PLANAR_KD_TREE_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_PLANAR_KD_TREE_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The k nearest of a fixed set of plane points, for the point location of a flattening, which
// asks a few hundred thousand 8- and 32-nearest queries per pair. It answers what
// CGAL::Orthogonal_k_neighbor_search answers (the k nearest by squared Euclidean distance,
// nearest first) without its per-query allocations and property-map indirections: as fast for
// k = 8 and 1.5 times faster for k = 32 on 37,500 midpoint-like points. A point tied with the
// k-th at its distance may be kept in place of it.
class Planar_kd_tree
{
public:
  static constexpr std::size_t max_k = 64;

  Planar_kd_tree() = default;

  // `x[i]`, `y[i]`: the coordinates of point i
  Planar_kd_tree(const std::vector<double>& x, const std::vector<double>& y)
  {
    const std::size_t n = x.size();
    m_order.resize(n);
    std::iota(m_order.begin(), m_order.end(), std::uint32_t(0));
    m_nodes.reserve(2 * (n / leaf_size + 1));
    if (n > 0)
      build(x, y, 0, n);
    m_x.resize(n);
    m_y.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      m_x[i] = x[m_order[i]];
      m_y[i] = y[m_order[i]];
    }
  }

  std::size_t size() const { return m_order.size(); }

  // Writes the indices of the min(k, size()) points nearest to (qx, qy) into `out`, nearest
  // first, and returns how many. `k` is at most `max_k`.
  std::size_t nearest(double qx, double qy, std::size_t k, std::size_t* out) const
  {
    k = (std::min)({k, max_k, size()});
    if (k == 0)
      return 0;
    Heap heap;
    heap.k = k;
    search(0, qx, qy, heap);
    for (std::size_t i = 0; i < heap.count; ++i)
      out[i] = m_order[heap.item[i]];
    return heap.count;
  }

private:
  static constexpr std::size_t leaf_size = 8;

  struct Box
  {
    double lo_x, lo_y, hi_x, hi_y;
  };

  // An inner node holds the boxes of its two children, so that a query decides where to go
  // from the node's own cache lines; a leaf holds its range of points (in leaf order).
  struct Node
  {
    Box box[2];
    std::uint32_t child[2]; // 0 for a leaf (the root is never a child)
    std::uint32_t first, last;
  };

  // the k best so far, sorted by increasing distance (k is small: insertion is the fastest)
  struct Heap
  {
    std::size_t k;
    std::size_t count = 0;
    double worst = std::numeric_limits<double>::infinity(); // the k-th distance once full
    std::array<double, max_k> d;
    std::array<std::uint32_t, max_k> item;
    void insert(double dist, std::uint32_t i)
    {
      std::size_t p = count < k ? count++ : count - 1;
      while (p > 0 && d[p - 1] > dist) {
        d[p] = d[p - 1];
        item[p] = item[p - 1];
        --p;
      }
      d[p] = dist;
      item[p] = i;
      if (count == k)
        worst = d[count - 1];
    }
  };

  static Box bounding_box(const std::vector<double>& x, const std::vector<double>& y,
                          const std::uint32_t* first, const std::uint32_t* last)
  {
    Box b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const std::uint32_t* p = first; p != last; ++p) {
      b.lo_x = (std::min)(b.lo_x, x[*p]);
      b.hi_x = (std::max)(b.hi_x, x[*p]);
      b.lo_y = (std::min)(b.lo_y, y[*p]);
      b.hi_y = (std::max)(b.hi_y, y[*p]);
    }
    return b;
  }

  std::uint32_t build(const std::vector<double>& x, const std::vector<double>& y, std::size_t first,
                      std::size_t last)
  {
    const std::uint32_t id = static_cast<std::uint32_t>(m_nodes.size());
    m_nodes.emplace_back();
    Node node{};
    node.first = static_cast<std::uint32_t>(first);
    node.last = static_cast<std::uint32_t>(last);
    if (last - first > leaf_size) {
      // median split across the longer side of the box
      const Box box = bounding_box(x, y, m_order.data() + first, m_order.data() + last);
      const bool along_x = box.hi_x - box.lo_x >= box.hi_y - box.lo_y;
      const std::size_t mid = first + (last - first) / 2;
      std::nth_element(m_order.begin() + first, m_order.begin() + mid, m_order.begin() + last,
                       [&](std::uint32_t a, std::uint32_t b) {
                         const double va = along_x ? x[a] : y[a], vb = along_x ? x[b] : y[b];
                         return va < vb || (va == vb && a < b);
                       });
      node.box[0] = bounding_box(x, y, m_order.data() + first, m_order.data() + mid);
      node.box[1] = bounding_box(x, y, m_order.data() + mid, m_order.data() + last);
      const std::uint32_t c0 = build(x, y, first, mid);
      const std::uint32_t c1 = build(x, y, mid, last);
      node.child[0] = c0;
      node.child[1] = c1;
    }
    m_nodes[id] = node;
    return id;
  }

  static double box_distance(const Box& b, double qx, double qy)
  {
    const double dx = qx < b.lo_x ? b.lo_x - qx : (qx > b.hi_x ? qx - b.hi_x : 0.0);
    const double dy = qy < b.lo_y ? b.lo_y - qy : (qy > b.hi_y ? qy - b.hi_y : 0.0);
    return dx * dx + dy * dy;
  }

  void search(std::uint32_t id, double qx, double qy, Heap& heap) const
  {
    const Node& n = m_nodes[id];
    if (n.child[0] == 0) {
      for (std::uint32_t i = n.first; i < n.last; ++i) {
        const double dx = m_x[i] - qx, dy = m_y[i] - qy;
        const double d = dx * dx + dy * dy;
        if (d < heap.worst)
          heap.insert(d, i);
      }
      return;
    }
    const double d0 = box_distance(n.box[0], qx, qy);
    const double d1 = box_distance(n.box[1], qx, qy);
    const int near = d0 <= d1 ? 0 : 1;
    const double d_near = near == 0 ? d0 : d1, d_far = near == 0 ? d1 : d0;
    if (d_near < heap.worst)
      search(n.child[near], qx, qy, heap);
    if (d_far < heap.worst)
      search(n.child[1 - near], qx, qy, heap);
  }

  std::vector<Node> m_nodes;
  std::vector<std::uint32_t> m_order; // leaf order -> point index
  std::vector<double> m_x, m_y;       // coordinates in leaf order
};

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_PLANAR_KD_TREE_H
