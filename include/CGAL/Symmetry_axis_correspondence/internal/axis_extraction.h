// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_EXTRACTION_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_EXTRACTION_H

// The axis curve of a reflective self-map r with f(v) = d(v, r(v)), for any map (extrinsic or
// intrinsic): the two halves that r swaps are grown from a far point a and its image r(a) by a
// watershed that floods from high to low f, so that the halves meet along the valley of f. The
// half of a, made a topological disc (its largest face component, with the holes of its
// complement filled and its pinch vertices resolved), is bounded by one closed simple loop of
// mesh edges: the axis, with a smooth polyline through it pulled back onto the surface.

#include <CGAL/Symmetry_axis_correspondence/Mesh_classification.h>
#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

template <class TriangleMesh>
class Axis_loop_extractor
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

public:
  explicit Axis_loop_extractor(const TriangleMesh& tm) : m_tm(tm)
  {
    for (vertex_descriptor v : vertices(tm))
      m_vertex.push_back(v);
    for (face_descriptor f : faces(tm))
      m_face.push_back(f);
    m_vid = CGAL::get_initialized_vertex_index_map(tm);
    m_fid = CGAL::get_initialized_face_index_map(tm);
  }

  // Labels every vertex 0 (side of `a`) or 1 (side of `b`) by watershed flooding from high f.
  // f is quantised to 1e-9 of its maximum so that rounding noise (a rotated copy of the mesh)
  // does not reorder equal values: ties go to the smaller vertex index.
  std::vector<int> watershed(const std::vector<double>& f_in, std::size_t a, std::size_t b) const
  {
    double fmax = 0;
    for (double x : f_in)
      fmax = (std::max)(fmax, x);
    std::vector<double> f(f_in.size());
    for (std::size_t i = 0; i < f.size(); ++i)
      f[i] = fmax > 0 ? std::round(f_in[i] / fmax * 1e9) : 0.0;
    std::vector<int> label(m_vertex.size(), -1);
    using Item = std::pair<double, std::pair<std::size_t, int>>; // f, (vertex, label)
    auto lower = [](const Item& x, const Item& y) {
      if (x.first != y.first)
        return x.first < y.first; // max-heap on f
      return x.second.first > y.second.first; // ties: smaller index first (deterministic)
    };
    std::priority_queue<Item, std::vector<Item>, decltype(lower)> queue(lower);
    queue.push({f[a], {a, 0}});
    queue.push({f[b], {b, 1}});
    while (!queue.empty()) {
      const Item it = queue.top();
      queue.pop();
      const std::size_t v = it.second.first;
      if (label[v] >= 0)
        continue;
      label[v] = it.second.second;
      for (vertex_descriptor w : vertices_around_target(halfedge(m_vertex[v], m_tm), m_tm)) {
        const std::size_t wi = std::size_t(get(m_vid, w));
        if (label[wi] < 0)
          queue.push({f[wi], {wi, label[v]}});
      }
    }
    return label;
  }

  // The closed simple loop of vertices bounding side 0 (the longest such loop on a surface of
  // higher genus), or empty when there is none.
  std::vector<std::size_t> boundary_loop(const std::vector<int>& vertex_label) const
  {
    const std::size_t nf = m_face.size();
    std::vector<char> inside(nf, 0);
    for (std::size_t i = 0; i < nf; ++i) {
      int zeros = 0;
      for (vertex_descriptor v : vertices_around_face(halfedge(m_face[i], m_tm), m_tm))
        zeros += vertex_label[get(m_vid, v)] == 0;
      inside[i] = zeros >= 2;
    }
    for (int round = 0; round < 100; ++round) {
      make_disc(inside);
      std::size_t pinches = resolve_pinches(inside);
      if (pinches == 0)
        break;
    }
    // walk the boundary loops of the inside faces; on a genus-zero surface there is one, on a
    // surface of higher genus (handles crossing the axis) the longest is the axis
    std::vector<char> visited(num_halfedges(m_tm), 0);
    auto hid = CGAL::get_initialized_halfedge_index_map(m_tm);
    std::vector<std::size_t> best;
    for (halfedge_descriptor start : halfedges(m_tm)) {
      if (!is_boundary_of_inside(start, inside) || visited[get(hid, start)])
        continue;
      std::vector<std::size_t> loop;
      halfedge_descriptor h = start;
      do {
        visited[get(hid, h)] = 1;
        loop.push_back(std::size_t(get(m_vid, target(h, m_tm))));
        h = next_boundary(h, inside);
      } while (h != start && loop.size() <= visited.size());
      if (loop.size() > best.size())
        best.swap(loop);
    }
    // simple: no vertex twice (pinches were resolved)
    std::vector<char> seen(m_vertex.size(), 0);
    for (std::size_t v : best) {
      if (seen[v])
        return {};
      seen[v] = 1;
    }
    return best;
  }

  // The points of `loop`: its vertices' positions.
  template <class Point>
  std::vector<Point> loop_points(const std::vector<std::size_t>& loop, const std::vector<Point>& positions) const
  {
    std::vector<Point> out;
    for (std::size_t v : loop)
      out.push_back(positions[v]);
    return out;
  }

  // The points of `loop`, a boundary of the side g > 0: each vertex moved to the mean of the
  // zero crossings of g (linear along the edges) towards its neighbours with g <= 0; a vertex
  // with none (a resolved pinch) stays where it is.
  template <class Point>
  std::vector<Point> zero_crossings(const std::vector<std::size_t>& loop, const std::vector<double>& g,
                                    const std::vector<Point>& positions) const
  {
    std::vector<Point> out;
    for (std::size_t v : loop) {
      double x = 0, y = 0, z = 0;
      int count = 0;
      for (vertex_descriptor w : vertices_around_target(halfedge(m_vertex[v], m_tm), m_tm)) {
        const std::size_t wi = std::size_t(get(m_vid, w));
        if (!(g[v] > 0 && g[wi] <= 0))
          continue;
        const double t = g[v] / (g[v] - g[wi]);
        const Point& p = positions[v];
        const Point& q = positions[wi];
        x += CGAL::to_double(p.x()) + t * CGAL::to_double(q.x() - p.x());
        y += CGAL::to_double(p.y()) + t * CGAL::to_double(q.y() - p.y());
        z += CGAL::to_double(p.z()) + t * CGAL::to_double(q.z() - p.z());
        ++count;
      }
      out.push_back(count > 0 ? Point(x / count, y / count, z / count) : positions[v]);
    }
    return out;
  }

private:
  bool in(face_descriptor f, const std::vector<char>& inside) const
  {
    return f != boost::graph_traits<TriangleMesh>::null_face() && inside[get(m_fid, f)];
  }
  bool is_boundary_of_inside(halfedge_descriptor h, const std::vector<char>& inside) const
  {
    return in(face(h, m_tm), inside) && !in(face(opposite(h, m_tm), m_tm), inside);
  }
  halfedge_descriptor next_boundary(halfedge_descriptor h, const std::vector<char>& inside) const
  {
    halfedge_descriptor g = next(h, m_tm);
    while (in(face(opposite(g, m_tm), m_tm), inside))
      g = next(opposite(g, m_tm), m_tm);
    return g;
  }

  // face components (through edges) of the faces with inside == value
  std::vector<std::size_t> components(const std::vector<char>& inside, char value,
                                      std::size_t& count) const
  {
    std::vector<std::size_t> comp(m_face.size(), std::size_t(-1));
    count = 0;
    std::vector<std::size_t> stack;
    for (std::size_t s = 0; s < m_face.size(); ++s) {
      if (inside[s] != value || comp[s] != std::size_t(-1))
        continue;
      comp[s] = count;
      stack.push_back(s);
      while (!stack.empty()) {
        const std::size_t f = stack.back();
        stack.pop_back();
        for (halfedge_descriptor h : halfedges_around_face(halfedge(m_face[f], m_tm), m_tm)) {
          face_descriptor g = face(opposite(h, m_tm), m_tm);
          if (g == boost::graph_traits<TriangleMesh>::null_face())
            continue;
          const std::size_t gi = std::size_t(get(m_fid, g));
          if (inside[gi] == value && comp[gi] == std::size_t(-1)) {
            comp[gi] = count;
            stack.push_back(gi);
          }
        }
      }
      ++count;
    }
    return comp;
  }

  static std::size_t largest(const std::vector<std::size_t>& comp, std::size_t count)
  {
    std::vector<std::size_t> size(count, 0);
    for (std::size_t c : comp)
      if (c != std::size_t(-1))
        ++size[c];
    return std::size_t(std::max_element(size.begin(), size.end()) - size.begin());
  }

  // keeps the largest inside component and the largest outside component, the rest swapped
  void make_disc(std::vector<char>& inside) const
  {
    std::size_t count;
    std::vector<std::size_t> comp = components(inside, 1, count);
    if (count > 1) {
      const std::size_t keep = largest(comp, count);
      for (std::size_t i = 0; i < inside.size(); ++i)
        if (inside[i] && comp[i] != keep)
          inside[i] = 0;
    }
    comp = components(inside, 0, count);
    if (count > 1) {
      const std::size_t keep = largest(comp, count);
      for (std::size_t i = 0; i < inside.size(); ++i)
        if (!inside[i] && comp[i] != keep)
          inside[i] = 1;
    }
  }

  // A vertex where the inside touches itself has several inside wedges; adds the faces of all
  // but the largest outside wedge there to the inside. Returns the number of such vertices.
  std::size_t resolve_pinches(std::vector<char>& inside) const
  {
    std::size_t pinches = 0;
    for (vertex_descriptor v : m_vertex) {
      // count inside/outside switches around v
      int switches = 0;
      std::vector<face_descriptor> ring;
      for (halfedge_descriptor h : halfedges_around_target(halfedge(v, m_tm), m_tm))
        ring.push_back(face(h, m_tm));
      for (std::size_t k = 0; k < ring.size(); ++k)
        switches += in(ring[k], inside) != in(ring[(k + 1) % ring.size()], inside);
      if (switches <= 2)
        continue;
      ++pinches;
      // outside wedges: maximal runs of outside faces; keep the longest outside
      std::size_t begin = 0;
      while (!in(ring[begin], inside))
        ++begin; // there is an inside face since switches > 0
      std::vector<std::vector<std::size_t>> runs;
      std::vector<std::size_t> run;
      for (std::size_t k = 1; k <= ring.size(); ++k) {
        const std::size_t idx = (begin + k) % ring.size();
        if (!in(ring[idx], inside) && ring[idx] != boost::graph_traits<TriangleMesh>::null_face())
          run.push_back(idx);
        else if (!run.empty()) {
          runs.push_back(run);
          run.clear();
        }
      }
      std::size_t keep = 0;
      for (std::size_t r = 1; r < runs.size(); ++r)
        if (runs[r].size() > runs[keep].size())
          keep = r;
      for (std::size_t r = 0; r < runs.size(); ++r)
        if (r != keep)
          for (std::size_t idx : runs[r])
            inside[get(m_fid, ring[idx])] = 1;
    }
    return pinches;
  }

  const TriangleMesh& m_tm;
  std::vector<vertex_descriptor> m_vertex;
  std::vector<face_descriptor> m_face;
  typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type m_vid;
  typename CGAL::GetInitializedFaceIndexMap<TriangleMesh>::const_type m_fid;
};

// The AABB tree of a mesh's faces, ready for parallel closest-point queries.
template <class TriangleMesh, class VPM>
using Face_tree = CGAL::AABB_tree<CGAL::AABB_traits<
  typename CGAL::Kernel_traits<typename boost::property_traits<VPM>::value_type>::Kernel,
  CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VPM>>>;

template <class TriangleMesh, class VPM>
void build_face_tree(const TriangleMesh& tm, VPM vpm, Face_tree<TriangleMesh, VPM>& tree)
{
  tree.insert(faces(tm).first, faces(tm).second, tm, vpm);
  tree.build();
  tree.accelerate_distance_queries(); // built now: queries are then const and thread-safe
}

// Smooth closed polyline through the loop, pulled back onto the surface.
template <class Point, class Tree>
std::vector<Point> smooth_closed_polyline(const std::vector<Point>& loop, const Tree& tree,
                                          int iterations)
{
  std::vector<Point> p = loop;
  const std::size_t n = p.size();
  if (n < 3)
    return p;
  for (int it = 0; it < iterations; ++it) {
    std::vector<Point> q(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Point& a = p[(i + n - 1) % n];
      const Point& b = p[i];
      const Point& c = p[(i + 1) % n];
      q[i] = Point((a.x() + 2 * b.x() + c.x()) / 4, (a.y() + 2 * b.y() + c.y()) / 4,
                   (a.z() + 2 * b.z() + c.z()) / 4);
    }
    p.swap(q);
  }
  for (Point& x : p)
    x = tree.closest_point(x);
  return p;
}

template <class Point>
double closed_length(const std::vector<Point>& p)
{
  double l = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    l += std::sqrt(CGAL::to_double(CGAL::squared_distance(p[i], p[(i + 1) % p.size()])));
  return l;
}

// Axis of the self-map `axis.work_map` (work-vertex indices), f = `axis.image_distance`.
// Without `g`, the halves are the watershed of f from a far vertex a and r(a) (extrinsic maps:
// exact up to the plane fit, and projected onto the plane afterwards). With `g`, the lowest
// antisymmetric eigenfunction of the map (intrinsic maps, which are noisy), they are its signs and
// the loop's points are placed at its zero crossings. Returns false when there is no loop.
template <class TriangleMesh, class Point, class Tree>
bool extract_axis_curve(const TriangleMesh& tm, const std::vector<Point>& positions,
                        const Tree& tree, Symmetry_axis<Point>& axis,
                        std::vector<double> g = std::vector<double>())
{
  const std::vector<double>& f = axis.image_distance;
  double fmax = 0;
  for (double x : f)
    fmax = (std::max)(fmax, x);
  // the seed: a vertex of largest f, compared at 1e-9 of the maximum so that rounding noise
  // does not move it (ties: the smallest index)
  std::size_t a = 0;
  for (std::size_t v = 1; v < f.size(); ++v)
    if (std::round(f[v] / fmax * 1e9) > std::round(f[a] / fmax * 1e9))
      a = v;
  const std::size_t b = axis.work_map[a];
  if (a == b)
    return false;
  Axis_loop_extractor<TriangleMesh> extractor(tm);
  std::vector<int> side;
  if (!g.empty()) {
    if (g[a] < 0)
      for (double& x : g)
        x = -x;
    side.resize(g.size());
    for (std::size_t v = 0; v < g.size(); ++v)
      side[v] = g[v] > 0 ? 0 : 1;
  } else {
    side = extractor.watershed(f, a, b);
  }
  axis.loop = extractor.boundary_loop(side);
  if (axis.loop.size() < 3)
    return false;
  const std::vector<Point> raw = g.empty() ? extractor.loop_points(axis.loop, positions)
                                           : extractor.zero_crossings(axis.loop, g, positions);
  axis.polyline = smooth_closed_polyline(raw, tree, 3);
  axis.length = closed_length(axis.polyline);
  return true;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_EXTRACTION_H
