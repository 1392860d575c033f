// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_INTERPOLATE_CORRESPONDENCES_H
#define CGAL_INTERPOLATE_CORRESPONDENCES_H

/// \file interpolate_correspondences.h
/// Dense maps that interpolate given correspondences between two work meshes by blending the
/// conformal maps of triplets of them (`blend_triplet_maps()`, `interpolate_correspondences()`).

#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/carry_to_input.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/covering_set.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/Real_timer.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the dense map that interpolates given correspondences between two work
/// meshes, by blending the conformal maps of the given triplets.
///
/// Each triplet defines a conformal map; they are ranked by their mean confidence and the
/// `maximum_number_of_blended_maps` best are blended with per-point confidence weights (no
/// consistency selection: the correspondences are trusted).
///
/// \param a the source work mesh and `sa` its conformal analysis
/// \param sa the conformal analysis of `a.mesh()`
/// \param b the target work mesh
/// \param sb the conformal analysis of `b.mesh()`
/// \param triplets the triplets of corresponding work-mesh vertices
/// \param np optional named parameters: `maximum_number_of_blended_maps` (default 25),
///   `confidence_smoothing_iterations` (default 10), the refinement's
///   `number_of_refinement_iterations` (default 2), `number_of_refinement_landmarks` (default 256)
///   `refinement_radius` (default 0.07), `refinement_scale_radius` (default 0.07) and
///   `refinement_scale_stiffness` (default infinity), and
///   `extremity_refit_radius` (default 0.08), see `blended_intrinsic_map()`
/// \throws std::invalid_argument when no triplet defines a map
/// \returns the dense map, with the triplets blended and their confidences
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Blended_map<TriangleMesh> blend_triplet_maps(const Work_mesh<TriangleMesh>& a,
                                             const Conformal_surface<TriangleMesh>& sa,
                                             const Work_mesh<TriangleMesh>& b,
                                             const Conformal_surface<TriangleMesh>& sb,
                                             const std::vector<Triplet_correspondence>& triplets,
                                             const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  const Dense_map_settings dense_map = Dense_map_settings::from_named_parameters(np);
  const std::size_t max_blended = dense_map.maximum_number_of_blended_maps;
  Blended_map<TriangleMesh> out(a.input_mesh(), b.input_mesh());
  CGAL::Real_timer timer;
  timer.start();
  std::vector<Conformal_map<TriangleMesh>> maps;
  std::vector<Triplet_correspondence> kept;
  for (const Triplet_correspondence& t : triplets) {
    std::optional<Conformal_map<TriangleMesh>> m =
      Conformal_map<TriangleMesh>::from_triplet(sa.flattening(), sb.flattening(), t.source, t.target);
    if (m) {
      maps.push_back(*m);
      kept.push_back(t);
    }
  }
  if (maps.empty())
    throw std::invalid_argument("blend_triplet_maps: no triplet defines a conformal map");
  out.number_of_candidate_triplets = triplets.size();
  const std::vector<internal::Evaluated_map> evaluated = internal::evaluate_maps(maps, sa);
  out.number_of_evaluated_maps = evaluated.size();
  std::vector<double> mean(evaluated.size());
  for (std::size_t m = 0; m < evaluated.size(); ++m)
    mean[m] = evaluated[m].mean_confidence;
  std::vector<std::size_t> order = internal::decreasing_order(mean);
  order.resize((std::min)(order.size(), max_blended));
  std::vector<Conformal_map<TriangleMesh>> chosen;
  for (std::size_t k : order) {
    chosen.push_back(maps[k]);
    out.blended_work_triplets.push_back(kept[k]);
    out.blended_confidences.push_back(mean[k]);
  }
  out.timings.emplace_back("confidence", timer.time());
  internal::blend_to_input(chosen, a, sa, b, sb, dense_map, out);
  return out;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the dense map that interpolates sparse vertex correspondences between two
/// work meshes: the triplets are formed from the pairs (all of them up to 2,000, otherwise an
/// evenly spread deterministic selection) and blended by `blend_triplet_maps()`.
///
/// \param pairs corresponding work-mesh vertex indices `(vertex of a, vertex of b)`, at least 3
/// \throws std::invalid_argument with fewer than 3 pairs
/// \param a the source work mesh
/// \param sa the conformal analysis of `a.mesh()`
/// \param b the target work mesh
/// \param sb the conformal analysis of `b.mesh()`
/// \param np optional named parameters of `blend_triplet_maps()`
/// \returns the dense map
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Blended_map<TriangleMesh> interpolate_correspondences(const Work_mesh<TriangleMesh>& a,
                                                      const Conformal_surface<TriangleMesh>& sa,
                                                      const Work_mesh<TriangleMesh>& b,
                                                      const Conformal_surface<TriangleMesh>& sb,
                                                      const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                                      const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  const std::size_t n = pairs.size();
  if (n < 3)
    throw std::invalid_argument("interpolate_correspondences: at least 3 correspondences are needed");
  std::vector<Triplet_correspondence> triplets;
  const std::size_t total = n * (n - 1) * (n - 2) / 6;
  const std::size_t cap = 2000;
  const std::size_t stride = total <= cap ? 1 : (total + cap - 1) / cap;
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t l = j + 1; l < n; ++l, ++k)
        if (k % stride == 0)
          triplets.push_back({{{pairs[i].first, pairs[j].first, pairs[l].first}},
                              {{pairs[i].second, pairs[j].second, pairs[l].second}}});
  return blend_triplet_maps(a, sa, b, sb, triplets, np);
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_INTERPOLATE_CORRESPONDENCES_H
