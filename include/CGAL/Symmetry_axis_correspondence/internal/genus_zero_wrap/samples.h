// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SAMPLES_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SAMPLES_H

// Part of wrap_genus_zero(): the surface to wrap (`Wrap_input`: its triangles, their BVH, box,
// diagonal and area), deterministic samples of it (`surface_samples()`) and the fit of a wrap
// to them (`sample_fit()`).

#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/bvh.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/squared_distance_3.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
#include <iostream>
#endif

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The surface to wrap: a triangle soup, with its non-degenerate triangles, their BVH, the
// bounding box, its diagonal and the area (filled in by `build()`).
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

// The surface to wrap of the soup `points`/`triangles` (triangles with a repeated index are
// left out), not yet built.
template <class K, class PointRange, class TriangleRange>
Wrap_input<K> wrap_input_from_soup(const PointRange& points, const TriangleRange& triangles)
{
  Wrap_input<K> in;
  in.points.assign(points.begin(), points.end());
  for (const auto& t : triangles) {
    const std::array<std::size_t, 3> f{{std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])}};
    if (f[0] != f[1] && f[1] != f[2] && f[0] != f[2])
      in.faces.push_back(f);
  }
  return in;
}

// The surface to wrap of the mesh `input` (the first three vertices of each face; points in
// vertex-index order), not yet built.
template <class K, class InputMesh>
Wrap_input<K> wrap_input_from_mesh(const InputMesh& input)
{
  Wrap_input<K> in;
  auto vim = CGAL::get_initialized_vertex_index_map(input);
  in.points.resize(num_vertices(input));
  for (auto v : vertices(input))
    in.points[get(vim, v)] = get(CGAL::vertex_point, input, v);
  for (auto f : faces(input)) {
    std::array<std::size_t, 3> t;
    int k = 0;
    for (auto v : vertices_around_face(halfedge(f, input), input))
      if (k < 3)
        t[k++] = std::size_t(get(vim, v));
    if (k == 3)
      in.faces.push_back(t);
  }
  return in;
}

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

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_SAMPLES_H
