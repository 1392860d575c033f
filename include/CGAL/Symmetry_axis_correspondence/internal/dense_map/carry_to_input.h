// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_CARRY_TO_INPUT_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_CARRY_TO_INPUT_H

// The last steps of every dense map: the rigid refit of the extremities and the refinement by
// geodesic landmarks of the blend on the work meshes, then its carrying to the input vertices
// of the source, located on the target's input (the one way back to the input, `Work_mesh`).

#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/blend.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/extremity_refit.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/locate_on_work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/refine.h>

#include <CGAL/Real_timer.h>

#include <tbb/parallel_for.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The triplets `work` of work vertices of `a` and `b` on their input vertices.
template <class TriangleMesh>
std::vector<Triplet_correspondence> input_triplets(const Work_mesh<TriangleMesh>& a, const Work_mesh<TriangleMesh>& b,
                                                   const std::vector<Triplet_correspondence>& work)
{
  std::vector<Triplet_correspondence> out;
  out.reserve(work.size());
  for (const Triplet_correspondence& t : work) {
    Triplet_correspondence x;
    for (int k = 0; k < 3; ++k) {
      x.source[k] = a.input_vertex(t.source[k]);
      x.target[k] = b.input_vertex(t.target[k]);
    }
    out.push_back(x);
  }
  return out;
}

// Refines a blend of `blend_on_work_meshes()` (`refine_blended_points()`) and carries it to the
// input vertices of `a`, into `out.map`.
template <class TriangleMesh>
void refine_and_carry_to_input(std::vector<Point3>& blended, const Work_mesh<TriangleMesh>& a,
                               const Conformal_surface<TriangleMesh>& sa, const Work_mesh<TriangleMesh>& b,
                               const Conformal_surface<TriangleMesh>& sb, const Dense_map_settings& settings,
                               Blended_map<TriangleMesh>& out)
{
  using Point = typename Work_mesh<TriangleMesh>::Point;
  CGAL::Real_timer timer;
  timer.start();
  {
    const Indexed_triangle_mesh target_connectivity(b.mesh()); // sb's mesh: both steps walk it
    out.number_of_refitted_extremities = refit_blended_extremities(sa, sb, target_connectivity, settings, blended);
    out.timings.emplace_back("extremity refit", timer.time());
    timer.reset();
    refine_blended_points(sa, b, sb, target_connectivity, settings, blended);
  }
  out.timings.emplace_back("refinement", timer.time());
  timer.reset();

  out.work_map.emplace(locate_on_work_mesh(blended, a.mesh(), b.mesh()));
  // the blended points carried to the input vertices of a (`Work_mesh::carry_to_input()`),
  // each located on b's input (`Work_mesh::locate_on_input()`)
  const std::vector<Point3> carried = a.carry_to_input(blended);
  const std::size_t n_in = out.map.size();
  std::vector<typename Surface_map<TriangleMesh>::Face_location> images(n_in);
  tbb::parallel_for(std::size_t(0), n_in, [&](std::size_t i) {
    images[i] = b.locate_on_input(Point(carried[i][0], carried[i][1], carried[i][2]));
  });
  for (std::size_t i = 0; i < n_in; ++i)
    out.map.set_image(i, images[i]);
  out.blended_triplets = input_triplets(a, b, out.blended_work_triplets);
  out.number_of_work_vertices = {{std::size_t(num_vertices(a.mesh())), std::size_t(num_vertices(b.mesh()))}};
  out.number_of_feature_points = {{sa.feature_points().size(), sb.feature_points().size()}};
  out.timings.emplace_back("carry to input", timer.time());
}

// The dense map on the input vertices of `a` from blended conformal maps between the work meshes
// (`masks`: see `blend_maps_at_vertices()`), refined by `refine_blended_points()`.
template <class TriangleMesh>
void blend_to_input(const std::vector<Conformal_map<TriangleMesh>>& maps, const Work_mesh<TriangleMesh>& a,
                    const Conformal_surface<TriangleMesh>& sa, const Work_mesh<TriangleMesh>& b,
                    const Conformal_surface<TriangleMesh>& sb, const Dense_map_settings& settings,
                    Blended_map<TriangleMesh>& out, const std::vector<std::vector<float>>* masks = nullptr)
{
  std::vector<Point3> blended = blend_on_work_meshes(maps, sa, sb, settings, out, masks);
  refine_and_carry_to_input(blended, a, sa, b, sb, settings, out);
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_CARRY_TO_INPUT_H
