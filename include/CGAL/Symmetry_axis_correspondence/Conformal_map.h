// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_CONFORMAL_MAP_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_CONFORMAL_MAP_H

#include <CGAL/Symmetry_axis_correspondence/Mid_edge_flattening.h>
#include <CGAL/Symmetry_axis_correspondence/Mobius_transformation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <optional>
#include <stdexcept>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief A conformal map between two genus-zero surfaces: flatten the source, apply a Möbius
/// transformation, and come back through the target's flattening
/// (`Mid_edge_flattening::locate()`).
///
/// A map defined by a triplet of corresponding points (`from_triplet()`) sends those three
/// points exactly onto each other. With `reflect` set, the source plane is conjugated first:
/// the map reverses orientation (a reflective self-map of a surface needs this).
///
/// The confidence of the map at a point is `1 - (1 - min(r, 1/r))^2` where `r` is the local
/// ratio of area elements, target over source, both measured as fractions of their surface's
/// area: 1 for an area-preserving map, 0 where one of the areas is negligible against the
/// other (Kim, Lipman and Funkhouser 2011).
///
/// \tparam TriangleMesh the mesh type of both flattenings
/// \tparam VertexPointMap the point map type of both flattenings
template <class TriangleMesh, class VertexPointMap = CGAL::Default>
class Conformal_map
{
public:
  /// the flattening type
  using Flattening = Mid_edge_flattening<TriangleMesh, VertexPointMap>;
  /// a complex number
  using Complex = typename Flattening::Complex;
  /// a point of a mesh
  using Face_location = typename Flattening::Face_location;

  /// the map `target.locate(mobius(z))` with `z` the source image (conjugated if `reflect`).
  /// Both flattenings must outlive the map.
  /// \param source the flattening of the source mesh
  /// \param target the flattening of the target mesh
  /// \param mobius the transformation from the source plane to the target plane
  /// \param reflect whether the source plane is conjugated first (an orientation-reversing map)
  Conformal_map(const Flattening& source, const Flattening& target, const Mobius_transformation& mobius,
                bool reflect = false)
    : m_source(&source), m_target(&target), m_mobius(mobius), m_reflect(reflect)
  {}

  /// \brief the map defined by the correspondences `source vertex a[k] -> target vertex b[k]`,
  /// given by vertex index, or no map when two of the points have the same image in a plane.
  /// \param source the flattening of the source mesh
  /// \param target the flattening of the target mesh
  /// \param a three source vertex indices
  /// \param b the three target vertex indices they correspond to
  /// \param reflect whether the map conjugates the source plane first
  /// \returns the map, or `std::nullopt` when two points of `a` or of `b` coincide in their plane
  static std::optional<Conformal_map> from_triplet(const Flattening& source, const Flattening& target,
                                                   const std::array<std::size_t, 3>& a,
                                                   const std::array<std::size_t, 3>& b, bool reflect = false)
  {
    std::array<Complex, 3> z, w;
    for (int k = 0; k < 3; ++k) {
      z[k] = source.vertex_image(a[k]);
      if (reflect)
        z[k] = Flattening::reflect(z[k]);
      w[k] = target.vertex_image(b[k]);
    }
    try {
      return Conformal_map(source, target, Mobius_transformation::from_three_pairs(z, w), reflect);
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
  }

  /// the source flattening
  /// \returns the source flattening
  const Flattening& source() const { return *m_source; }
  /// the target flattening
  /// \returns the target flattening
  const Flattening& target() const { return *m_target; }
  /// the Möbius transformation between the two planes
  /// \returns the Möbius transformation between the two planes
  const Mobius_transformation& mobius() const { return m_mobius; }
  /// whether the source plane is conjugated before the Möbius transformation
  /// \returns `true` if the source plane is conjugated before the Möbius transformation
  bool reflects() const { return m_reflect; }

  /// the image in the target plane of the source plane point `z`
  /// \param z a point of the source plane
  /// \returns its image in the target plane
  Complex plane_image(const Complex& z) const { return m_mobius(m_reflect ? Flattening::reflect(z) : z); }

  /// the image of source vertex `i` (by index) on the target mesh
  /// \param i the index of a source vertex
  /// \returns its image on the target mesh
  Face_location operator()(std::size_t i) const { return m_target->locate(plane_image(m_source->vertex_image(i))); }
  /// the image of a point of the source mesh on the target mesh
  /// \param p a point of the source mesh
  /// \returns its image on the target mesh
  Face_location operator()(const Face_location& p) const { return m_target->locate(plane_image(m_source->image(p))); }

  /// \brief the image of source vertex `i` and the map's confidence there; the confidence is 0
  /// where the image falls into the target's puncture (outside its flattened image), since the
  /// puncture face stands there for a whole region of the plane.
  /// \param i the index of a source vertex
  /// \param confidence receives the confidence, in [0, 1]
  /// \returns the image of `i` on the target mesh
  Face_location image_and_confidence(std::size_t i, double& confidence) const
  {
    bool inside = false;
    const Face_location loc = m_target->locate(plane_image(m_source->vertex_image(i)), &inside);
    confidence = inside ? confidence_of_ratio(area_ratio(i, loc)) : 0.0;
    return loc;
  }

  /// \brief the area ratio `r` (target over source, as fractions of the areas) at source vertex
  /// `i` whose image is `image`
  /// \param i the index of a source vertex
  /// \param image its image on the target mesh
  /// \returns the area ratio `r`
  double area_ratio(std::size_t i, const Face_location& image) const
  {
    return area_ratio_at(m_source->vertex_image(i), m_source->log_conformal_factor(i), image);
  }
  /// the area ratio at a source point `p` whose image is `image`
  /// \param p a point of the source mesh
  /// \param image its image on the target mesh
  /// \returns the area ratio `r`
  double area_ratio(const Face_location& p, const Face_location& image) const
  {
    return area_ratio_at(m_source->image(p), m_source->log_conformal_factor(p), image);
  }

  /// the confidence `1 - (1 - min(r, 1/r))^2` of an area ratio `r`
  /// \param r an area ratio, target over source
  /// \returns the confidence, in [0, 1] (1 for `r = 1`)
  static double confidence_of_ratio(double r)
  {
    if (!(r > 0.0) || !std::isfinite(r))
      return 0.0;
    const double m = (std::min)(r, 1.0 / r);
    return 1.0 - (1.0 - m) * (1.0 - m);
  }

  /// the confidence at source vertex `i` whose image is `image`
  /// \param i the index of a source vertex
  /// \param image its image on the target mesh
  /// \returns the confidence, in [0, 1]
  double confidence(std::size_t i, const Face_location& image) const
  {
    return confidence_of_ratio(area_ratio(i, image));
  }

private:
  double area_ratio_at(const Complex& z, double source_log_factor, const Face_location& image) const
  {
    // plane element of the source = factor1 * dA1; Mobius scales it by |m'|^2; the target
    // area element is that over factor2
    const Complex zz = m_reflect ? Flattening::reflect(z) : z;
    const double log_scale = 2.0 * std::log(std::abs(m_mobius.derivative(zz)));
    return std::exp(source_log_factor + log_scale - m_target->log_conformal_factor(image));
  }

  const Flattening* m_source;
  const Flattening* m_target;
  Mobius_transformation m_mobius;
  bool m_reflect;
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_CONFORMAL_MAP_H
