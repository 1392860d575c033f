// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_H

// Internals of wrap_genus_zero(): topology-preserving voxel carving (the shrink-wrap), its
// mesher, the closest-point flow, the alpha-wrap candidate and the fit measure.

#include <CGAL/Symmetry_axis_correspondence/Mesh_classification.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>
#include <CGAL/box_intersection_d.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <queue>
#include <utility>
#include <vector>
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
#include <iostream>
#endif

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

template <class K>
struct Wrap_input
{
  using Point = typename K::Point_3;
  using Triangle = typename K::Triangle_3;

  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<Triangle> triangles;
  std::vector<std::size_t> triangle_face; // the face of each triangle
  Triangle_bvh tree;                       // of the triangles, in their order
  CGAL::Bbox_3 bbox;
  double diagonal = 0;
  double area = 0;

  void build()
  {
    triangles.clear();
    triangle_face.clear();
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const auto& f = faces[i];
      Triangle t(points[f[0]], points[f[1]], points[f[2]]);
      if (!t.is_degenerate()) {
        triangles.push_back(t);
        triangle_face.push_back(i);
      }
    }
    std::vector<double> coords;
    coords.reserve(9 * triangles.size());
    for (const Triangle& t : triangles)
      for (int v = 0; v < 3; ++v) {
        coords.push_back(CGAL::to_double(t[v].x()));
        coords.push_back(CGAL::to_double(t[v].y()));
        coords.push_back(CGAL::to_double(t[v].z()));
      }
    tree.build(std::move(coords));
    bbox = CGAL::Bbox_3();
    for (const Point& p : points)
      bbox += p.bbox();
    diagonal = std::sqrt(CGAL::square(bbox.xmax() - bbox.xmin()) +
                         CGAL::square(bbox.ymax() - bbox.ymin()) +
                         CGAL::square(bbox.zmax() - bbox.zmin()));
    area = 0;
    for (const Triangle& t : triangles)
      area += std::sqrt(CGAL::to_double(t.squared_area()));
  }
};

// Deterministic samples of the input surface: every vertex used by a face, every triangle
// centroid, and low-discrepancy points in each triangle in proportion to its area (about `n`).
template <class K>
struct Surface_samples
{
  std::vector<typename K::Point_3> points; // the vertices first, then triangle by triangle
  std::size_t number_of_vertex_samples = 0;
  std::vector<std::size_t> vertex_sample; // sample of each input point (if used by a face)
  std::vector<std::size_t> triangle;      // triangle of each sample after the vertices
};

template <class K>
Surface_samples<K> surface_samples(const Wrap_input<K>& in, std::size_t n)
{
  using Point = typename K::Point_3;
  Surface_samples<K> out;
  std::vector<Point>& s = out.points;
  std::vector<char> used(in.points.size(), 0);
  for (const auto& f : in.faces)
    for (std::size_t i : f)
      used[i] = 1;
  out.vertex_sample.assign(in.points.size(), std::size_t(-1));
  for (std::size_t i = 0; i < in.points.size(); ++i)
    if (used[i]) {
      out.vertex_sample[i] = s.size();
      s.push_back(in.points[i]);
    }
  out.number_of_vertex_samples = s.size();
  const double density = in.area > 0 ? double(n) / in.area : 0.0;
  for (std::size_t ti = 0; ti < in.triangles.size(); ++ti) {
    const auto& t = in.triangles[ti];
    s.push_back(CGAL::centroid(t[0], t[1], t[2]));
    out.triangle.push_back(ti);
    const double a = std::sqrt(CGAL::to_double(t.squared_area()));
    const std::size_t m = std::size_t(a * density);
    for (std::size_t i = 1; i <= m; ++i) {
      // R2 sequence, folded into the triangle
      double u = std::fmod(0.5 + double(i) * 0.7548776662466927, 1.0);
      double v = std::fmod(0.5 + double(i) * 0.5698402909980532, 1.0);
      if (u + v > 1) {
        u = 1 - u;
        v = 1 - v;
      }
      const double w = 1 - u - v;
      s.push_back(Point(w * t[0].x() + u * t[1].x() + v * t[2].x(),
                        w * t[0].y() + u * t[1].y() + v * t[2].y(),
                        w * t[0].z() + u * t[1].z() + v * t[2].z()));
      out.triangle.push_back(ti);
    }
  }
  return out;
}

// One-sided Hausdorff distances from the samples to the surface `wrap`: over all of them
// (first) and over those flagged in `visible` (second). The same maxima as the distances of
// every sample, found with fewer queries: the distance is 1-Lipschitz, so a sample within
// `|s - v|` of a vertex `v` of its triangle is no farther from `wrap` than `d(v) + |s - v|`;
// after the vertices, only the samples whose bound exceeds the maximum so far (less a margin
// far above rounding errors) are measured. The thresholds are fixed before the samples are
// measured in parallel: the result does not depend on the thread count.
template <class K, class Mesh>
std::pair<double, double> sample_fit(const Wrap_input<K>& in, const Surface_samples<K>& samples,
                                     const std::vector<char>& visible, const Mesh& wrap)
{
  Triangle_bvh tree;
  build_bvh(wrap, std::vector<typename Mesh::Face_index>(faces(wrap).first, faces(wrap).second), tree);
  const std::vector<typename K::Point_3>& s = samples.points;
  const std::size_t nv = samples.number_of_vertex_samples;
  std::vector<double> d(s.size(), 0.0);
  tbb::parallel_for(std::size_t(0), nv, [&](std::size_t i) {
    d[i] = std::sqrt(tree.squared_distance(s[i]));
  });
  double all = 0, vis = 0;
  for (std::size_t i = 0; i < nv; ++i) {
    all = (std::max)(all, d[i]);
    if (visible[i])
      vis = (std::max)(vis, d[i]);
  }
  const double margin = 1e-9 * in.diagonal;
  std::vector<std::size_t> todo;
  for (std::size_t i = nv; i < s.size(); ++i) {
    const auto& f = in.faces[in.triangle_face[samples.triangle[i - nv]]];
    double bound = -1;
    for (std::size_t k : f) {
      const double b = d[samples.vertex_sample[k]] +
                       std::sqrt(CGAL::to_double(CGAL::squared_distance(s[i], in.points[k])));
      if (bound < 0 || b < bound)
        bound = b;
    }
    if (bound > all - margin || (visible[i] && bound > vis - margin))
      todo.push_back(i);
  }
  tbb::parallel_for(std::size_t(0), todo.size(), [&](std::size_t j) {
    d[todo[j]] = std::sqrt(tree.squared_distance(s[todo[j]]));
  });
  for (std::size_t i : todo) {
    all = (std::max)(all, d[i]);
    if (visible[i])
      vis = (std::max)(vis, d[i]);
  }
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
  std::cerr << "fit: " << nv << " vertex samples, " << todo.size() << " of " << s.size() - nv
            << " others measured\n";
#endif
  return {all, vis};
}

// ---------------------------------------------------------------------------------------------
// Topology-preserving carving of a voxel grid, from a solid box inward, farthest voxels first,
// keeping every voxel within `d0` of the input. Removing only simple voxels keeps the solid a
// topological ball; keeping it well-composed (no two voxels of one colour touching only along
// an edge or at a corner) makes its boundary a closed 2-manifold.
class Voxel_carving
{
public:
  int n[3] = {0, 0, 0};
  std::vector<unsigned char> state; // 0 background, 1 solid, 2 solid kept (near the input)

  std::size_t index(int i, int j, int k) const
  {
    return (std::size_t(k) * std::size_t(n[1]) + std::size_t(j)) * std::size_t(n[0]) + std::size_t(i);
  }
  bool solid(int i, int j, int k) const
  {
    if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2])
      return false;
    return state[index(i, j, k)] != 0;
  }

  // neighbourhood of (i,j,k) as a 3x3x3 cube of 0/1, with the centre removed
  void cube(int i, int j, int k, bool c[27]) const
  {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          c[(dz + 1) * 9 + (dy + 1) * 3 + (dx + 1)] = solid(i + dx, j + dy, k + dz);
    c[13] = false;
  }

  static bool is_simple(const bool c[27])
  {
    // object: one 26-component among the 26 neighbours
    int label[27];
    std::fill(label, label + 27, -1);
    int comps = 0;
    int stack[27];
    for (int s = 0; s < 27; ++s) {
      if (s == 13 || !c[s] || label[s] >= 0)
        continue;
      if (++comps > 1)
        return false;
      int top = 0;
      stack[top++] = s;
      label[s] = comps;
      while (top > 0) {
        const int u = stack[--top];
        const int ux = u % 3, uy = (u / 3) % 3, uz = u / 9;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int x = ux + dx, y = uy + dy, z = uz + dz;
              if (x < 0 || y < 0 || z < 0 || x > 2 || y > 2 || z > 2)
                continue;
              const int w = z * 9 + y * 3 + x;
              if (w != 13 && c[w] && label[w] < 0) {
                label[w] = comps;
                stack[top++] = w;
              }
            }
      }
    }
    if (comps != 1)
      return false;
    // background: one 6-component, within the 18-neighbourhood, touching a face neighbour
    auto in18 = [](int w) {
      const int x = w % 3, y = (w / 3) % 3, z = w / 9;
      return w != 13 && (x == 1 || y == 1 || z == 1);
    };
    std::fill(label, label + 27, -1);
    const int faces6[6] = {4, 10, 12, 14, 16, 22};
    int bcomps = 0;
    for (int s : faces6) {
      if (c[s] || label[s] >= 0)
        continue;
      if (++bcomps > 1)
        return false;
      int top = 0;
      stack[top++] = s;
      label[s] = bcomps;
      while (top > 0) {
        const int u = stack[--top];
        const int ux = u % 3, uy = (u / 3) % 3, uz = u / 9;
        const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (const auto& e : d) {
          const int x = ux + e[0], y = uy + e[1], z = uz + e[2];
          if (x < 0 || y < 0 || z < 0 || x > 2 || y > 2 || z > 2)
            continue;
          const int w = z * 9 + y * 3 + x;
          if (in18(w) && !c[w] && label[w] < 0) {
            label[w] = bcomps;
            stack[top++] = w;
          }
        }
      }
    }
    return bcomps == 1;
  }

  // whether the solid stays well-composed when (i,j,k) becomes background
  bool stays_well_composed(int i, int j, int k) const
  {
    for (int oz = -1; oz <= 0; ++oz)
      for (int oy = -1; oy <= 0; ++oy)
        for (int ox = -1; ox <= 0; ++ox) {
          bool b[2][2][2];
          int count = 0;
          for (int z = 0; z < 2; ++z)
            for (int y = 0; y < 2; ++y)
              for (int x = 0; x < 2; ++x) {
                const int a = i + ox + x, bb = j + oy + y, cc = k + oz + z;
                b[x][y][z] = (a == i && bb == j && cc == k) ? false : solid(a, bb, cc);
                count += b[x][y][z];
              }
          // edge configurations: the four voxels around an edge, diagonal pattern
          for (int s = 0; s < 2; ++s) {
            const bool q[3][4] = {{b[s][0][0], b[s][1][0], b[s][0][1], b[s][1][1]},
                                  {b[0][s][0], b[1][s][0], b[0][s][1], b[1][s][1]},
                                  {b[0][0][s], b[1][0][s], b[0][1][s], b[1][1][s]}};
            for (const auto& e : q)
              if (e[0] == e[3] && e[1] == e[2] && e[0] != e[1])
                return false;
          }
          // corner configurations: two voxels of one colour on a main diagonal, six of the other
          if (count == 2 || count == 6) {
            const bool colour = (count == 2);
            const int diag[4][2][3] = {{{0, 0, 0}, {1, 1, 1}}, {{1, 0, 0}, {0, 1, 1}},
                                       {{0, 1, 0}, {1, 0, 1}}, {{0, 0, 1}, {1, 1, 0}}};
            for (const auto& dd : diag)
              if (b[dd[0][0]][dd[0][1]][dd[0][2]] == colour && b[dd[1][0]][dd[1][1]][dd[1][2]] == colour)
                return false;
          }
        }
    return true;
  }

  // carves; `distance[v]` is the distance of voxel v's centre to the input
  void carve(const std::vector<float>& distance, float d0)
  {
    const std::size_t total = state.size();
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const bool border = i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1;
          const std::size_t v = index(i, j, k);
          state[v] = border ? 0 : (distance[v] < d0 ? 2 : 1);
        }
    // max-heap on (distance, index): deterministic
    using Entry = std::pair<float, std::uint64_t>;
    std::priority_queue<Entry> heap;
    std::vector<char> queued(total, 0);
    auto push = [&](std::size_t v) {
      if (!queued[v]) {
        queued[v] = 1;
        heap.push(Entry(distance[v], std::uint64_t(v)));
      }
    };
    auto coords = [&](std::size_t v, int& i, int& j, int& k) {
      i = int(v % std::size_t(n[0]));
      j = int((v / std::size_t(n[0])) % std::size_t(n[1]));
      k = int(v / (std::size_t(n[0]) * std::size_t(n[1])));
    };
    for (std::size_t v = 0; v < total; ++v) {
      if (state[v] != 1)
        continue;
      int i, j, k;
      coords(v, i, j, k);
      if (!solid(i + 1, j, k) || !solid(i - 1, j, k) || !solid(i, j + 1, k) ||
          !solid(i, j - 1, k) || !solid(i, j, k + 1) || !solid(i, j, k - 1))
        push(v);
    }
    bool c[27];
    while (!heap.empty()) {
      const std::size_t v = std::size_t(heap.top().second);
      heap.pop();
      queued[v] = 0;
      if (state[v] != 1)
        continue;
      int i, j, k;
      coords(v, i, j, k);
      cube(i, j, k, c);
      // must touch the background through a face, be simple, and keep the solid well-composed
      if (c[4] && c[10] && c[12] && c[14] && c[16] && c[22])
        continue;
      if (!is_simple(c) || !stays_well_composed(i, j, k))
        continue;
      state[v] = 0;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int a = i + dx, b = j + dy, cc = k + dz;
            if (a < 0 || b < 0 || cc < 0 || a >= n[0] || b >= n[1] || cc >= n[2])
              continue;
            const std::size_t w = index(a, b, cc);
            if (state[w] == 1)
              push(w);
          }
    }
  }
};

// Uniform Laplacian smoothing with a per-vertex weight, `iterations` times.
template <class Mesh>
void laplacian_smooth(Mesh& m, int iterations, double weight)
{
  using Point = typename Mesh::Point;
  std::vector<Point> next(m.number_of_vertices());
  for (int it = 0; it < iterations; ++it) {
    for (auto v : m.vertices()) {
      double s[3] = {0, 0, 0};
      int deg = 0;
      for (auto w : vertices_around_target(m.halfedge(v), m)) {
        const Point& p = m.point(w);
        s[0] += CGAL::to_double(p.x());
        s[1] += CGAL::to_double(p.y());
        s[2] += CGAL::to_double(p.z());
        ++deg;
      }
      const Point& p = m.point(v);
      if (deg == 0) {
        next[v.idx()] = p;
        continue;
      }
      next[v.idx()] = Point((1 - weight) * CGAL::to_double(p.x()) + weight * s[0] / deg,
                            (1 - weight) * CGAL::to_double(p.y()) + weight * s[1] / deg,
                            (1 - weight) * CGAL::to_double(p.z()) + weight * s[2] / deg);
    }
    for (auto v : m.vertices())
      m.point(v) = next[v.idx()];
  }
}

// Taubin's non-shrinking smoothing: `pairs` pairs of steps of weights 0.5 and -0.53.
template <class Mesh>
void taubin_smooth(Mesh& m, int pairs)
{
  for (int i = 0; i < pairs; ++i) {
    laplacian_smooth(m, 1, 0.5);
    laplacian_smooth(m, 1, -0.53);
  }
}

template <class Mesh>
void compact(Mesh& m)
{
  Mesh c;
  CGAL::copy_face_graph(m, c);
  m = std::move(c);
}

template <class Mesh>
bool valid_genus_zero(const Mesh& m)
{
  return classify_mesh(m).is_closed_genus_zero_manifold();
}

// The pairs of faces of `m` that intersect (as `self_intersections()` reports them), when only
// the vertices flagged in `moved` have moved since a check that found no pair, or only pairs
// whose faces all have a flagged vertex. A pair of faces none of which has a flagged vertex was
// then clear and has not changed; so only the faces around the flagged vertices, with the
// faces their boxes meet, are checked: the same pairs as a check of the whole mesh.
template <class Mesh, class OutputIterator>
OutputIterator self_intersections_around(const Mesh& m, const std::vector<char>& moved,
                                         OutputIterator out)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Face = typename Mesh::Face_index;
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, Face>;
  std::vector<Box> changed, all;
  all.reserve(m.number_of_faces());
  std::vector<char> in_range(m.number_of_faces() + m.number_of_removed_faces(), 0);
  for (Face f : m.faces()) {
    CGAL::Bbox_3 b;
    bool c = false;
    for (auto v : vertices_around_face(m.halfedge(f), m)) {
      b += m.point(v).bbox();
      c = c || moved[v.idx()] != 0;
    }
    all.emplace_back(b, f);
    if (c) {
      changed.emplace_back(b, f);
      in_range[f.idx()] = 1;
    }
  }
  if (changed.empty())
    return out;
  if (2 * changed.size() > all.size()) // most faces: a check of all is cheaper
    return PMP::self_intersections<CGAL::Sequential_tag>(faces(m), m, out);
  CGAL::box_intersection_d(
    changed.begin(), changed.end(), all.begin(), all.end(),
    [&](const Box& a, const Box& b) { in_range[a.info().idx()] = in_range[b.info().idx()] = 1; },
    CGAL::Box_intersection_d::Box_traits_d<Box>(), std::ptrdiff_t(2000));
  std::vector<Face> range;
  for (Face f : m.faces())
    if (in_range[f.idx()])
      range.push_back(f);
  return PMP::self_intersections<CGAL::Sequential_tag>(range, m, out);
}

// Remeshes `m` isotropically to about `target` vertices, unless that breaks it (topology or
// self-intersections): then `m` is left as it was.
template <class Mesh>
void remesh_to(Mesh& m, std::size_t target, unsigned int iterations)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const double area = CGAL::to_double(PMP::area(m));
  const double length = 1.08 * std::sqrt(2.0 * area / (std::sqrt(3.0) * double(target)));
  // thin parts (a membrane one voxel thick) may not survive long edges: then shorter ones
  for (double factor : {1.0, 0.7, 0.5}) {
    Mesh trial = m;
    // no projection onto the previous surface: across a thin part the closest point may be on
    // the other side; the closest-point flow puts the vertices back on the input afterwards
    PMP::isotropic_remeshing(faces(trial), factor * length, trial,
                             CGAL::parameters::number_of_iterations(iterations).do_project(false));
    compact(trial);
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    std::cerr << "wrap remeshing x" << factor << ": " << num_vertices(trial) << " vertices, valid "
              << valid_genus_zero(trial) << ", self-intersecting "
              << PMP::does_self_intersect(trial) << "\n";
#endif
    if (!valid_genus_zero(trial))
      continue;
    // where thin parts crossed, smooth the faces involved and their neighbourhood apart
    std::vector<char> mark;
    for (int attempt = 0; attempt < 4; ++attempt) {
      std::vector<std::pair<typename Mesh::Face_index, typename Mesh::Face_index>> pairs;
      if (attempt == 0)
        PMP::self_intersections<CGAL::Sequential_tag>(faces(trial), trial, std::back_inserter(pairs));
      else // only the smoothed vertices moved
        self_intersections_around(trial, mark, std::back_inserter(pairs));
      if (pairs.empty()) {
        m = std::move(trial);
        return;
      }
      mark.assign(trial.number_of_vertices(), 0);
      for (const auto& fp : pairs)
        for (auto f : {fp.first, fp.second})
          for (auto v : vertices_around_face(trial.halfedge(f), trial))
            mark[v.idx()] = 1;
      for (int ring = 0; ring < 2; ++ring) {
        std::vector<char> grown = mark;
        for (auto v : trial.vertices())
          if (mark[v.idx()])
            for (auto w : vertices_around_target(trial.halfedge(v), trial))
              grown[w.idx()] = 1;
        mark.swap(grown);
      }
      for (int it = 0; it < 3; ++it) {
        std::vector<typename Mesh::Point> next(trial.points().begin(), trial.points().end());
        for (auto v : trial.vertices()) {
          if (!mark[v.idx()])
            continue;
          double c[3] = {0, 0, 0};
          int deg = 0;
          for (auto w : vertices_around_target(trial.halfedge(v), trial)) {
            const auto& q = trial.point(w);
            c[0] += CGAL::to_double(q.x());
            c[1] += CGAL::to_double(q.y());
            c[2] += CGAL::to_double(q.z());
            ++deg;
          }
          const auto& p = trial.point(v);
          next[v.idx()] = typename Mesh::Point(0.5 * CGAL::to_double(p.x()) + 0.5 * c[0] / deg,
                                               0.5 * CGAL::to_double(p.y()) + 0.5 * c[1] / deg,
                                               0.5 * CGAL::to_double(p.z()) + 0.5 * c[2] / deg);
        }
        for (auto v : trial.vertices())
          trial.point(v) = next[v.idx()];
      }
    }
  }
}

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

// The shrink-wrap: voxel carving at `resolution` cells along the longest side of the bounding
// box, boundary extraction, smoothing, remeshing, closest-point flow.
// Which voxels the outside reaches through voxels clear of the input (distance >= d0),
// whatever the topology: samples of the input with no such voxel near them are sealed inside it
// (or behind gaps narrower than a voxel), where no wrap of the outside can go.
struct Reachability
{
  double origin[3] = {0, 0, 0};
  double h = 0;
  int n[3] = {0, 0, 0};
  std::vector<char> reached;

  void flood(const std::vector<float>& distance, float d0)
  {
    const std::size_t total = reached.size();
    std::vector<std::size_t> stack;
    auto idx = [&](int i, int j, int k) {
      return (std::size_t(k) * std::size_t(n[1]) + std::size_t(j)) * std::size_t(n[0]) + std::size_t(i);
    };
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          if (i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1) {
            const std::size_t v = idx(i, j, k);
            if (distance[v] >= d0 && !reached[v]) {
              reached[v] = 1;
              stack.push_back(v);
            }
          }
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      const int i = int(v % std::size_t(n[0])), j = int((v / std::size_t(n[0])) % std::size_t(n[1])),
                k = int(v / (std::size_t(n[0]) * std::size_t(n[1])));
      const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      for (const auto& e : d) {
        const int a = i + e[0], b = j + e[1], c = k + e[2];
        if (a < 0 || b < 0 || c < 0 || a >= n[0] || b >= n[1] || c >= n[2])
          continue;
        const std::size_t w = idx(a, b, c);
        if (w < total && !reached[w] && distance[w] >= d0) {
          reached[w] = 1;
          stack.push_back(w);
        }
      }
    }
  }

  // whether a reached voxel lies within two voxels of p
  template <class Point>
  bool near_outside(const Point& p) const
  {
    const double x[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = int(std::floor((x[a] - origin[a]) / h));
    for (int dk = -2; dk <= 2; ++dk)
      for (int dj = -2; dj <= 2; ++dj)
        for (int di = -2; di <= 2; ++di) {
          const int i = c[0] + di, j = c[1] + dj, k = c[2] + dk;
          if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2])
            return true; // outside the grid is outside
          if (reached[(std::size_t(k) * std::size_t(n[1]) + std::size_t(j)) * std::size_t(n[0]) + std::size_t(i)])
            return true;
        }
    return false;
  }

  // whether a reached voxel within two voxels of p, a point of the input `tree`, is in sight of
  // p: no triangle of the input between them. Without the sight line a sample just inside a
  // closed part (toilet_0001: the bowl's walls poking into the tank, a voxel above its floor)
  // would count as reached from across that zero-thickness floor.
  template <class Point>
  bool sees_outside(const Point& p, const Triangle_bvh& tree) const
  {
    const double x[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = int(std::floor((x[a] - origin[a]) / h));
    std::vector<std::pair<double, std::array<double, 3>>> seen; // reached centres, nearest first
    for (int dk = -2; dk <= 2; ++dk)
      for (int dj = -2; dj <= 2; ++dj)
        for (int di = -2; di <= 2; ++di) {
          const int i = c[0] + di, j = c[1] + dj, k = c[2] + dk;
          if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2])
            return true; // outside the grid is outside
          if (!reached[(std::size_t(k) * std::size_t(n[1]) + std::size_t(j)) * std::size_t(n[0]) + std::size_t(i)])
            continue;
          const std::array<double, 3> q{{origin[0] + (i + 0.5) * h, origin[1] + (j + 0.5) * h,
                                         origin[2] + (k + 0.5) * h}};
          seen.emplace_back((q[0] - x[0]) * (q[0] - x[0]) + (q[1] - x[1]) * (q[1] - x[1]) +
                              (q[2] - x[2]) * (q[2] - x[2]), q);
        }
    std::sort(seen.begin(), seen.end());
    // p lies on the input: crossings within a quarter voxel of p (its own triangles, layers of
    // a soup doubled within that distance, which the fit does not resolve) do not hide it
    std::size_t blocker = Triangle_bvh::none;
    for (const auto& s : seen)
      if (!tree.segment_hits(x, s.second.data(), 0.25 * h / std::sqrt(s.first), &blocker))
        return true;
    return false;
  }
};

template <class K, class Mesh>
bool shrink_wrap(const Wrap_input<K>& in, int resolution, std::size_t target, Mesh& out,
                 std::vector<std::pair<std::string, double>>& timings,
                 Reachability* reach = nullptr, bool only_reachability = false)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Point = typename K::Point_3;
  CGAL::Real_timer timer;
  timer.start();
  const double side[3] = {in.bbox.xmax() - in.bbox.xmin(), in.bbox.ymax() - in.bbox.ymin(),
                          in.bbox.zmax() - in.bbox.zmin()};
  const double longest = (std::max)({side[0], side[1], side[2]});
  if (!(longest > 0))
    return false;
  const double h = longest / double(resolution);
  const int pad = 3;
  Voxel_carving vc;
  // the grid is centred on the bounding box, so that a mirror-symmetric input gets a
  // mirror-symmetric grid
  const double lo[3] = {in.bbox.xmin(), in.bbox.ymin(), in.bbox.zmin()};
  double origin[3];
  for (int a = 0; a < 3; ++a) {
    vc.n[a] = int(std::ceil(side[a] / h)) + 2 * pad;
    origin[a] = lo[a] + 0.5 * side[a] - 0.5 * vc.n[a] * h;
  }
  const std::size_t total = std::size_t(vc.n[0]) * std::size_t(vc.n[1]) * std::size_t(vc.n[2]);
  vc.state.assign(total, 1);
  std::vector<float> distance(total);
  // blocks of 4^3 voxels: far from the input, the distance to the block's closest input point
  // stands for the distance (it only orders the carving there); near it, exact distances
  const int B = 4;
  const int nb[3] = {(vc.n[0] + B - 1) / B, (vc.n[1] + B - 1) / B, (vc.n[2] + B - 1) / B};
  const double d0 = 0.87 * h;
  tbb::parallel_for(0, nb[0] * nb[1] * nb[2], [&](int b) {
    const int bi = b % nb[0], bj = (b / nb[0]) % nb[1], bk = b / (nb[0] * nb[1]);
    const Point cb(origin[0] + (bi + 0.5) * B * h, origin[1] + (bj + 0.5) * B * h,
                   origin[2] + (bk + 0.5) * B * h);
    Point qb;
    const std::size_t tb = in.tree.closest_point(cb, qb);
    const double db = std::sqrt(CGAL::to_double(CGAL::squared_distance(cb, qb)));
    const bool far = db > 0.5 * std::sqrt(3.0) * B * h + 2.0 * d0;
    std::size_t hint = tb; // the triangle closest to the voxel before
    for (int k = bk * B; k < (std::min)(vc.n[2], (bk + 1) * B); ++k)
      for (int j = bj * B; j < (std::min)(vc.n[1], (bj + 1) * B); ++j)
        for (int i = bi * B; i < (std::min)(vc.n[0], (bi + 1) * B); ++i) {
          const Point c(origin[0] + (i + 0.5) * h, origin[1] + (j + 0.5) * h, origin[2] + (k + 0.5) * h);
          double sq;
          if (far)
            sq = CGAL::to_double(CGAL::squared_distance(c, qb));
          else {
            const double x[3] = {CGAL::to_double(c.x()), CGAL::to_double(c.y()), CGAL::to_double(c.z())};
            double r[3];
            hint = in.tree.closest(x, sq, r, hint);
          }
          distance[vc.index(i, j, k)] = float(std::sqrt(sq));
        }
  });
  if (reach != nullptr) {
    for (int a = 0; a < 3; ++a) {
      reach->origin[a] = origin[a];
      reach->n[a] = vc.n[a];
    }
    reach->h = h;
    reach->reached.assign(total, 0);
    reach->flood(distance, float(d0));
    if (only_reachability)
      return false;
  }
  timings.emplace_back("shrink-wrap: distance field", timer.time());
  timer.reset();
  // voxels whose centre is within half a diagonal touch the input: they stay
  vc.carve(distance, float(d0));
  timings.emplace_back("shrink-wrap: carving", timer.time());
  timer.reset();

  // boundary quads of the solid, outward, two triangles each
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> tris;
  std::vector<std::int64_t> corner(std::size_t(vc.n[0] + 1) * std::size_t(vc.n[1] + 1) * std::size_t(vc.n[2] + 1), -1);
  auto corner_id = [&](int i, int j, int k) {
    const std::size_t c = (std::size_t(k) * std::size_t(vc.n[1] + 1) + std::size_t(j)) * std::size_t(vc.n[0] + 1) + std::size_t(i);
    if (corner[c] < 0) {
      corner[c] = std::int64_t(points.size());
      points.push_back(Point(origin[0] + i * h, origin[1] + j * h, origin[2] + k * h));
    }
    return std::size_t(corner[c]);
  };
  for (int k = 0; k < vc.n[2]; ++k)
    for (int j = 0; j < vc.n[1]; ++j)
      for (int i = 0; i < vc.n[0]; ++i) {
        if (!vc.solid(i, j, k))
          continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int dir = -1; dir <= 1; dir += 2) {
            int q[3] = {i, j, k};
            q[axis] += dir;
            if (vc.solid(q[0], q[1], q[2]))
              continue;
            // the face of the voxel at coordinate (dir > 0 ? +1 : 0) along `axis`
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            int base[3] = {i, j, k};
            if (dir > 0)
              base[axis] += 1;
            std::array<std::size_t, 4> c;
            const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
            for (int m = 0; m < 4; ++m) {
              int p[3] = {base[0], base[1], base[2]};
              p[u] += du[m];
              p[w] += dw[m];
              c[m] = corner_id(p[0], p[1], p[2]);
            }
            // (u, w, axis) is right-handed: counter-clockwise seen from +axis
            if (dir > 0) {
              tris.push_back({c[0], c[1], c[2]});
              tris.push_back({c[0], c[2], c[3]});
            } else {
              tris.push_back({c[0], c[2], c[1]});
              tris.push_back({c[0], c[3], c[2]});
            }
          }
      }
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, tris, m);
  timings.emplace_back("shrink-wrap: boundary", timer.time());
  timer.reset();
  if (!valid_genus_zero(m))
    return false;
  // smooth the staircase, then remesh to the target size and let it settle on the input
  taubin_smooth(m, 4);
  if (PMP::does_self_intersect<CGAL::Sequential_tag>(m))
    return false;
  remesh_to(m, target, 2);
  timings.emplace_back("shrink-wrap: smooth and remesh", timer.time());
  timer.reset();
  closest_point_flow(m, in, 4.0 * h, 10);
  timings.emplace_back("shrink-wrap: flow", timer.time());
  timer.reset();
  out = std::move(m);
  return true;
}

// CGAL's alpha wrap at alpha = diagonal / d for d = 80, 40, 20, 10, 5: the first of genus zero.
template <class K, class Mesh>
bool alpha_wrap_genus_zero(const Wrap_input<K>& in, Mesh& out, double& alpha)
{
  // coarse to fine: finer wraps cost more and open more handles; keep the finest of genus
  // zero before the first that is not
  bool found = false;
  for (double d : {5.0, 10.0, 20.0, 40.0}) {
    Mesh w;
    const double a = in.diagonal / d;
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    CGAL::Real_timer at;
    at.start();
#endif
    CGAL::alpha_wrap_3(in.points, in.faces, a, a / 30.0, w);
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    std::cerr << "alpha wrap 1/" << d << ": " << num_vertices(w) << " vertices, genus zero "
              << valid_genus_zero(w) << ", " << at.time() << " s\n";
#endif
    if (valid_genus_zero(w)) {
      out = std::move(w);
      alpha = a;
      found = true;
    } else if (d > 5.0)
      break;
  }
  return found;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_H
