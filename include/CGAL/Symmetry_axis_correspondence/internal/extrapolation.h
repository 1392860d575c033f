// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_EXTRAPOLATION_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_EXTRAPOLATION_H

// The extrapolation of axis correspondences to a dense map (section 4.3 of the paper; the
// documentation of `extrapolate_correspondences()` says how): the features of each surface,
// the costs and the assignment of feature pairs, the triplets and their conformal maps, and the
// masks of the maps that break a feature pair, up to the blend on the work meshes.

#include <CGAL/Symmetry_axis_correspondence/Axis_alignment.h>
#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/internal/axis_features.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/blend.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/carry_to_input.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/covering_set.h>
#include <CGAL/Symmetry_axis_correspondence/internal/landmark_alignment.h>

#include <CGAL/Real_timer.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

namespace internal {

// A feature at work vertex `w` of `s`, its input vertex by `Work_mesh::input_vertex()`.
template <class TriangleMesh>
Axis_feature make_axis_feature(const Surface_analysis<TriangleMesh>& s, std::size_t w, double axis_distance,
                               double persistence, int side, double mirror_distance)
{
  Axis_feature x;
  x.vertex = s.work_mesh().input_vertex(w);
  x.work_vertex = w;
  x.axis_distance = axis_distance;
  x.persistence = persistence;
  x.side = side;
  x.mirror_distance = mirror_distance;
  return x;
}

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
  auto feature = [&](std::size_t w, double d, double p, int side, double m) {
    return make_axis_feature(s, w, d, p, side, m);
  };
  for (const auto& m : persistent_maxima(s.vertex_neighbours(), f.distance, persistence)) {
    if (f.side[m.first] == 0)
      continue;
    out.push_back(feature(m.first, f.distance[m.first], m.second, f.side[m.first], image[m.first] * scale));
    if (out.size() == max_features)
      break;
  }
  for (std::size_t v : s.conformal_surface().feature_points()) {
    if (out.size() >= max_features)
      break;
    const bool listed = std::any_of(out.begin(), out.end(), [&](const Axis_feature& x) { return x.work_vertex == v; });
    if (f.distance[v] <= on_axis && !listed)
      out.push_back(feature(v, f.distance[v], 0.0, 0, 0.0));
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
  auto feature = [&](std::size_t w, double d, double p, int side, double m) {
    return make_axis_feature(s, w, d, p, side, m);
  };
  for (std::size_t v : vertices)
    out.push_back(feature(v, f.distance[v], 0.0, f.side[v], image[v] * scale));
  return out;
}

// Whether a feature lies on the symmetry plane, its side of the loop a matter of chance: within
// `on_plane` of its mirror image, and attached at the loop (its distance from the axis less its
// persistence, the level at which its part joins the rest, within `on_plane` too: a tail whose
// base the loop passes). A hand held near the plane is within `on_plane` of its mirror image as
// well, but its arm joins the body at the shoulder, off the loop, and its side is that of the
// arm: the profile costs alone may favour the swap of two hands held near the plane.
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
// plane, and the two tips must pair (a lion's tail with a cat's). Two features on the axis are
// not paired: their triplets would be three points of the axes, as the extrapolation's own axis
// triplets are.
//
// Why the persistence: the profile less its minimum is the same for a limb's tip and for a
// small bump beside it (a finger on a hand), so a bump of persistence 0.05 can take the tip's
// partner from the tip itself; at weight 0.01 a bump ten times less persistent than the
// partner pays 0.01 ln 10 = 0.023 more.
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

// `extrapolate_correspondences()` up to the blend on the work meshes, into `out` (all but the
// map) and `blended` (its confidence and timings), so that `find_surface_correspondence()`
// refines only the map it keeps.
template <class TriangleMesh>
std::vector<Point3> extrapolate_on_work_meshes(const Surface_analysis<TriangleMesh>& a,
                                               const Surface_analysis<TriangleMesh>& b, const Axis_alignment& alignment,
                                               const Extrapolation_settings& settings,
                                               const Dense_map_settings& dense_map,
                                               Surface_correspondence<TriangleMesh>& out,
                                               Blended_map<TriangleMesh>& blended)
{
  const double persistence = settings.feature_persistence;
  const std::size_t max_features = settings.maximum_number_of_axis_features;
  const double max_cost = settings.maximum_feature_pair_cost;
  const double persistence_ratio_weight = settings.feature_persistence_ratio_weight;
  const std::size_t M = settings.number_of_triplet_axis_points;
  const double spacing = settings.triplet_axis_spacing;
  const double break_radius = settings.feature_break_radius;
  // a feature this close to its mirror image lies on the symmetry plane: which side of the
  // loop it falls on is chance (a tail)
  const double on_plane = settings.on_plane_feature_distance;
  if (alignment.axis_1 >= a.axes().size() || alignment.axis_2 >= b.axes().size())
    throw std::invalid_argument("extrapolate_correspondences: the alignment does not refer to axes of the surfaces");
  const std::vector<std::pair<std::size_t, std::size_t>>& cc = alignment.work_vertex_pairs;
  if (cc.size() < 3)
    throw std::invalid_argument("extrapolate_correspondences: fewer than 3 axis correspondences");

  out.alignment = alignment;
  CGAL::Real_timer timer;
  timer.start();

  // features and their distance fields
  const std::vector<std::pair<std::size_t, std::size_t>>& given = settings.given_feature_pairs;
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
      ids.push_back(x.work_vertex);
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
      triplets.push_back({{{p.first, q.first, out.features_1[f.first].work_vertex}},
                          {{p.second, q.second, out.features_2[f.second].work_vertex}}});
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
      const auto v = internal::nearest_corner(maps[m](out.features_1[f.first].work_vertex), tb);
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
    internal::best_covering_set(evaluated, a.conformal_surface(), b.conformal_surface(), dense_map, nullptr);
  std::vector<Conformal_map<TriangleMesh>> chosen;
  std::vector<std::vector<float>> masks;
  const std::size_t nv = num_vertices(a.work_mesh().mesh());
  for (std::size_t k : set) {
    chosen.push_back(maps[k]);
    out.blended_work_triplets.push_back(kept[k]);
    out.blended_confidences.push_back(evaluated[k].mean_confidence);
    masks.emplace_back();
    if (!broken[k].empty()) {
      masks.back().assign(nv, 1.0f);
      for (std::size_t v = 0; v < nv; ++v)
        if (in_broken_region(k, v))
          masks.back()[v] = 0.0f;
    }
  }
  out.blended_triplets = input_triplets(a.work_mesh(), b.work_mesh(), out.blended_work_triplets);
  out.timings.emplace_back("covering set", timer.time());
  std::vector<Point3> points =
    blend_on_work_meshes(chosen, a.conformal_surface(), b.conformal_surface(), dense_map, blended, &masks);
  out.confidence = blended.mean_confidence;
  out.symmetry_axis_confidence = blended.mean_confidence;
  return points;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_EXTRAPOLATION_H
