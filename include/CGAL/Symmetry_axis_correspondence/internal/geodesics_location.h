// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_LOCATION_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_LOCATION_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// Distance field of a point p = sum_k b[k] c_k of a face from the fields d[k] of its corners
// c_k, with e[k] = |p - c_k|: the barycentric interpolation of the corner fields (first-order
// exact far from the face) clamped to the triangle-inequality bounds
// [max_k (d_k - e_k), min_k (d_k + e_k)].
inline void geodesics_combine_corner_fields(const std::array<double, 3>& b,
                                            const std::array<double, 3>& e,
                                            const std::array<const std::vector<double>*, 3>& d,
                                            std::vector<double>& out)
{
  const std::size_t n = d[0]->size();
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double lower = -std::numeric_limits<double>::infinity();
    double upper = std::numeric_limits<double>::infinity();
    double interpolated = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double dk = (*d[k])[i];
      lower = (std::max)(lower, dk - e[k]);
      upper = (std::min)(upper, dk + e[k]);
      interpolated += b[k] * dk;
    }
    out[i] = (std::min)(upper, (std::max)(lower, interpolated));
  }
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_LOCATION_H
