// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_PARAMETERS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

/// \file parameters.h
/// The package's own named parameters.
///
/// CGAL 5.5 cannot add member functions to its `Named_function_parameters` chain from outside,
/// so the package's tags live in `CGAL::Symmetry_axis_correspondence::internal_np` and its free
/// functions in `CGAL::Symmetry_axis_correspondence::parameters` return genuine CGAL parameter
/// objects: CGAL's own members chain after them, e.g.
/// `parameters::number_of_work_vertices(5000).vertex_point_map(vpm)`, and one of ours takes a
/// previous chain as its second argument, e.g.
/// `parameters::number_of_samples(128, parameters::number_of_work_vertices(5000))`.
/// CGAL functions ignore tags they do not know, so one chain can be passed on to them.

// Declares the tag `X` in `internal_np` and the two functions `parameters::X(value)` and
// `parameters::X(value, previous_chain)`.
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(X)                                   \
  namespace internal_np {                                                                       \
  enum X##_t { X };                                                                             \
  }                                                                                             \
  namespace parameters {                                                                        \
  template <class K>                                                                            \
  CGAL::Named_function_parameters<K, internal_np::X##_t> X(const K& k)                          \
  {                                                                                             \
    return CGAL::Named_function_parameters<K, internal_np::X##_t>(k);                           \
  }                                                                                             \
  template <class K, class T, class G, class B>                                                 \
  CGAL::Named_function_parameters<K, internal_np::X##_t, CGAL::Named_function_parameters<T, G, B>> \
  X(const K& k, const CGAL::Named_function_parameters<T, G, B>& np)                             \
  {                                                                                             \
    return CGAL::Named_function_parameters<K, internal_np::X##_t,                               \
                                           CGAL::Named_function_parameters<T, G, B>>(k, np);    \
  }                                                                                             \
  }

namespace CGAL {
namespace Symmetry_axis_correspondence {

// Work mesh and genus-zero wrap (`Work_mesh`, `wrap_genus_zero()`)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Number of vertices the work mesh is remeshed to (default 10,000, the paper's M).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(number_of_work_vertices)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Relative tolerance around `number_of_work_vertices` within which an input is used as it is
/// (default 0.3: an input of 7,000 to 13,000 vertices is not remeshed for the default target).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(work_mesh_tolerance)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Whether the work mesh of a genus-zero surface with holes fills them (default true).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(fill_holes)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Whether a work mesh may be a closed manifold of genus above zero (default false).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(allow_higher_genus)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Number of isotropic remeshing iterations per pass (default 3).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(number_of_remeshing_iterations)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// The work budget of each remeshing pass of the work mesh: a pass is stopped when its mesh grows
/// past this many times the larger of the vertex counts of the surface remeshed and of the target
/// (default 10).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(maximum_remeshing_growth)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// The `Wrap_mode` of `Work_mesh` (default `Wrap_mode::automatic`).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(wrap_mode)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// The `Wrap_method` of `wrap_genus_zero()` (default `Wrap_method::best`).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(wrap_method)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Voxels along the longest side of the bounding box in the shrink-wrap (default 96).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(wrap_resolution)
// Geodesics and features (`Geodesic_features`, `Conformal_surface`)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Number of farthest-point samples (default 256).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(number_of_samples)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Vertex the farthest-point sampling starts from (default: the vertex of index 0).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(first_sample)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Maximum number of AGD feature points (default 10).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(maximum_number_of_features)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Geodesic radius, as a fraction of sqrt(area), within which an AGD maximum must dominate to be
/// a feature point (default 0.1).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(feature_radius)
// Symmetry axes (`extract_symmetry_axes()`)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Acceptance threshold of a symmetry plane: the largest mean distance between reflected
/// surface samples and the surface, over sqrt(area) (default 0.012).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(symmetry_threshold)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// A plane is accepted only if its delta is at most this times the best plane's (default 2).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(relative_symmetry_threshold)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Number of surface samples of the reflective ICP (default 1500; the final score uses 3x more).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(number_of_symmetry_samples)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// An output iterator receiving every candidate `Symmetry_plane`, accepted or not.
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(plane_candidates_output)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// An output iterator receiving `std::pair<std::string, double>` timings of each step.
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(timings_output)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Which kinds of symmetry `extract_symmetry_axes()` looks for: a `Symmetry_kind_selection`
/// (default `Symmetry_kind_selection::automatic`).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(symmetry_kind_selection)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Largest number of self-triplet conformal maps evaluated for intrinsic symmetries (default 300).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(maximum_number_of_symmetry_maps)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Number of top eigenvectors of the consistency matrix, each giving one candidate intrinsic
/// symmetry map (default 5).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(number_of_symmetry_eigenvectors)
// Axis alignment (`Axis_descriptors`, `align_symmetry_axes()`)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Number of uniformly spaced samples an axis curve is resampled to (default 200, the paper's N).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(number_of_axis_samples)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Weight of the 32-bin geodesic-distance histogram block of the axis descriptors (default 1).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(histogram_weight)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Weight of the 10 axis-curve curvatures of the axis descriptors (default 1).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(axis_curvature_weight)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Weight of the 10 across-the-axis surface curvatures of the axis descriptors (default 1).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(surface_curvature_weight)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Cost of leaving an axis sample unmatched in the axis alignment (default 0.5, the paper's).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(gap_cost)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Exponent a of the product of the two axes' QAxis in the alignment score
/// Q = (QAxis QAxis)^a / (D + epsilon) (default 0.5; 1 is the paper's Q).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(axis_quality_exponent)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// How the axis alignment searches the start points of each cyclic alignment, a
/// `Cyclic_alignment` (default `Cyclic_alignment::divide_and_conquer`; both give the same
/// alignment).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(cyclic_alignment)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Fraction by which the curvature profiles alone must align the chosen pair of axes better in
/// the other direction for the alignment to take that direction (default 0.05; 1 or more: never).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(curvature_direction_margin)
// Dense maps: covering set, blend, extremity refit, refinement (every method)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Largest number of conformal maps blended into a dense map (default 25).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(maximum_number_of_blended_maps)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Distance, as a fraction of sqrt(target area), under which two maps agree (default 0.05).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(consistency_radius)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Distance, as a fraction of sqrt(target area), within which a map's image agrees with a set's
/// when the set of blended maps grows (default 0.2).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(agreement_radius)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Largest fraction of the confidence a map shares with the blended set on which it may
/// disagree with the set and still join it (default 0.05).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(maximum_disagreement)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Rounds of neighbour averaging of each map's confidence before blending (default 10).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(confidence_smoothing_iterations)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Rounds of refinement of a blended map by geodesic landmarks (default 2; 0 leaves the blend as
/// it is): each source vertex moves to the target point whose geodesic distances to the images
/// of the landmarks best match its own distances to them.
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(number_of_refinement_iterations)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Number of landmarks of the refinement: the first farthest-point samples of the source
/// (default 256, all the samples of its conformal analysis).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(number_of_refinement_landmarks)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Geodesic radius, as a fraction of sqrt(source area), of the Gaussian weight of a landmark in
/// the refinement (default 0.07).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(refinement_radius)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// How strongly the refinement holds, at each candidate point, the ratio of the target's
/// normalised geodesic distances (times the map's local scale, `refinement_scale_radius`) to the
/// source's at 1 (default `std::numeric_limits<double>::infinity()`: s = 1): at each target
/// vertex the distances are scaled further by the factor s minimising
/// \f$ \sum_k w_k (x_k - s\,d_k)^2 + \lambda (s - 1)^2 \sum_k w_k x_k^2 \f$. A finite value lets
/// the scale vary further at each candidate point, for shapes of different proportions; the
/// averaged local scale (`refinement_scale_radius`) usually serves them better.
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(refinement_scale_stiffness)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Geodesic radius, as a fraction of sqrt(source area), over which the refinement averages the
/// local scale of the map (default 0.07; 0: no local scale, the surfaces taken as isometric).
/// Before the first round, the factor between the target's and the source's normalised
/// distances to the landmarks is fitted at each vertex of the blend and its logarithm averaged
/// with Gaussian weights of this radius; the refinement then matches the source's distances with
/// the target's times that factor. A blend that is shifted keeps a factor near 1, and shapes of
/// different proportions (a lion and a cat) get theirs.
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(refinement_scale_radius)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Geodesic radius, as a fraction of sqrt(source area), of the disk around each feature point
/// of the source that is refitted rigidly before the refinement (default 0.08; 0 refits none).
/// Near the tip of a limb a blend of conformal maps may turn the tip about the limb (a hand about
/// its forearm), which the refinement by landmarks does
/// not undo: each disk is fitted onto the target's surface by ICP from 8 turns about the limb,
/// and the best fit replaces the blend in the disk when its mean distance to the surface is
/// below 3/4 of that of the fit started from the blend.
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(extremity_refit_radius)
// Blended Intrinsic Maps (`blended_intrinsic_map()`)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Largest number of candidate triplet maps evaluated by `blended_intrinsic_map()` (default 1000).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(maximum_number_of_candidate_maps)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Number of best-ranked candidate triplets screened (default 3000): those after the first
/// `maximum_number_of_candidate_maps` are evaluated on the first 32 farthest-point samples only,
/// and the most confident quarter of `maximum_number_of_candidate_maps` of them joins the
/// candidates (a value no larger than `maximum_number_of_candidate_maps` screens none).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(number_of_screened_candidate_maps)
// Extrapolation (`extrapolate_correspondences()`)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Smallest persistence, as a fraction of sqrt(area), of a maximum of the geodesic distance
/// from the axis for it to be a feature point of the extrapolation (default 0.05).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(feature_persistence)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Largest number of feature points per surface in the extrapolation (default 16).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(maximum_number_of_axis_features)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Largest cost (mean difference of normalised geodesic distances to the axis correspondences,
/// each less the feature's distance to the nearest one)
/// of a feature pair; a feature whose every partner costs more stays unmatched (default 0.15).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(maximum_feature_pair_cost)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Weight of |ln(p1 / p2)|, the log-ratio of the persistences p1 and p2 of two features, added
/// to the cost of the pair (default 0.01; 0: the distance profiles alone).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(feature_persistence_ratio_weight)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Distance, as a fraction of sqrt(area), beyond which a conformal map that sends a matched
/// feature away from its partner is not trusted around that feature (default 0.1).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(feature_break_radius)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Distance, as a fraction of sqrt(area), from a feature to its mirror image below which the
/// feature lies on the symmetry plane and may pair with a feature on either side, when its part
/// also joins the rest of the surface within that distance of the axis (a tail, not a hand held
/// near the plane) (default 0.05).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(on_plane_feature_distance)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Number M of evenly spaced axis correspondences the triplets are built on (default 50).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(number_of_triplet_axis_points)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Distance along the axis, as a fraction of its length, from the first to the second axis
/// point of a triplet (default 0.1).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(triplet_axis_spacing)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Feature correspondences given in place of the ones `extrapolate_correspondences()` finds
/// (cF): pairs of input vertex ids of the source and target surfaces (default: none, cF is
/// computed).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(given_feature_pairs)
// The whole method (`find_surface_correspondence()`)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Whether `find_surface_correspondence()` also computes the Blended Intrinsic Maps of the pair
/// and keeps the more confident of the two maps (default `true`).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(blended_intrinsic_map_fallback)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// The mean distance between the images of the symmetry-axis and Blended Intrinsic Maps blends,
/// over the square root of the target's area, above which `find_surface_correspondence()` keeps
/// the symmetry-axis map whatever the confidences (default 0.215).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(fallback_disagreement)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Correspondences of points on the symmetry axes, pairs of input vertex ids of the source and
/// target surfaces, from which `find_surface_correspondence()` builds the alignment
/// (`align_symmetry_axes_through_landmarks()`) in place of `align_symmetry_axes()` (default:
/// none, the axes are aligned by their descriptors).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(axis_landmarks)

// Map quality (`evaluate_map_quality()`, `Map_quality_evaluator`)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Number K of farthest-point samples of the source whose distance fields, and those of their
/// images, measure the geodesic distortion of a map (default 48).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(number_of_quality_samples)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Fraction of its fair share of the images (its share of the target's area) that a target
/// vertex must receive to count as reached by a map in its coverage (default 0.25).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(coverage_share)
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// The geodesic distortion, as a fraction of sqrt(area), at which the distortion factor of the
/// quality score of a map, and of the quality of a vertex, is 1/e (default 0.1, the best of 0.05,
/// 0.1 and 0.2 on the Quality benchmark's maps).
/// \returns a named parameter object, which CGAL's named parameters chain after (see \ref bgl_namedparameters)
CGAL_SYMMETRY_AXIS_CORRESPONDENCE_NAMED_PARAMETER(quality_distortion_scale)

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_PARAMETERS_H
