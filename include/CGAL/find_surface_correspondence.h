// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_FIND_SURFACE_CORRESPONDENCE_H
#define CGAL_FIND_SURFACE_CORRESPONDENCE_H

/// \file find_surface_correspondence.h
/// The symmetry-axis method end to end (`find_surface_correspondence()`) and its last stage,
/// the extrapolation of axis correspondences to a dense map (`extrapolate_correspondences()`).

#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/internal/axis_features.h>
#include <CGAL/Symmetry_axis_correspondence/internal/run_both.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>
#include <CGAL/align_symmetry_axes.h>
#include <CGAL/blended_intrinsic_map.h>

#include <CGAL/Real_timer.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

namespace internal {

// The geodesic distance from an axis loop and the side of the loop of every work vertex.
struct Axis_distance_field
{
  std::vector<double> distance; // over sqrt(area)
  std::vector<int> side;
};

template <class TriangleMesh>
Axis_distance_field axis_distance_field(const Surface_analysis<TriangleMesh>& s, std::size_t axis_index)
{
  const std::vector<std::size_t>& loop = s.axes()[axis_index].loop;
  const auto& solver = s.conformal_surface().solver();
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> sources;
  for (std::size_t v : loop)
    sources.push_back(solver.vertex(v));
  Axis_distance_field out;
  out.distance = solver.distances_from_vertices(sources);
  const double scale = 1.0 / std::sqrt(s.conformal_surface().area());
  for (double& x : out.distance)
    x *= scale;
  out.side = axis_loop_sides(s.work_mesh().mesh(), s.vertex_neighbours(), loop);
  return out;
}

// The features of one surface: persistent maxima of the distance from the axis loop, off the
// loop; then the surface's extremities (the conformal surface's feature points) within
// `on_axis` of the loop, as features on the axis (side 0, mirror distance and persistence 0):
// the tip of a tail that the loop runs along. `max_features` in all.
template <class TriangleMesh>
std::vector<Axis_feature> axis_features(const Surface_analysis<TriangleMesh>& s, std::size_t axis_index,
                                        double persistence, std::size_t max_features, double on_axis)
{
  const Axis_distance_field f = axis_distance_field(s, axis_index);
  const std::vector<double>& image = s.axes()[axis_index].image_distance;
  const double scale = 1.0 / std::sqrt(s.conformal_surface().area());
  std::vector<Axis_feature> out;
  for (const auto& m : persistent_maxima(s.vertex_neighbours(), f.distance, persistence)) {
    if (f.side[m.first] == 0)
      continue;
    out.push_back({m.first, f.distance[m.first], m.second, f.side[m.first], image[m.first] * scale});
    if (out.size() == max_features)
      break;
  }
  for (std::size_t v : s.conformal_surface().feature_points()) {
    if (out.size() >= max_features)
      break;
    const bool listed = std::any_of(out.begin(), out.end(), [&](const Axis_feature& x) { return x.vertex == v; });
    if (f.distance[v] <= on_axis && !listed)
      out.push_back({v, f.distance[v], 0.0, 0, 0.0});
  }
  return out;
}

// The given work vertices as features of one surface (persistence 0).
template <class TriangleMesh>
std::vector<Axis_feature> given_axis_features(const Surface_analysis<TriangleMesh>& s, std::size_t axis_index,
                                              const std::vector<std::size_t>& vertices)
{
  const Axis_distance_field f = axis_distance_field(s, axis_index);
  const std::vector<double>& image = s.axes()[axis_index].image_distance;
  const double scale = 1.0 / std::sqrt(s.conformal_surface().area());
  std::vector<Axis_feature> out;
  for (std::size_t v : vertices)
    out.push_back({v, f.distance[v], 0.0, f.side[v], image[v] * scale});
  return out;
}

// Whether a feature lies on the symmetry plane, its side of the loop a matter of chance: within
// `on_plane` of its mirror image, and attached at the loop (its distance from the axis less its
// persistence, the level at which its part joins the rest, within `on_plane` too: a tail whose
// base the loop passes). A hand held near the plane is within `on_plane` of its mirror image as
// well, but its arm joins the body at the shoulder, off the loop, and its side is that of the
// arm: on FAUST tr_reg_006 -> tr_reg_008, whose source holds its hands near the plane (mirror
// distances 0.012 and 0.024, joining at 0.12), the two hands paired across (the profile costs
// favour the swap, 0.046 against 0.073) and the symmetry-axis map had 0.58 of its points within
// 0.05 (0.67 within 0.25); 0.88 (0.99) with the sides kept.
template <class Feature>
bool on_the_plane(const Feature& f, double on_plane)
{
  return f.mirror_distance <= on_plane && f.axis_distance - f.persistence <= on_plane;
}

// The features on the axis (side 0) of `features` dropped when `other` (the other surface's) has
// no feature off its loop on the plane, the only kind they may pair with: their distance fields
// are not solved for nothing.
template <class Feature>
void drop_unpairable_axis_features(std::vector<Feature>& features, const std::vector<Feature>& other, double on_plane)
{
  for (const Feature& g : other)
    if (g.side != 0 && on_the_plane(g, on_plane))
      return;
  features.erase(std::remove_if(features.begin(), features.end(), [](const Feature& f) { return f.side == 0; }),
                 features.end());
}

// The costs of the feature pairs (row-major, features_1.size() x features_2.size()): the mean
// absolute difference of the two features' profiles of normalised geodesic distances to the
// axis correspondences `cc` (`d1[i]`, `d2[j]`: the features' distance fields, `s1`, `s2`: one
// over sqrt(area)), each profile less its minimum, plus `persistence_ratio_weight` times
// |ln(p1 / p2)| of their persistences when both have one (not given features). Infinite for a
// pair across the sides of the aligned loops unless one feature is on the plane
// (`on_the_plane()`), and for a feature on the axis (side 0) with anything but a feature of the
// other surface off its loop and on the plane.
//
// Why features on the axis: where the symmetry plane cuts a tail lengthwise the loop runs out
// along it and its tip is no maximum of the distance from the loop; where the loop passes the
// tail's base instead (a thin tail, or one a little off the plane) the tip is a feature on the
// plane. On lion -> cat of the benchmark (sumner data) the lion's tail is a feature (mirror
// distance 0.007) and the cat's is on its loop; unpaired, the lion's tail went 1.0 sqrt(area)
// astray in the symmetry-axis map (0.965 of the points within 0.25; 1.000 with the pair). Two
// features on the axis are not paired: their triplets would be three points of the axes, as the
// extrapolation's own axis triplets are (tried: SCAPE mesh002 -> mesh007 0.525 -> 0.455).
//
// Why the persistence: the profile less its minimum is the same for a limb's tip and for a
// small bump beside it (a finger on a hand), so a bump of persistence 0.05 can take the tip's
// partner from the tip itself (found on FAUST tr_reg_000 -> tr_reg_001: a bump cost 0.035
// against the tip's 0.040, persistences 0.054 and 0.57 for a partner of 0.53; the term adds
// 0.01 * ln(0.53 / 0.054) = 0.023 to the bump's pair). The six pairs of CGAL's camel -> cow,
// whose legs differ in length, cost 0.004 to 0.013 more.
template <class Feature>
std::vector<double> feature_pair_costs(const std::vector<Feature>& features_1, const std::vector<Feature>& features_2,
                                       const std::vector<std::vector<double>>& d1,
                                       const std::vector<std::vector<double>>& d2,
                                       const std::vector<std::pair<std::size_t, std::size_t>>& cc, double s1, double s2,
                                       bool reversed, double on_plane, double persistence_ratio_weight)
{
  // each profile less its minimum (the distance from the feature to the nearest axis
  // correspondence), so that a limb longer on one surface than on the other (a camel's against
  // a cow's) does not raise the cost of the true pair
  auto profiles = [&](const std::vector<std::vector<double>>& d, double scale, bool first) {
    std::vector<std::vector<double>> out(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
      double o = std::numeric_limits<double>::infinity();
      for (const auto& p : cc)
        o = (std::min)(o, d[i][first ? p.first : p.second] * scale);
      for (const auto& p : cc)
        out[i].push_back(d[i][first ? p.first : p.second] * scale - o);
    }
    return out;
  };
  const std::vector<std::vector<double>> p1 = profiles(d1, s1, true), p2 = profiles(d2, s2, false);
  const std::size_t n1 = features_1.size(), n2 = features_2.size();
  std::vector<double> cost(n1 * n2, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n1; ++i)
    for (std::size_t j = 0; j < n2; ++j) {
      const Feature& f = features_1[i];
      const Feature& g = features_2[j];
      if (f.side == 0 || g.side == 0) {
        const Feature& other = f.side == 0 ? g : f;
        if (other.side == 0 || !on_the_plane(other, on_plane))
          continue;
      } else {
        const int expected = reversed ? -f.side : f.side;
        if (g.side != expected && !on_the_plane(f, on_plane) && !on_the_plane(g, on_plane))
          continue;
      }
      double sum = 0.0;
      for (std::size_t k = 0; k < cc.size(); ++k)
        sum += std::abs(p1[i][k] - p2[j][k]);
      double c = sum / double(cc.size());
      if (f.persistence > 0.0 && g.persistence > 0.0)
        c += persistence_ratio_weight * std::abs(std::log(f.persistence / g.persistence));
      cost[i * n2 + j] = c;
    }
  return cost;
}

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

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief aligns the symmetry axes of two analysed surfaces (`align_symmetry_axes()` on their
/// descriptors) and carries the vertex pairs to the input meshes.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param a the analysis of the source surface
/// \param b the analysis of the target surface
/// \param np the named parameters of the overload taking descriptors (`gap_cost` and the
///   descriptor weights)
/// \returns the alignment, with `vertex_pairs` on the work meshes and `input_vertex_pairs` on
///   the input meshes
/// \throws std::invalid_argument when a surface has no symmetry axis
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Axis_alignment align_symmetry_axes(const Surface_analysis<TriangleMesh>& a, const Surface_analysis<TriangleMesh>& b,
                                   const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  Axis_alignment alignment = align_symmetry_axes(a.axis_descriptors(), b.axis_descriptors(), np);
  internal::carry_pairs_to_input(a.work_mesh(), b.work_mesh(), alignment);
  return alignment;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief builds the alignment of a symmetry axis of each surface from a few given
/// correspondences of points on the axes (landmarks), in place of `align_symmetry_axes()`.
///
/// For users who know some points of the symmetry axes (the tip of the nose, the navel, the
/// root of the tail) on both surfaces, and for the stage ablation of the benchmark (Figure 7 of
/// the paper: the extrapolation started from correct axis correspondences). The axis of each
/// surface nearest its landmarks (least mean geodesic distance) is chosen, each landmark is
/// moved to its nearest loop vertex, and the direction of the second axis is the one in which
/// the landmarks come in the same cyclic order as on the first (landmarks that break that order
/// are left out, fewest first). `number_of_axis_samples` points evenly spaced by arc length on
/// the first axis are then paired with the points of the second whose arc-length position is
/// interpolated linearly between the landmarks around them, and converted to one-to-one
/// vertex pairs as the alignment of `align_symmetry_axes()` is.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param a the analysis of the source surface
/// \param b the analysis of the target surface
/// \param landmarks pairs (vertex of the input mesh of `a`, vertex of the input mesh of `b`)
///   of corresponding points on the symmetry axes, as vertex indices; at least 3
/// \param np optional named parameters among the ones listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_axis_samples}
///     \cgalParamDescription{the number of evenly spaced points of the first axis that are paired}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{200}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the alignment, with `vertex_pairs` on the work meshes and `input_vertex_pairs` on the
///   input meshes; `sample_pairs` and `warping_pairs` index the evenly spaced points of the
///   two axes, `cost` is the mean geodesic distance of the landmarks from the chosen axes over
///   sqrt(area), `score` is 0 and `candidates` is empty
/// \throws std::invalid_argument when a surface has no axis, a vertex index is out of range, or
///   fewer than 3 landmarks are left in a consistent order
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Axis_alignment align_symmetry_axes_through_landmarks(const Surface_analysis<TriangleMesh>& a,
                                                     const Surface_analysis<TriangleMesh>& b,
                                                     const std::vector<std::pair<std::size_t, std::size_t>>& landmarks,
                                                     const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::size_t N = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::number_of_axis_samples), std::size_t(200)));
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
    out.vertex_pairs.emplace_back(v1, v2);
  }
  internal::carry_pairs_to_input(a.work_mesh(), b.work_mesh(), out);
  return out;
}

namespace internal {

// `extrapolate_correspondences()` up to the blend on the work meshes, into `out` (all but the
// map) and `blended` (its confidence and timings), so that `find_surface_correspondence()`
// refines only the map it keeps.
template <class TriangleMesh, class NamedParameters>
std::vector<Point3> extrapolate_on_work_meshes(const Surface_analysis<TriangleMesh>& a,
                                               const Surface_analysis<TriangleMesh>& b, const Axis_alignment& alignment,
                                               const NamedParameters& np, Surface_correspondence<TriangleMesh>& out,
                                               Blended_map<TriangleMesh>& blended)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double persistence = choose_parameter(get_parameter(np, internal_np::feature_persistence), 0.05);
  const std::size_t max_features = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::maximum_number_of_axis_features), std::size_t(16)));
  const double max_cost = choose_parameter(get_parameter(np, internal_np::maximum_feature_pair_cost), 0.15);
  const double persistence_ratio_weight =
    choose_parameter(get_parameter(np, internal_np::feature_persistence_ratio_weight), 0.01);
  if (!(persistence_ratio_weight >= 0.0) || !std::isfinite(persistence_ratio_weight))
    throw std::invalid_argument("extrapolate_correspondences: feature_persistence_ratio_weight must be finite and "
                                "not negative");
  const std::size_t M = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::number_of_triplet_axis_points), std::size_t(50)));
  const double spacing = choose_parameter(get_parameter(np, internal_np::triplet_axis_spacing), 0.1);
  const double break_radius = choose_parameter(get_parameter(np, internal_np::feature_break_radius), 0.1);
  // a feature this close to its mirror image lies on the symmetry plane: which side of the
  // loop it falls on is chance (a tail)
  const double on_plane = choose_parameter(get_parameter(np, internal_np::on_plane_feature_distance), 0.05);
  if (alignment.axis_1 >= a.axes().size() || alignment.axis_2 >= b.axes().size())
    throw std::invalid_argument("extrapolate_correspondences: the alignment does not refer to axes of the surfaces");
  const std::vector<std::pair<std::size_t, std::size_t>>& cc = alignment.vertex_pairs;
  if (cc.size() < 3)
    throw std::invalid_argument("extrapolate_correspondences: fewer than 3 axis correspondences");

  out.alignment = alignment;
  CGAL::Real_timer timer;
  timer.start();

  // features and their distance fields
  const std::vector<std::pair<std::size_t, std::size_t>> given =
    choose_parameter(get_parameter(np, internal_np::given_feature_pairs), std::vector<std::pair<std::size_t, std::size_t>>());
  if (given.empty()) {
    out.features_1 = internal::axis_features(a, alignment.axis_1, persistence, max_features, on_plane);
    out.features_2 = internal::axis_features(b, alignment.axis_2, persistence, max_features, on_plane);
    // (only features off the axis decide, so the order of the two calls does not matter)
    internal::drop_unpairable_axis_features(out.features_1, out.features_2, on_plane);
    internal::drop_unpairable_axis_features(out.features_2, out.features_1, on_plane);
  } else {
    internal::check_input_vertex_ids(a, given, true, "extrapolate_correspondences: given_feature_pairs");
    internal::check_input_vertex_ids(b, given, false, "extrapolate_correspondences: given_feature_pairs");
    std::vector<std::size_t> v1, v2;
    for (const auto& p : given) {
      v1.push_back(a.work_mesh().work_vertex(p.first));
      v2.push_back(b.work_mesh().work_vertex(p.second));
    }
    out.features_1 = internal::given_axis_features(a, alignment.axis_1, v1);
    out.features_2 = internal::given_axis_features(b, alignment.axis_2, v2);
  }
  auto fields = [](const Surface_analysis<TriangleMesh>& s, const std::vector<Axis_feature>& f) {
    std::vector<std::size_t> ids;
    for (const Axis_feature& x : f)
      ids.push_back(x.vertex);
    return s.conformal_surface().solver().distances_from_many_indices(ids);
  };
  const std::vector<std::vector<double>> d1 = fields(a, out.features_1);
  const std::vector<std::vector<double>> d2 = fields(b, out.features_2);
  out.timings.emplace_back("features", timer.time());
  timer.reset();

  // cF: assignment on the distances to cC, orientation kept
  const std::size_t n1 = out.features_1.size(), n2 = out.features_2.size();
  const double s1 = 1.0 / std::sqrt(a.conformal_surface().area()), s2 = 1.0 / std::sqrt(b.conformal_surface().area());
  const std::vector<double> cost = feature_pair_costs(out.features_1, out.features_2, d1, d2, cc, s1, s2,
                                                      alignment.reversed, on_plane, persistence_ratio_weight);
  if (given.empty()) {
    for (const auto& p : internal::assignment_with_unmatched(cost, n1, n2, 0.5 * max_cost)) {
      out.feature_pairs.push_back(p);
      out.feature_pair_costs.push_back(cost[p.first * n2 + p.second]);
    }
  } else {
    for (std::size_t k = 0; k < n1; ++k) {
      out.feature_pairs.emplace_back(k, k);
      out.feature_pair_costs.push_back(cost[k * n2 + k]); // infinite across sides
    }
  }
  out.timings.emplace_back("feature correspondences", timer.time());
  timer.reset();

  // triplets: M axis points, each with the one `spacing` further on, with every feature pair;
  // and with the axis points a third and two thirds of the way round
  const std::size_t P = cc.size();
  const std::size_t step = (std::max)(std::size_t(1), static_cast<std::size_t>(std::lround(spacing * double(P))));
  const std::size_t m_used = (std::min)(M, P);
  std::vector<Triplet_correspondence> triplets;
  for (std::size_t m = 0; m < m_used; ++m) {
    const std::size_t k = m * P / m_used;
    const auto& p = cc[k];
    const auto& q = cc[(k + step) % P];
    for (const auto& f : out.feature_pairs)
      triplets.push_back({{{p.first, q.first, out.features_1[f.first].vertex}},
                          {{p.second, q.second, out.features_2[f.second].vertex}}});
    const auto& r1 = cc[(k + P / 3) % P];
    const auto& r2 = cc[(k + 2 * P / 3) % P];
    triplets.push_back({{{p.first, r1.first, r2.first}}, {{p.second, r1.second, r2.second}}});
  }
  out.number_of_triplets = triplets.size();
  std::vector<Conformal_map<TriangleMesh>> maps;
  std::vector<Triplet_correspondence> kept;
  for (const Triplet_correspondence& t : triplets) {
    std::optional<Conformal_map<TriangleMesh>> m = Conformal_map<TriangleMesh>::from_triplet(
      a.conformal_surface().flattening(), b.conformal_surface().flattening(), t.source, t.target);
    if (m) {
      maps.push_back(*m);
      kept.push_back(t);
    }
  }
  if (maps.empty())
    throw std::runtime_error("extrapolate_correspondences: no triplet defines a conformal map");
  std::vector<internal::Evaluated_map> evaluated = internal::evaluate_maps(maps, a.conformal_surface());

  // A conformal map is only right near its triplet. Where it sends a matched feature farther
  // than `feature_break_radius` from the feature's partner, it is wrong on that limb (often on
  // the mirror limb, where area distortion does not show it): its confidence is set to zero
  // within half the feature's axis distance from the feature, for the choice of maps and for
  // the blend.
  const TriangleMesh& tb = b.work_mesh().mesh();
  const auto vim_b = CGAL::get_initialized_vertex_index_map(tb);
  std::vector<std::vector<std::size_t>> broken(maps.size());
  tbb::parallel_for(std::size_t(0), maps.size(), [&](std::size_t m) {
    for (std::size_t q = 0; q < out.feature_pairs.size(); ++q) {
      const auto& f = out.feature_pairs[q];
      const auto v = internal::nearest_corner(maps[m](out.features_1[f.first].vertex), tb);
      if (d2[f.second][get(vim_b, v)] * s2 > break_radius)
        broken[m].push_back(f.first);
    }
  });
  auto in_broken_region = [&](std::size_t m, std::size_t v) {
    for (std::size_t f : broken[m])
      if (d1[f][v] * s1 < 0.5 * out.features_1[f].axis_distance)
        return true;
    return false;
  };
  const std::vector<std::size_t>& samples = a.conformal_surface().features().samples.samples;
  const std::vector<double>& weights = a.conformal_surface().features().samples.voronoi_areas;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    if (broken[m].empty())
      continue;
    double sum = 0.0, wsum = 0.0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      if (in_broken_region(m, samples[k]))
        evaluated[m].confidence[k] = 0.0;
      sum += weights[k] * evaluated[m].confidence[k];
      wsum += weights[k];
    }
    evaluated[m].mean_confidence = wsum > 0.0 ? sum / wsum : 0.0;
  }
  out.timings.emplace_back("conformal maps", timer.time());
  timer.reset();

  // the covering set of best coverage less isometric distortion (as in
  // `blended_intrinsic_map()`), blended with the same masks
  const std::vector<std::size_t> set =
    internal::best_covering_set(evaluated, a.conformal_surface(), b.conformal_surface(), np, nullptr);
  std::vector<Conformal_map<TriangleMesh>> chosen;
  std::vector<std::vector<float>> masks;
  const std::size_t nv = num_vertices(a.work_mesh().mesh());
  for (std::size_t k : set) {
    chosen.push_back(maps[k]);
    out.blended_triplets.push_back(kept[k]);
    out.blended_confidences.push_back(evaluated[k].mean_confidence);
    masks.emplace_back();
    if (!broken[k].empty()) {
      masks.back().assign(nv, 1.0f);
      for (std::size_t v = 0; v < nv; ++v)
        if (in_broken_region(k, v))
          masks.back()[v] = 0.0f;
    }
  }
  out.timings.emplace_back("covering set", timer.time());
  std::vector<Point3> points =
    blend_on_work_meshes(chosen, a.conformal_surface(), b.conformal_surface(), np, blended, &masks);
  out.confidence = blended.mean_confidence;
  out.symmetry_axis_confidence = blended.mean_confidence;
  return points;
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief extrapolates the axis correspondences of an alignment to a dense map between two
/// surfaces (section 4.3 of the paper).
///
/// <b>Features.</b> On each surface, the persistent maxima of the geodesic distance from the
/// chosen axis loop (persistence at least `feature_persistence`; the tips of limbs, ears, a
/// tail), each on one side of the loop; and the surface's extremities (the feature points of
/// its `Conformal_surface`) within `on_plane_feature_distance` of the loop, as features on the
/// axis: the tip of a tail along which the loop runs, which pairs with a tail off the other
/// surface's loop (a thin tail, or one a little off the plane, whose loop passes its base); they
/// are left out when the other surface has no such feature.
///
/// <b>Feature correspondences cF.</b> Each feature is described by its geodesic distances to
/// the axis correspondences cC (`alignment.vertex_pairs`), over sqrt(area), less the smallest of
/// them (its distance to the nearest axis correspondence): the profile of where along the axis
/// the part is attached, the same for a limb longer on one surface than on the other (a
/// camel's leg against a cow's). The cost of a pair is the mean absolute difference of the two
/// descriptions, plus `feature_persistence_ratio_weight` times |ln(p1 / p2)| of the two
/// features' persistences: the profile alone is the same for a limb's tip and for a small bump
/// beside it (a finger), which then could take the tip's partner. Points on a symmetry axis are
/// equidistant from mirror-image features, so this cost cannot tell left from right: the
/// alignment's direction does. The true map preserves orientation, so the left side of the
/// source loop goes to the left side of the target loop walked in the aligned direction (the
/// right side of the target's own order when `alignment.reversed`); pairs across are
/// forbidden, except for features closer than `on_plane_feature_distance` to their mirror
/// image whose part joins the rest of the surface within that distance of the axis (their
/// distance from the axis less their persistence): a tail lies on the plane, on either side of
/// the loop by chance, while a hand held near the plane keeps the side of its arm. A feature on
/// the axis pairs only with such a feature of the other surface, off its loop. The assignment of least total cost (Hungarian method) in which a feature may stay
/// unmatched at half `maximum_feature_pair_cost` gives cF (parts present on one surface only,
/// as a centaur's arms against a horse, stay unmatched).
///
/// <b>Dense map.</b> `number_of_triplet_axis_points` evenly spaced axis correspondences, each
/// with the one `triplet_axis_spacing` of the axis further on, combined with each feature pair
/// (and, so that a surface without features still gets a map, with the axis correspondences a
/// third and two thirds of the way round). Each triplet defines a conformal map with an
/// area-distortion confidence (`Conformal_map`). A map is only right near its triplet: where it
/// sends a matched feature farther than `feature_break_radius` from the feature's partner (often
/// onto the mirror limb, where area distortion does not show), its confidence is zero within
/// half the feature's axis distance of the feature. The maps are then chosen and blended as in
/// `blended_intrinsic_map()` (covering sets grown from the most confident and most consistent
/// maps, the set of best coverage less isometric distortion, per-point confidence-weighted
/// mode), and the map is carried to the input vertices.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param a the analysis of the source surface
/// \param b the analysis of the target surface
/// \param alignment the alignment of an axis of `a` with an axis of `b`
///   (`align_symmetry_axes()` on their descriptors)
/// \param np optional named parameters among the ones listed below, and those of
///   `blend_triplet_maps()` (`maximum_number_of_blended_maps`, `confidence_smoothing_iterations`,
///   and the refinement: `number_of_refinement_iterations`, `number_of_refinement_landmarks`,
///   `refinement_radius`, `refinement_scale_radius`, `refinement_scale_stiffness`;
///   `extremity_refit_radius`)
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{feature_persistence}
///     \cgalParamDescription{smallest persistence of a feature point, as a fraction of sqrt(area)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.05}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_number_of_axis_features}
///     \cgalParamDescription{largest number of feature points per surface (the most persistent)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{16}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_feature_pair_cost}
///     \cgalParamDescription{largest cost of a feature pair}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.15}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_persistence_ratio_weight}
///     \cgalParamDescription{weight of |ln(p1 / p2)|, the log-ratio of the two features'
///       persistences, in the cost of a feature pair (0: the distance profiles alone)}
///     \cgalParamType{`double`, finite and not negative}
///     \cgalParamDefault{0.01}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_break_radius}
///     \cgalParamDescription{distance (fraction of sqrt(area) of the target) beyond which a
///       conformal map that sends a matched feature away from its partner loses its confidence
///       around that feature}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{on_plane_feature_distance}
///     \cgalParamDescription{distance (fraction of sqrt(area)) from a feature to its mirror image
///       below which the feature lies on the symmetry plane (a tail) and may pair across sides,
///       when its distance from the axis less its persistence is below it too (not a hand held
///       near the plane)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.05}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_triplet_axis_points}
///     \cgalParamDescription{the number M of axis points the triplets are built on}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{50}
///   \cgalParamNEnd
///   \cgalParamNBegin{triplet_axis_spacing}
///     \cgalParamDescription{distance along the axis between the two axis points of a triplet,
///       as a fraction of the number of axis correspondences}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{given_feature_pairs}
///     \cgalParamDescription{feature correspondences in place of cF (known landmarks off the
///       axis, or the ground truth in the benchmark's stage ablation): pairs of input vertex
///       indices of the source and target surfaces; they become the features, paired in order}
///     \cgalParamType{`std::vector<std::pair<std::size_t, std::size_t>>`}
///     \cgalParamDefault{empty: the features and cF are found}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the map with the features, cF and the blended triplets; `alignment` is copied in.
/// \throws std::invalid_argument when the alignment has fewer than 3 vertex pairs or does not
///   refer to axes of `a` and `b`, when a given feature pair refers to a vertex out of range, or
///   when `feature_persistence_ratio_weight` is negative or not finite
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Surface_correspondence<TriangleMesh>
extrapolate_correspondences(const Surface_analysis<TriangleMesh>& a, const Surface_analysis<TriangleMesh>& b,
                            const Axis_alignment& alignment,
                            const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  Surface_correspondence<TriangleMesh> out(a.input_mesh(), b.input_mesh());
  Blended_map<TriangleMesh> blended(a.input_mesh(), b.input_mesh());
  std::vector<internal::Point3> points = internal::extrapolate_on_work_meshes(a, b, alignment, np, out, blended);
  internal::refine_and_carry_to_input(points, a.work_mesh(), a.conformal_surface(), b.work_mesh(),
                                      b.conformal_surface(), np, blended);
  out.map = blended.map;
  out.timings.insert(out.timings.end(), blended.timings.begin(), blended.timings.end());
  return out;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes a dense map between two analysed surfaces by the symmetry-axis method:
/// aligns their axes (`align_symmetry_axes()` on the descriptors of the analyses) and
/// extrapolates the alignment (`extrapolate_correspondences()`).
///
/// Use this overload to map one surface to several others: each analysis is computed once.
///
/// <b>Fallback.</b> A map built on a wrong axis (an intrinsic self-map gone astray on a posed
/// shape) or on a poor alignment is wrong nearly everywhere, and its confidence, the
/// area-weighted mean area-distortion confidence of the blend, falls with it (measured on the
/// benchmark pairs: 0.48 for a wrong centaur axis against 0.90 for the Blended Intrinsic Maps of
/// the same pair). Unless `blended_intrinsic_map_fallback` is `false`, the pair's Blended
/// Intrinsic Maps (`blended_intrinsic_map()` on the analyses' work meshes and conformal
/// surfaces, so at the cost of its candidate maps only) are computed too, and the map of higher
/// confidence is kept; `method` says which, and both confidences are reported.
///
/// \param a the analysis of the source surface
/// \param b the analysis of the target surface
/// \param np named parameters of `align_symmetry_axes()`, `extrapolate_correspondences()` and
///   `blended_intrinsic_map()`, and:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{blended_intrinsic_map_fallback}
///     \cgalParamDescription{whether the Blended Intrinsic Maps of the pair are computed too and
///       kept when more confident than the symmetry-axis map}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{axis_landmarks}
///     \cgalParamDescription{known correspondences of points on the symmetry axes (pairs of
///       input vertex indices, at least 3): the alignment is built through them by
///       `align_symmetry_axes_through_landmarks()` instead of by `align_symmetry_axes()`}
///     \cgalParamType{`std::vector<std::pair<std::size_t, std::size_t>>`}
///     \cgalParamDefault{empty}
///   \cgalParamNEnd
///   \cgalParamNBegin{given_feature_pairs}
///     \cgalParamDescription{known feature correspondences in place of cF (see
///       `extrapolate_correspondences()`)}
///     \cgalParamType{`std::vector<std::pair<std::size_t, std::size_t>>`}
///     \cgalParamDefault{empty}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the map from the input vertices of `a` to the input mesh of `b` with the alignment
///   (its `input_vertex_pairs` on the input meshes), the features, cF, the blended triplets, the
///   confidences, the method kept and the time of each pairwise step. The output does not
///   depend on the number of threads.
/// \throws No_symmetry_error when a surface has no symmetry axis
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Surface_correspondence<TriangleMesh>
find_surface_correspondence(const Surface_analysis<TriangleMesh>& a, const Surface_analysis<TriangleMesh>& b,
                            const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const bool fallback = choose_parameter(get_parameter(np, internal_np::blended_intrinsic_map_fallback), true);
  if (a.axes().empty())
    throw No_symmetry_error(0, "find_surface_correspondence: the source surface has no reflective symmetry axis");
  if (b.axes().empty())
    throw No_symmetry_error(1, "find_surface_correspondence: the target surface has no reflective symmetry axis");
  const std::vector<std::pair<std::size_t, std::size_t>> landmarks =
    choose_parameter(get_parameter(np, internal_np::axis_landmarks), std::vector<std::pair<std::size_t, std::size_t>>());
  CGAL::Real_timer timer;
  timer.start();
  Axis_alignment alignment;
  if (landmarks.empty()) {
    alignment = align_symmetry_axes(a, b, np);
  } else {
    alignment = align_symmetry_axes_through_landmarks(a, b, landmarks, np);
  }
  const double t_align = timer.time();
  Surface_correspondence<TriangleMesh> out(a.input_mesh(), b.input_mesh());
  Blended_map<TriangleMesh> kept(a.input_mesh(), b.input_mesh());
  std::vector<internal::Point3> points = internal::extrapolate_on_work_meshes(a, b, alignment, np, out, kept);
  out.timings.insert(out.timings.begin(), {"axis alignment", t_align});
  out.timings.insert(out.timings.end(), kept.timings.begin(), kept.timings.end());
  kept.timings.clear();
  std::string prefix;
  if (fallback) {
    // the two blends are compared before refinement (which does not change their confidence),
    // and only the one kept is refined and carried to the input
    Blended_map<TriangleMesh> bim(a.input_mesh(), b.input_mesh());
    std::vector<internal::Point3> bim_points =
      internal::blended_intrinsic_map_on_work_meshes(a.conformal_surface(), b.conformal_surface(), np, bim);
    for (const auto& t : bim.timings)
      out.timings.emplace_back("fallback: " + t.first, t.second);
    bim.timings.clear();
    out.blended_intrinsic_map_confidence = bim.mean_confidence;
    if (bim.mean_confidence > out.confidence) {
      out.confidence = bim.mean_confidence;
      out.method = Correspondence_method::blended_intrinsic_maps;
      kept = std::move(bim);
      points = std::move(bim_points);
      prefix = "fallback: ";
    }
  }
  internal::refine_and_carry_to_input(points, a.work_mesh(), a.conformal_surface(), b.work_mesh(),
                                      b.conformal_surface(), np, kept);
  out.map = std::move(kept.map);
  for (const auto& t : kept.timings)
    out.timings.emplace_back(prefix + t.first, t.second);
  return out;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes a dense map between two surfaces by the symmetry-axis method of Liu, Kim and
/// Funkhouser (2012), from the input meshes to the map on their vertices.
///
/// Analyses both surfaces, at once (`Surface_analysis`: work mesh, geodesics, flattening,
/// symmetry axes, axis descriptors) and runs the overload taking the analyses; the per-surface
/// steps appear first in `timings`, prefixed `"A: "` and `"B: "` (the two analyses overlap in
/// time). When both surfaces are unusable, the error is the source's.
///
/// \param tm1 the source surface: a connected, manifold, genus-zero triangle mesh
/// \param tm2 the target surface, of the same kind
/// \param np named parameters of `Surface_analysis` and of the overload taking the analyses
///   (`blended_intrinsic_map_fallback` among them)
/// \throws Input_error when a surface cannot have a genus-zero work mesh
/// \throws No_symmetry_error when a surface has no symmetry axis
/// \returns the map on the input vertices of `tm1`, with the alignment, the features and the timings
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Surface_correspondence<TriangleMesh> find_surface_correspondence(const TriangleMesh& tm1, const TriangleMesh& tm2,
                                                                 const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  std::optional<Surface_analysis<TriangleMesh>> analysis_a, analysis_b;
  internal::run_both([&] { analysis_a.emplace(tm1, np); }, [&] { analysis_b.emplace(tm2, np); });
  const Surface_analysis<TriangleMesh>& a = *analysis_a;
  const Surface_analysis<TriangleMesh>& b = *analysis_b;
  Surface_correspondence<TriangleMesh> out = find_surface_correspondence(a, b, np);
  std::vector<std::pair<std::string, double>> t;
  for (const auto& x : a.timings())
    t.emplace_back("A: " + x.first, x.second);
  for (const auto& x : b.timings())
    t.emplace_back("B: " + x.first, x.second);
  out.timings.insert(out.timings.begin(), t.begin(), t.end());
  return out;
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_FIND_SURFACE_CORRESPONDENCE_H
