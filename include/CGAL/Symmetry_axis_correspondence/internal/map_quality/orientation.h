// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_ORIENTATION_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_ORIENTATION_H

// Orientation of a map: the image triangle (f(a), f(b), f(c)) of a source face (a, b, c) is
// turned over when its normal points against the target's normal at the images (the sum of the
// unit normals of the three image faces). A reflection (a left/right swap) turns every triangle
// over; a collapsed image triangle (zero area) is not counted as turned over.

#include <CGAL/Symmetry_axis_correspondence/internal/map_quality/indexed_surface.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

struct Image_orientation
{
  double flipped_fraction = 0.0;              // area-weighted fraction of turned-over source faces
  std::vector<double> vertex_flipped_fraction; // the same over the faces around each source vertex
  std::vector<double> image_face_areas;        // area of the straight image triangle of each source face
};

inline Image_orientation image_orientation(const Quality_surface& source, const Quality_surface& target,
                                           const std::vector<Quality_image>& images)
{
  Image_orientation out;
  const std::size_t n = source.number_of_vertices();
  std::vector<double> around(n, 0.0), flipped_around(n, 0.0);
  out.image_face_areas.assign(source.triangles.size(), 0.0);
  double flipped = 0.0;
  for (std::size_t t = 0; t < source.triangles.size(); ++t) {
    const std::array<std::size_t, 3>& c = source.triangles[t];
    const Quality_point n_image = quality_cross(images[c[0]].point, images[c[1]].point, images[c[2]].point);
    Quality_point n_target{{0.0, 0.0, 0.0}};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d)
        n_target[d] += target.face_normals[images[c[k]].face][d];
    out.image_face_areas[t] = 0.5 * quality_norm(n_image);
    const bool turned = quality_dot(n_image, n_target) < 0.0;
    const double a = source.face_areas[t];
    if (turned)
      flipped += a;
    for (int k = 0; k < 3; ++k) {
      around[c[k]] += a;
      if (turned)
        flipped_around[c[k]] += a;
    }
  }
  out.flipped_fraction = flipped / source.area;
  out.vertex_flipped_fraction.assign(n, 0.0);
  for (std::size_t v = 0; v < n; ++v)
    if (around[v] > 0.0)
      out.vertex_flipped_fraction[v] = flipped_around[v] / around[v];
  return out;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_ORIENTATION_H
