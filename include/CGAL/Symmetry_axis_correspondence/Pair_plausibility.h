// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_PAIR_PLAUSIBILITY_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_PAIR_PLAUSIBILITY_H

/// \file Pair_plausibility.h
/// Whether two surfaces are likely to be of one class, whatever the map between them: their
/// distributions of geodesic distances, how much their work meshes depart from the inputs, and
/// how many of their features pair. A pair unlikely to match makes the map's verdict `failed`.

#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Map_quality.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/map_quality/verdict.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The bounds of `judge_pair_plausibility()`: beyond the first of each pair of bounds the
/// map is doubtful, beyond the second failed.
struct Pair_plausibility_settings
{
  ///@{
  /// bounds of `Pair_plausibility::shape_distance`
  double doubtful_shape_distance = 0.12;
  double failed_shape_distance = 0.2;
  ///@}
  ///@{
  /// bounds of the larger of `Pair_plausibility::work_mesh_deviation`
  double doubtful_work_mesh_deviation = 0.05;
  double failed_work_mesh_deviation = 0.1;
  ///@}
  ///@{
  /// bounds of `Pair_plausibility::feature_count_ratio` (below them)
  double doubtful_feature_count_ratio = 0.5;
  double failed_feature_count_ratio = 0.25;
  ///@}
  ///@{
  /// bounds of `Pair_plausibility::paired_feature_fraction` (below them)
  double doubtful_paired_feature_fraction = 0.5;
  double failed_paired_feature_fraction = 0.25;
  ///@}
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief What tells whether two surfaces can be of one class (`measure_pair_plausibility()`).
struct Pair_plausibility
{
  /// the 1-Wasserstein distance between the two surfaces' distributions of the geodesic
  /// distance between two random points, each over the square root of its surface's area (the
  /// farthest-point samples of `Conformal_surface`, weighted by their Voronoi areas): 0 for
  /// isometric surfaces, about 0.03 for two poses of a person, more for a sphere and an animal
  double shape_distance = 0;
  /// the largest distance from an input vertex to its work mesh (`Work_mesh::deviation()`), over
  /// the square root of the input's area, for each surface: large when the wrap of a soup changed
  /// its shape
  std::array<double, 2> work_mesh_deviation{{0, 0}};
  /// the numbers of feature points (extremities: `Conformal_surface::feature_points()`) of the
  /// two surfaces
  std::array<std::size_t, 2> feature_counts{{0, 0}};
  /// the smaller of `feature_counts` over the larger (1 when neither has any): a four-legged
  /// animal and a legless one, or a chair, have different numbers of extremities
  double feature_count_ratio = 1;
  /// the number of feature pairs of the map over the smaller of the two numbers of features
  /// (the symmetry-axis method's feature pairs cF); empty when not given
  std::optional<double> paired_feature_fraction;
};

namespace internal {

// The area-weighted distribution of the normalised geodesic distance between two samples, as
// its quantiles at the midpoints of `levels` equal steps of probability.
inline std::vector<double> distance_quantiles(const Geodesic_samples& s, std::size_t levels)
{
  const std::size_t k = s.samples.size();
  const double scale = std::sqrt(s.total_area);
  std::vector<std::pair<double, double>> values; // (distance, weight)
  values.reserve(k * k);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j)
      values.emplace_back(s.distances[i][s.samples[j]] / scale, s.voronoi_areas[i] * s.voronoi_areas[j]);
  std::sort(values.begin(), values.end());
  double total = 0;
  for (const auto& v : values)
    total += v.second;
  std::vector<double> q(levels, 0.0);
  double below = 0;
  std::size_t at = 0;
  for (std::size_t l = 0; l < levels && !values.empty(); ++l) {
    const double level = (double(l) + 0.5) / double(levels) * total;
    while (at + 1 < values.size() && below + values[at].second < level)
      below += values[at++].second;
    q[l] = values[at].first;
  }
  return q;
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief measures whether the surfaces of two analyses can be of one class.
/// \tparam TriangleMesh the mesh type of the analyses
/// \param work_a the work mesh of the first surface
/// \param surface_a its conformal analysis (the farthest-point samples)
/// \param work_b the work mesh of the second surface
/// \param surface_b its conformal analysis
/// \returns the measures, without `paired_feature_fraction`
template <class TriangleMesh>
Pair_plausibility measure_pair_plausibility(const Work_mesh<TriangleMesh>& work_a,
                                            const Conformal_surface<TriangleMesh>& surface_a,
                                            const Work_mesh<TriangleMesh>& work_b,
                                            const Conformal_surface<TriangleMesh>& surface_b)
{
  Pair_plausibility p;
  constexpr std::size_t levels = 100;
  const std::vector<double> qa = internal::distance_quantiles(surface_a.features().samples, levels);
  const std::vector<double> qb = internal::distance_quantiles(surface_b.features().samples, levels);
  for (std::size_t l = 0; l < levels; ++l)
    p.shape_distance += std::abs(qa[l] - qb[l]) / double(levels);
  p.feature_counts = {{surface_a.feature_points().size(), surface_b.feature_points().size()}};
  const std::size_t more = (std::max)(p.feature_counts[0], p.feature_counts[1]);
  p.feature_count_ratio = more == 0 ? 1.0 : double((std::min)(p.feature_counts[0], p.feature_counts[1])) / double(more);
  const Work_mesh<TriangleMesh>* w[2] = {&work_a, &work_b};
  for (int i = 0; i < 2; ++i)
    p.work_mesh_deviation[i] = w[i]->input_area() > 0 ? w[i]->deviation() / std::sqrt(w[i]->input_area()) : 0.0;
  return p;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief records in `quality` (`Map_quality::report()`) each measure of `p` beyond its bounds.
/// \param p the measures of the pair
/// \param quality the quality of a map between the two surfaces
/// \param settings the bounds
inline void judge_pair_plausibility(const Pair_plausibility& p, Map_quality& quality,
                                    const Pair_plausibility_settings& settings = Pair_plausibility_settings())
{
  const std::string unlikely = "the surfaces are unlikely to be of one class: ";
  internal::judge_measure(quality, p.shape_distance, settings.doubtful_shape_distance,
                          settings.failed_shape_distance, true,
                          unlikely + internal::quality_format("their distributions of geodesic distances differ by %.3f "
                                                              "sqrt(area)", p.shape_distance));
  const int worse = p.work_mesh_deviation[1] > p.work_mesh_deviation[0] ? 1 : 0;
  internal::judge_measure(quality, p.work_mesh_deviation[worse], settings.doubtful_work_mesh_deviation,
                          settings.failed_work_mesh_deviation, true,
                          std::string(worse == 0 ? "the source's" : "the target's") +
                            internal::quality_format(" work mesh departs from its input by %.3f sqrt(area)",
                                                     p.work_mesh_deviation[worse]));
  internal::judge_measure(quality, p.feature_count_ratio, settings.doubtful_feature_count_ratio,
                          settings.failed_feature_count_ratio, false,
                          unlikely + "the source has " + std::to_string(p.feature_counts[0]) + " extremities and the target " +
                            std::to_string(p.feature_counts[1]));
  if (p.paired_feature_fraction)
    internal::judge_measure(quality, *p.paired_feature_fraction, settings.doubtful_paired_feature_fraction,
                            settings.failed_paired_feature_fraction, false,
                            unlikely + internal::quality_format("%.0f%% of their features pair",
                                                                100.0 * *p.paired_feature_fraction));
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_PAIR_PLAUSIBILITY_H
