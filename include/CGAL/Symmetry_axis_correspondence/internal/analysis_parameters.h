// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANALYSIS_PARAMETERS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANALYSIS_PARAMETERS_H

// Every setting that changes a `Surface_analysis`, as one line of `name=value` pairs (doubles
// to 17 digits): recorded in a saved analysis, compared when it is loaded, and hashed into the
// names of cached analyses.

#include <CGAL/Symmetry_axis_correspondence/Axis_descriptors.h>
#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>

#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

template <class VertexDescriptor>
std::string analysis_parameters_text(const Work_mesh_settings& w, const Geodesic_feature_settings<VertexDescriptor>& f,
                                     const Symmetry_axes_settings& a, const Axis_descriptor_settings& d)
{
  std::ostringstream s;
  s << std::setprecision(std::numeric_limits<double>::max_digits10);
  s << "wrap_method=" << to_string(w.wrap_method) << " wrap_resolution=" << w.wrap_resolution
    << " number_of_work_vertices=" << w.number_of_work_vertices
    << " shrink_wrap_remeshing_iterations=" << w.shrink_wrap_remeshing_iterations
    << " alpha_wrap_remeshing_iterations=" << w.alpha_wrap_remeshing_iterations
    << " work_mesh_tolerance=" << w.work_mesh_tolerance
    << " number_of_remeshing_iterations=" << w.number_of_remeshing_iterations << " fill_holes=" << w.fill_holes
    << " allow_higher_genus=" << w.allow_higher_genus << " wrap_mode=" << to_string(w.wrap_mode)
    << " maximum_remeshing_growth=" << w.maximum_remeshing_growth;
  s << " number_of_samples=" << f.number_of_samples << " first_sample=" << (f.first_sample ? "given" : "none")
    << " maximum_number_of_features=" << f.maximum_number_of_features << " feature_radius=" << f.feature_radius;
  s << " symmetry_kind_selection=" << int(a.symmetry_kind_selection) << " symmetry_threshold=" << a.symmetry_threshold
    << " relative_symmetry_threshold=" << a.relative_symmetry_threshold
    << " number_of_symmetry_samples=" << a.number_of_symmetry_samples
    << " maximum_number_of_symmetry_maps=" << a.maximum_number_of_symmetry_maps
    << " number_of_symmetry_eigenvectors=" << a.number_of_symmetry_eigenvectors
    << " maximum_number_of_blended_maps=" << a.maximum_number_of_blended_maps
    << " consistency_radius=" << a.consistency_radius;
  s << " number_of_axis_samples=" << d.number_of_axis_samples << " histogram_weight=" << d.histogram_weight
    << " axis_curvature_weight=" << d.axis_curvature_weight << " surface_curvature_weight=" << d.surface_curvature_weight;
  return s.str();
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANALYSIS_PARAMETERS_H
