// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_BLENDED_INTRINSIC_MAP_H
#define CGAL_BLENDED_INTRINSIC_MAP_H

/// \file blended_intrinsic_map.h
/// The automatic Blended Intrinsic Maps method (`blended_intrinsic_map()`): candidate conformal
/// maps from triplets of feature points, then the dense-map steps every method shares
/// (`Blended_map.h`).

#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/carry_to_input.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/covering_set.h>
#include <CGAL/Symmetry_axis_correspondence/run_both.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/Real_timer.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The settings of the candidate search of `blended_intrinsic_map()`; each member's
/// initial value is the default of the named parameter of the same name.
struct Blended_intrinsic_map_settings
{
  /// the number of best-ranked candidate triplets turned into conformal maps
  std::size_t maximum_number_of_candidate_maps = 1000;
  /// the number of best-ranked candidate triplets screened on 32 samples
  std::size_t number_of_screened_candidate_maps = 3000;

  /// \brief reads the named parameters of the candidate search, each absent one taking the
  /// member's initial value.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param np the named parameters
  /// \returns the settings
  template <class NamedParameters>
  static Blended_intrinsic_map_settings from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Blended_intrinsic_map_settings s;
    s.maximum_number_of_candidate_maps =
      choose_parameter(get_parameter(np, internal_np::maximum_number_of_candidate_maps), s.maximum_number_of_candidate_maps);
    s.number_of_screened_candidate_maps = choose_parameter(
      get_parameter(np, internal_np::number_of_screened_candidate_maps), s.number_of_screened_candidate_maps);
    return s;
  }
};

namespace internal {

// `blended_intrinsic_map()` up to the blend on the work meshes (not refined, not carried to the
// input), so that `find_surface_correspondence()` refines only the map it keeps.
template <class TriangleMesh>
std::vector<Point3> blended_intrinsic_map_on_work_meshes(const Conformal_surface<TriangleMesh>& sa,
                                                         const Conformal_surface<TriangleMesh>& sb,
                                                         const Blended_intrinsic_map_settings& settings,
                                                         const Dense_map_settings& dense_map,
                                                         Blended_map<TriangleMesh>& out)
{
  const std::size_t max_candidates = settings.maximum_number_of_candidate_maps;
  const std::size_t max_screened = settings.number_of_screened_candidate_maps;

  CGAL::Real_timer timer;
  timer.start();

  // candidate triplets: every triplet of source features against every ordered triplet of
  // target features, ranked by the disagreement of normalised geodesic distances and AGD
  const std::vector<std::size_t>& fa = sa.feature_points();
  const std::vector<std::size_t>& fb = sb.feature_points();
  if (fa.size() < 3 || fb.size() < 3)
    throw Input_error("", Input_problem::unsupported_surface,
                      "Blended Intrinsic Maps need at least 3 feature points (extremities) on each surface; the "
                      "source has " + std::to_string(fa.size()) + " and the target " + std::to_string(fb.size()));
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
  const std::vector<std::size_t> best_set = internal::best_covering_set(evaluated, sa, sb, dense_map, &best_distortion);
  out.isometric_distortion = best_distortion;
  out.timings.emplace_back("consistent sets", timer.time());
  timer.reset();

  std::vector<Conformal_map<TriangleMesh>> chosen;
  for (std::size_t k : best_set) {
    chosen.push_back(maps[k]);
    out.blended_work_triplets.push_back(triplets[k]);
    out.blended_confidences.push_back(mean[k]);
  }
  return blend_on_work_meshes(chosen, sa, sb, dense_map, out);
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
  const Dense_map_settings dense_map = Dense_map_settings::from_named_parameters(np);
  Blended_map<TriangleMesh> out(a.input_mesh(), b.input_mesh());
  std::vector<internal::Point3> blended = internal::blended_intrinsic_map_on_work_meshes(
    sa, sb, Blended_intrinsic_map_settings::from_named_parameters(np), dense_map, out);
  internal::refine_and_carry_to_input(blended, a, sa, b, sb, dense_map, out);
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
/// \throws Input_error when a surface is not genus zero, connected and manifold, or has fewer
///   than 3 feature points
/// \returns the dense map from `tm1` to `tm2`, on their input vertices, without `work_map` (the
///   work meshes end with the call); `timings` begins with the work meshes and the conformal
///   analyses
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Blended_map<TriangleMesh> blended_intrinsic_map(const TriangleMesh& tm1, const TriangleMesh& tm2,
                                                const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  CGAL::Real_timer timer;
  timer.start();
  std::optional<Work_mesh<TriangleMesh>> work_a, work_b;
  run_both([&] { work_a.emplace(tm1, np); }, [&] { work_b.emplace(tm2, np); });
  const Work_mesh<TriangleMesh>& a = *work_a;
  const Work_mesh<TriangleMesh>& b = *work_b;
  const double t_work = timer.time();
  timer.reset();
  std::optional<Conformal_surface<TriangleMesh>> surface_a, surface_b;
  run_both([&] { surface_a.emplace(a.mesh(), np); }, [&] { surface_b.emplace(b.mesh(), np); });
  const Conformal_surface<TriangleMesh>& sa = *surface_a;
  const Conformal_surface<TriangleMesh>& sb = *surface_b;
  const double t_conformal = timer.time();
  Blended_map<TriangleMesh> out = blended_intrinsic_map(a, sa, b, sb, np);
  out.timings.insert(out.timings.begin(), {{"work meshes", t_work}, {"geodesics and flattening", t_conformal}});
  out.work_map.reset(); // its work meshes end with this call
  return out;
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_BLENDED_INTRINSIC_MAP_H
