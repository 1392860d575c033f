// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_CORRESPONDENCE_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_CORRESPONDENCE_H

#include <CGAL/Symmetry_axis_correspondence/Axis_alignment.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_map.h>
#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>

#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <optional>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The exception thrown by `find_surface_correspondence()` when a surface has no
/// reflective symmetry axis to align.
class No_symmetry_error : public std::runtime_error
{
public:
  /// the error for surface `which` (0: the source, 1: the target)
  /// \param which 0 for the source surface, 1 for the target
  /// \param message the explanation
  No_symmetry_error(int which, const std::string& message) : std::runtime_error(message), m_which(which) {}
  /// 0 when the source surface has no axis, 1 when the target has none
  /// \returns 0 when the source surface has no axis, 1 when the target has none
  int surface() const { return m_which; }

private:
  int m_which;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief Which method made the map of a `Surface_correspondence`.
enum class Correspondence_method {
  symmetry_axes,         ///< the symmetry-axis method (`extrapolate_correspondences()`)
  blended_intrinsic_maps ///< the fallback of `find_surface_correspondence()`: `blended_intrinsic_map()`
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// A short name of `m` ("symaxis", "bim"), as the `symaxis` program writes it.
/// \param m the method
/// \returns the name, a string literal
inline const char* to_string(Correspondence_method m)
{
  return m == Correspondence_method::symmetry_axes ? "symaxis" : "bim";
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief A feature point of the extrapolation stage: a persistent maximum of the geodesic
/// distance from the chosen symmetry axis (the tip of a limb, an ear, a wing), or an extremity
/// of the surface on the axis (see `side`).
struct Axis_feature
{
  /// the input vertex of the feature (`Work_mesh::input_vertex()` of `work_vertex`)
  std::size_t vertex = 0;
  /// its geodesic distance from the axis, over sqrt(area)
  double axis_distance = 0;
  /// its persistence, over sqrt(area)
  double persistence = 0;
  /// the side of the axis loop it lies on: +1 left of the loop walked in its order (seen from
  /// outside), -1 right; 0 for a feature on the axis (an extremity of the surface within
  /// `on_plane_feature_distance` of the loop, such as the tip of a tail along which the loop runs)
  int side = 0;
  /// the distance between the feature and its image by the axis's symmetry map, over
  /// sqrt(area): small for a feature on the symmetry plane (a tail), whose side means little
  double mirror_distance = 0;
  /// the work-mesh vertex of the feature
  std::size_t work_vertex = 0;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The settings of `extrapolate_correspondences()`; each member's initial value is the
/// default of the named parameter of the same name.
struct Extrapolation_settings
{
  /// smallest persistence, as a fraction of sqrt(area), of a feature point
  double feature_persistence = 0.05;
  /// largest number of feature points per surface
  std::size_t maximum_number_of_axis_features = 16;
  /// largest cost of a feature pair
  double maximum_feature_pair_cost = 0.15;
  /// weight of |ln(p1 / p2)| of the two features' persistences in the cost of a pair
  double feature_persistence_ratio_weight = 0.01;
  /// distance, as a fraction of sqrt(area), beyond which a map breaks a feature pair
  double feature_break_radius = 0.1;
  /// distance, as a fraction of sqrt(area), under which a feature lies on the symmetry plane
  double on_plane_feature_distance = 0.05;
  /// the number M of axis points the triplets are built on
  std::size_t number_of_triplet_axis_points = 50;
  /// distance along the axis between the two axis points of a triplet, as a fraction of it
  double triplet_axis_spacing = 0.1;
  /// feature correspondences given in place of cF, as input vertex pairs (empty: found)
  std::vector<std::pair<std::size_t, std::size_t>> given_feature_pairs;

  /// \brief reads the named parameters of the extrapolation, each absent one taking the
  /// member's initial value.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param np the named parameters
  /// \returns the settings
  /// \throws std::invalid_argument when `feature_persistence_ratio_weight` is negative or not finite
  template <class NamedParameters>
  static Extrapolation_settings from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Extrapolation_settings s;
    s.feature_persistence = choose_parameter(get_parameter(np, internal_np::feature_persistence), s.feature_persistence);
    s.maximum_number_of_axis_features = choose_parameter(
      get_parameter(np, internal_np::maximum_number_of_axis_features), s.maximum_number_of_axis_features);
    s.maximum_feature_pair_cost =
      choose_parameter(get_parameter(np, internal_np::maximum_feature_pair_cost), s.maximum_feature_pair_cost);
    s.feature_persistence_ratio_weight = choose_parameter(
      get_parameter(np, internal_np::feature_persistence_ratio_weight), s.feature_persistence_ratio_weight);
    s.feature_break_radius = choose_parameter(get_parameter(np, internal_np::feature_break_radius), s.feature_break_radius);
    s.on_plane_feature_distance =
      choose_parameter(get_parameter(np, internal_np::on_plane_feature_distance), s.on_plane_feature_distance);
    s.number_of_triplet_axis_points = choose_parameter(
      get_parameter(np, internal_np::number_of_triplet_axis_points), s.number_of_triplet_axis_points);
    s.triplet_axis_spacing = choose_parameter(get_parameter(np, internal_np::triplet_axis_spacing), s.triplet_axis_spacing);
    s.given_feature_pairs = choose_parameter(get_parameter(np, internal_np::given_feature_pairs), s.given_feature_pairs);
    if (!(s.feature_persistence_ratio_weight >= 0.0) || !std::isfinite(s.feature_persistence_ratio_weight))
      throw std::invalid_argument("extrapolate_correspondences: feature_persistence_ratio_weight must be finite and "
                                  "not negative");
    return s;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The result of `find_surface_correspondence()` and `extrapolate_correspondences()`:
/// the dense map between the two input surfaces and everything found on the way.
///
/// Vertex indices are work-mesh vertex indices unless the member says input.
template <class TriangleMesh>
struct Surface_correspondence
{
  /// the dense map: every vertex of the first input mesh to a point of the second
  Surface_map<TriangleMesh> map;
  /// the same map between the work meshes, before its carrying to the input: every vertex of the
  /// first work mesh to a point of the second (what `Map_quality_evaluator` measures); set with
  /// `map`
  std::optional<Surface_map<TriangleMesh>> work_map;
  /// the alignment of the chosen pair of axes; its `work_vertex_pairs` are the axis
  /// correspondences cC, its `vertex_pairs` the same on the input vertices
  Axis_alignment alignment;
  ///@{
  /// the feature points of the first and of the second surface
  std::vector<Axis_feature> features_1, features_2;
  ///@}
  /// the feature correspondences cF: (position in `features_1`, position in `features_2`)
  std::vector<std::pair<std::size_t, std::size_t>> feature_pairs;
  /// the cost of each pair of `feature_pairs`: the mean difference of the two features'
  /// geodesic distances to the axis correspondences, each less the feature's distance to the
  /// nearest one, over sqrt(area) (infinite for a given pair across the sides of the axes)
  std::vector<double> feature_pair_costs;
  /// the number of triplets the dense map was built from
  std::size_t number_of_triplets = 0;
  /// the triplets of the blended conformal maps, in input vertex indices
  std::vector<Triplet_correspondence> blended_triplets;
  /// the triplets of the blended conformal maps, in work-mesh vertex indices
  std::vector<Triplet_correspondence> blended_work_triplets;
  /// the mean confidence of each blended map
  std::vector<double> blended_confidences;
  /// the area-weighted mean confidence of the blended map on the first work mesh, in [0, 1]
  double confidence = 0;
  /// the method that made `map`: the symmetry-axis method unless `find_surface_correspondence()`
  /// found the Blended Intrinsic Maps more confident and in agreement with it (`map_disagreement`)
  Correspondence_method method = Correspondence_method::symmetry_axes;
  /// the confidence of the symmetry-axis map (equal to `confidence` when it is the one kept)
  double symmetry_axis_confidence = 0;
  /// the confidence of the Blended Intrinsic Maps fallback, or -1 when it was not computed
  double blended_intrinsic_map_confidence = -1;
  /// the mean distance between the images of the symmetry-axis and Blended Intrinsic Maps blends
  /// over the square root of the target's area, or -1 when they were not both computed
  double map_disagreement = -1;
  /// seconds of each step, prefixed by the surface ("A: ", "B: ") for the per-surface ones
  std::vector<std::pair<std::string, double>> timings;

  /// an empty result between the two input meshes
  /// \param source the source input mesh
  /// \param target the target input mesh
  Surface_correspondence(const TriangleMesh& source, const TriangleMesh& target) : map(source, target) {}
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_CORRESPONDENCE_H
