// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SYMMETRY_AXIS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SYMMETRY_AXIS_H

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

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
