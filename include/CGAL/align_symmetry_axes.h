// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_ALIGN_SYMMETRY_AXES_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_ALIGN_SYMMETRY_AXES_H

#include <CGAL/Symmetry_axis_correspondence/Axis_alignment.h>
#include <CGAL/Symmetry_axis_correspondence/Axis_descriptors.h>
#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>
#include <CGAL/Symmetry_axis_correspondence/internal/axis_alignment_search.h>
#include <CGAL/Symmetry_axis_correspondence/internal/landmark_alignment.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {


/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief aligns the symmetry axes of two meshes from their precomputed descriptors.
///
/// For every pair (A, B) of an axis of the first mesh and one of the second, both directions of
/// B and every start point on B, the dynamic time warping of Eq. 5 of the paper computes the
/// edit distance D between the descriptor strings (substitution cost: the L2 distance of the
/// descriptors; gap cost `gap_cost`; a one-to-many stretch costs the smaller of the two per
/// extra sample). The alignment of largest Q = (QAxis(A) QAxis(B))^a / (D + 1e-9) is kept (ties:
/// the first in the order axis of mesh 1, axis of mesh 2, forwards before backwards, smaller
/// start), with a = `axis_quality_exponent`, 1/2 by default: the geometric mean of the two QAxis
/// over D (a product of the QAxis below 0 counts as 0). The paper's Q (a = 1) weighs the
/// axes' QAxis as much as the alignment's evidence, and an intrinsic self-map gone wrong can
/// have a long zero set (a large QAxis) and win against a right axis of lower cost; a = 1/2
/// lets the cost decide more, a = 0 ignores the axes' quality.
/// The direction of the pair of axes kept is then checked on the curvature profiles alone (the
/// descriptor features after the distance histogram): when they align that pair in the other
/// direction at a cost D lower by more than the fraction `curvature_direction_margin`, the
/// alignment of the other direction is kept instead (`Axis_alignment::turned_by_curvature`). The
/// distance histograms are global: between shapes of other proportions (a gorilla and a person)
/// they change along the whole axis and can prefer the front-to-back turn of the body, which the
/// local curvature of the face, the chest and the back tells apart.
/// By default (`Cyclic_alignment::divide_and_conquer`) the costs of all start points of a pair
/// of axes come from Maes' divide and conquer in O(N^2 log N) time, in parallel over pairs and
/// directions; `Cyclic_alignment::every_start` warps every start point, sixteen at a time by a
/// vectorisable kernel, in O(N^3), in parallel over pairs, directions and start blocks. Both
/// give the same floating-point cost for every start, hence the same alignment. Each warping is
/// sequential, so the result is identical for any number of threads. Its path is converted to
/// one-to-one sample pairs (each one-to-many run replaced by its middle sample) and to work-mesh
/// vertex pairs (the nearest vertex of each sample; a pair whose vertex on either side already
/// appears is dropped).
///
/// \tparam Point the point type of the meshes.
/// \param d1 descriptors of the axes of the first mesh (the map goes from it to the second).
/// \param d2 descriptors of the axes of the second mesh.
/// \param np optional named parameters among the following:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{gap_cost}
///     \cgalParamDescription{the cost of an unmatched sample}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{axis_quality_exponent}
///     \cgalParamDescription{the exponent a of the product of the two QAxis in Q (1: the paper's Q)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{cyclic_alignment}
///     \cgalParamDescription{how the start points of each cyclic alignment are searched (same result)}
///     \cgalParamType{`Cyclic_alignment`}
///     \cgalParamDefault{`Cyclic_alignment::divide_and_conquer`}
///   \cgalParamNEnd
///   \cgalParamNBegin{curvature_direction_margin}
///     \cgalParamDescription{the fraction by which the curvature profiles alone must align the kept pair of
///       axes better in the other direction for that direction to be taken (1 or more: never)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.05}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \pre both have at least one axis of at least one sample.
/// \returns the best alignment, with its candidates and work-mesh vertex pairs (`work_vertex_pairs`;
///   `vertex_pairs` empty)
template <class Point, class CGAL_NP_TEMPLATE_PARAMETERS>
Axis_alignment align_symmetry_axes(const Axis_descriptors<Point>& d1, const Axis_descriptors<Point>& d2,
                                   const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  return internal::align_axis_descriptors(d1, d2, Axis_alignment_settings::from_named_parameters(np));
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief aligns the symmetry axes of two work meshes.
///
/// Builds a `Geodesic_distance_solver` and farthest-point samples (`number_of_samples`) of each
/// mesh, computes the axis descriptors (`compute_axis_descriptors()`) and aligns them (the
/// overload taking `Axis_descriptors`). To align one mesh with several others, compute its
/// descriptors once and use that overload.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (the work meshes the axes were extracted on).
/// \tparam Point its point type.
/// \param tm1,tm2 the meshes; the map goes from `tm1` to `tm2`.
/// \param axes1,axes2 their axes, e.g. from `extract_symmetry_axes()`.
/// \param np optional named parameters among the following:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_samples}
///     \cgalParamDescription{farthest-point samples of the geodesic-distance histograms}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{256}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_axis_samples}
///     \cgalParamDescription{see `compute_axis_descriptors()`}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{200}
///   \cgalParamNEnd
///   \cgalParamNBegin{histogram_weight}
///     \cgalParamDescription{see `compute_axis_descriptors()`}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{axis_curvature_weight}
///     \cgalParamDescription{see `compute_axis_descriptors()`}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{surface_curvature_weight}
///     \cgalParamDescription{see `compute_axis_descriptors()`}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{axis_quality_exponent}
///     \cgalParamDescription{see `align_symmetry_axes()` on descriptors}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{gap_cost}
///     \cgalParamDescription{the cost of an unmatched sample}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{cyclic_alignment}
///     \cgalParamDescription{see the overload taking descriptors}
///     \cgalParamType{`Cyclic_alignment`}
///     \cgalParamDefault{`Cyclic_alignment::divide_and_conquer`}
///   \cgalParamNEnd
///   \cgalParamNBegin{curvature_direction_margin}
///     \cgalParamDescription{see the overload taking descriptors}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.05}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the alignment, with `work_vertex_pairs` on the meshes given and `vertex_pairs` empty.
template <class TriangleMesh, class Point, class CGAL_NP_TEMPLATE_PARAMETERS>
Axis_alignment align_symmetry_axes(const TriangleMesh& tm1, const std::vector<Symmetry_axis<Point>>& axes1,
                                   const TriangleMesh& tm2, const std::vector<Symmetry_axis<Point>>& axes2,
                                   const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  CGAL::Real_timer timer;
  timer.start();
  const Geodesic_distance_solver<TriangleMesh> s1(tm1), s2(tm2);
  const Geodesic_samples g1 = compute_farthest_point_samples(s1, np);
  const Geodesic_samples g2 = compute_farthest_point_samples(s2, np);
  const double t_geodesics = timer.time();
  timer.reset();
  const Axis_descriptors<Point> d1 = compute_axis_descriptors(tm1, axes1, g1, np);
  const Axis_descriptors<Point> d2 = compute_axis_descriptors(tm2, axes2, g2, np);
  const double t_descriptors = timer.time();
  Axis_alignment result = align_symmetry_axes(d1, d2, np);
  result.timings.insert(result.timings.begin(), {{"geodesic samples", t_geodesics}, {"descriptors", t_descriptors}});
  return result;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief aligns the symmetry axes of two work meshes and reports the vertex pairs on the
/// input meshes too: see the overload taking the meshes. Each work vertex of a pair is carried
/// to its input vertex (`Work_mesh::input_vertex()`); pairs that become duplicates on the input
/// are dropped from `vertex_pairs`.
/// \param w1 the work mesh of the first surface (the map goes from it to the second)
/// \param axes1 its axes, e.g. from `extract_symmetry_axes()`
/// \param w2 the work mesh of the second surface
/// \param axes2 its axes
/// \param np the named parameters of the overload taking the meshes
/// \returns the alignment, with `work_vertex_pairs` on the work meshes and `vertex_pairs` on the
///   input meshes of `w1` and `w2`
template <class TriangleMesh, class Point, class CGAL_NP_TEMPLATE_PARAMETERS>
Axis_alignment align_symmetry_axes(const Work_mesh<TriangleMesh>& w1, const std::vector<Symmetry_axis<Point>>& axes1,
                                   const Work_mesh<TriangleMesh>& w2, const std::vector<Symmetry_axis<Point>>& axes2,
                                   const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  Axis_alignment result = align_symmetry_axes(w1.mesh(), axes1, w2.mesh(), axes2, np);
  internal::carry_pairs_to_input(w1, w2, result);
  return result;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief aligns the symmetry axes of two analysed surfaces (`align_symmetry_axes()` on their
/// descriptors) and carries the vertex pairs to the input meshes.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param a the analysis of the source surface
/// \param b the analysis of the target surface
/// \param np the named parameters of the overload taking descriptors (`gap_cost` and the
///   descriptor weights)
/// \returns the alignment, with `work_vertex_pairs` on the work meshes and `vertex_pairs` on
///   the input meshes
/// \throws std::invalid_argument when a surface has no symmetry axis
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Axis_alignment align_symmetry_axes(const Surface_analysis<TriangleMesh>& a, const Surface_analysis<TriangleMesh>& b,
                                   const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  Axis_alignment alignment = align_symmetry_axes(a.axis_descriptors(), b.axis_descriptors(), np);
  internal::carry_pairs_to_input(a.work_mesh(), b.work_mesh(), alignment);
  return alignment;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief builds the alignment of a symmetry axis of each surface from a few given
/// correspondences of points on the axes (landmarks), in place of `align_symmetry_axes()`.
///
/// For users who know some points of the symmetry axes (the tip of the nose, the navel, the
/// root of the tail) on both surfaces, and for the stage ablation of the benchmark (Figure 7 of
/// the paper: the extrapolation started from correct axis correspondences). The axis of each
/// surface nearest its landmarks (least mean geodesic distance) is chosen, each landmark is
/// moved to its nearest loop vertex, and the direction of the second axis is the one in which
/// the landmarks come in the same cyclic order as on the first (landmarks that break that order
/// are left out, fewest first). `number_of_axis_samples` points evenly spaced by arc length on
/// the first axis are then paired with the points of the second whose arc-length position is
/// interpolated linearly between the landmarks around them, and converted to one-to-one
/// vertex pairs as the alignment of `align_symmetry_axes()` is.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param a the analysis of the source surface
/// \param b the analysis of the target surface
/// \param landmarks pairs (vertex of the input mesh of `a`, vertex of the input mesh of `b`)
///   of corresponding points on the symmetry axes, as vertex indices; at least 3
/// \param np optional named parameters among the ones listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_axis_samples}
///     \cgalParamDescription{the number of evenly spaced points of the first axis that are paired}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{200}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the alignment, with `work_vertex_pairs` on the work meshes and `vertex_pairs` on the
///   input meshes; `sample_pairs` and `warping_pairs` index the evenly spaced points of the
///   two axes, `cost` is the mean geodesic distance of the landmarks from the chosen axes over
///   sqrt(area), `score` is 0 and `candidates` is empty
/// \throws std::invalid_argument when a surface has no axis, a vertex index is out of range, or
///   fewer than 3 landmarks are left in a consistent order
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Axis_alignment align_symmetry_axes_through_landmarks(const Surface_analysis<TriangleMesh>& a,
                                                     const Surface_analysis<TriangleMesh>& b,
                                                     const std::vector<std::pair<std::size_t, std::size_t>>& landmarks,
                                                     const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  return internal::align_through_landmarks(a, b, landmarks,
                                           Axis_descriptor_settings::from_named_parameters(np).number_of_axis_samples);
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_ALIGN_SYMMETRY_AXES_H
