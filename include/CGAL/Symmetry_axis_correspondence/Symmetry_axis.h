// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SYMMETRY_AXIS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SYMMETRY_AXIS_H

#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

/// \file Symmetry_axis.h
/// The types of the symmetry-axis stage: its settings (`Symmetry_axes_settings`) and its results
/// (`Symmetry_plane`, `Symmetry_axis`).

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// The kinds of reflective symmetry that `extract_symmetry_axes()` looks for.
enum class Symmetry_kind_selection {
  automatic, ///< the paper's order: extrinsic planes, intrinsic maps only if no plane is accepted
  extrinsic, ///< symmetry planes only
  intrinsic  ///< intrinsic self-maps only (the planes are not searched)
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The settings of `extract_symmetry_axes()`: each member's initial value is the default
/// of the named parameter of the same name.
struct Symmetry_axes_settings
{
  /// which kinds of symmetry are searched
  Symmetry_kind_selection symmetry_kind_selection = Symmetry_kind_selection::automatic;
  /// acceptance threshold of a symmetry plane: the largest mean distance between reflected
  /// surface samples and the surface, over sqrt(area)
  double symmetry_threshold = 0.012;
  /// a plane is accepted only if its delta is at most this times the best plane's
  double relative_symmetry_threshold = 2.0;
  /// surface samples of the reflective ICP; the final delta uses three times as many
  std::size_t number_of_symmetry_samples = 1500;
  /// the largest number of self-triplet conformal maps evaluated (intrinsic)
  std::size_t maximum_number_of_symmetry_maps = 300;
  /// the number of top eigenvectors of the consistency matrix, one candidate intrinsic map each
  std::size_t number_of_symmetry_eigenvectors = 5;
  /// the largest number of triplet maps blended into one intrinsic candidate (the default of
  /// the dense maps, `Dense_map_settings`)
  std::size_t maximum_number_of_blended_maps = Dense_map_settings().maximum_number_of_blended_maps;
  /// sigma of the consistency matrix of the intrinsic maps, as a fraction of sqrt(area); the
  /// blend averages the images within twice that of the mode (the default of the dense maps,
  /// `Dense_map_settings`)
  double consistency_radius = Dense_map_settings().consistency_radius;

  /// \brief reads the named parameters of `extract_symmetry_axes()`, each absent one taking the
  /// member's initial value.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param np the named parameters
  /// \returns the settings
  template <class NamedParameters>
  static Symmetry_axes_settings from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Symmetry_axes_settings s;
    s.symmetry_kind_selection =
      choose_parameter(get_parameter(np, internal_np::symmetry_kind_selection), s.symmetry_kind_selection);
    s.symmetry_threshold = choose_parameter(get_parameter(np, internal_np::symmetry_threshold), s.symmetry_threshold);
    s.relative_symmetry_threshold =
      choose_parameter(get_parameter(np, internal_np::relative_symmetry_threshold), s.relative_symmetry_threshold);
    s.number_of_symmetry_samples =
      choose_parameter(get_parameter(np, internal_np::number_of_symmetry_samples), s.number_of_symmetry_samples);
    s.maximum_number_of_symmetry_maps = static_cast<std::size_t>(choose_parameter(
      get_parameter(np, internal_np::maximum_number_of_symmetry_maps), s.maximum_number_of_symmetry_maps));
    s.number_of_symmetry_eigenvectors = static_cast<std::size_t>(choose_parameter(
      get_parameter(np, internal_np::number_of_symmetry_eigenvectors), s.number_of_symmetry_eigenvectors));
    s.maximum_number_of_blended_maps = static_cast<std::size_t>(choose_parameter(
      get_parameter(np, internal_np::maximum_number_of_blended_maps), s.maximum_number_of_blended_maps));
    s.consistency_radius = choose_parameter(get_parameter(np, internal_np::consistency_radius), s.consistency_radius);
    return s;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// Whether a symmetry is a reflection of space (a plane) or an isometry of the surface only.
enum class Symmetry_kind {
  extrinsic, ///< a reflection through a plane maps the surface onto itself
  intrinsic  ///< an intrinsic (geodesic-preserving) reflection maps the surface onto itself
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// A short name of `k` ("extrinsic", "intrinsic"), as the `symaxis` program writes it.
/// \param k the kind of symmetry
/// \returns the name, a string literal
inline const char* to_string(Symmetry_kind k)
{
  return k == Symmetry_kind::extrinsic ? "extrinsic" : "intrinsic";
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief A reflective symmetry plane: the points x with `normal · x = offset`, `normal` unit.
struct Symmetry_plane
{
  std::array<double, 3> normal = {1, 0, 0}; ///< unit normal
  double offset = 0;                        ///< signed distance of the plane from the origin
  /// mean distance between the reflected surface samples and the surface, over sqrt(area)
  double delta = 0;
  /// the same before the plane was refined by reflective ICP
  double delta_before_refinement = 0;
  /// true when `delta` is below the acceptance threshold
  bool accepted = false;

  /// the signed distance of `(x, y, z)` from the plane.
  /// \param x the first coordinate of the point
  /// \param y the second coordinate
  /// \param z the third coordinate
  /// \returns the distance, positive on the side the normal points to
  double signed_distance(double x, double y, double z) const
  {
    return normal[0] * x + normal[1] * y + normal[2] * z - offset;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief A reflective symmetry of a surface and its axis curve: the closed curve of points that
/// the symmetry leaves in place.
///
/// Vertex indices refer to the work mesh (`vertices(mesh)` order) unless said otherwise.
/// \tparam Point the point type of the mesh.
template <class Point>
struct Symmetry_axis
{
  /// extrinsic (a plane) or intrinsic
  Symmetry_kind kind = Symmetry_kind::extrinsic;
  /// the plane of an extrinsic symmetry
  std::optional<Symmetry_plane> plane;
  /// the axis as a closed simple loop of work-mesh vertex indices (the first is not repeated)
  std::vector<std::size_t> loop;
  /// a smooth closed polyline through the loop, on the surface (the first point not repeated)
  std::vector<Point> polyline;
  /// the symmetry map on the work mesh: `work_map[v]` is the image of work vertex `v`
  std::vector<std::size_t> work_map;
  /// the symmetry map on the input mesh: `input_map[i]` is the image of input vertex `i`
  std::vector<std::size_t> input_map;
  /// f(v) = distance between work vertex `v` and its image (Euclidean or geodesic)
  std::vector<double> image_distance;
  /// length of the polyline
  double length = 0;
  /// QAxis: the length over sqrt(surface area) for an extrinsic axis
  double quality = 0;
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SYMMETRY_AXIS_H
