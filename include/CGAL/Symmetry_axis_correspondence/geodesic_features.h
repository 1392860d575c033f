// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_GEODESIC_FEATURES_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_GEODESIC_FEATURES_H

#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/internal/geodesics_features.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <vector>

/// \file geodesic_features.h
/// Farthest-point sampling, sample Voronoi areas, the average geodesic distance (AGD) and its
/// extrema, computed from the distance fields of a `Geodesic_distance_solver`.

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief The settings of the geodesic features of a mesh (`compute_farthest_point_samples()`,
/// `compute_agd_feature_points()`, `compute_geodesic_features()`, `Conformal_surface`): each
/// member's initial value is the default of the named parameter of the same name.
/// \tparam VertexDescriptor the vertex descriptor of the mesh (`Solver::vertex_descriptor`)
template <class VertexDescriptor>
struct Geodesic_feature_settings
{
  /// the number of farthest-point samples (all the vertices if there are fewer)
  std::size_t number_of_samples = 256;
  /// the vertex the farthest-point sampling starts from (none: the vertex of index 0)
  std::optional<VertexDescriptor> first_sample;
  /// the largest number of AGD feature points
  std::size_t maximum_number_of_features = 10;
  /// the geodesic radius, as a fraction of sqrt(area), within which an AGD maximum must
  /// dominate to be a feature point
  double feature_radius = 0.1;

  /// \brief reads the named parameters of the geodesic features, each absent one taking the
  /// member's initial value.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param np the named parameters
  /// \returns the settings
  template <class NamedParameters>
  static Geodesic_feature_settings from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Geodesic_feature_settings s;
    s.number_of_samples = static_cast<std::size_t>(
      choose_parameter(get_parameter(np, internal_np::number_of_samples), s.number_of_samples));
    s.first_sample = choose_parameter(get_parameter(np, internal_np::first_sample), s.first_sample);
    s.maximum_number_of_features = static_cast<std::size_t>(
      choose_parameter(get_parameter(np, internal_np::maximum_number_of_features), s.maximum_number_of_features));
    s.feature_radius =
      static_cast<double>(choose_parameter(get_parameter(np, internal_np::feature_radius), s.feature_radius));
    return s;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief Farthest-point samples of a mesh with their distance fields and geodesic Voronoi areas.
///
/// All vertices are designated by their index in the solver's distance fields.
struct Geodesic_samples
{
  /// The sampled vertices, in the order they were chosen; `samples[0]` is the first sample.
  std::vector<std::size_t> samples;
  /// `covering_radii[k]` is the covering radius after `k + 1` samples: the largest distance
  /// from a vertex to its nearest sample among `samples[0..k]`. The sequence is non-increasing.
  std::vector<double> covering_radii;
  /// `distances[j][i]` is the estimated geodesic distance from `samples[j]` to vertex `i`.
  std::vector<std::vector<double>> distances;
  /// `nearest_sample[i]` is the position `j` in `samples` of the sample nearest to vertex `i`
  /// (the smallest such `j` on ties).
  std::vector<std::size_t> nearest_sample;
  /// `voronoi_areas[j]` is the area A_j of the geodesic Voronoi cell of `samples[j]`: the sum of
  /// the barycentric areas of the vertices whose nearest sample is `samples[j]`. They sum to
  /// `total_area`.
  std::vector<double> voronoi_areas;
  /// The surface area.
  double total_area = 0.0;
  /// The number of distance fields `compute_farthest_point_samples()` solved: one per sample plus
  /// the speculative fields of predicted samples that were not chosen (wasted work).
  std::size_t number_of_solved_fields = 0;
  /// The number of samples whose field had been solved speculatively, in the block of an earlier
  /// sample, rather than in a block of its own.
  std::size_t number_of_predicted_samples = 0;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief The result of `compute_geodesic_features()`: samples, AGD and its extrema.
struct Geodesic_features
{
  /// The farthest-point samples.
  Geodesic_samples samples;
  /// The average geodesic distance of every vertex (see `compute_average_geodesic_distance()`).
  std::vector<double> agd;
  /// The AGD feature points, by decreasing AGD (see `compute_agd_feature_points()`).
  std::vector<std::size_t> features;
  /// The vertex of smallest AGD (see `agd_minimum()`).
  std::size_t minimum = 0;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes farthest-point samples in the heat-method geodesic metric of `solver`.
///
/// The first sample is `first_sample`; each next sample is the vertex farthest from all the
/// samples so far (the smallest vertex index on ties). This is deterministic. The distance
/// fields are kept in the result for later use (AGD, descriptors). The sampling stops early if
/// every vertex is a sample.
///
/// The choice of a sample needs the fields of all earlier ones, but the solves are not run one
/// after the other: with the field of the next sample, those of the samples predicted to follow
/// it (the farthest points when the unknown distances from the predicted samples are replaced
/// by Euclidean distances) are solved in the same call to `distances_from_many_indices()`, as a
/// block, in parallel. A predicted field is used only if that vertex is indeed chosen later;
/// since every field is bit-identical to its single-source query, the result is exactly that of
/// the sequential algorithm, whatever the predictions and the number of threads.
///
/// \tparam Solver an instance of `Geodesic_distance_solver`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
///
/// \param solver the distance solver of the mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_samples}
///     \cgalParamDescription{the number of samples (a parameter of
///       `CGAL::Symmetry_axis_correspondence::parameters`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{256, or the number of vertices if smaller}
///   \cgalParamNEnd
///   \cgalParamNBegin{first_sample}
///     \cgalParamDescription{the vertex the sampling starts from (a parameter of
///       `CGAL::Symmetry_axis_correspondence::parameters`)}
///     \cgalParamType{`Solver::vertex_descriptor`}
///     \cgalParamDefault{the vertex of index 0}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \pre `number_of_samples >= 1`
/// \returns the samples, their distance fields and Voronoi areas
template <class Solver, class CGAL_NP_TEMPLATE_PARAMETERS>
Geodesic_samples compute_farthest_point_samples(const Solver& solver,
                                                const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  return compute_farthest_point_samples(
    solver, Geodesic_feature_settings<typename Solver::vertex_descriptor>::from_named_parameters(np));
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes farthest-point samples as the overload taking named parameters, with the
/// settings `settings` (`number_of_samples` and `first_sample` are used).
/// \tparam Solver an instance of `Geodesic_distance_solver`
/// \param solver the distance solver of the mesh
/// \param settings the settings
/// \pre `settings.number_of_samples >= 1`
/// \returns the samples, their distance fields and Voronoi areas
template <class Solver>
Geodesic_samples
compute_farthest_point_samples(const Solver& solver,
                               const Geodesic_feature_settings<typename Solver::vertex_descriptor>& settings)
{
  const std::size_t n = solver.number_of_vertices();
  const std::size_t wanted = settings.number_of_samples;
  if (wanted < 1)
    throw std::invalid_argument("compute_farthest_point_samples: number_of_samples must be >= 1");
  const std::size_t count = (std::min)(wanted, n);
  const typename Solver::vertex_descriptor first =
    settings.first_sample ? *settings.first_sample : solver.vertex(0);

  Geodesic_samples result;
  result.total_area = solver.total_area();
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  std::vector<char> chosen(n, 0);
  result.nearest_sample.assign(n, 0);
  std::size_t next = solver.index(first);
  if (next >= n || !(solver.vertex(next) == first))
    throw std::invalid_argument("compute_farthest_point_samples: first_sample is not a vertex");

  // Speculation: fields solved per block (the next sample and its predicted followers), and the
  // fields solved but not used yet, kept while they may still be chosen.
  const std::size_t block = 8, kept = 4 * block;
  std::vector<std::array<double, 3>> position(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = solver.point(i);
    position[i] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
  std::vector<std::size_t> cached_vertex;
  std::vector<std::vector<double>> cached_field;
  std::vector<double> predicted_nearest;
  std::vector<char> predicted(n, 0);

  while (result.samples.size() < count) {
    const std::size_t j = result.samples.size();
    std::size_t slot = std::find(cached_vertex.begin(), cached_vertex.end(), next) - cached_vertex.begin();
    if (slot < cached_vertex.size()) {
      ++result.number_of_predicted_samples;
    } else {
      // The block: next, then greedily the farthest vertex under min(nearest, Euclidean distance
      // to next and to the vertices predicted so far), up to the number of samples still wanted.
      std::vector<std::size_t> sources(1, next);
      std::vector<std::size_t> marked(1, next);
      predicted[next] = 1;
      predicted_nearest = nearest;
      std::size_t last = next;
      for (std::size_t ahead = 1; sources.size() < block && j + ahead < count; ++ahead) {
        const std::array<double, 3>& q = position[last];
        std::size_t best = n;
        for (std::size_t i = 0; i < n; ++i) {
          const double dx = position[i][0] - q[0], dy = position[i][1] - q[1], dz = position[i][2] - q[2];
          const double e = std::sqrt(dx * dx + dy * dy + dz * dz);
          if (e < predicted_nearest[i])
            predicted_nearest[i] = e;
          if (!chosen[i] && !predicted[i] && (best == n || predicted_nearest[i] > predicted_nearest[best]))
            best = i;
        }
        if (best == n)
          break;
        predicted[best] = 1;
        marked.push_back(best);
        last = best;
        if (std::find(cached_vertex.begin(), cached_vertex.end(), best) == cached_vertex.end())
          sources.push_back(best);
      }
      for (std::size_t v : marked)
        predicted[v] = 0;
      std::vector<std::vector<double>> fields = solver.distances_from_many_indices(sources);
      result.number_of_solved_fields += sources.size();
      for (std::size_t k = 0; k < sources.size(); ++k) {
        cached_vertex.push_back(sources[k]);
        cached_field.push_back(std::move(fields[k]));
      }
      slot = cached_vertex.size() - sources.size();
    }
    result.samples.push_back(next);
    chosen[next] = 1;
    result.distances.push_back(std::move(cached_field[slot]));
    cached_vertex.erase(cached_vertex.begin() + slot);
    cached_field.erase(cached_field.begin() + slot);
    if (cached_vertex.size() > kept) { // the oldest mispredictions are the least likely chosen
      const std::size_t drop = cached_vertex.size() - kept;
      cached_vertex.erase(cached_vertex.begin(), cached_vertex.begin() + drop);
      cached_field.erase(cached_field.begin(), cached_field.begin() + drop);
    }
    const std::vector<double>& d = result.distances.back();
    double radius = 0.0;
    std::size_t farthest = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (d[i] < nearest[i]) {
        nearest[i] = d[i];
        result.nearest_sample[i] = j;
      }
      if (chosen[i])
        nearest[i] = 0.0; // a sample is at distance 0 from itself, whatever the heat error
      if (nearest[i] > radius)
        radius = nearest[i];
      if (!chosen[i] && (farthest == n || nearest[i] > nearest[farthest]))
        farthest = i;
    }
    for (std::size_t k = 0; k <= j; ++k)
      result.nearest_sample[result.samples[k]] = k;
    result.covering_radii.push_back(radius);
    if (farthest == n)
      break;
    next = farthest;
  }
  result.voronoi_areas.assign(result.samples.size(), 0.0);
  const std::vector<double>& area = solver.vertex_areas();
  for (std::size_t i = 0; i < n; ++i)
    result.voronoi_areas[result.nearest_sample[i]] += area[i];
  return result;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the average geodesic distance of every vertex from farthest-point samples.
///
/// With samples \f$ s_j \f$, Voronoi areas \f$ A_j \f$ and total area \f$ A = \sum_j A_j \f$,
/// \f[ \mathrm{AGD}(v) = \frac{\sum_j d(v, s_j)\, A_j}{A \sqrt{A}}, \f]
/// the area-weighted mean geodesic distance from `v` to the surface, in units of
/// \f$ \sqrt{A} \f$. (Dividing \f$ \sum_j d\,A_j \f$ by \f$ \sqrt{A} \f$ only would not be
/// scale-invariant; the extra division by \f$ A \f$ makes the value invariant under scaling
/// and independent of the number of samples.) It is large at
/// the tips of protrusions and smallest near the "centre" of the surface.
///
/// \returns one value per vertex index
/// \param samples farthest-point samples with their distance fields and Voronoi areas
template <class SamplesType = Geodesic_samples>
std::vector<double> compute_average_geodesic_distance(const SamplesType& samples)
{
  if (samples.samples.empty())
    throw std::invalid_argument("compute_average_geodesic_distance: no samples");
  const std::size_t n = samples.distances.front().size();
  std::vector<double> agd(n, 0.0);
  for (std::size_t j = 0; j < samples.samples.size(); ++j) {
    const double a = samples.voronoi_areas[j];
    const std::vector<double>& d = samples.distances[j];
    for (std::size_t i = 0; i < n; ++i)
      agd[i] += a * d[i];
  }
  const double norm = samples.total_area * std::sqrt(samples.total_area);
  for (double& x : agd)
    x /= norm;
  return agd;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief returns the vertex of smallest value of `agd` (the smallest index on ties).
///
/// It is the natural puncture of the mesh for the conformal flattening (the point "most
/// inside"), and the natural start of a sampling.
/// \param agd one value per vertex index, e.g. from `compute_average_geodesic_distance()`
/// \returns the index of the vertex of smallest AGD
inline std::size_t agd_minimum(const std::vector<double>& agd)
{
  if (agd.empty())
    throw std::invalid_argument("agd_minimum: empty field");
  std::size_t best = 0;
  for (std::size_t i = 1; i < agd.size(); ++i)
    if (agd[i] < agd[best])
      best = i;
  return best;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the AGD feature points: the vertices whose AGD is the largest within a
/// geodesic ball of radius `feature_radius`·\f$ \sqrt{A} \f$ around them.
///
/// Candidates are the strict local maxima of `agd` over the 1-ring (ties broken by the smaller
/// index). They are examined by decreasing AGD; a candidate is kept if no vertex at heat-method
/// distance below the radius has a higher AGD. Its distance field is solved for that purpose
/// (several candidates at a time, in parallel; the result does not depend on the number of
/// threads). The examination stops when `maximum_number_of_features` points are kept.
///
/// \tparam Solver an instance of `Geodesic_distance_solver`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
///
/// \param solver the distance solver of the mesh
/// \param agd one value per vertex index, e.g. from `compute_average_geodesic_distance()`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{feature_radius}
///     \cgalParamDescription{radius of the neighbourhood a feature must dominate, as a fraction
///       of the square root of the surface area (a parameter of
///       `CGAL::Symmetry_axis_correspondence::parameters`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_number_of_features}
///     \cgalParamDescription{the largest number of feature points returned (a parameter of
///       `CGAL::Symmetry_axis_correspondence::parameters`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{10}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the feature vertices (indices), by decreasing AGD
/// \pre `agd.size() == solver.number_of_vertices()`
template <class Solver, class CGAL_NP_TEMPLATE_PARAMETERS>
std::vector<std::size_t> compute_agd_feature_points(const Solver& solver, const std::vector<double>& agd,
                                                    const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  return compute_agd_feature_points(
    solver, agd, Geodesic_feature_settings<typename Solver::vertex_descriptor>::from_named_parameters(np));
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the AGD feature points as the overload taking named parameters, with the
/// settings `settings` (`feature_radius` and `maximum_number_of_features` are used).
/// \tparam Solver an instance of `Geodesic_distance_solver`
/// \param solver the distance solver of the mesh
/// \param agd one value per vertex index, e.g. from `compute_average_geodesic_distance()`
/// \param settings the settings
/// \returns the feature vertices (indices), by decreasing AGD
/// \pre `agd.size() == solver.number_of_vertices()`
template <class Solver>
std::vector<std::size_t>
compute_agd_feature_points(const Solver& solver, const std::vector<double>& agd,
                           const Geodesic_feature_settings<typename Solver::vertex_descriptor>& settings)
{
  const std::size_t n = solver.number_of_vertices();
  if (agd.size() != n)
    throw std::invalid_argument("compute_agd_feature_points: agd of the wrong size");
  const double radius_fraction = settings.feature_radius;
  const std::size_t max_features = settings.maximum_number_of_features;
  const double radius = radius_fraction * std::sqrt(solver.total_area());

  const std::vector<std::vector<std::size_t>> adj = internal::geodesics_vertex_adjacency(solver);
  std::vector<std::size_t> candidates;
  for (std::size_t v = 0; v < n; ++v) {
    bool is_max = true;
    for (std::size_t u : adj[v])
      if (!internal::geodesics_higher(agd, v, u)) {
        is_max = false;
        break;
      }
    if (is_max)
      candidates.push_back(v);
  }
  std::sort(candidates.begin(), candidates.end(),
            [&](std::size_t a, std::size_t b) { return internal::geodesics_higher(agd, a, b); });

  std::vector<std::size_t> features;
  const std::size_t batch = 8; // fixed, so that the result is independent of the thread count
  for (std::size_t first = 0; first < candidates.size() && features.size() < max_features;
       first += batch) {
    const std::size_t last = (std::min)(candidates.size(), first + batch);
    const std::vector<std::size_t> group(candidates.begin() + first, candidates.begin() + last);
    const std::vector<std::vector<double>> fields = solver.distances_from_many_indices(group);
    for (std::size_t k = 0; k < group.size() && features.size() < max_features; ++k) {
      if (internal::geodesics_dominates(agd, fields[k], group[k], radius))
        features.push_back(group[k]);
    }
  }
  return features;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes farthest-point samples, the AGD, its feature points and its minimum.
///
/// Combines `compute_farthest_point_samples()`, `compute_average_geodesic_distance()`,
/// `compute_agd_feature_points()` and `agd_minimum()`, and accepts all their named parameters.
///
/// \tparam Solver an instance of `Geodesic_distance_solver`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_samples}
///     \cgalParamDescription{see `compute_farthest_point_samples()`}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{256}
///   \cgalParamNEnd
///   \cgalParamNBegin{first_sample}
///     \cgalParamDescription{see `compute_farthest_point_samples()`}
///     \cgalParamType{`Solver::vertex_descriptor`}
///     \cgalParamDefault{the vertex of index 0}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_radius}
///     \cgalParamDescription{see `compute_agd_feature_points()`}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_number_of_features}
///     \cgalParamDescription{see `compute_agd_feature_points()`}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{10}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \param solver the distance solver of the mesh
/// \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
/// \returns the samples, the AGD and the feature points
template <class Solver, class CGAL_NP_TEMPLATE_PARAMETERS>
Geodesic_features compute_geodesic_features(const Solver& solver,
                                            const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  return compute_geodesic_features(
    solver, Geodesic_feature_settings<typename Solver::vertex_descriptor>::from_named_parameters(np));
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes farthest-point samples, the AGD, its feature points and its minimum as the
/// overload taking named parameters, with the settings `settings`.
/// \tparam Solver an instance of `Geodesic_distance_solver`
/// \param solver the distance solver of the mesh
/// \param settings the settings
/// \returns the samples, the AGD and the feature points
template <class Solver>
Geodesic_features
compute_geodesic_features(const Solver& solver,
                          const Geodesic_feature_settings<typename Solver::vertex_descriptor>& settings)
{
  Geodesic_features result;
  result.samples = compute_farthest_point_samples(solver, settings);
  result.agd = compute_average_geodesic_distance(result.samples);
  result.features = compute_agd_feature_points(solver, result.agd, settings);
  result.minimum = agd_minimum(result.agd);
  return result;
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_GEODESIC_FEATURES_H
