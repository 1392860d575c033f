// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_INNER_VERTEX_INTERPOLATION_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_INNER_VERTEX_INTERPOLATION_H

// Part of the way back from a wrap to the input (`Work_mesh::carry_to_input()`): the values at
// the input vertices whose location on the wrap is ambiguous (inner faces of a soup),
// interpolated from their unambiguous neighbours (`interpolate_inner_values()`).

#include <CGAL/Kernel_traits.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include <Eigen/Dense>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// Replaces the value `out[i]` of every input vertex farther than `tau` from the wrap
// (`distance[i] > tau`) by the radial-basis-function interpolation (kernel r, with a linear
// polynomial) of the values of its 12 nearest vertices within `tau` (one per position: split
// non-manifold vertices share theirs); `positions[i]` is the point of input vertex i. Nothing
// changes when no vertex is that far, or fewer than 4 are near; a non-finite interpolation
// keeps the value.
template <class Point, std::size_t D>
void interpolate_inner_values(const std::vector<Point>& positions,
                              const std::vector<double>& distance, double tau,
                              std::vector<std::array<double, D>>& out)
{
  using GT = typename CGAL::Kernel_traits<Point>::Kernel;
  using Traits = CGAL::Search_traits_3<GT>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  using KdTree = typename Search::Tree;
  const std::size_t n = positions.size();
  std::vector<Point> sure_points;
  std::vector<std::size_t> sure, unsure;
  std::map<Point, std::size_t> index_of;
  for (std::size_t i = 0; i < n; ++i) {
    if (distance[i] <= tau) {
      // one sample per position (split non-manifold vertices share theirs)
      if (index_of.emplace(positions[i], sure_points.size()).second) {
        sure_points.push_back(positions[i]);
        sure.push_back(i);
      }
    } else
      unsure.push_back(i);
  }
  if (unsure.empty() || sure.size() < 4)
    return;
  const KdTree tree(sure_points.begin(), sure_points.end());
  const std::size_t k = (std::min)(std::size_t(12), sure.size());
  // kernel |x - y| and a linear polynomial; tiny regularisation for (near) coincident samples
  tbb::parallel_for(std::size_t(0), unsure.size(), [&](std::size_t u) {
    const std::size_t i = unsure[u];
    std::vector<std::size_t> nb;
    Search search(tree, positions[i], unsigned(k));
    for (auto it = search.begin(); it != search.end(); ++it)
      nb.push_back(index_of.at(it->first));
    // the search order of equal distances is the tree's: sort for determinism
    std::sort(nb.begin(), nb.end());
    const int m = int(nb.size());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m + 4, m + 4);
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m + 4, int(D));
    auto coords = [&](std::size_t j) {
      const Point& p = sure_points[j];
      return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    };
    const Eigen::Vector3d c = coords(nb[0]);
    double scale = 0;
    for (int a = 0; a < m; ++a)
      scale = (std::max)(scale, (coords(nb[a]) - c).norm());
    if (!(scale > 0))
      scale = 1;
    for (int a = 0; a < m; ++a) {
      const Eigen::Vector3d pa = (coords(nb[a]) - c) / scale;
      for (int q = 0; q < m; ++q)
        A(a, q) = (pa - (coords(nb[q]) - c) / scale).norm();
      A(a, a) += 1e-9;
      A(a, m) = A(m, a) = 1.0;
      for (int d = 0; d < 3; ++d)
        A(a, m + 1 + d) = A(m + 1 + d, a) = pa[d];
      for (std::size_t d = 0; d < D; ++d)
        b(a, int(d)) = out[sure[nb[a]]][d];
    }
    const Eigen::MatrixXd coef = A.colPivHouseholderQr().solve(b);
    const Eigen::Vector3d x = (Eigen::Vector3d(CGAL::to_double(positions[i].x()),
                                               CGAL::to_double(positions[i].y()),
                                               CGAL::to_double(positions[i].z())) - c) / scale;
    std::array<double, D> r;
    for (std::size_t d = 0; d < D; ++d) {
      double s = coef(m, int(d)) + x.dot(coef.block(m + 1, int(d), 3, 1).col(0));
      for (int a = 0; a < m; ++a)
        s += coef(a, int(d)) * (x - (coords(nb[a]) - c) / scale).norm();
      r[d] = std::isfinite(s) ? s : out[i][d];
    }
    out[i] = r;
  });
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_INNER_VERTEX_INTERPOLATION_H
