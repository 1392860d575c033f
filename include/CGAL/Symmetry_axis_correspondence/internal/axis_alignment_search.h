// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_ALIGNMENT_SEARCH_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_ALIGNMENT_SEARCH_H

// The search of `align_symmetry_axes()`: cost matrices of every pair of axes and direction,
// cyclic dynamic time warping of every start (internal/cyclic_dtw.h), the best alignment and
// its conversion to one-to-one sample and vertex pairs.

#include <CGAL/Symmetry_axis_correspondence/Axis_alignment.h>
#include <CGAL/Symmetry_axis_correspondence/Axis_descriptors.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/cyclic_dtw.h>

#include <CGAL/Real_timer.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// Original index on the second axis of position j of its rotation s, forwards or backwards.
inline std::size_t rotated_index(std::size_t j, std::size_t s, bool reversed, std::size_t nb)
{
  const std::size_t m = (j + s) % nb;
  return reversed ? (nb - m) % nb : m;
}

// Middle element of each run of consecutive pairs sharing their first (key 0) or second member.
inline std::vector<std::pair<std::size_t, std::size_t>>
collapse_runs(const std::vector<std::pair<std::size_t, std::size_t>>& in, int key)
{
  std::vector<std::pair<std::size_t, std::size_t>> out;
  auto k = [key](const std::pair<std::size_t, std::size_t>& p) { return key == 0 ? p.first : p.second; };
  for (std::size_t b = 0; b < in.size();) {
    std::size_t e = b + 1;
    while (e < in.size() && k(in[e]) == k(in[b]))
      ++e;
    out.push_back(in[b + (e - b - 1) / 2]);
    b = e;
  }
  return out;
}

// Fills `alignment.vertex_pairs` from its work-mesh `work_vertex_pairs`, keeping the pairs
// one-to-one: a pair whose input vertex on either side is already taken is dropped.
template <class TriangleMesh>
void carry_pairs_to_input(const Work_mesh<TriangleMesh>& w1, const Work_mesh<TriangleMesh>& w2,
                          Axis_alignment& alignment)
{
  std::set<std::size_t> used1, used2;
  alignment.vertex_pairs.clear();
  for (const auto& p : alignment.work_vertex_pairs) {
    const std::size_t i1 = w1.input_vertex(p.first);
    const std::size_t i2 = w2.input_vertex(p.second);
    if (used1.count(i1) || used2.count(i2))
      continue;
    used1.insert(i1);
    used2.insert(i2);
    alignment.vertex_pairs.emplace_back(i1, i2);
  }
}

// The alignment of largest score over every pair of axes, both directions and every start
// (the documentation of `align_symmetry_axes()` on descriptors says how).
template <class Point>
Axis_alignment align_axis_descriptors(const Axis_descriptors<Point>& d1, const Axis_descriptors<Point>& d2,
                                      const Axis_alignment_settings& settings)
{
  constexpr std::size_t D = Axis_descriptors<Point>::dimension;
  constexpr std::size_t L = internal::dtw_lanes;
  const double gap = settings.gap_cost;
  const Cyclic_alignment algorithm = settings.cyclic_alignment;
  const double quality_exponent = settings.axis_quality_exponent;
  const double epsilon = 1e-9;
  if (!(quality_exponent >= 0.0) || !std::isfinite(quality_exponent))
    throw std::invalid_argument("align_symmetry_axes: axis_quality_exponent must be finite and non-negative");
  const double margin = settings.curvature_direction_margin;
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw std::invalid_argument("align_symmetry_axes: curvature_direction_margin must be finite and non-negative");
  if (d1.axes.empty() || d2.axes.empty())
    throw std::invalid_argument("align_symmetry_axes: a mesh has no axis");

  Axis_alignment result;
  CGAL::Real_timer timer;
  timer.start();

  // one doubled cost matrix per pair of axes and direction
  struct Job
  {
    std::size_t a1, a2;
    bool reversed;
  };
  std::vector<Job> jobs;
  for (std::size_t a1 = 0; a1 < d1.axes.size(); ++a1)
    for (std::size_t a2 = 0; a2 < d2.axes.size(); ++a2)
      for (int r = 0; r < 2; ++r)
        jobs.push_back({a1, a2, r == 1});
  // the doubled matrix of descriptor distances over the features [first, D) of job q
  auto cost_matrix = [&](std::size_t q, std::size_t first, internal::Doubled_costs& c) {
    const Sampled_axis<Point>& A = d1.axes[jobs[q].a1];
    const Sampled_axis<Point>& B = d2.axes[jobs[q].a2];
    if (A.size() == 0 || B.size() == 0)
      throw std::invalid_argument("align_symmetry_axes: an axis has no sample");
    c = internal::Doubled_costs(A.size(), B.size());
    for (std::size_t i = 0; i < A.size(); ++i) {
      const double* x = A.descriptor(i, D);
      for (std::size_t m = 0; m < B.size(); ++m) {
        const double* y = B.descriptor(internal::rotated_index(m, 0, jobs[q].reversed, B.size()), D);
        double s = 0;
        for (std::size_t k = first; k < D; ++k)
          s += (x[k] - y[k]) * (x[k] - y[k]);
        c.values[i * c.width + m] = float(std::sqrt(s));
      }
    }
    c.wrap();
  };
  std::vector<internal::Doubled_costs> costs(jobs.size());
  tbb::parallel_for(std::size_t(0), jobs.size(), [&](std::size_t q) { cost_matrix(q, 0, costs[q]); });
  result.timings.emplace_back("cost matrices", timer.time());
  timer.reset();

  // the cost of every start of every job
  std::vector<std::vector<double>> totals(jobs.size());
  if (algorithm == Cyclic_alignment::divide_and_conquer) {
    tbb::parallel_for(std::size_t(0), jobs.size(),
                      [&](std::size_t q) { internal::dtw_all_rotations(costs[q], gap, totals[q]); });
  } else {
    // dtw_lanes starts per task
    std::vector<std::size_t> first_task(jobs.size() + 1, 0);
    for (std::size_t q = 0; q < jobs.size(); ++q)
      first_task[q + 1] = first_task[q] + (costs[q].nb + L - 1) / L;
    for (std::size_t q = 0; q < jobs.size(); ++q)
      totals[q].resize(first_task[q + 1] * L - first_task[q] * L);
    tbb::parallel_for(std::size_t(0), first_task.back(), [&](std::size_t t) {
      const std::size_t q = std::size_t(std::upper_bound(first_task.begin(), first_task.end(), t) -
                                        first_task.begin()) - 1;
      const std::size_t block = t - first_task[q];
      thread_local std::vector<float> buffer;
      internal::dtw_lane_block(costs[q], block * L, gap, totals[q].data() + block * L, buffer);
    });
  }
  result.timings.emplace_back("warping", timer.time());
  timer.reset();

  // the best start of each job, then the best job (sequential: a fixed order)
  std::size_t best_job = 0;
  double best_score = -1;
  std::vector<std::size_t> best_starts(jobs.size(), 0);
  for (std::size_t q = 0; q < jobs.size(); ++q) {
    std::size_t& s_best = best_starts[q];
    for (std::size_t s = 1; s < costs[q].nb; ++s)
      if (totals[q][s] < totals[q][s_best])
        s_best = s;
    const double cost = totals[q][s_best];
    // a product below 0 (a caller's own descriptors) counts as 0: no NaN from a fractional power
    const double qq = (std::max)(0.0, d1.axes[jobs[q].a1].quality * d2.axes[jobs[q].a2].quality);
    const double score = std::pow(qq, quality_exponent) / (cost + epsilon);
    result.candidates.push_back({jobs[q].a1, jobs[q].a2, jobs[q].reversed,
                                 internal::rotated_index(0, s_best, jobs[q].reversed, costs[q].nb),
                                 cost, score});
    if (score > best_score) {
      best_score = score;
      best_job = q;
    }
  }

  // The direction of the chosen axes, checked on the curvature profiles alone. On shapes of
  // other proportions (a gorilla and a person) the distance histograms change along the whole
  // axis and can prefer the front-to-back turn of the body; the curvature profiles are local
  // and keep the face, the chest and the back apart. Jobs come in pairs, forwards then backwards.
  if (margin < 1.0) {
    const std::size_t first = Axis_descriptors<Point>::histogram_bins;
    double curvature_cost[2];
    const std::size_t pair_jobs[2] = {best_job, best_job ^ std::size_t(1)};
    tbb::parallel_for(0, 2, [&](int k) {
      internal::Doubled_costs c;
      cost_matrix(pair_jobs[k], first, c);
      std::vector<double> t;
      internal::dtw_all_rotations(c, gap, t);
      curvature_cost[k] = *std::min_element(t.begin(), t.begin() + std::ptrdiff_t(c.nb));
    });
    if (curvature_cost[1] < (1.0 - margin) * curvature_cost[0]) {
      best_job = pair_jobs[1];
      best_score = result.candidates[best_job].score;
      result.turned_by_curvature = true;
    }
  }

  const Job& job = jobs[best_job];
  const std::size_t best_start = best_starts[best_job];
  const internal::Doubled_costs& c = costs[best_job];
  std::vector<internal::Dtw_step> path;
  result.cost = internal::dtw_traceback(c, best_start, gap, path);
  result.score = best_score;
  result.axis_1 = job.a1;
  result.axis_2 = job.a2;
  result.reversed = job.reversed;
  result.start = internal::rotated_index(0, best_start, job.reversed, c.nb);
  result.number_of_samples_1 = c.na;
  result.number_of_samples_2 = c.nb;
  std::vector<std::pair<std::size_t, std::size_t>> matched;
  for (const internal::Dtw_step& s : path)
    if (s.match)
      matched.emplace_back(s.i, s.j);
  for (const auto& m : matched)
    result.warping_pairs.emplace_back(m.first, internal::rotated_index(m.second, best_start, job.reversed, c.nb));
  matched = internal::collapse_runs(internal::collapse_runs(matched, 0), 1);
  std::set<std::size_t> used1, used2;
  const Sampled_axis<Point>& A = d1.axes[job.a1];
  const Sampled_axis<Point>& B = d2.axes[job.a2];
  for (const auto& m : matched) {
    const std::size_t j = internal::rotated_index(m.second, best_start, job.reversed, c.nb);
    result.sample_pairs.emplace_back(m.first, j);
    const std::size_t v1 = A.nearest_vertex.empty() ? m.first : A.nearest_vertex[m.first];
    const std::size_t v2 = B.nearest_vertex.empty() ? j : B.nearest_vertex[j];
    if (used1.count(v1) || used2.count(v2))
      continue;
    used1.insert(v1);
    used2.insert(v2);
    result.work_vertex_pairs.emplace_back(v1, v2);
  }
  result.timings.emplace_back("traceback", timer.time());
  return result;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_AXIS_ALIGNMENT_SEARCH_H
