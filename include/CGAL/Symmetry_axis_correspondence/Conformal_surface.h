// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_CONFORMAL_SURFACE_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_CONFORMAL_SURFACE_H

#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/Mid_edge_flattening.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>

#include <CGAL/Real_timer.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

namespace internal {
template <class TriangleMesh>
struct Analysis_io;
} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief Everything the conformal stages need to know about one closed genus-zero work mesh,
/// computed once and reused for every map the mesh takes part in: the geodesic solver, the
/// farthest-point samples with their distance fields, the average geodesic distance and its
/// feature points, the distance fields of the feature points, and the mid-edge flattening
/// punctured at the vertex of smallest AGD.
///
/// Vertices are designated by their index in the solver (the order of `vertices()`).
///
/// \tparam TriangleMesh a model of `FaceListGraph` (a closed genus-zero triangle mesh)
template <class TriangleMesh>
class Conformal_surface
{
public:
  /// the geodesic solver type
  using Solver = Geodesic_distance_solver<TriangleMesh>;
  /// the flattening type
  using Flattening = Mid_edge_flattening<TriangleMesh>;
  /// the settings of the geodesic features
  using Feature_settings = Geodesic_feature_settings<typename Solver::vertex_descriptor>;

  /// \brief analyses `mesh`, which must outlive the object.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param mesh a closed genus-zero triangle mesh (a work mesh)
  /// \param np optional named parameters of `compute_geodesic_features()`: `number_of_samples`,
  ///   `first_sample`, `maximum_number_of_features`, `feature_radius` (see
  ///   `Geodesic_feature_settings` for their defaults)
  template <class CGAL_NP_TEMPLATE_PARAMETERS>
  explicit Conformal_surface(const TriangleMesh& mesh, const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
    : Conformal_surface(mesh, Feature_settings::from_named_parameters(np))
  {}

  /// \brief analyses `mesh`, which must outlive the object, with the settings `settings` of its
  /// geodesic features.
  /// \param mesh a closed genus-zero triangle mesh (a work mesh)
  /// \param settings the settings of `compute_geodesic_features()`
  Conformal_surface(const TriangleMesh& mesh, const Feature_settings& settings)
    : m_mesh(mesh), m_solver(mesh),
      m_features(timed("geodesic features", [&] { return compute_geodesic_features(m_solver, settings); })),
      m_flattening(timed_flattening())
  {
    m_timings.emplace_back("flattening", m_flattening_timer.time());
    CGAL::Real_timer t;
    t.start();
    m_feature_distances = m_solver.distances_from_many_indices(m_features.features);
    m_timings.emplace_back("feature distances", t.time());
  }

  Conformal_surface(const Conformal_surface&) = delete;
  Conformal_surface& operator=(const Conformal_surface&) = delete;

  /// the mesh
  /// \returns the mesh
  const TriangleMesh& mesh() const { return m_mesh; }
  /// the geodesic solver (factored)
  /// \returns the geodesic solver (factored)
  const Solver& solver() const { return m_solver; }
  /// the samples, AGD and feature points
  /// \returns the samples, AGD and feature points
  const Geodesic_features& features() const { return m_features; }
  /// the feature points (vertex indices), by decreasing AGD
  /// \returns the feature points (vertex indices), by decreasing AGD
  const std::vector<std::size_t>& feature_points() const { return m_features.features; }
  /// `feature_distances()[k][i]`: geodesic distance from feature point `k` to vertex `i`
  /// \returns the distances, one row per feature point and one value per vertex index
  const std::vector<std::vector<double>>& feature_distances() const { return m_feature_distances; }
  /// the mid-edge flattening
  /// \returns the mid-edge flattening
  const Flattening& flattening() const { return m_flattening; }
  /// the surface area
  /// \returns the surface area
  double area() const { return m_solver.total_area(); }
  /// the time of each step of the construction, in seconds
  /// \returns the time of each step of the construction, in seconds
  const std::vector<std::pair<std::string, double>>& timings() const { return m_timings; }

private:
  template <class>
  friend struct internal::Analysis_io;
  // the analysis of `mesh` from its saved parts: the features and their distances, the state of
  // the solver's factored engine and the flattening's harmonic function (all checked against
  // `mesh` by the reader), so that neither factorisation is made again
  Conformal_surface(const TriangleMesh& mesh, internal::Factored_heat_state&& heat_state, Geodesic_features&& features,
                    const std::vector<double>& harmonic, std::vector<std::vector<double>>&& feature_distances,
                    std::vector<std::pair<std::string, double>> timings)
    : m_mesh(mesh), m_timings(std::move(timings)), m_solver(mesh, std::move(heat_state)),
      m_features(std::move(features)), m_flattening(loaded_flattening(harmonic)),
      m_feature_distances(std::move(feature_distances))
  {}

  template <class F>
  auto timed(const char* name, F&& f) -> decltype(f())
  {
    CGAL::Real_timer t;
    t.start();
    auto r = f();
    m_timings.emplace_back(name, t.time());
    return r;
  }

  // the flattening is not copyable: build it in place through a guaranteed-elided prvalue
  Flattening timed_flattening()
  {
    m_flattening_timer.start();
    return Flattening(m_mesh, m_solver.vertex(m_features.minimum));
  }
  Flattening loaded_flattening(const std::vector<double>& harmonic)
  {
    return Flattening(m_mesh, m_solver.vertex(m_features.minimum), harmonic);
  }

  const TriangleMesh& m_mesh;
  std::vector<std::pair<std::string, double>> m_timings;
  Solver m_solver;
  Geodesic_features m_features;
  CGAL::Real_timer m_flattening_timer;
  Flattening m_flattening;
  std::vector<std::vector<double>> m_feature_distances;
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_CONFORMAL_SURFACE_H
