// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_ALIGN_SYMMETRY_AXES_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_ALIGN_SYMMETRY_AXES_H

#include <CGAL/Symmetry_axis_correspondence/Axis_alignment.h>
#include <CGAL/Symmetry_axis_correspondence/Axis_descriptors.h>
#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>
#include <CGAL/Symmetry_axis_correspondence/internal/cyclic_dtw.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/named_params_helper.h>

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

// Fills `alignment.input_vertex_pairs` from its work-mesh `vertex_pairs`, keeping the pairs
// one-to-one: a pair whose input vertex on either side is already taken is dropped.
template <class TriangleMesh>
void carry_pairs_to_input(const Work_mesh<TriangleMesh>& w1, const Work_mesh<TriangleMesh>& w2,
                          Axis_alignment& alignment)
{
  std::set<std::size_t> used1, used2;
  alignment.input_vertex_pairs.clear();
  for (const auto& p : alignment.vertex_pairs) {
    const std::size_t i1 = w1.input_vertex(p.first);
    const std::size_t i2 = w2.input_vertex(p.second);
    if (used1.count(i1) || used2.count(i2))
      continue;
    used1.insert(i1);
    used2.insert(i2);
    alignment.input_vertex_pairs.emplace_back(i1, i2);
  }
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief aligns the symmetry axes of two meshes from their precomputed descriptors.
///
/// For every pair (A, B) of an axis of the first mesh and one of the second, both directions of
/// B and every start point on B, the dynamic time warping of Eq. 5 of the paper computes the
/// edit distance D between the descriptor strings (substitution cost: the L2 distance of the
/// descriptors; gap cost `gap_cost`; a one-to-many stretch costs the smaller of the two per
/// extra sample). The alignment of largest Q = (QAxis(A) QAxis(B))^a / (D + 1e-9) is kept (ties:
/// the first in the order axis of mesh 1, axis of mesh 2, forwards before backwards, smaller
/// start), with a = `axis_quality_exponent`, 1/2 by default: the geometric mean of the two QAxis
/// over D (a product of the QAxis below 0 counts as 0). The paper's Q (a = 1) weighs the
/// axes' QAxis as much as the alignment's evidence, and an intrinsic self-map gone wrong can
/// have a long zero set of large QAxis: on SCAPE mesh003 (the first axis 1.54, a wrong map; the
/// right one 0.88) it picks the wrong axis against each of the three SCAPE meshes tried (0.53
/// sqrt(area) from the true partners against 0.04 for the right axis); a = 1/2 and 1/4 pick the
/// right one and change no other choice among 41 benchmark pairs, a = 0 (the cost alone) picks
/// wrong axes on the pairs of TOSCA cat1 and cat2.
/// By default (`Cyclic_alignment::divide_and_conquer`) the costs of all start points of a pair
/// of axes come from Maes' divide and conquer in O(N^2 log N) time, in parallel over pairs and
/// directions; `Cyclic_alignment::every_start` warps every start point, sixteen at a time by a
/// vectorisable kernel, in O(N^3), in parallel over pairs, directions and start blocks. Both
/// give the same floating-point cost for every start, hence the same alignment. Each warping is
/// sequential, so the result is identical for any number of threads. Its path is converted to
/// one-to-one sample pairs (each one-to-many run replaced by its middle sample) and to work-mesh
/// vertex pairs (the nearest vertex of each sample; a pair whose vertex on either side already
/// appears is dropped).
///
/// \tparam Point the point type of the meshes.
/// \param d1 descriptors of the axes of the first mesh (the map goes from it to the second).
/// \param d2 descriptors of the axes of the second mesh.
/// \param np optional named parameters among the following:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{gap_cost}
///     \cgalParamDescription{the cost of an unmatched sample}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{axis_quality_exponent}
///     \cgalParamDescription{the exponent a of the product of the two QAxis in Q (1: the paper's Q)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{cyclic_alignment}
///     \cgalParamDescription{how the start points of each cyclic alignment are searched (same result)}
///     \cgalParamType{`Cyclic_alignment`}
///     \cgalParamDefault{`Cyclic_alignment::divide_and_conquer`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \pre both have at least one axis of at least one sample.
/// \returns the best alignment, with its candidates and vertex pairs (`input_vertex_pairs` empty)
template <class Point, class CGAL_NP_TEMPLATE_PARAMETERS>
Axis_alignment align_symmetry_axes(const Axis_descriptors<Point>& d1, const Axis_descriptors<Point>& d2,
                                   const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  constexpr std::size_t D = Axis_descriptors<Point>::dimension;
  constexpr std::size_t L = internal::dtw_lanes;
  const double gap = choose_parameter(get_parameter(np, internal_np::gap_cost), 0.5);
  const Cyclic_alignment algorithm =
    choose_parameter(get_parameter(np, internal_np::cyclic_alignment), Cyclic_alignment::divide_and_conquer);
  const double quality_exponent = choose_parameter(get_parameter(np, internal_np::axis_quality_exponent), 0.5);
  const double epsilon = 1e-9;
  if (!(quality_exponent >= 0.0) || !std::isfinite(quality_exponent))
    throw std::invalid_argument("align_symmetry_axes: axis_quality_exponent must be finite and non-negative");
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
  std::vector<internal::Doubled_costs> costs(jobs.size());
  tbb::parallel_for(std::size_t(0), jobs.size(), [&](std::size_t q) {
    const Sampled_axis<Point>& A = d1.axes[jobs[q].a1];
    const Sampled_axis<Point>& B = d2.axes[jobs[q].a2];
    if (A.size() == 0 || B.size() == 0)
      throw std::invalid_argument("align_symmetry_axes: an axis has no sample");
    internal::Doubled_costs& c = costs[q];
    c = internal::Doubled_costs(A.size(), B.size());
    for (std::size_t i = 0; i < A.size(); ++i) {
      const double* x = A.descriptor(i, D);
      for (std::size_t m = 0; m < B.size(); ++m) {
        const double* y = B.descriptor(internal::rotated_index(m, 0, jobs[q].reversed, B.size()), D);
        double s = 0;
        for (std::size_t k = 0; k < D; ++k)
          s += (x[k] - y[k]) * (x[k] - y[k]);
        c.values[i * c.width + m] = float(std::sqrt(s));
      }
    }
    c.wrap();
  });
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
  std::size_t best_job = 0, best_start = 0;
  double best_score = -1;
  for (std::size_t q = 0; q < jobs.size(); ++q) {
    std::size_t s_best = 0;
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
      best_start = s_best;
    }
  }

  const Job& job = jobs[best_job];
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
    result.vertex_pairs.emplace_back(v1, v2);
  }
  result.timings.emplace_back("traceback", timer.time());
  return result;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief aligns the symmetry axes of two work meshes.
///
/// Builds a `Geodesic_distance_solver` and farthest-point samples (`number_of_samples`) of each
/// mesh, computes the axis descriptors (`compute_axis_descriptors()`) and aligns them (the
/// overload taking `Axis_descriptors`). To align one mesh with several others, compute its
/// descriptors once and use that overload.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (the work meshes the axes were extracted on).
/// \tparam Point its point type.
/// \param tm1,tm2 the meshes; the map goes from `tm1` to `tm2`.
/// \param axes1,axes2 their axes, e.g. from `extract_symmetry_axes()`.
/// \param np optional named parameters among the following:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_samples}
///     \cgalParamDescription{farthest-point samples of the geodesic-distance histograms}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{256}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_axis_samples}
///     \cgalParamDescription{see `compute_axis_descriptors()`}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{200}
///   \cgalParamNEnd
///   \cgalParamNBegin{histogram_weight}
///     \cgalParamDescription{see `compute_axis_descriptors()`}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{axis_curvature_weight}
///     \cgalParamDescription{see `compute_axis_descriptors()`}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{surface_curvature_weight}
///     \cgalParamDescription{see `compute_axis_descriptors()`}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{axis_quality_exponent}
///     \cgalParamDescription{see `align_symmetry_axes()` on descriptors}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{gap_cost}
///     \cgalParamDescription{the cost of an unmatched sample}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{cyclic_alignment}
///     \cgalParamDescription{see the overload taking descriptors}
///     \cgalParamType{`Cyclic_alignment`}
///     \cgalParamDefault{`Cyclic_alignment::divide_and_conquer`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the alignment, with `input_vertex_pairs` empty.
template <class TriangleMesh, class Point, class CGAL_NP_TEMPLATE_PARAMETERS>
Axis_alignment align_symmetry_axes(const TriangleMesh& tm1, const std::vector<Symmetry_axis<Point>>& axes1,
                                   const TriangleMesh& tm2, const std::vector<Symmetry_axis<Point>>& axes2,
                                   const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  CGAL::Real_timer timer;
  timer.start();
  const Geodesic_distance_solver<TriangleMesh> s1(tm1), s2(tm2);
  const Geodesic_samples g1 = compute_farthest_point_samples(s1, np);
  const Geodesic_samples g2 = compute_farthest_point_samples(s2, np);
  const double t_geodesics = timer.time();
  timer.reset();
  const Axis_descriptors<Point> d1 = compute_axis_descriptors(tm1, axes1, g1, np);
  const Axis_descriptors<Point> d2 = compute_axis_descriptors(tm2, axes2, g2, np);
  const double t_descriptors = timer.time();
  Axis_alignment result = align_symmetry_axes(d1, d2, np);
  result.timings.insert(result.timings.begin(), {{"geodesic samples", t_geodesics}, {"descriptors", t_descriptors}});
  return result;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief aligns the symmetry axes of two work meshes and reports the vertex pairs on the
/// input meshes too: see the overload taking the meshes. Each work vertex of a pair is carried
/// to the nearest corner of the input face it lies on (`Work_mesh::work_vertex_location()`);
/// pairs that become duplicates on the input are dropped from `input_vertex_pairs`.
/// \param w1 the work mesh of the first surface (the map goes from it to the second)
/// \param axes1 its axes, e.g. from `extract_symmetry_axes()`
/// \param w2 the work mesh of the second surface
/// \param axes2 its axes
/// \param np the named parameters of the overload taking the meshes
/// \returns the alignment, with `input_vertex_pairs` on the input meshes of `w1` and `w2`
template <class TriangleMesh, class Point, class CGAL_NP_TEMPLATE_PARAMETERS>
Axis_alignment align_symmetry_axes(const Work_mesh<TriangleMesh>& w1, const std::vector<Symmetry_axis<Point>>& axes1,
                                   const Work_mesh<TriangleMesh>& w2, const std::vector<Symmetry_axis<Point>>& axes2,
                                   const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  Axis_alignment result = align_symmetry_axes(w1.mesh(), axes1, w2.mesh(), axes2, np);
  internal::carry_pairs_to_input(w1, w2, result);
  return result;
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_ALIGN_SYMMETRY_AXES_H
