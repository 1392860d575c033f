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

// axis alignment (issue 6)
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

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_PARAMETERS_H
