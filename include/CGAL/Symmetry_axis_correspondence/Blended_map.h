// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_BLENDED_MAP_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_BLENDED_MAP_H

/// \file Blended_map.h
/// The dense-map layer shared by every method: the triplet correspondences whose conformal maps
/// are blended, the blended result (`Blended_map`) and the settings of the covering set, the
/// blend, the rigid refit of the extremities and the refinement (`Dense_map_settings`).

#include <CGAL/Symmetry_axis_correspondence/Surface_map.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The settings of the steps every dense map goes through: the choice of the covering
/// set of conformal maps, their blend, the rigid refit of the extremities and the refinement by
/// geodesic landmarks. Each member's initial value is the default of the named parameter of the
/// same name (see `blended_intrinsic_map()`).
struct Dense_map_settings
{
  /// the largest number of conformal maps blended
  std::size_t maximum_number_of_blended_maps = 25;
  /// distance, as a fraction of sqrt(target area), under which two maps agree
  double consistency_radius = 0.05;
  /// distance, as a fraction of sqrt(target area), within which a map agrees with a growing set
  double agreement_radius = 0.2;
  /// largest fraction of the confidence shared with the set on which a map may disagree with it
  double maximum_disagreement = 0.05;
  /// rounds of neighbour averaging of each map's confidence before blending
  std::size_t confidence_smoothing_iterations = 10;
  /// rounds of refinement by geodesic landmarks (0: none)
  std::size_t number_of_refinement_iterations = 2;
  /// number of landmarks of the refinement (the first farthest-point samples of the source)
  std::size_t number_of_refinement_landmarks = 256;
  /// geodesic radius, as a fraction of sqrt(source area), of a landmark's Gaussian weight
  double refinement_radius = 0.07;
  /// how strongly the refinement holds a further scale of the target's distances at 1
  double refinement_scale_stiffness = std::numeric_limits<double>::infinity();
  /// geodesic radius, as a fraction of sqrt(source area), over which the local scale is averaged
  double refinement_scale_radius = 0.07;
  /// geodesic radius, as a fraction of sqrt(source area), of the disks refitted rigidly (0: none)
  double extremity_refit_radius = 0.08;

  /// \brief reads the named parameters of the dense-map steps, each absent one taking the
  /// member's initial value.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param np the named parameters
  /// \returns the settings
  template <class NamedParameters>
  static Dense_map_settings from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Dense_map_settings s;
    s.maximum_number_of_blended_maps =
      choose_parameter(get_parameter(np, internal_np::maximum_number_of_blended_maps), s.maximum_number_of_blended_maps);
    s.consistency_radius = choose_parameter(get_parameter(np, internal_np::consistency_radius), s.consistency_radius);
    s.agreement_radius = choose_parameter(get_parameter(np, internal_np::agreement_radius), s.agreement_radius);
    s.maximum_disagreement =
      choose_parameter(get_parameter(np, internal_np::maximum_disagreement), s.maximum_disagreement);
    s.confidence_smoothing_iterations = choose_parameter(
      get_parameter(np, internal_np::confidence_smoothing_iterations), s.confidence_smoothing_iterations);
    s.number_of_refinement_iterations = choose_parameter(
      get_parameter(np, internal_np::number_of_refinement_iterations), s.number_of_refinement_iterations);
    s.number_of_refinement_landmarks = choose_parameter(
      get_parameter(np, internal_np::number_of_refinement_landmarks), s.number_of_refinement_landmarks);
    s.refinement_radius = choose_parameter(get_parameter(np, internal_np::refinement_radius), s.refinement_radius);
    s.refinement_scale_stiffness =
      choose_parameter(get_parameter(np, internal_np::refinement_scale_stiffness), s.refinement_scale_stiffness);
    s.refinement_scale_radius =
      choose_parameter(get_parameter(np, internal_np::refinement_scale_radius), s.refinement_scale_radius);
    s.extremity_refit_radius =
      choose_parameter(get_parameter(np, internal_np::extremity_refit_radius), s.extremity_refit_radius);
    return s;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// A correspondence of three source points with three target points (work-mesh vertex indices).
struct Triplet_correspondence
{
  /// the source vertices
  std::array<std::size_t, 3> source;
  /// the target vertices, `target[k]` corresponding to `source[k]`
  std::array<std::size_t, 3> target;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief The result of `blended_intrinsic_map()` and `interpolate_correspondences()`: the dense
/// map between the input meshes and what was found on the way.
template <class TriangleMesh>
struct Blended_map
{
  /// the dense map: every vertex of the first input mesh to a point of the second
  Surface_map<TriangleMesh> map;
  /// the same map between the work meshes, before its carrying to the input: every vertex of the
  /// first work mesh to a point of the second (what `Map_quality_evaluator` measures); set with
  /// `map`
  std::optional<Surface_map<TriangleMesh>> work_map;
  /// the triplets of the blended maps, in input vertex indices (`Work_mesh::input_vertex()` of
  /// `blended_work_triplets`)
  std::vector<Triplet_correspondence> blended_triplets;
  /// the triplets of the blended maps, in work-mesh vertex indices
  std::vector<Triplet_correspondence> blended_work_triplets;
  /// the mean confidence (area distortion, 1 is best) of each blended map on the samples
  std::vector<double> blended_confidences;
  /// the number of vertices of the source's and of the target's work mesh
  std::array<std::size_t, 2> number_of_work_vertices{{0, 0}};
  /// the number of feature points of the source's and of the target's conformal analysis
  std::array<std::size_t, 2> number_of_feature_points{{0, 0}};
  /// the number of candidate triplets considered
  std::size_t number_of_candidate_triplets = 0;
  /// the number of candidate conformal maps evaluated
  std::size_t number_of_evaluated_maps = 0;
  /// the number of feature-point disks whose blend a rigid fit replaced (`extremity_refit_radius`)
  std::size_t number_of_refitted_extremities = 0;
  /// the area-weighted mean over the first work mesh of the blended map's confidence
  double mean_confidence = 0.0;
  /// the isometric distortion of the chosen set on the samples: the mean difference of
  /// geodesic distances between pairs of samples and between their images, over sqrt(area)
  /// (`blended_intrinsic_map()` only)
  double isometric_distortion = 0.0;
  /// the time of each step, in seconds
  std::vector<std::pair<std::string, double>> timings;

  /// an empty result for the two meshes
  /// \param source the source mesh
  /// \param target the target mesh
  Blended_map(const TriangleMesh& source, const TriangleMesh& target) : map(source, target) {}
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_BLENDED_MAP_H
