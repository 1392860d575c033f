// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_DESCRIPTORS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_DESCRIPTORS_H

// Pieces of the axis descriptors: uniform resampling of a closed polyline, the geodesic-distance
// histogram, the two curvature profiles. Vectors are Eigen::Vector3d (doubles, whatever the
// kernel) because all of this is feature computation, not geometry to be kept exact.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// A point of a closed polyline: on segment [seg, seg + 1 mod n], at fraction t from `seg`.
struct Polyline_position
{
  std::size_t seg = 0;
  double t = 0;
};

// `count` points at uniform arc-length spacing along the closed polyline `p`, from p[0].
inline std::vector<Polyline_position> uniform_positions(const std::vector<Eigen::Vector3d>& p,
                                                        std::size_t count)
{
  const std::size_t n = p.size();
  std::vector<double> cum(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    cum[i + 1] = cum[i] + (p[(i + 1) % n] - p[i]).norm();
  const double total = cum[n];
  std::vector<Polyline_position> out(count);
  std::size_t seg = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double s = total * double(k) / double(count);
    while (seg + 1 < n && cum[seg + 1] <= s)
      ++seg;
    const double len = cum[seg + 1] - cum[seg];
    out[k].seg = seg;
    out[k].t = len > 0 ? std::clamp((s - cum[seg]) / len, 0.0, 1.0) : 0.0;
  }
  return out;
}

// Signed turning angle of a -> b -> c: positive when the path turns away from the normal `n`
// (the curve bends around a convex part of the surface).
inline double signed_turning_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   const Eigen::Vector3d& c, const Eigen::Vector3d& n)
{
  const Eigen::Vector3d e1 = b - a, e2 = c - b;
  const double l1 = e1.norm(), l2 = e2.norm();
  if (l1 == 0 || l2 == 0)
    return 0.0;
  const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
  return (e2 / l2 - e1 / l1).dot(n) < 0 ? angle : -angle;
}

// Soft (linear) binning of the value x in [0, 1] into `bins` bins with weight w.
inline void add_to_histogram(double x, double w, double* h, std::size_t bins)
{
  const double t = std::clamp(x, 0.0, 1.0) * double(bins) - 0.5;
  const double f = std::floor(t);
  const long b0 = long(f);
  const double frac = t - f;
  const long last = long(bins) - 1;
  h[std::clamp(b0, 0L, last)] += w * (1 - frac);
  h[std::clamp(b0 + 1, 0L, last)] += w * frac;
}

// Gaussian blur of a histogram (deviation `sigma` bins), mass-preserving at the ends. With a
// few hundred surface samples, 32 sharp bins hold a handful of samples each and their counts
// are mostly sampling noise; blurring by 2 bins brings the distance between the descriptors of
// the same point on two tessellations of one shape from 0.6 to 0.17 (histogram block), while
// unrelated points stay 1.2-1.3 apart (measured on the mirror shape of the tests).
inline void blur_histogram(double* h, std::size_t bins, double sigma)
{
  if (!(sigma > 0))
    return;
  const long reach = long(std::ceil(3 * sigma)), n = long(bins);
  std::vector<double> kernel(2 * reach + 1), out(bins, 0.0);
  for (long d = -reach; d <= reach; ++d)
    kernel[d + reach] = std::exp(-double(d * d) / (2 * sigma * sigma));
  for (long b = 0; b < n; ++b) {
    if (h[b] == 0)
      continue;
    double total = 0;
    for (long c = (std::max)(0L, b - reach); c <= (std::min)(n - 1, b + reach); ++c)
      total += kernel[c - b + reach];
    for (long c = (std::max)(0L, b - reach); c <= (std::min)(n - 1, b + reach); ++c)
      out[c] += h[b] * kernel[c - b + reach] / total;
  }
  std::copy(out.begin(), out.end(), h);
}

// Each of the `dims` columns starting at `first` of the row-major `rows` x `stride` table to
// zero mean and unit deviation over the rows. Columns whose deviation is below half the average
// deviation are divided by that floor instead: near-constant bins (far tails of the histogram)
// would otherwise turn sampling noise into unit-variance features (with the floor at a tenth
// the same-point distance above grows by 6%, at 1 the unrelated-point distance drops by 7%).
inline void standardise_columns(std::vector<double>& v, std::size_t rows, std::size_t stride,
                                std::size_t first, std::size_t dims)
{
  if (rows == 0)
    return;
  std::vector<double> mean(dims, 0.0), dev(dims, 0.0);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t d = 0; d < dims; ++d)
      mean[d] += v[r * stride + first + d];
  for (double& m : mean)
    m /= double(rows);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t d = 0; d < dims; ++d) {
      const double x = v[r * stride + first + d] - mean[d];
      dev[d] += x * x;
    }
  double avg = 0;
  for (double& s : dev) {
    s = std::sqrt(s / double(rows));
    avg += s / double(dims);
  }
  const double floor = (std::max)(0.5 * avg, 1e-12);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t d = 0; d < dims; ++d)
      v[r * stride + first + d] = (v[r * stride + first + d] - mean[d]) / (std::max)(dev[d], floor);
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_DESCRIPTORS_H
