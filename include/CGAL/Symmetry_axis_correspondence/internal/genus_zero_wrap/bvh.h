// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_BVH_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_BVH_H

// Part of wrap_genus_zero(): closest points on, and segments through, a set of triangles in
// double precision (`Triangle_bvh`), and the BVH of a mesh's faces (`build_bvh()`).

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// Closest points on a set of triangles, in double precision: a bounding-volume hierarchy
// (median splits along the longest side, leaves of at most four triangles) searched nearer
// child first. Much cheaper than the AABB tree's kernel predicates for the many queries of the
// flow; the traversal is fixed by the triangles alone, so that every query is deterministic.
class Triangle_bvh
{
public:
  static constexpr std::size_t none = std::size_t(-1);

  // the triangles: `coords[9 t .. 9 t + 8]` are the corners of triangle t
  void build(std::vector<double> coords)
  {
    m_coords = std::move(coords);
    const std::size_t n = m_coords.size() / 9;
    m_order.resize(n);
    std::vector<double> centre(3 * n);
    for (std::size_t t = 0; t < n; ++t) {
      m_order[t] = std::uint32_t(t);
      for (int a = 0; a < 3; ++a)
        centre[3 * t + a] = (m_coords[9 * t + a] + m_coords[9 * t + 3 + a] + m_coords[9 * t + 6 + a]) / 3.0;
    }
    m_nodes.clear();
    m_nodes.reserve(n / 2 + 2);
    if (n > 0) {
      m_nodes.emplace_back();
      build_node(0, 0, n, centre);
    }
  }

  std::size_t size() const { return m_coords.size() / 9; }

  // the same for a kernel point `p`: the triangle, and its closest point in `q`
  template <class Point>
  std::size_t closest_point(const Point& p, Point& q, std::size_t hint = none) const
  {
    const double x[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    double sq, r[3];
    const std::size_t t = closest(x, sq, r, hint);
    q = Point(r[0], r[1], r[2]);
    return t;
  }

  // the squared distance from a kernel point `p`
  template <class Point>
  double squared_distance(const Point& p, std::size_t hint = none) const
  {
    const double x[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    double sq, r[3];
    closest(x, sq, r, hint);
    return sq;
  }

  // the triangle closest to `p` (`none` when there is none), its squared distance `sq` and the
  // closest point `q`; `hint`, when given, is a triangle to start from (a near one speeds up)
  std::size_t closest(const double p[3], double& sq, double q[3], std::size_t hint = none) const
  {
    std::size_t best = none;
    sq = std::numeric_limits<double>::infinity();
    if (m_nodes.empty())
      return best;
    if (hint != none) {
      sq = point_triangle(p, &m_coords[9 * hint], q);
      best = hint;
    }
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    double r[3];
    while (top > 0) {
      const Node& nd = m_nodes[stack[--top]];
      if (box_distance(p, nd) >= sq && best != none)
        continue;
      if (nd.count > 0) {
        for (std::uint32_t k = nd.first; k < nd.first + nd.count; ++k) {
          const std::size_t t = m_order[k];
          if (t == hint)
            continue;
          const double d = point_triangle(p, &m_coords[9 * t], r);
          if (d < sq || best == none) {
            sq = d;
            best = t;
            q[0] = r[0];
            q[1] = r[1];
            q[2] = r[2];
          }
        }
        continue;
      }
      const std::uint32_t a = nd.first, b = nd.first + 1;
      const double da = box_distance(p, m_nodes[a]), db = box_distance(p, m_nodes[b]);
      // the nearer child is searched first
      if (da <= db) {
        if (db < sq || best == none) stack[top++] = b;
        if (da < sq || best == none) stack[top++] = a;
      } else {
        if (da < sq || best == none) stack[top++] = a;
        if (db < sq || best == none) stack[top++] = b;
      }
    }
    return best;
  }

  // whether the segment from `a` to `b` meets a triangle at a parameter in (t0, 1] (edges and
  // corners of a triangle count: a wall of several triangles has no cracks). `blocker`, when
  // given, is a triangle tested first (a wall hides most segments from one point) and receives
  // the triangle met.
  bool segment_hits(const double a[3], const double b[3], double t0, std::size_t* blocker = nullptr) const
  {
    if (m_nodes.empty())
      return false;
    double d[3], inv[3];
    for (int i = 0; i < 3; ++i) {
      d[i] = b[i] - a[i];
      inv[i] = d[i] != 0 ? 1.0 / d[i] : std::numeric_limits<double>::infinity();
    }
    if (blocker != nullptr && *blocker != none && segment_triangle(a, d, &m_coords[9 * *blocker], t0))
      return true;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& nd = m_nodes[stack[--top]];
      // slab test on [t0, 1], a little widened against rounding
      double lo = t0, hi = 1.0;
      bool miss = false;
      for (int i = 0; i < 3 && !miss; ++i) {
        const double e = 1e-12 * (nd.hi[i] - nd.lo[i]) + 1e-300;
        if (d[i] == 0) {
          miss = a[i] < nd.lo[i] - e || a[i] > nd.hi[i] + e;
          continue;
        }
        double ta = (nd.lo[i] - e - a[i]) * inv[i], tb = (nd.hi[i] + e - a[i]) * inv[i];
        if (ta > tb)
          std::swap(ta, tb);
        lo = (std::max)(lo, ta);
        hi = (std::min)(hi, tb);
        miss = lo > hi;
      }
      if (miss)
        continue;
      if (nd.count > 0) {
        for (std::uint32_t k = nd.first; k < nd.first + nd.count; ++k)
          if (segment_triangle(a, d, &m_coords[9 * m_order[k]], t0)) {
            if (blocker != nullptr)
              *blocker = m_order[k];
            return true;
          }
        continue;
      }
      stack[top++] = nd.first;
      stack[top++] = nd.first + 1;
    }
    return false;
  }

  static double dot(const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
  static void cross(const double* u, const double* v, double* w)
  {
    w[0] = u[1] * v[2] - u[2] * v[1];
    w[1] = u[2] * v[0] - u[0] * v[2];
    w[2] = u[0] * v[1] - u[1] * v[0];
  }

  // whether a + t d, t in (t0, 1], meets triangle t (Moeller-Trumbore, closed triangle)
  static bool segment_triangle(const double a[3], const double d[3], const double* t, double t0)
  {
    const double* p0 = t;
    const double* p1 = t + 3;
    const double* p2 = t + 6;
    double e1[3], e2[3], s[3];
    for (int i = 0; i < 3; ++i) {
      e1[i] = p1[i] - p0[i];
      e2[i] = p2[i] - p0[i];
      s[i] = a[i] - p0[i];
    }
    double pv[3], qv[3];
    cross(d, e2, pv);
    const double det = dot(e1, pv);
    double n[3];
    cross(e1, e2, n);
    // parallel to the plane (within 1e-12 of the triangle's size): no crossing counted
    if (std::abs(det) <= 1e-12 * std::sqrt(dot(n, n) * dot(d, d)))
      return false;
    const double f = 1.0 / det;
    const double u = f * dot(s, pv);
    const double tol = 1e-9;
    if (u < -tol || u > 1 + tol)
      return false;
    cross(s, e1, qv);
    const double v = f * dot(d, qv);
    if (v < -tol || u + v > 1 + tol)
      return false;
    const double tt = f * dot(e2, qv);
    return tt > t0 && tt <= 1.0;
  }

  // squared distance from p to triangle t (corners t[0..8]) and the closest point q
  // (Ericson, Real-Time Collision Detection, 5.1.5)
  static double point_triangle(const double p[3], const double* t, double q[3])
  {
    const double* a = t;
    const double* b = t + 3;
    const double* c = t + 6;
    double ab[3], ac[3], ap[3];
    for (int i = 0; i < 3; ++i) {
      ab[i] = b[i] - a[i];
      ac[i] = c[i] - a[i];
      ap[i] = p[i] - a[i];
    }
    auto at = [&](const double* o, const double* d, double s) {
      for (int i = 0; i < 3; ++i)
        q[i] = o[i] + s * d[i];
    };
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) {
      at(a, ab, 0);
    } else {
      double bp[3], cp[3];
      for (int i = 0; i < 3; ++i) {
        bp[i] = p[i] - b[i];
        cp[i] = p[i] - c[i];
      }
      const double d3 = dot(ab, bp), d4 = dot(ac, bp);
      const double d5 = dot(ab, cp), d6 = dot(ac, cp);
      const double vc = d1 * d4 - d3 * d2;
      const double vb = d5 * d2 - d1 * d6;
      const double va = d3 * d6 - d5 * d4;
      if (d3 >= 0 && d4 <= d3) {
        at(b, ab, 0);
      } else if (d6 >= 0 && d5 <= d6) {
        at(c, ab, 0);
      } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        at(a, ab, d1 / (d1 - d3));
      } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        at(a, ac, d2 / (d2 - d6));
      } else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        double bc[3];
        for (int i = 0; i < 3; ++i)
          bc[i] = c[i] - b[i];
        at(b, bc, (d4 - d3) / ((d4 - d3) + (d5 - d6)));
      } else {
        const double sum = va + vb + vc;
        if (sum > 0) {
          const double v = vb / sum, w = vc / sum;
          for (int i = 0; i < 3; ++i)
            q[i] = a[i] + ab[i] * v + ac[i] * w;
        } else { // degenerate: the nearest corner
          const double da = dot(ap, ap), db = dot(bp, bp), dc = dot(cp, cp);
          at(da <= db && da <= dc ? a : (db <= dc ? b : c), ab, 0);
        }
      }
    }
    double s = 0;
    for (int i = 0; i < 3; ++i)
      s += (p[i] - q[i]) * (p[i] - q[i]);
    return s;
  }

private:
  struct Node
  {
    double lo[3], hi[3];
    std::uint32_t first; // leaf: first triangle in m_order; inner: left child (right is next)
    std::uint32_t count; // leaf: number of triangles; inner: 0
  };
  std::vector<Node> m_nodes;
  std::vector<std::uint32_t> m_order;
  std::vector<double> m_coords;

  static double box_distance(const double p[3], const Node& nd)
  {
    double s = 0;
    for (int i = 0; i < 3; ++i) {
      const double e = p[i] < nd.lo[i] ? nd.lo[i] - p[i] : (p[i] > nd.hi[i] ? p[i] - nd.hi[i] : 0.0);
      s += e * e;
    }
    return s;
  }

  // fills node `slot` over m_order[begin, end)
  void build_node(std::uint32_t slot, std::size_t begin, std::size_t end, const std::vector<double>& centre)
  {
    Node nd;
    double clo[3], chi[3];
    for (int i = 0; i < 3; ++i) {
      nd.lo[i] = clo[i] = std::numeric_limits<double>::infinity();
      nd.hi[i] = chi[i] = -std::numeric_limits<double>::infinity();
    }
    for (std::size_t k = begin; k < end; ++k) {
      const std::size_t t = m_order[k];
      for (int v = 0; v < 3; ++v)
        for (int i = 0; i < 3; ++i) {
          nd.lo[i] = (std::min)(nd.lo[i], m_coords[9 * t + 3 * v + i]);
          nd.hi[i] = (std::max)(nd.hi[i], m_coords[9 * t + 3 * v + i]);
        }
      for (int i = 0; i < 3; ++i) {
        clo[i] = (std::min)(clo[i], centre[3 * t + i]);
        chi[i] = (std::max)(chi[i], centre[3 * t + i]);
      }
    }
    if (end - begin <= 4) {
      nd.first = std::uint32_t(begin);
      nd.count = std::uint32_t(end - begin);
      m_nodes[slot] = nd;
      return;
    }
    int axis = 0;
    for (int i = 1; i < 3; ++i)
      if (chi[i] - clo[i] > chi[axis] - clo[axis])
        axis = i;
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(m_order.begin() + std::ptrdiff_t(begin), m_order.begin() + std::ptrdiff_t(mid),
                     m_order.begin() + std::ptrdiff_t(end), [&](std::uint32_t x, std::uint32_t y) {
                       const double cx = centre[3 * x + axis], cy = centre[3 * y + axis];
                       return cx < cy || (cx == cy && x < y);
                     });
    const std::uint32_t left = std::uint32_t(m_nodes.size()); // the children are consecutive
    m_nodes.emplace_back();
    m_nodes.emplace_back();
    nd.first = left;
    nd.count = 0;
    m_nodes[slot] = nd;
    build_node(left, begin, mid, centre);
    build_node(left + 1, mid, end, centre);
  }
};

// The triangles of the faces `fs` of `m`, in that order, in a `Triangle_bvh`.
template <class Mesh>
void build_bvh(const Mesh& m, const std::vector<typename Mesh::Face_index>& fs, Triangle_bvh& bvh)
{
  std::vector<double> coords(9 * fs.size());
  for (std::size_t t = 0; t < fs.size(); ++t) {
    std::size_t k = 9 * t;
    for (auto v : vertices_around_face(m.halfedge(fs[t]), m)) {
      const auto& p = m.point(v);
      coords[k++] = CGAL::to_double(p.x());
      coords[k++] = CGAL::to_double(p.y());
      coords[k++] = CGAL::to_double(p.z());
    }
  }
  bvh.build(std::move(coords));
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_BVH_H
