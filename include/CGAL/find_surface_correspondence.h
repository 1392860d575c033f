// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_FIND_SURFACE_CORRESPONDENCE_H
#define CGAL_FIND_SURFACE_CORRESPONDENCE_H

/// \file find_surface_correspondence.h
/// The symmetry-axis method end to end (`find_surface_correspondence()`): the alignment of the
/// axes, their extrapolation to a dense map, and the choice between that map and the pair's
/// Blended Intrinsic Maps.

#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/carry_to_input.h>
#include <CGAL/Symmetry_axis_correspondence/internal/extrapolation.h>
#include <CGAL/Symmetry_axis_correspondence/run_both.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>
#include <CGAL/align_symmetry_axes.h>
#include <CGAL/blended_intrinsic_map.h>
#include <CGAL/extrapolate_correspondences.h>

#include <CGAL/Real_timer.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The settings of `find_surface_correspondence()` beyond those of its stages; each
/// member's initial value is the default of the named parameter of the same name.
struct Correspondence_settings
{
  /// whether the pair's Blended Intrinsic Maps are computed too and kept when more confident
  bool blended_intrinsic_map_fallback = true;
  /// the mean distance between the images of the two maps, over the square root of the target's
  /// area, above which the symmetry-axis map is kept whatever the two confidences
  double fallback_disagreement = 0.215;
  /// known correspondences of points on the axes (input vertex pairs) to align through (empty:
  /// the axes are aligned by their descriptors)
  std::vector<std::pair<std::size_t, std::size_t>> axis_landmarks;

  /// \brief reads the named parameters, each absent one taking the member's initial value.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param np the named parameters
  /// \returns the settings
  template <class NamedParameters>
  static Correspondence_settings from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Correspondence_settings s;
    s.blended_intrinsic_map_fallback =
      choose_parameter(get_parameter(np, internal_np::blended_intrinsic_map_fallback), s.blended_intrinsic_map_fallback);
    s.fallback_disagreement =
      choose_parameter(get_parameter(np, internal_np::fallback_disagreement), s.fallback_disagreement);
    s.axis_landmarks = choose_parameter(get_parameter(np, internal_np::axis_landmarks), s.axis_landmarks);
    return s;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes a dense map between two analysed surfaces by the symmetry-axis method:
/// aligns their axes (`align_symmetry_axes()` on the descriptors of the analyses) and
/// extrapolates the alignment (`extrapolate_correspondences()`).
///
/// Use this overload to map one surface to several others: each analysis is computed once.
///
/// <b>Fallback.</b> A map built on a wrong axis (an intrinsic self-map gone astray on a posed
/// shape) or on a poor alignment is wrong nearly everywhere, and its confidence, the
/// area-weighted mean area-distortion confidence of the blend, falls with it, well below the
/// confidence of the pair's Blended Intrinsic Maps. Unless `blended_intrinsic_map_fallback` is `false`, the pair's Blended
/// Intrinsic Maps (`blended_intrinsic_map()` on the analyses' work meshes and conformal
/// surfaces, so at the cost of its candidate maps only) are computed too, and the map of higher
/// confidence is kept; `method` says which, and both confidences are reported. They need 3
/// feature points on each surface: with fewer, the symmetry-axis map is kept and
/// `blended_intrinsic_map_confidence` stays -1.
///
/// Two maps that disagree as a whole, one of them turned front to back or upside down, can have
/// the same confidence: between shapes of other proportions (a gorilla and a person) the
/// distortion of the right map is as large as that of the wrong one. When the mean distance
/// between the images of the two blends exceeds `fallback_disagreement` times the square root of
/// the target's area, the symmetry-axis map, whose direction the curvature profiles of the axes
/// checked, is kept whatever the confidences (`map_disagreement` reports the distance).
///
/// \param a the analysis of the source surface
/// \param b the analysis of the target surface
/// \param np named parameters of `align_symmetry_axes()`, `extrapolate_correspondences()` and
///   `blended_intrinsic_map()`, and:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{blended_intrinsic_map_fallback}
///     \cgalParamDescription{whether the Blended Intrinsic Maps of the pair are computed too and
///       kept when more confident than the symmetry-axis map}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{fallback_disagreement}
///     \cgalParamDescription{the mean distance between the images of the symmetry-axis and Blended
///       Intrinsic Maps blends, over the square root of the target's area, above which the
///       symmetry-axis map is kept whatever the confidences (infinity: always the more confident)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.215}
///   \cgalParamNEnd
///   \cgalParamNBegin{axis_landmarks}
///     \cgalParamDescription{known correspondences of points on the symmetry axes (pairs of
///       input vertex indices, at least 3): the alignment is built through them by
///       `align_symmetry_axes_through_landmarks()` instead of by `align_symmetry_axes()`}
///     \cgalParamType{`std::vector<std::pair<std::size_t, std::size_t>>`}
///     \cgalParamDefault{empty}
///   \cgalParamNEnd
///   \cgalParamNBegin{given_feature_pairs}
///     \cgalParamDescription{known feature correspondences in place of cF (see
///       `extrapolate_correspondences()`)}
///     \cgalParamType{`std::vector<std::pair<std::size_t, std::size_t>>`}
///     \cgalParamDefault{empty}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the map from the input vertices of `a` to the input mesh of `b` with the alignment
///   (its `vertex_pairs` on the input vertices), the features, cF, the blended triplets, the
///   confidences, the method kept and the time of each pairwise step. The output does not
///   depend on the number of threads.
/// \throws No_symmetry_error when a surface has no symmetry axis, or when the axes align in fewer
///   than 3 points without the Blended Intrinsic Maps to replace the map (with them, the map is
///   theirs and `symmetry_axis_confidence` is 0)
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Surface_correspondence<TriangleMesh>
find_surface_correspondence(const Surface_analysis<TriangleMesh>& a, const Surface_analysis<TriangleMesh>& b,
                            const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  const Correspondence_settings settings = Correspondence_settings::from_named_parameters(np);
  if (!(settings.fallback_disagreement >= 0.0))
    throw std::invalid_argument("find_surface_correspondence: fallback_disagreement must be non-negative");
  const Extrapolation_settings extrapolation = Extrapolation_settings::from_named_parameters(np);
  const Dense_map_settings dense_map = Dense_map_settings::from_named_parameters(np);
  if (a.axes().empty())
    throw No_symmetry_error(0, "find_surface_correspondence: the source surface has no reflective symmetry axis");
  if (b.axes().empty())
    throw No_symmetry_error(1, "find_surface_correspondence: the target surface has no reflective symmetry axis");
  const std::vector<std::pair<std::size_t, std::size_t>>& landmarks = settings.axis_landmarks;
  CGAL::Real_timer timer;
  timer.start();
  Axis_alignment alignment;
  if (landmarks.empty()) {
    alignment = align_symmetry_axes(a, b, np);
  } else {
    alignment = align_symmetry_axes_through_landmarks(a, b, landmarks, np);
  }
  const double t_align = timer.time();
  Surface_correspondence<TriangleMesh> out(a.input_mesh(), b.input_mesh());
  Blended_map<TriangleMesh> kept(a.input_mesh(), b.input_mesh());
  const bool fallback_possible = settings.blended_intrinsic_map_fallback &&
                                 a.conformal_surface().feature_points().size() >= 3 &&
                                 b.conformal_surface().feature_points().size() >= 3;
  std::vector<internal::Point3> points;
  if (alignment.work_vertex_pairs.size() >= 3)
    points = internal::extrapolate_on_work_meshes(a, b, alignment, extrapolation, dense_map, out, kept);
  else if (fallback_possible) // no symmetry-axis map: the Blended Intrinsic Maps are kept below
    out.alignment = alignment;
  else
    throw No_symmetry_error(0, "find_surface_correspondence: the symmetry axes of the two surfaces align in " +
                                 std::to_string(alignment.work_vertex_pairs.size()) + " points, 3 are needed");
  out.timings.insert(out.timings.begin(), {"axis alignment", t_align});
  out.timings.insert(out.timings.end(), kept.timings.begin(), kept.timings.end());
  kept.timings.clear();
  std::string prefix;
  if (fallback_possible) {
    // the two blends are compared before refinement (which does not change their confidence),
    // and only the one kept is refined and carried to the input
    Blended_map<TriangleMesh> bim(a.input_mesh(), b.input_mesh());
    std::vector<internal::Point3> bim_points =
      internal::blended_intrinsic_map_on_work_meshes(
      a.conformal_surface(), b.conformal_surface(), Blended_intrinsic_map_settings::from_named_parameters(np), dense_map, bim);
    for (const auto& t : bim.timings)
      out.timings.emplace_back("fallback: " + t.first, t.second);
    bim.timings.clear();
    out.blended_intrinsic_map_confidence = bim.mean_confidence;
    if (!points.empty())
      out.map_disagreement =
        internal::mean_image_distance(points, bim_points) / std::sqrt(b.conformal_surface().area());
    const bool disagree = !(out.map_disagreement <= settings.fallback_disagreement);
    if (points.empty() || (bim.mean_confidence > out.confidence && !disagree)) {
      out.confidence = bim.mean_confidence;
      out.method = Correspondence_method::blended_intrinsic_maps;
      kept = std::move(bim);
      points = std::move(bim_points);
      prefix = "fallback: ";
    }
  }
  internal::refine_and_carry_to_input(points, a.work_mesh(), a.conformal_surface(), b.work_mesh(),
                                      b.conformal_surface(), dense_map, kept);
  out.map = std::move(kept.map);
  out.work_map = std::move(kept.work_map);
  for (const auto& t : kept.timings)
    out.timings.emplace_back(prefix + t.first, t.second);
  return out;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes a dense map between two surfaces by the symmetry-axis method of Liu, Kim and
/// Funkhouser (2012), from the input meshes to the map on their vertices.
///
/// Analyses both surfaces, at once (`Surface_analysis`: work mesh, geodesics, flattening,
/// symmetry axes, axis descriptors) and runs the overload taking the analyses; the per-surface
/// steps appear first in `timings`, prefixed `"A: "` and `"B: "` (the two analyses overlap in
/// time). When both surfaces are unusable, the error is the source's.
///
/// \param tm1 the source surface: a connected, manifold, genus-zero triangle mesh
/// \param tm2 the target surface, of the same kind
/// \param np named parameters of `Surface_analysis` and of the overload taking the analyses
///   (`blended_intrinsic_map_fallback` among them)
/// \throws Input_error when a surface cannot have a genus-zero work mesh
/// \throws No_symmetry_error when a surface has no symmetry axis
/// \returns the map on the input vertices of `tm1`, with the alignment, the features and the
///   timings, without `work_map` (the work meshes end with the call)
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Surface_correspondence<TriangleMesh> find_surface_correspondence(const TriangleMesh& tm1, const TriangleMesh& tm2,
                                                                 const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  std::optional<Surface_analysis<TriangleMesh>> analysis_a, analysis_b;
  run_both([&] { analysis_a.emplace(tm1, np); }, [&] { analysis_b.emplace(tm2, np); });
  const Surface_analysis<TriangleMesh>& a = *analysis_a;
  const Surface_analysis<TriangleMesh>& b = *analysis_b;
  Surface_correspondence<TriangleMesh> out = find_surface_correspondence(a, b, np);
  std::vector<std::pair<std::string, double>> t;
  for (const auto& x : a.timings())
    t.emplace_back("A: " + x.first, x.second);
  for (const auto& x : b.timings())
    t.emplace_back("B: " + x.first, x.second);
  out.timings.insert(out.timings.begin(), t.begin(), t.end());
  out.work_map.reset(); // its work meshes end with this call
  return out;
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_FIND_SURFACE_CORRESPONDENCE_H
