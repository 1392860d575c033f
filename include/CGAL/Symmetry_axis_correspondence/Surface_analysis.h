// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_ANALYSIS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_ANALYSIS_H

#include <CGAL/Symmetry_axis_correspondence/Axis_descriptors.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/analysis_parameters.h>
#include <CGAL/Symmetry_axis_correspondence/internal/vertex_neighbours.h>
#include <CGAL/extract_symmetry_axes.h>

#include <CGAL/Real_timer.h>

#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief Everything the symmetry-axis method computes on one surface before it meets another:
/// the work mesh, its conformal analysis (geodesic solver, samples, features, flattening), its
/// symmetry axes and their descriptors.
///
/// Computed once per surface and reused for every pair the surface takes part in
/// (`find_surface_correspondence()` taking two analyses). Not copyable; the input mesh must
/// outlive the object.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
template <class TriangleMesh>
class Surface_analysis
{
public:
  /// the point type of the meshes
  using Point = typename Work_mesh<TriangleMesh>::Point;

  /// \brief analyses `input`: builds its work mesh, its `Conformal_surface`, extracts its
  /// symmetry axes with `extract_symmetry_axes()` (extrinsic, or intrinsic when no plane is
  /// accepted, reusing the conformal analysis) and computes their descriptors with
  /// `compute_axis_descriptors()`.
  ///
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param input a closed, connected, manifold genus-zero triangle mesh
  /// \param np named parameters of `Work_mesh`, `Conformal_surface`, `extract_symmetry_axes()`
  ///   and `compute_axis_descriptors()`, passed to each
  /// \throws Input_error when the surface cannot have a genus-zero work mesh
  /// An analysis with no axis is valid (`axes()` empty); it cannot be aligned.
  template <class CGAL_NP_TEMPLATE_PARAMETERS>
  explicit Surface_analysis(const TriangleMesh& input, const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
  {
    const Work_mesh_settings work_settings = Work_mesh_settings::from_named_parameters(np);
    const typename Conformal_surface<TriangleMesh>::Feature_settings features =
      Conformal_surface<TriangleMesh>::Feature_settings::from_named_parameters(np);
    const Symmetry_axes_settings axes_settings = Symmetry_axes_settings::from_named_parameters(np);
    auto outputs = internal::Symmetry_axes_outputs<CGAL_NP_CLASS>::from_named_parameters(np);
    const Axis_descriptor_settings descriptor_settings = Axis_descriptor_settings::from_named_parameters(np);
    m_parameters = internal::analysis_parameters_text(work_settings, features, axes_settings, descriptor_settings);
    CGAL::Real_timer timer;
    timer.start();
    m_work = std::make_unique<Work_mesh<TriangleMesh>>(input, work_settings);
    m_timings.emplace_back("work mesh", timer.time());
    timer.reset();
    m_surface = std::make_unique<Conformal_surface<TriangleMesh>>(m_work->mesh(), features);
    m_timings.emplace_back("geodesics, features and flattening", timer.time());
    timer.reset();
    internal::symmetry_axes(*m_work, m_surface.get(), std::back_inserter(m_axes), axes_settings, features,
                            outputs.plane_candidates, outputs.timings);
    m_timings.emplace_back("symmetry axes", timer.time());
    timer.reset();
    if (!m_axes.empty())
      m_descriptors =
        compute_axis_descriptors(m_work->mesh(), m_axes, m_surface->features().samples, descriptor_settings);
    m_neighbours = internal::vertex_neighbours(m_work->mesh());
    m_timings.emplace_back("axis descriptors", timer.time());
  }

  Surface_analysis(const Surface_analysis&) = delete;
  Surface_analysis& operator=(const Surface_analysis&) = delete;

  /// the input mesh
  /// \returns the input mesh
  const TriangleMesh& input_mesh() const { return m_work->input_mesh(); }
  /// the work mesh (and the locations of the input vertices on it)
  /// \returns the work mesh (and the locations of the input vertices on it)
  const Work_mesh<TriangleMesh>& work_mesh() const { return *m_work; }
  /// the conformal analysis of the work mesh
  /// \returns the conformal analysis of the work mesh
  const Conformal_surface<TriangleMesh>& conformal_surface() const { return *m_surface; }
  /// the symmetry axes of the work mesh, best first
  /// \returns the symmetry axes of the work mesh, best first
  const std::vector<Symmetry_axis<Point>>& axes() const { return m_axes; }
  /// the descriptors of the axes (empty when there is no axis)
  /// \returns the descriptors of the axes (empty when there is no axis)
  const Axis_descriptors<Point>& axis_descriptors() const { return m_descriptors; }
  /// the neighbours of every work-mesh vertex, by vertex index
  /// \returns the neighbours of every work-mesh vertex, by vertex index
  const std::vector<std::vector<std::size_t>>& vertex_neighbours() const { return m_neighbours; }
  /// the seconds of each step of the analysis
  /// \returns the seconds of each step of the analysis
  const std::vector<std::pair<std::string, double>>& timings() const { return m_timings; }

private:
  template <class>
  friend struct internal::Analysis_io;
  Surface_analysis() = default; // filled by `internal::Analysis_io` from a saved analysis

  std::string m_parameters; // `internal::analysis_parameters_text()` of the settings it was made with
  std::unique_ptr<Work_mesh<TriangleMesh>> m_work;
  std::unique_ptr<Conformal_surface<TriangleMesh>> m_surface;
  std::vector<Symmetry_axis<Point>> m_axes;
  Axis_descriptors<Point> m_descriptors;
  std::vector<std::vector<std::size_t>> m_neighbours;
  std::vector<std::pair<std::string, double>> m_timings;
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_ANALYSIS_H
