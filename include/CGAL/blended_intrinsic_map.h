// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_BLENDED_INTRINSIC_MAP_H
#define CGAL_BLENDED_INTRINSIC_MAP_H

/// \file blended_intrinsic_map.h
/// Dense maps between genus-zero surfaces by blending conformal maps: the automatic Blended
/// Intrinsic Maps method (`blended_intrinsic_map()`) and the dense map interpolating given
/// sparse correspondences (`interpolate_correspondences()`).

#include <CGAL/Symmetry_axis_correspondence/Conformal_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_map.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/extremity_refit.h>
#include <CGAL/Symmetry_axis_correspondence/internal/map_blending.h>
#include <CGAL/Symmetry_axis_correspondence/internal/map_refinement.h>
#include <CGAL/Symmetry_axis_correspondence/internal/run_both.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Real_timer.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// A correspondence of three source points with three target points (work-mesh vertex indices).
struct Triplet_correspondence
{
  /// the source vertices
  std::array<std::size_t, 3> source;
  /// the target vertices, `target[k]` corresponding to `source[k]`
  std::array<std::size_t, 3> target;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief The result of `blended_intrinsic_map()` and `interpolate_correspondences()`: the dense
/// map between the input meshes and what was found on the way.
template <class TriangleMesh>
struct Blended_map
{
  /// the dense map: every vertex of the first input mesh to a point of the second
  Surface_map<TriangleMesh> map;
  /// the triplets of the blended maps
  std::vector<Triplet_correspondence> blended_triplets;
  /// the mean confidence (area distortion, 1 is best) of each blended map on the samples
  std::vector<double> blended_confidences;
  /// the number of candidate triplets considered
  std::size_t number_of_candidate_triplets = 0;
  /// the number of candidate conformal maps evaluated
  std::size_t number_of_evaluated_maps = 0;
  /// the number of feature-point disks whose blend a rigid fit replaced (`extremity_refit_radius`)
  std::size_t number_of_refitted_extremities = 0;
  /// the area-weighted mean over the first work mesh of the blended map's confidence
  double mean_confidence = 0.0;
  /// the isometric distortion of the chosen set on the samples: the mean difference of
  /// geodesic distances between pairs of samples and between their images, over sqrt(area)
  /// (`blended_intrinsic_map()` only)
  double isometric_distortion = 0.0;
  /// the time of each step, in seconds
  std::vector<std::pair<std::string, double>> timings;

  /// an empty result for the two meshes
  /// \param source the source mesh
  /// \param target the target mesh
  Blended_map(const TriangleMesh& source, const TriangleMesh& target) : map(source, target) {}
};

namespace internal {

// Refines the blended points of the source's work vertices (on or near the target's work
// mesh) by geodesic landmarks (internal/map_refinement.h). The landmarks are the first
// farthest-point samples of the source, whose distance fields the conformal analysis holds;
// their images are those of the map being refined, so each round moves them too.
template <class TriangleMesh, class NamedParameters>
void refine_blended_points(const Conformal_surface<TriangleMesh>& sa, const Work_mesh<TriangleMesh>& b,
                           const Conformal_surface<TriangleMesh>& sb, const Indexed_triangle_mesh& connectivity,
                           const NamedParameters& np, std::vector<Point3>& blended)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Point = typename Work_mesh<TriangleMesh>::Point;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  const std::size_t iterations = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::number_of_refinement_iterations), std::size_t(2)));
  const double radius = choose_parameter(get_parameter(np, internal_np::refinement_radius), 0.07);
  const Geodesic_samples& samples = sa.features().samples;
  const std::size_t nk = (std::min)(
    static_cast<std::size_t>(
      choose_parameter(get_parameter(np, internal_np::number_of_refinement_landmarks), std::size_t(256))),
    samples.samples.size());
  if (iterations == 0 || nk < 3)
    return;
  if (!(radius > 0.0))
    throw std::invalid_argument("refinement_radius must be positive");
  const double stiffness = choose_parameter(get_parameter(np, internal_np::refinement_scale_stiffness),
                                            std::numeric_limits<double>::infinity());
  if (!(stiffness >= 0.0))
    throw std::invalid_argument("refinement_scale_stiffness must be non-negative");
  const double scale_radius = choose_parameter(get_parameter(np, internal_np::refinement_scale_radius), 0.07);
  if (!(scale_radius >= 0.0))
    throw std::invalid_argument("refinement_scale_radius must be non-negative");
  const TriangleMesh& wb = b.mesh(); // `connectivity` is that of wb
  const auto vim = CGAL::get_initialized_vertex_index_map(wb);
  std::vector<Point> points(connectivity.neighbours.size());
  for (auto v : vertices(wb))
    points[get(vim, v)] = get(CGAL::vertex_point, wb, v);
  // each descent starts at the corner nearest to the blended point's projection onto the
  // target: the nearest vertex of a point averaged off the surface may be across a thin part
  std::vector<std::size_t> images(blended.size());
  {
    using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type;
    CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VPM>>> tree;
    CGAL::Polygon_mesh_processing::build_AABB_tree(wb, tree);
    tree.accelerate_distance_queries(); // built now: the parallel queries only read it
    tbb::parallel_for(std::size_t(0), blended.size(), [&](std::size_t v) {
      images[v] = get(vim, nearest_corner(CGAL::Polygon_mesh_processing::locate_with_AABB_tree(
                                            Point(blended[v][0], blended[v][1], blended[v][2]), tree, wb),
                                          wb));
    });
  }
  const double source_scale = 1.0 / std::sqrt(sa.area()), target_scale = 1.0 / std::sqrt(sb.area());
  std::vector<Refined_image> refined;
  // A landmark whose image did not move in the last round keeps its field: a field depends on
  // its source vertex only (the blocked solves are bit-identical to single ones), and after the
  // first round most images stay (154 of 256 on SCAPE mesh000 -> mesh001, 222 in the third).
  std::vector<std::size_t> landmark_images(nk, std::numeric_limits<std::size_t>::max());
  std::vector<std::vector<double>> fields(nk);
  std::vector<double> factors; // the map's local scale, fitted on the blend (empty: 1)
  for (std::size_t it = 0; it < iterations; ++it) {
    std::vector<std::size_t> moved, moved_images;
    for (std::size_t k = 0; k < nk; ++k)
      if (images[samples.samples[k]] != landmark_images[k]) {
        landmark_images[k] = images[samples.samples[k]];
        moved.push_back(k);
        moved_images.push_back(landmark_images[k]);
      }
    std::vector<std::vector<double>> solved = sb.solver().distances_from_many_indices(moved_images);
    for (std::size_t m = 0; m < moved.size(); ++m)
      fields[moved[m]] = std::move(solved[m]);
    if (it == 0 && scale_radius > 0.0)
      factors = local_map_scales(nk, samples.distances, source_scale, fields, target_scale, radius, scale_radius,
                                 images);
    refined = refine_by_landmarks(nk, samples.distances, source_scale, fields, target_scale, connectivity, radius,
                                  stiffness, images, factors);
  }
  for (std::size_t v = 0; v < blended.size(); ++v) {
    Point3 p{{0.0, 0.0, 0.0}};
    const std::array<std::size_t, 3>& f = connectivity.face_corners[refined[v].face];
    for (int c = 0; c < 3; ++c) {
      const Point& q = points[f[c]];
      p[0] += refined[v].weights[c] * CGAL::to_double(q.x());
      p[1] += refined[v].weights[c] * CGAL::to_double(q.y());
      p[2] += refined[v].weights[c] * CGAL::to_double(q.z());
    }
    blended[v] = p;
  }
}

// Refits the disks around the source's feature points in the blended points (on or near the
// target's work mesh) rigidly (internal/extremity_refit.h); returns the number of disks refitted.
template <class TriangleMesh, class NamedParameters>
std::size_t refit_blended_extremities(const Conformal_surface<TriangleMesh>& sa, const Conformal_surface<TriangleMesh>& sb,
                                      const Indexed_triangle_mesh& target, const NamedParameters& np,
                                      std::vector<Point3>& blended)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Extremity_refit_settings settings;
  settings.radius = choose_parameter(get_parameter(np, internal_np::extremity_refit_radius), settings.radius);
  if (!(settings.radius >= 0.0))
    throw std::invalid_argument("extremity_refit_radius must be non-negative");
  if (settings.radius == 0.0 || sa.feature_points().empty())
    return 0;
  auto points_of = [](const TriangleMesh& tm) {
    const auto vim = CGAL::get_initialized_vertex_index_map(tm);
    std::vector<Point3> out(num_vertices(tm));
    for (auto v : vertices(tm)) {
      const auto& q = get(CGAL::vertex_point, tm, v);
      out[get(vim, v)] = {{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}};
    }
    return out;
  };
  const std::vector<Point3> source_points = points_of(sa.mesh()), target_points = points_of(sb.mesh());
  const std::vector<std::size_t>& tips = sa.feature_points();
  std::vector<std::size_t> tip_images(tips.size());
  for (std::size_t k = 0; k < tips.size(); ++k) { // the nearest target vertex: a few queries
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < target_points.size(); ++t) {
      const double d = squared_distance3(target_points[t], blended[tips[k]]);
      if (d < best) {
        best = d;
        tip_images[k] = t;
      }
    }
  }
  const std::vector<Extremity_refit> refits =
    refit_extremities(source_points, tips, sa.feature_distances(), std::sqrt(sa.area()), target_points, target,
                      std::sqrt(sb.area()), tip_images, settings, blended);
  return static_cast<std::size_t>(
    std::count_if(refits.begin(), refits.end(), [](const Extremity_refit& r) { return r.accepted; }));
}

// The blend of conformal maps between the work meshes at the source's work vertices (`masks`:
// see `blend_maps_at_vertices()`), not yet refined: sets `out.mean_confidence` (the refinement
// does not change it, so two blends can be compared before either is refined).
template <class TriangleMesh, class NamedParameters>
std::vector<Point3> blend_on_work_meshes(const std::vector<Conformal_map<TriangleMesh>>& maps,
                                         const Conformal_surface<TriangleMesh>& sa,
                                         const Conformal_surface<TriangleMesh>& sb, const NamedParameters& np,
                                         Blended_map<TriangleMesh>& out,
                                         const std::vector<std::vector<float>>* masks = nullptr)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::size_t smoothing = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::confidence_smoothing_iterations), std::size_t(10)));
  CGAL::Real_timer timer;
  timer.start();
  std::vector<Point3> blended;
  std::vector<double> confidence;
  const double mode_radius = 2.0 * choose_parameter(get_parameter(np, internal_np::consistency_radius), 0.05) *
                             std::sqrt(sb.area());
  blend_maps_at_vertices(maps, smoothing, 0.05, mode_radius, blended, confidence, masks);
  const std::vector<double>& vertex_area = sa.solver().vertex_areas();
  double csum = 0.0, asum = 0.0;
  for (std::size_t v = 0; v < confidence.size(); ++v) {
    csum += vertex_area[v] * confidence[v];
    asum += vertex_area[v];
  }
  out.mean_confidence = asum > 0.0 ? csum / asum : 0.0;
  out.timings.emplace_back("blend", timer.time());
  return blended;
}

// Refines a blend of `blend_on_work_meshes()` (`refine_blended_points()`) and carries it to the
// input vertices of `a`, into `out.map`.
template <class TriangleMesh, class NamedParameters>
void refine_and_carry_to_input(std::vector<Point3>& blended, const Work_mesh<TriangleMesh>& a,
                               const Conformal_surface<TriangleMesh>& sa, const Work_mesh<TriangleMesh>& b,
                               const Conformal_surface<TriangleMesh>& sb, const NamedParameters& np,
                               Blended_map<TriangleMesh>& out)
{
  using Point = typename Work_mesh<TriangleMesh>::Point;
  CGAL::Real_timer timer;
  timer.start();
  {
    const Indexed_triangle_mesh target_connectivity(b.mesh()); // sb's mesh: both steps walk it
    out.number_of_refitted_extremities = refit_blended_extremities(sa, sb, target_connectivity, np, blended);
    out.timings.emplace_back("extremity refit", timer.time());
    timer.reset();
    refine_blended_points(sa, b, sb, target_connectivity, np, blended);
  }
  out.timings.emplace_back("refinement", timer.time());
  timer.reset();

  // the blended points carried to the input vertices of a (`Work_mesh::carry_to_input()`),
  // each located on b's input (`Work_mesh::locate_on_input()`)
  const std::vector<Point3> carried = a.carry_to_input(blended);
  const std::size_t n_in = out.map.size();
  std::vector<typename Surface_map<TriangleMesh>::Face_location> images(n_in);
  tbb::parallel_for(std::size_t(0), n_in, [&](std::size_t i) {
    images[i] = b.locate_on_input(Point(carried[i][0], carried[i][1], carried[i][2]));
  });
  for (std::size_t i = 0; i < n_in; ++i)
    out.map.set_image(i, images[i]);
  out.timings.emplace_back("carry to input", timer.time());
}

// The dense map on the input vertices of `a` from blended conformal maps between the work meshes
// (`masks`: see `blend_maps_at_vertices()`), refined by `refine_blended_points()`.
template <class TriangleMesh, class NamedParameters>
void blend_to_input(const std::vector<Conformal_map<TriangleMesh>>& maps, const Work_mesh<TriangleMesh>& a,
                    const Conformal_surface<TriangleMesh>& sa, const Work_mesh<TriangleMesh>& b,
                    const Conformal_surface<TriangleMesh>& sb, const NamedParameters& np,
                    Blended_map<TriangleMesh>& out, const std::vector<std::vector<float>>* masks = nullptr)
{
  std::vector<Point3> blended = blend_on_work_meshes(maps, sa, sb, np, out, masks);
  refine_and_carry_to_input(blended, a, sa, b, sb, np, out);
}

// Evaluates the candidate maps on the source samples, in parallel.
template <class TriangleMesh>
std::vector<Evaluated_map> evaluate_maps(const std::vector<Conformal_map<TriangleMesh>>& maps,
                                         const Conformal_surface<TriangleMesh>& sa)
{
  const Geodesic_samples& samples = sa.features().samples;
  std::vector<Evaluated_map> out(maps.size());
  tbb::parallel_for(std::size_t(0), maps.size(), [&](std::size_t m) {
    out[m] = evaluate_map(maps[m], samples.samples, samples.voronoi_areas);
  });
  return out;
}

// indices of `values` by decreasing value, ties by index
inline std::vector<std::size_t> decreasing_order(const std::vector<double>& values)
{
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return values[x] > values[y]; });
  return order;
}

// The set of maps to blend, chosen among `evaluated` (maps from `sa`'s surface to `sb`'s): seeds
// are the first member of the consistent set of each of the top three eigenvectors of the
// consistency matrix of the 200 most confident maps, and the ten most confident maps; each seed
// grows into a covering set (`grow_covering_set()`), and the set of best coverage less
// isometric distortion wins. The sets are told apart by their coverage less the isometric
// distortion of their blend on the samples (each sample taken by its most confident member): a
// set with a limb on the wrong limb stretches geodesic distances, which area distortion alone
// does not see, while distortion alone cannot tell a person from its front-back turned copy.
template <class TriangleMesh, class NamedParameters>
std::vector<std::size_t> best_covering_set(const std::vector<Evaluated_map>& evaluated,
                                           const Conformal_surface<TriangleMesh>& sa,
                                           const Conformal_surface<TriangleMesh>& sb, const NamedParameters& np,
                                           double* distortion_out)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::size_t max_blended = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::maximum_number_of_blended_maps), std::size_t(25)));
  const double radius = choose_parameter(get_parameter(np, internal_np::consistency_radius), 0.05);
  std::vector<double> mean(evaluated.size());
  for (std::size_t m = 0; m < evaluated.size(); ++m)
    mean[m] = evaluated[m].mean_confidence;
  std::vector<std::size_t> order = decreasing_order(mean);
  order.resize((std::min)(order.size(), std::size_t(200)));
  std::vector<Evaluated_map> top;
  for (std::size_t m : order)
    top.push_back(evaluated[m]);
  const std::vector<double>& sample_weights = sa.features().samples.voronoi_areas;
  const double agreement_radius =
    choose_parameter(get_parameter(np, internal_np::agreement_radius), 0.2) * std::sqrt(sb.area());
  const double max_disagreement = choose_parameter(get_parameter(np, internal_np::maximum_disagreement), 0.05);
  std::vector<std::size_t> seeds;
  for (std::size_t first : consistency_seeds(top, sample_weights, radius * std::sqrt(sb.area()), 3))
    seeds.push_back(order[first]);
  for (std::size_t k = 0; k < order.size() && k < 10; ++k)
    seeds.push_back(order[k]);
  std::vector<char> tried(evaluated.size(), 0);
  std::vector<std::size_t> best_set;
  double best_distortion = std::numeric_limits<double>::infinity();
  double best_score = -std::numeric_limits<double>::infinity();
  const std::size_t ns = sample_weights.size();
  for (std::size_t seed : seeds) {
    if (tried[seed])
      continue;
    tried[seed] = 1;
    double coverage = 0.0;
    std::vector<std::size_t> set = grow_covering_set(evaluated, sample_weights, sb.features().samples, seed,
                                                     agreement_radius, max_disagreement, 0.005, max_blended, &coverage);
    std::vector<std::size_t> image_vertices(ns);
    for (std::size_t k = 0; k < ns; ++k) {
      std::size_t owner = set.front();
      for (std::size_t m : set)
        if (evaluated[m].confidence[k] > evaluated[owner].confidence[k])
          owner = m;
      image_vertices[k] = evaluated[owner].image_vertices[k];
    }
    const double distortion =
      isometric_distortion(image_vertices, sa.features().samples, sb.features().samples, sample_weights);
    const double score = coverage - distortion;
    if (score > best_score) {
      best_score = score;
      best_distortion = distortion;
      best_set = set;
    }
  }
  if (distortion_out)
    *distortion_out = best_distortion;
  return best_set;
}
} // namespace internal

namespace internal {

// `blended_intrinsic_map()` up to the blend on the work meshes (not refined, not carried to the
// input), so that `find_surface_correspondence()` refines only the map it keeps.
template <class TriangleMesh, class NamedParameters>
std::vector<Point3> blended_intrinsic_map_on_work_meshes(const Conformal_surface<TriangleMesh>& sa,
                                                         const Conformal_surface<TriangleMesh>& sb,
                                                         const NamedParameters& np, Blended_map<TriangleMesh>& out)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::size_t max_candidates = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::maximum_number_of_candidate_maps), std::size_t(1000)));
  const std::size_t max_screened = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::number_of_screened_candidate_maps), std::size_t(3000)));

  CGAL::Real_timer timer;
  timer.start();

  // candidate triplets: every triplet of source features against every ordered triplet of
  // target features, ranked by the disagreement of normalised geodesic distances and AGD
  const std::vector<std::size_t>& fa = sa.feature_points();
  const std::vector<std::size_t>& fb = sb.feature_points();
  if (fa.size() < 3 || fb.size() < 3)
    throw std::invalid_argument("blended_intrinsic_map: fewer than 3 feature points on a surface");
  const double ra = 1.0 / std::sqrt(sa.area()), rb = 1.0 / std::sqrt(sb.area());
  auto da = [&](std::size_t i, std::size_t j) { return sa.feature_distances()[i][fa[j]] * ra; };
  auto db = [&](std::size_t i, std::size_t j) { return sb.feature_distances()[i][fb[j]] * rb; };
  const std::vector<double>& agd_a = sa.features().agd;
  const std::vector<double>& agd_b = sb.features().agd;
  struct Candidate
  {
    double cost;
    std::array<std::size_t, 3> i, j; // feature positions
  };
  std::vector<Candidate> candidates;
  for (std::size_t i0 = 0; i0 < fa.size(); ++i0)
    for (std::size_t i1 = i0 + 1; i1 < fa.size(); ++i1)
      for (std::size_t i2 = i1 + 1; i2 < fa.size(); ++i2)
        for (std::size_t j0 = 0; j0 < fb.size(); ++j0)
          for (std::size_t j1 = 0; j1 < fb.size(); ++j1)
            for (std::size_t j2 = 0; j2 < fb.size(); ++j2) {
              if (j0 == j1 || j1 == j2 || j0 == j2)
                continue;
              const double dd = (std::max)({std::abs(da(i0, i1) - db(j0, j1)), std::abs(da(i1, i2) - db(j1, j2)),
                                            std::abs(da(i0, i2) - db(j0, j2))});
              const double dg = (std::max)({std::abs(agd_a[fa[i0]] - agd_b[fb[j0]]), std::abs(agd_a[fa[i1]] - agd_b[fb[j1]]),
                                            std::abs(agd_a[fa[i2]] - agd_b[fb[j2]])});
              candidates.push_back({dd + dg, {{i0, i1, i2}}, {{j0, j1, j2}}});
            }
  out.number_of_candidate_triplets = candidates.size();
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.cost < y.cost; });
  const std::size_t first_cut = (std::max)(max_candidates, max_screened);
  if (candidates.size() > first_cut)
    candidates.resize(first_cut);

  std::vector<Conformal_map<TriangleMesh>> maps;
  std::vector<Triplet_correspondence> triplets;
  for (const Candidate& c : candidates) {
    const Triplet_correspondence t{{{fa[c.i[0]], fa[c.i[1]], fa[c.i[2]]}}, {{fb[c.j[0]], fb[c.j[1]], fb[c.j[2]]}}};
    std::optional<Conformal_map<TriangleMesh>> m =
      Conformal_map<TriangleMesh>::from_triplet(sa.flattening(), sb.flattening(), t.source, t.target);
    if (m) {
      maps.push_back(*m);
      triplets.push_back(t);
    }
  }
  // The triplet cost misses good maps on shapes with many similar features (dog0 -> dog1: every
  // set of the first 1000 maps a foreleg onto the chest). The maps after the first
  // `max_candidates`, up to `max_screened`, are screened on the first 32 farthest-point samples,
  // and the most confident quarter of `max_candidates` of them is evaluated too.
  if (maps.size() > max_candidates) {
    const Geodesic_samples& samples = sa.features().samples;
    const std::size_t ns = (std::min)(std::size_t(32), samples.samples.size());
    const std::vector<std::size_t> first_samples(samples.samples.begin(), samples.samples.begin() + ns);
    const std::vector<double> first_weights(samples.voronoi_areas.begin(), samples.voronoi_areas.begin() + ns);
    std::vector<double> screened(maps.size());
    tbb::parallel_for(max_candidates, maps.size(), [&](std::size_t m) {
      screened[m] = internal::evaluate_map(maps[m], first_samples, first_weights).mean_confidence;
    });
    // the first max_candidates kept whatever their screened confidence
    for (std::size_t m = 0; m < max_candidates; ++m)
      screened[m] = std::numeric_limits<double>::infinity();
    std::vector<std::size_t> order = internal::decreasing_order(screened);
    order.resize((std::min)(order.size(), max_candidates + max_candidates / 4));
    std::sort(order.begin(), order.end());
    std::vector<Conformal_map<TriangleMesh>> kept_maps;
    std::vector<Triplet_correspondence> kept_triplets;
    for (std::size_t m : order) {
      kept_maps.push_back(maps[m]);
      kept_triplets.push_back(triplets[m]);
    }
    maps.swap(kept_maps);
    triplets.swap(kept_triplets);
  }
  out.timings.emplace_back("candidates", timer.time());
  timer.reset();

  std::vector<internal::Evaluated_map> evaluated = internal::evaluate_maps(maps, sa);
  out.number_of_evaluated_maps = evaluated.size();
  out.timings.emplace_back("confidence", timer.time());
  timer.reset();
  if (evaluated.empty())
    throw std::runtime_error("blended_intrinsic_map: no candidate map could be built");

  std::vector<double> mean(evaluated.size());
  for (std::size_t m = 0; m < evaluated.size(); ++m)
    mean[m] = evaluated[m].mean_confidence;
  double best_distortion = 0.0;
  const std::vector<std::size_t> best_set = internal::best_covering_set(evaluated, sa, sb, np, &best_distortion);
  out.isometric_distortion = best_distortion;
  out.timings.emplace_back("consistent sets", timer.time());
  timer.reset();

  std::vector<Conformal_map<TriangleMesh>> chosen;
  for (std::size_t k : best_set) {
    chosen.push_back(maps[k]);
    out.blended_triplets.push_back(triplets[k]);
    out.blended_confidences.push_back(mean[k]);
  }
  return blend_on_work_meshes(chosen, sa, sb, np, out);
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the dense map between two genus-zero surfaces by the automatic Blended
/// Intrinsic Maps method (Kim, Lipman and Funkhouser 2011).
///
/// Candidate conformal maps come from triplets of AGD feature points of both surfaces, ranked by
/// how well the triplets' mutual geodesic distances and AGD values agree: the first
/// `maximum_number_of_candidate_maps` are candidates, and of the next ones, up to
/// `number_of_screened_candidate_maps`, those most confident on 32 samples (a quarter as many);
/// each candidate is
/// evaluated at the farthest-point samples of the first surface (area-distortion confidence);
/// the consistency matrix of the 200 most confident candidates gives, through its top three
/// eigenvectors, three seed maps, joined by the ten most confident candidates; each seed grows greedily into a set, adding the map that most
/// raises the coverage (the area-weighted best confidence over the samples) among the maps that
/// agree with the set where both are confident; the set of best coverage less isometric
/// distortion (the mean change of geodesic distances between samples, over sqrt(area)) is
/// blended with
/// per-point confidence weights around the weighted mode of the images; where no map is
/// confident (a thin protrusion, such as a tail's tuft, that every conformal map shrinks to
/// almost nothing) a point takes, after its more confident neighbours, the mode nearest to
/// their images. The disks around the source's feature points are then refitted rigidly where a
/// rigid fit beats the blend's by a margin (`extremity_refit_radius`: a blend may turn a hand
/// about its forearm), and the map is
/// refined by geodesic landmarks (`number_of_refinement_iterations` rounds): each vertex moves,
/// by a descent from its image, to the target point whose geodesic distances to the images of
/// the source's farthest-point samples best match its own distances to them, the target's
/// times the map's local scale (fitted on the blend and averaged over `refinement_scale_radius`:
/// shapes of different proportions), nearby samples
/// weighted most (a Gaussian of radius `refinement_radius`); this sharpens a map that is right at
/// the scale of limbs. The result is carried to the input vertices of the first
/// surface, each mapped to a point of the second input surface.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
///
/// \param a the work mesh of the source surface, with its conformal analysis `sa`
/// \param sa the conformal analysis of `a.mesh()`
/// \param b the work mesh of the target surface
/// \param sb the conformal analysis of `b.mesh()`
/// \param np optional named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{maximum_number_of_candidate_maps}
///     \cgalParamDescription{the number of best-ranked candidate triplets turned into conformal maps}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{1000}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_screened_candidate_maps}
///     \cgalParamDescription{the number of best-ranked candidate triplets screened on 32 samples, of
///       which the most confident quarter of `maximum_number_of_candidate_maps` beyond the first
///       `maximum_number_of_candidate_maps` joins the candidates}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{3000}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_number_of_blended_maps}
///     \cgalParamDescription{the largest consistent set blended}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{25}
///   \cgalParamNEnd
///   \cgalParamNBegin{consistency_radius}
///     \cgalParamDescription{distance (fraction of sqrt(area) of the target) within which two maps agree}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.05}
///   \cgalParamNEnd
///   \cgalParamNBegin{agreement_radius}
///     \cgalParamDescription{distance (fraction of sqrt(area) of the target) within which a
///       candidate agrees with the growing set}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.2}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_disagreement}
///     \cgalParamDescription{largest fraction of the confidence shared with the set on which a
///       candidate may disagree with it and still join}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.05}
///   \cgalParamNEnd
///   \cgalParamNBegin{confidence_smoothing_iterations}
///     \cgalParamDescription{rounds of neighbour averaging of each map's confidence before blending}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{10}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_refinement_iterations}
///     \cgalParamDescription{rounds of refinement of the blend by geodesic landmarks (0: none)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{2}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_refinement_landmarks}
///     \cgalParamDescription{the number of farthest-point samples of the source used as landmarks}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{256}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_radius}
///     \cgalParamDescription{geodesic radius (fraction of sqrt(area) of the source) of a landmark's
///       Gaussian weight in the refinement}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.07}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_scale_stiffness}
///     \cgalParamDescription{how strongly the refinement holds a further scale of the target's
///       normalised distances at each candidate point at 1 (infinity: none)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`std::numeric_limits<double>::infinity()`}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_scale_radius}
///     \cgalParamDescription{geodesic radius (fraction of sqrt(area) of the source) over which the
///       map's local scale is averaged before the refinement (0: scale 1, the surfaces taken as
///       isometric)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.07}
///   \cgalParamNEnd
///   \cgalParamNBegin{extremity_refit_radius}
///     \cgalParamDescription{geodesic radius (fraction of sqrt(area) of the source) of the disk
///       around each feature point refitted rigidly onto the target before the refinement
///       (0: none)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.08}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the map from the input vertices of `a` to the input mesh of `b`, with the blended
/// triplets, their confidences and the time of each step. The output does not depend on the
/// number of threads.
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Blended_map<TriangleMesh> blended_intrinsic_map(const Work_mesh<TriangleMesh>& a,
                                                const Conformal_surface<TriangleMesh>& sa,
                                                const Work_mesh<TriangleMesh>& b,
                                                const Conformal_surface<TriangleMesh>& sb,
                                                const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  Blended_map<TriangleMesh> out(a.input_mesh(), b.input_mesh());
  std::vector<internal::Point3> blended = internal::blended_intrinsic_map_on_work_meshes(sa, sb, np, out);
  internal::refine_and_carry_to_input(blended, a, sa, b, sb, np, out);
  return out;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes `blended_intrinsic_map()` between two input meshes: builds their work meshes
/// and conformal analyses first (the two surfaces' at once; when both are unusable, the error
/// is the source's).
///
/// \param tm1 the source surface: a connected, manifold, genus-zero triangle mesh
/// \param tm2 the target surface, of the same kind
/// \param np named parameters of `Work_mesh`, `Conformal_surface` and
///   `blended_intrinsic_map()`
/// \throws Input_error when a surface is not genus zero, connected and manifold
/// \returns the dense map from `tm1` to `tm2`, on their input vertices
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Blended_map<TriangleMesh> blended_intrinsic_map(const TriangleMesh& tm1, const TriangleMesh& tm2,
                                                const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  std::optional<Work_mesh<TriangleMesh>> work_a, work_b;
  internal::run_both([&] { work_a.emplace(tm1, np); }, [&] { work_b.emplace(tm2, np); });
  const Work_mesh<TriangleMesh>& a = *work_a;
  const Work_mesh<TriangleMesh>& b = *work_b;
  std::optional<Conformal_surface<TriangleMesh>> surface_a, surface_b;
  internal::run_both([&] { surface_a.emplace(a.mesh(), np); }, [&] { surface_b.emplace(b.mesh(), np); });
  const Conformal_surface<TriangleMesh>& sa = *surface_a;
  const Conformal_surface<TriangleMesh>& sb = *surface_b;
  return blended_intrinsic_map(a, sa, b, sb, np);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the dense map that interpolates given correspondences between two work
/// meshes, by blending the conformal maps of the given triplets.
///
/// Each triplet defines a conformal map; they are ranked by their mean confidence and the
/// `maximum_number_of_blended_maps` best are blended with per-point confidence weights (no
/// consistency selection: the correspondences are trusted).
///
/// \param a the source work mesh and `sa` its conformal analysis
/// \param sa the conformal analysis of `a.mesh()`
/// \param b the target work mesh
/// \param sb the conformal analysis of `b.mesh()`
/// \param triplets the triplets of corresponding work-mesh vertices
/// \param np optional named parameters: `maximum_number_of_blended_maps` (default 25),
///   `confidence_smoothing_iterations` (default 10), the refinement's
///   `number_of_refinement_iterations` (default 2), `number_of_refinement_landmarks` (default 256)
///   `refinement_radius` (default 0.07), `refinement_scale_radius` (default 0.07) and
///   `refinement_scale_stiffness` (default infinity), and
///   `extremity_refit_radius` (default 0.08), see `blended_intrinsic_map()`
/// \throws std::invalid_argument when no triplet defines a map
/// \returns the dense map, with the triplets blended and their confidences
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Blended_map<TriangleMesh> blend_triplet_maps(const Work_mesh<TriangleMesh>& a,
                                             const Conformal_surface<TriangleMesh>& sa,
                                             const Work_mesh<TriangleMesh>& b,
                                             const Conformal_surface<TriangleMesh>& sb,
                                             const std::vector<Triplet_correspondence>& triplets,
                                             const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::size_t max_blended = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::maximum_number_of_blended_maps), std::size_t(25)));
  Blended_map<TriangleMesh> out(a.input_mesh(), b.input_mesh());
  CGAL::Real_timer timer;
  timer.start();
  std::vector<Conformal_map<TriangleMesh>> maps;
  std::vector<Triplet_correspondence> kept;
  for (const Triplet_correspondence& t : triplets) {
    std::optional<Conformal_map<TriangleMesh>> m =
      Conformal_map<TriangleMesh>::from_triplet(sa.flattening(), sb.flattening(), t.source, t.target);
    if (m) {
      maps.push_back(*m);
      kept.push_back(t);
    }
  }
  if (maps.empty())
    throw std::invalid_argument("blend_triplet_maps: no triplet defines a conformal map");
  out.number_of_candidate_triplets = triplets.size();
  const std::vector<internal::Evaluated_map> evaluated = internal::evaluate_maps(maps, sa);
  out.number_of_evaluated_maps = evaluated.size();
  std::vector<double> mean(evaluated.size());
  for (std::size_t m = 0; m < evaluated.size(); ++m)
    mean[m] = evaluated[m].mean_confidence;
  std::vector<std::size_t> order = internal::decreasing_order(mean);
  order.resize((std::min)(order.size(), max_blended));
  std::vector<Conformal_map<TriangleMesh>> chosen;
  for (std::size_t k : order) {
    chosen.push_back(maps[k]);
    out.blended_triplets.push_back(kept[k]);
    out.blended_confidences.push_back(mean[k]);
  }
  out.timings.emplace_back("confidence", timer.time());
  internal::blend_to_input(chosen, a, sa, b, sb, np, out);
  return out;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the dense map that interpolates sparse vertex correspondences between two
/// work meshes: the triplets are formed from the pairs (all of them up to 2,000, otherwise an
/// evenly spread deterministic selection) and blended by `blend_triplet_maps()`.
///
/// \param pairs corresponding work-mesh vertex indices `(vertex of a, vertex of b)`, at least 3
/// \throws std::invalid_argument with fewer than 3 pairs
/// \param a the source work mesh
/// \param sa the conformal analysis of `a.mesh()`
/// \param b the target work mesh
/// \param sb the conformal analysis of `b.mesh()`
/// \param np optional named parameters of `blend_triplet_maps()`
/// \returns the dense map
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Blended_map<TriangleMesh> interpolate_correspondences(const Work_mesh<TriangleMesh>& a,
                                                      const Conformal_surface<TriangleMesh>& sa,
                                                      const Work_mesh<TriangleMesh>& b,
                                                      const Conformal_surface<TriangleMesh>& sb,
                                                      const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                                                      const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  const std::size_t n = pairs.size();
  if (n < 3)
    throw std::invalid_argument("interpolate_correspondences: at least 3 correspondences are needed");
  std::vector<Triplet_correspondence> triplets;
  const std::size_t total = n * (n - 1) * (n - 2) / 6;
  const std::size_t cap = 2000;
  const std::size_t stride = total <= cap ? 1 : (total + cap - 1) / cap;
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t l = j + 1; l < n; ++l, ++k)
        if (k % stride == 0)
          triplets.push_back({{{pairs[i].first, pairs[j].first, pairs[l].first}},
                              {{pairs[i].second, pairs[j].second, pairs[l].second}}});
  return blend_triplet_maps(a, sa, b, sb, triplets, np);
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_BLENDED_INTRINSIC_MAP_H
