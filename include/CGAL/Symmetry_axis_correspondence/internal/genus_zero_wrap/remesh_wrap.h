// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_REMESH_WRAP_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_REMESH_WRAP_H

// Part of wrap_genus_zero(): the remeshing of a wrap to about a vertex count without breaking it
// (`remesh_wrap()`).

#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/self_intersections.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/smoothing.h>
#include <CGAL/Symmetry_axis_correspondence/internal/remesh_to_vertex_count.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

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

// Remeshes the wrap `m` isotropically to about `target` vertices (one pass of
// `remesh_to_vertex_count()` at the estimated edge length, `iterations` iterations), unless that
// breaks it (topology or self-intersections): then `m` is left as it was. Thin parts (a membrane
// one voxel thick) may not survive long edges: then 0.7 and 0.5 times that length are tried.
// Where thin parts cross after a remeshing, the faces involved and their neighbourhood are
// smoothed apart, a few times.
template <class Mesh>
void remesh_wrap(Mesh& m, std::size_t target, unsigned int iterations)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  Vertex_count_search search;
  search.target = target;
  search.area = CGAL::to_double(PMP::area(m));
  search.number_of_passes = 1;
  search.number_of_iterations = iterations;
  // no projection onto the previous surface: across a thin part the closest point may be on the
  // other side; the closest-point flow puts the vertices back on the input afterwards
  search.project = false;
  // the work budget of each pass, the work mesh's default: a pass that outgrows it leaves
  // `trial` empty, which is no valid wrap
  search.maximum_growth = default_maximum_remeshing_growth;
  for (double factor : {1.0, 0.7, 0.5}) {
    search.length_factor = factor;
    Mesh trial;
    remesh_to_vertex_count(m, search, trial);
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    std::cerr << "wrap remeshing x" << factor << ": " << num_vertices(trial) << " vertices, valid "
              << valid_genus_zero(trial) << ", self-intersecting "
              << PMP::does_self_intersect(trial) << "\n";
#endif
    if (!valid_genus_zero(trial))
      continue;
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
      laplacian_smooth(trial, 3, 0.5, &mark);
    }
  }
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_REMESH_WRAP_H
