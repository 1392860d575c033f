// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_REMESH_TO_VERTEX_COUNT_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_REMESH_TO_VERTEX_COUNT_H

// The isotropic remeshing of a surface to about a given number of vertices: the search of the
// edge length, shared by the work mesh and the genus-zero wrap.

#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <cmath>
#include <cstddef>
#include <iterator>
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
#include <iostream>
#endif

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// How `remesh_to_vertex_count()` searches the edge length; by default one pass at the estimated
// length, projecting onto the surface remeshed.
struct Vertex_count_search
{
  std::size_t target = 0;                // vertices wanted
  double area = 0;                       // the area the first edge length is estimated from
  double length_factor = 1.0;            // scales that first estimate
  unsigned int number_of_passes = 1;     // remeshings at most
  double tolerance = 0;                  // a pass within this relative error of `target` ends the search
  unsigned int number_of_iterations = 1; // of each `isotropic_remeshing()`
  bool project = true;                   // `do_project` of each `isotropic_remeshing()`
};

// Remeshes copies of `source` isotropically (each pass a copy `TriangleMesh trial = source`) and
// puts in `out` a compact copy of the pass whose vertex count is closest to `s.target` (the
// first of equal ones); returns the edge length of that pass.
//
// The first edge length is that of equilateral triangles covering `s.area` with F = 2V:
// area = 2V (sqrt(3)/4) L^2; remeshed triangles come out about 15% more numerous than that
// estimate (measured on the CGAL and TOSCA meshes), so it is lengthened by 8% to hit the target
// in one pass most of the time. The vertex count is a step function of the edge length
// (remeshing thresholds at 4/5 and 4/3 of it), so the length is searched: scaled by
// sqrt(count/target) until the target is bracketed, then bisected geometrically.
template <class TriangleMesh>
double remesh_to_vertex_count(const TriangleMesh& source, const Vertex_count_search& s,
                              TriangleMesh& out)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const double estimate = 1.08 * std::sqrt(2.0 * s.area / (std::sqrt(3.0) * double(s.target)));
  double length = s.length_factor * estimate;
  double best_length = 0, best_error = -1, too_fine = 0, too_coarse = 0;
  for (unsigned int pass = 0; pass < s.number_of_passes; ++pass) {
    TriangleMesh trial = source;
    PMP::isotropic_remeshing(
      faces(trial), length, trial,
      CGAL::parameters::number_of_iterations(s.number_of_iterations).do_project(s.project));
    // count by iteration: num_vertices() of a Surface_mesh includes removed vertices
    const double got = double(std::distance(vertices(trial).begin(), vertices(trial).end()));
    const double error = std::abs(got / double(s.target) - 1.0);
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    std::cerr << "remeshing pass " << pass << ": edge length " << length << " -> " << got
              << " vertices\n";
#endif
    if (best_error < 0 || error < best_error) {
      best_error = error;
      best_length = length;
      out = TriangleMesh();
      CGAL::copy_face_graph(trial, out); // a compact copy, without removed elements
    }
    if (error < s.tolerance)
      break;
    if (got > double(s.target))
      too_fine = length;
    else
      too_coarse = length;
    length = (too_fine > 0 && too_coarse > 0) ? std::sqrt(too_fine * too_coarse)
                                              : length * std::sqrt(got / double(s.target));
  }
  return best_length;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_REMESH_TO_VERTEX_COUNT_H
