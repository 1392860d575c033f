// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_EXTRAPOLATE_CORRESPONDENCES_H
#define CGAL_EXTRAPOLATE_CORRESPONDENCES_H

/// \file extrapolate_correspondences.h
/// The extrapolation of the axis correspondences of an alignment to a dense map between two
/// analysed surfaces (section 4.3 of the paper): `extrapolate_correspondences()`.

#include <CGAL/Symmetry_axis_correspondence/Axis_alignment.h>
#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/carry_to_input.h>
#include <CGAL/Symmetry_axis_correspondence/internal/extrapolation.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief extrapolates the axis correspondences of an alignment to a dense map between two
/// surfaces (section 4.3 of the paper).
///
/// <b>Features.</b> On each surface, the persistent maxima of the geodesic distance from the
/// chosen axis loop (persistence at least `feature_persistence`; the tips of limbs, ears, a
/// tail), each on one side of the loop; and the surface's extremities (the feature points of
/// its `Conformal_surface`) within `on_plane_feature_distance` of the loop, as features on the
/// axis: the tip of a tail along which the loop runs, which pairs with a tail off the other
/// surface's loop (a thin tail, or one a little off the plane, whose loop passes its base); they
/// are left out when the other surface has no such feature.
///
/// <b>Feature correspondences cF.</b> Each feature is described by its geodesic distances to
/// the axis correspondences cC (`alignment.work_vertex_pairs`), over sqrt(area), less the smallest of
/// them (its distance to the nearest axis correspondence): the profile of where along the axis
/// the part is attached, the same for a limb longer on one surface than on the other (a
/// camel's leg against a cow's). The cost of a pair is the mean absolute difference of the two
/// descriptions, plus `feature_persistence_ratio_weight` times |ln(p1 / p2)| of the two
/// features' persistences: the profile alone is the same for a limb's tip and for a small bump
/// beside it (a finger), which then could take the tip's partner. Points on a symmetry axis are
/// equidistant from mirror-image features, so this cost cannot tell left from right: the
/// alignment's direction does. The true map preserves orientation, so the left side of the
/// source loop goes to the left side of the target loop walked in the aligned direction (the
/// right side of the target's own order when `alignment.reversed`); pairs across are
/// forbidden, except for features closer than `on_plane_feature_distance` to their mirror
/// image whose part joins the rest of the surface within that distance of the axis (their
/// distance from the axis less their persistence): a tail lies on the plane, on either side of
/// the loop by chance, while a hand held near the plane keeps the side of its arm. A feature on
/// the axis pairs only with such a feature of the other surface, off its loop. The assignment of least total cost (Hungarian method) in which a feature may stay
/// unmatched at half `maximum_feature_pair_cost` gives cF (parts present on one surface only,
/// as a centaur's arms against a horse, stay unmatched).
///
/// <b>Dense map.</b> `number_of_triplet_axis_points` evenly spaced axis correspondences, each
/// with the one `triplet_axis_spacing` of the axis further on, combined with each feature pair
/// (and, so that a surface without features still gets a map, with the axis correspondences a
/// third and two thirds of the way round). Each triplet defines a conformal map with an
/// area-distortion confidence (`Conformal_map`). A map is only right near its triplet: where it
/// sends a matched feature farther than `feature_break_radius` from the feature's partner (often
/// onto the mirror limb, where area distortion does not show), its confidence is zero within
/// half the feature's axis distance of the feature. The maps are then chosen and blended as in
/// `blended_intrinsic_map()` (covering sets grown from the most confident and most consistent
/// maps, the set of best coverage less isometric distortion, per-point confidence-weighted
/// mode), and the map is carried to the input vertices.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param a the analysis of the source surface
/// \param b the analysis of the target surface
/// \param alignment the alignment of an axis of `a` with an axis of `b`
///   (`align_symmetry_axes()` on their descriptors)
/// \param np optional named parameters among the ones listed below, and those of
///   `blend_triplet_maps()` (`maximum_number_of_blended_maps`, `confidence_smoothing_iterations`,
///   and the refinement: `number_of_refinement_iterations`, `number_of_refinement_landmarks`,
///   `refinement_radius`, `refinement_scale_radius`, `refinement_scale_stiffness`;
///   `extremity_refit_radius`)
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{feature_persistence}
///     \cgalParamDescription{smallest persistence of a feature point, as a fraction of sqrt(area)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.05}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_number_of_axis_features}
///     \cgalParamDescription{largest number of feature points per surface (the most persistent)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{16}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_feature_pair_cost}
///     \cgalParamDescription{largest cost of a feature pair}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.15}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_persistence_ratio_weight}
///     \cgalParamDescription{weight of |ln(p1 / p2)|, the log-ratio of the two features'
///       persistences, in the cost of a feature pair (0: the distance profiles alone)}
///     \cgalParamType{`double`, finite and not negative}
///     \cgalParamDefault{0.01}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_break_radius}
///     \cgalParamDescription{distance (fraction of sqrt(area) of the target) beyond which a
///       conformal map that sends a matched feature away from its partner loses its confidence
///       around that feature}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{on_plane_feature_distance}
///     \cgalParamDescription{distance (fraction of sqrt(area)) from a feature to its mirror image
///       below which the feature lies on the symmetry plane (a tail) and may pair across sides,
///       when its distance from the axis less its persistence is below it too (not a hand held
///       near the plane)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.05}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_triplet_axis_points}
///     \cgalParamDescription{the number M of axis points the triplets are built on}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{50}
///   \cgalParamNEnd
///   \cgalParamNBegin{triplet_axis_spacing}
///     \cgalParamDescription{distance along the axis between the two axis points of a triplet,
///       as a fraction of the number of axis correspondences}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{given_feature_pairs}
///     \cgalParamDescription{feature correspondences in place of cF (known landmarks off the
///       axis, or the ground truth in the benchmark's stage ablation): pairs of input vertex
///       indices of the source and target surfaces; they become the features, paired in order}
///     \cgalParamType{`std::vector<std::pair<std::size_t, std::size_t>>`}
///     \cgalParamDefault{empty: the features and cF are found}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the map with the features, cF and the blended triplets; `alignment` is copied in.
/// \throws std::invalid_argument when the alignment has fewer than 3 vertex pairs or does not
///   refer to axes of `a` and `b`, when a given feature pair refers to a vertex out of range, or
///   when `feature_persistence_ratio_weight` is negative or not finite
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Surface_correspondence<TriangleMesh>
extrapolate_correspondences(const Surface_analysis<TriangleMesh>& a, const Surface_analysis<TriangleMesh>& b,
                            const Axis_alignment& alignment,
                            const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  const Dense_map_settings dense_map = Dense_map_settings::from_named_parameters(np);
  Surface_correspondence<TriangleMesh> out(a.input_mesh(), b.input_mesh());
  Blended_map<TriangleMesh> blended(a.input_mesh(), b.input_mesh());
  std::vector<internal::Point3> points = internal::extrapolate_on_work_meshes(
    a, b, alignment, Extrapolation_settings::from_named_parameters(np), dense_map, out, blended);
  internal::refine_and_carry_to_input(points, a.work_mesh(), a.conformal_surface(), b.work_mesh(),
                                      b.conformal_surface(), dense_map, blended);
  out.map = blended.map;
  out.timings.insert(out.timings.end(), blended.timings.begin(), blended.timings.end());
  return out;
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_EXTRAPOLATE_CORRESPONDENCES_H
