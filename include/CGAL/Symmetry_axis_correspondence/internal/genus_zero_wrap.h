// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_H

// Internals of wrap_genus_zero(): topology-preserving voxel carving (the shrink-wrap), its
// mesher, the closest-point flow, the alpha-wrap candidate and the fit measure.

#include <CGAL/Symmetry_axis_correspondence/Mesh_classification.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/alpha_wrap_3.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
#include <iostream>
#endif

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

template <class K>
struct Wrap_input
{
  using Point = typename K::Point_3;
  using Triangle = typename K::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<K, typename std::vector<Triangle>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> faces;
  std::vector<Triangle> triangles;
  Tree tree;
  CGAL::Bbox_3 bbox;
  double diagonal = 0;
  double area = 0;

  void build()
  {
    triangles.clear();
    for (const auto& f : faces) {
      Triangle t(points[f[0]], points[f[1]], points[f[2]]);
      if (!t.is_degenerate())
        triangles.push_back(t);
    }
    tree.clear();
    tree.insert(triangles.begin(), triangles.end());
    tree.build();
    tree.accelerate_distance_queries();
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
std::vector<typename K::Point_3> surface_samples(const Wrap_input<K>& in, std::size_t n)
{
  using Point = typename K::Point_3;
  std::vector<Point> s;
  std::vector<char> used(in.points.size(), 0);
  for (const auto& f : in.faces)
    for (std::size_t i : f)
      used[i] = 1;
  for (std::size_t i = 0; i < in.points.size(); ++i)
    if (used[i])
      s.push_back(in.points[i]);
  const double density = in.area > 0 ? double(n) / in.area : 0.0;
  for (const auto& t : in.triangles) {
    s.push_back(CGAL::centroid(t[0], t[1], t[2]));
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
    }
  }
  return s;
}

// Distance of each of `samples` to the surface `wrap`.
template <class K, class Mesh>
std::vector<double> distances_to_mesh(const std::vector<typename K::Point_3>& samples, const Mesh& wrap)
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  Tree tree(faces(wrap).first, faces(wrap).second, wrap);
  tree.accelerate_distance_queries();
  std::vector<double> d(samples.size());
  tbb::parallel_for(std::size_t(0), samples.size(), [&](std::size_t i) {
    d[i] = std::sqrt(CGAL::to_double(tree.squared_distance(samples[i])));
  });
  return d;
}

// One-sided Hausdorff distance from `samples` to the surface `wrap`.
template <class K, class Mesh>
double distance_to_mesh(const std::vector<typename K::Point_3>& samples, const Mesh& wrap)
{
  double m = 0;
  for (double x : distances_to_mesh<K>(samples, wrap))
    m = (std::max)(m, x);
  return m;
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
    for (int attempt = 0; attempt < 4; ++attempt) {
      std::vector<std::pair<typename Mesh::Face_index, typename Mesh::Face_index>> pairs;
      PMP::self_intersections<CGAL::Parallel_if_available_tag>(faces(trial), trial, std::back_inserter(pairs));
      if (pairs.empty()) {
        m = std::move(trial);
        return;
      }
      std::vector<char> mark(trial.number_of_vertices(), 0);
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
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Wrap_tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  int kept = 0;
  for (int s = 0; s < steps; ++s) {
    const std::vector<Point> before(m.points().begin(), m.points().end());
    // attraction: vertex -> (distance, corner), the farthest corner wins (ties: lower index)
    std::vector<std::pair<double, std::size_t>> pull(m.number_of_vertices(), {-1.0, 0});
    {
      Wrap_tree wt(faces(m).first, faces(m).second, m);
      wt.accelerate_distance_queries();
      std::vector<std::pair<double, std::size_t>> nearest(corners.size(), {-1.0, 0});
      tbb::parallel_for(std::size_t(0), corners.size(), [&](std::size_t c) {
        const auto pp = wt.closest_point_and_primitive(corners[c]);
        const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(corners[c], pp.first)));
        if (d > capture || d < 1e-3 * capture)
          return;
        double best = -1;
        std::size_t bv = 0;
        for (auto v : vertices_around_face(m.halfedge(pp.second), m)) {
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
      const Point q = pull[v.idx()].first > 0 ? corners[pull[v.idx()].second] : in.tree.closest_point(p);
      const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q)));
      if (d > capture || d == 0)
        return;
      const double t = (std::min)(1.0, 0.5 * len / d);
      moved[v.idx()] = p + t * (q - p);
    });
    for (auto v : vs)
      m.point(v) = moved[v.idx()];
    if (s + 1 < steps) // the last step lands on the input
      laplacian_smooth(m, 1, 0.2);
    // where the step made the surface intersect itself, undo it (the faces involved and their
    // neighbours), a few times; if that is not enough, undo the whole step and stop
    bool clean = false;
    for (int attempt = 0; attempt < 4 && !clean; ++attempt) {
      std::vector<std::pair<typename Mesh::Face_index, typename Mesh::Face_index>> pairs;
      PMP::self_intersections<CGAL::Parallel_if_available_tag>(faces(m), m, std::back_inserter(pairs));
      if (pairs.empty()) {
        clean = true;
        break;
      }
      std::vector<char> undo(m.number_of_vertices(), 0);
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
    if (!clean) {
      for (auto v : vs)
        m.point(v) = before[v.idx()];
      break;
    }
    ++kept;
  }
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
    const Point qb = in.tree.closest_point(cb);
    const double db = std::sqrt(CGAL::to_double(CGAL::squared_distance(cb, qb)));
    const bool far = db > 0.5 * std::sqrt(3.0) * B * h + 2.0 * d0;
    for (int k = bk * B; k < (std::min)(vc.n[2], (bk + 1) * B); ++k)
      for (int j = bj * B; j < (std::min)(vc.n[1], (bj + 1) * B); ++j)
        for (int i = bi * B; i < (std::min)(vc.n[0], (bi + 1) * B); ++i) {
          const Point c(origin[0] + (i + 0.5) * h, origin[1] + (j + 0.5) * h, origin[2] + (k + 0.5) * h);
          distance[vc.index(i, j, k)] =
            float(std::sqrt(CGAL::to_double(far ? CGAL::squared_distance(c, qb)
                                                : in.tree.squared_distance(c))));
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
  if (PMP::does_self_intersect<CGAL::Parallel_if_available_tag>(m))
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
    CGAL::alpha_wrap_3(in.points, in.faces, a, a / 30.0, w);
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
