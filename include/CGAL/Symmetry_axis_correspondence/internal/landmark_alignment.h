// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_LANDMARK_ALIGNMENT_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_LANDMARK_ALIGNMENT_H

// The alignment of two surfaces' axes through given correspondences of points on them
// (`align_symmetry_axes_through_landmarks()`), and the check of given input vertex ids.

#include <CGAL/Symmetry_axis_correspondence/Axis_alignment.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/internal/axis_alignment_search.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

template <class TriangleMesh>
void check_input_vertex_ids(const Surface_analysis<TriangleMesh>& s,
                            const std::vector<std::pair<std::size_t, std::size_t>>& pairs, bool first,
                            const char* what)
{
  const std::size_t n = num_vertices(s.input_mesh());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::size_t i = first ? pairs[k].first : pairs[k].second;
    if (i >= n)
      throw std::invalid_argument(std::string(what) + ": pair " + std::to_string(k) + " refers to vertex " +
                                  std::to_string(i) + " of the " + (first ? "source" : "target") + " surface, which has " +
                                  std::to_string(n) + " vertices");
  }
}

// `align_symmetry_axes_through_landmarks()` with `N` evenly spaced points on the first axis.
template <class TriangleMesh>
Axis_alignment align_through_landmarks(const Surface_analysis<TriangleMesh>& a, const Surface_analysis<TriangleMesh>& b,
                                       const std::vector<std::pair<std::size_t, std::size_t>>& landmarks,
                                       std::size_t N)
{
  const char* what = "align_symmetry_axes_through_landmarks";
  if (a.axes().empty() || b.axes().empty())
    throw std::invalid_argument(std::string(what) + ": the " + (a.axes().empty() ? "source" : "target") +
                                " surface has no symmetry axis");
  internal::check_input_vertex_ids(a, landmarks, true, what);
  internal::check_input_vertex_ids(b, landmarks, false, what);
  if (landmarks.size() < 3 || N < 3)
    throw std::invalid_argument(std::string(what) + ": fewer than 3 landmarks");

  // per surface: the axis nearest the landmarks, each landmark's nearest loop vertex and its
  // arc-length position in [0, 1) along the loop
  struct Placed
  {
    std::size_t axis = 0;
    double mean_distance = 0;
    std::vector<std::size_t> position; // index in the loop of each landmark
    std::vector<double> arc;           // arc length at each loop vertex, over the loop's length
  };
  auto place = [&](const Surface_analysis<TriangleMesh>& s, bool first) {
    std::vector<std::size_t> ids;
    for (const auto& p : landmarks)
      ids.push_back(s.work_mesh().work_vertex(first ? p.first : p.second));
    const auto d = s.conformal_surface().solver().distances_from_many_indices(ids);
    Placed best;
    best.mean_distance = std::numeric_limits<double>::infinity();
    for (std::size_t x = 0; x < s.axes().size(); ++x) {
      const std::vector<std::size_t>& loop = s.axes()[x].loop;
      Placed p;
      p.axis = x;
      for (std::size_t k = 0; k < ids.size(); ++k) {
        std::size_t arg = 0;
        for (std::size_t j = 1; j < loop.size(); ++j)
          if (d[k][loop[j]] < d[k][loop[arg]])
            arg = j;
        p.position.push_back(arg);
        p.mean_distance += d[k][loop[arg]] / double(ids.size());
      }
      if (p.mean_distance < best.mean_distance)
        best = std::move(p);
    }
    const std::vector<std::size_t>& loop = s.axes()[best.axis].loop;
    const TriangleMesh& tm = s.work_mesh().mesh();
    const auto& solver = s.conformal_surface().solver();
    best.arc.assign(loop.size() + 1, 0.0);
    for (std::size_t j = 0; j < loop.size(); ++j)
      best.arc[j + 1] = best.arc[j] + std::sqrt(CGAL::to_double(CGAL::squared_distance(
                                        get(CGAL::vertex_point, tm, solver.vertex(loop[j])),
                                        get(CGAL::vertex_point, tm, solver.vertex(loop[(j + 1) % loop.size()])))));
    for (double& t : best.arc)
      t /= best.arc.back();
    best.mean_distance /= std::sqrt(s.conformal_surface().area());
    return best;
  };
  const Placed pa = place(a, true), pb = place(b, false);

  // the landmarks in the order of the first loop; the direction of the second in which their
  // positions wind once round it, after leaving out the fewest
  auto frac = [](double x) { return x - std::floor(x); };
  std::vector<std::size_t> order(landmarks.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return pa.position[i] < pa.position[j]; });
  auto u_of = [&](std::size_t k, bool reversed) {
    const double t = pb.arc[pb.position[k]];
    return reversed ? frac(1.0 - t) : t;
  };
  auto winding = [&](const std::vector<std::size_t>& o, bool reversed) {
    double w = 0;
    for (std::size_t i = 0; i < o.size(); ++i)
      w += frac(u_of(o[(i + 1) % o.size()], reversed) - u_of(o[i], reversed));
    return std::lround(w);
  };
  std::vector<std::size_t> kept;
  bool reversed = false;
  for (std::size_t dropped = 0; dropped + 3 <= order.size() && kept.empty(); ++dropped) {
    // `dropped` landmarks left out, one at a time, each the one whose removal lowers the
    // winding most
    for (bool rev : {false, true}) {
      std::vector<std::size_t> o = order;
      for (std::size_t r = 0; r < dropped; ++r) {
        std::size_t best_i = 0;
        long best_w = std::numeric_limits<long>::max();
        for (std::size_t i = 0; i < o.size(); ++i) {
          std::vector<std::size_t> t = o;
          t.erase(t.begin() + std::ptrdiff_t(i));
          const long w = winding(t, rev);
          if (w < best_w) {
            best_w = w;
            best_i = i;
          }
        }
        o.erase(o.begin() + std::ptrdiff_t(best_i));
      }
      // coincident positions on the second loop cannot be ordered
      bool distinct = true;
      for (std::size_t i = 0; i < o.size(); ++i)
        if (pb.position[o[i]] == pb.position[o[(i + 1) % o.size()]] ||
            pa.position[o[i]] == pa.position[o[(i + 1) % o.size()]])
          distinct = false;
      if (distinct && winding(o, rev) == 1) {
        kept = o;
        reversed = rev;
        break;
      }
    }
  }
  if (kept.size() < 3)
    throw std::invalid_argument(std::string(what) + ": fewer than 3 landmarks in the same cyclic order on both axes");

  // N evenly spaced points of the first loop, each paired with the interpolated position on the second
  const std::vector<std::size_t>& loop_a = a.axes()[pa.axis].loop;
  const std::vector<std::size_t>& loop_b = b.axes()[pb.axis].loop;
  auto loop_index_at = [](const std::vector<double>& arc, double t) {
    const std::size_t n = arc.size() - 1;
    const std::size_t j = std::size_t(std::upper_bound(arc.begin(), arc.end(), t) - arc.begin());
    const std::size_t lo = j == 0 ? 0 : j - 1;
    const std::size_t hi = (std::min)(j, n);
    return (t - arc[lo] <= arc[hi] - t ? lo : hi) % n;
  };
  Axis_alignment out;
  out.axis_1 = pa.axis;
  out.axis_2 = pb.axis;
  out.reversed = reversed;
  out.cost = 0.5 * (pa.mean_distance + pb.mean_distance);
  out.number_of_samples_1 = out.number_of_samples_2 = N;
  const std::size_t K = kept.size();
  std::set<std::size_t> used1, used2;
  for (std::size_t i = 0; i < N; ++i) {
    const double s = double(i) / double(N);
    // the landmarks k (at or before s) and k + 1 round the first loop
    std::size_t k = K - 1;
    for (std::size_t j = 0; j < K; ++j)
      if (pa.arc[pa.position[kept[j]]] <= s)
        k = j;
    const std::size_t k1 = (k + 1) % K;
    const double s0 = pa.arc[pa.position[kept[k]]], s1 = pa.arc[pa.position[kept[k1]]];
    const double u0 = u_of(kept[k], reversed), u1 = u_of(kept[k1], reversed);
    const double span = frac(s1 - s0);
    const double u = frac(u0 + frac(u1 - u0) * (span > 0 ? frac(s - s0) / span : 0.0));
    const double t = reversed ? frac(1.0 - u) : u;
    const std::size_t j2 = std::size_t(std::lround(t * double(N))) % N;
    out.warping_pairs.emplace_back(i, j2);
    out.sample_pairs.emplace_back(i, j2);
    if (i == 0)
      out.start = j2;
    const std::size_t v1 = loop_a[loop_index_at(pa.arc, s)], v2 = loop_b[loop_index_at(pb.arc, t)];
    if (used1.count(v1) || used2.count(v2))
      continue;
    used1.insert(v1);
    used2.insert(v2);
    out.work_vertex_pairs.emplace_back(v1, v2);
  }
  internal::carry_pairs_to_input(a.work_mesh(), b.work_mesh(), out);
  return out;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_LANDMARK_ALIGNMENT_H
