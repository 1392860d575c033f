// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MAP_QUALITY_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MAP_QUALITY_H

#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_map.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/locate_on_work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/map_quality/coverage.h>
#include <CGAL/Symmetry_axis_correspondence/internal/map_quality/geodesic_distortion.h>
#include <CGAL/Symmetry_axis_correspondence/internal/map_quality/indexed_surface.h>
#include <CGAL/Symmetry_axis_correspondence/internal/map_quality/orientation.h>
#include <CGAL/Symmetry_axis_correspondence/internal/map_quality/verdict.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

/// \file Map_quality.h
/// Measures of the quality of a dense map without ground truth: geodesic distortion, coverage of
/// the target, orientation, consistency with a reverse map, a combined score and a quality per
/// source vertex.

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief The settings of the quality measures (`evaluate_map_quality()`,
/// `Map_quality_evaluator`): each member's initial value is the default of the named parameter
/// of the same name.
struct Map_quality_settings
{
  /// the number K of farthest-point samples of the source (all the vertices if there are fewer)
  std::size_t number_of_quality_samples = 48;
  /// the fraction of its fair share of the images a target vertex must receive to be reached
  double coverage_share = 0.25;
  /// the distortion, over sqrt(area), at which the distortion factor of the scores is 1/e
  double quality_distortion_scale = 0.1;
  /// the landmark distance, over sqrt(area), at which the landmark factor of the score is 1/e
  double landmark_distance_scale = 0.3;
  ///@{
  /// the thresholds of the verdict (`Map_quality::verdict`): below `good_score` a map is
  /// doubtful, below `failed_score` failed. The bounds of the verdict were chosen on the maps of
  /// the Quality benchmark (see the user manual, section "Quality of a map without ground truth")
  double good_score = 0.35;
  double failed_score = 0.1;
  ///@}
  ///@{
  /// a `coverage` below the first makes the map doubtful, below the second failed
  double doubtful_coverage = 0.7;
  double failed_coverage = 0.5;
  ///@}
  ///@{
  /// a `flipped_fraction` above the first makes the map doubtful, above the second failed
  double doubtful_flipped_fraction = 0.25;
  double failed_flipped_fraction = 0.5;
  ///@}
  ///@{
  /// a `distortion` above the first makes the map doubtful, above the second failed
  double doubtful_distortion = 0.08;
  double failed_distortion = 0.15;
  ///@}
  ///@{
  /// a `reverse_distance` above the first makes the map doubtful, above the second failed
  double doubtful_reverse_distance = 0.1;
  double failed_reverse_distance = 0.25;
  ///@}
  ///@{
  /// a `landmark_distance` above the first makes the map doubtful, above the second failed
  double doubtful_landmark_distance = 0.2;
  double failed_landmark_distance = 0.4;
  ///@}
  /// the largest number of landmark pairs measured (evenly chosen among those given)
  std::size_t maximum_number_of_landmarks = 16;

  /// \brief reads the named parameters of the quality measures, each absent one taking the
  /// member's initial value.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param np the named parameters
  /// \returns the settings
  template <class NamedParameters>
  static Map_quality_settings from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Map_quality_settings s;
    s.number_of_quality_samples = static_cast<std::size_t>(
      choose_parameter(get_parameter(np, internal_np::number_of_quality_samples), s.number_of_quality_samples));
    s.coverage_share =
      static_cast<double>(choose_parameter(get_parameter(np, internal_np::coverage_share), s.coverage_share));
    s.quality_distortion_scale = static_cast<double>(
      choose_parameter(get_parameter(np, internal_np::quality_distortion_scale), s.quality_distortion_scale));
    return s;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief How far a map can be trusted (`Map_quality::verdict`), from best to worst.
enum class Map_verdict {
  good,     ///< every measure within its bounds
  doubtful, ///< a measure beyond its doubtful bound: look at the map before using it
  failed    ///< a measure beyond its failed bound, or surfaces unlikely to be of one class
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// The name of `v` as the `symaxis` program writes it: "good", "doubtful" or "failed".
/// \param v the verdict
/// \returns the name, a string literal
inline const char* map_verdict_name(Map_verdict v)
{
  return v == Map_verdict::good ? "good" : v == Map_verdict::doubtful ? "doubtful" : "failed";
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief The quality of a dense map \f$ f \f$ from a surface \f$ A \f$ to a surface \f$ B \f$,
/// measured without ground truth.
///
/// Let \f$ p_1, \dots, p_K \f$ be farthest-point samples of \f$ A \f$, \f$ d_A \f$ and \f$ d_B \f$
/// the heat-method geodesic distances, \f$ s_A = \sqrt{\mathrm{area}(A)} \f$,
/// \f$ s_B = \sqrt{\mathrm{area}(B)} \f$, and \f$ \tau \f$ the `quality_distortion_scale`.
/// Distances are divided by the square root of their surface's area, so that a map onto a scaled
/// copy of a surface measures as the map onto the surface itself.
/// Per-vertex values are indexed by the source vertex indices of `Surface_map`.
struct Map_quality
{
  /// the geodesic distortion of each source vertex:
  /// \f$ e(v) = \frac{1}{K} \sum_k \left| d_A(p_k, v)/s_A - d_B(f(p_k), f(v))/s_B \right| \f$, with
  /// \f$ d_B(f(p_k), \cdot) \f$ the field of the image location (see
  /// `Geodesic_distance_solver::distances_from_location()`) interpolated barycentrically at
  /// \f$ f(v) \f$; 0 for an isometry
  std::vector<double> vertex_distortion;
  /// the area-weighted fraction of the faces around each source vertex that the map turns over
  std::vector<double> vertex_flipped_fraction;
  /// the quality of each source vertex, in [0, 1], 1 best:
  /// \f$ q(v) = e^{-e(v)/\tau} \, (1 - \phi(v)) \f$, \f$ \phi(v) \f$ its `vertex_flipped_fraction`
  std::vector<double> vertex_quality;
  /// the global geodesic distortion: the area-weighted mean of `vertex_distortion` over \f$ A \f$
  double distortion = 0;
  /// the fraction of the area of \f$ B \f$ reached by the images: source vertex areas are splatted
  /// onto the corners of their images with the barycentric weights, received and fair shares
  /// (each target vertex's share of the area) are averaged over rings of neighbours, and a
  /// target vertex is reached when it receives at least `coverage_share` times its fair share;
  /// 1 for a map onto an identical mesh, small for a map that collapses the source
  double coverage = 0;
  /// the largest ratio, over the geodesic Voronoi cells of the samples on \f$ A \f$, of the area
  /// of the cell's image (the straight triangles through the images of each face's corners) to
  /// the cell's area, both as fractions of their surface's area; 1 for an isometry, large where
  /// a small patch of the source is spread over the target
  double maximum_area_ratio = 0;
  /// the area-weighted fraction of the faces of \f$ A \f$ whose image triangle
  /// \f$ (f(a), f(b), f(c)) \f$ is turned over: its normal points against the sum of the normals
  /// of the target faces of the three images (a left/right swap turns every face over)
  double flipped_fraction = 0;
  /// with a reverse map \f$ g: B \to A \f$, the mean over the samples of
  /// \f$ d_A(p_k, g(f(p_k)))/s_A \f$, \f$ g \f$ applied at the target vertex nearest to
  /// \f$ f(p_k) \f$; empty without a reverse map
  std::optional<double> reverse_distance;
  /// with landmark pairs \f$ (a_j, b_j) \f$ (points of \f$ A \f$ and \f$ B \f$ believed to
  /// correspond, such as the axis correspondences of the symmetry-axis method), the mean over
  /// them of \f$ d_B(f(a_j), b_j)/s_B \f$; empty without landmarks
  std::optional<double> landmark_distance;
  /// the combined score, in [0, 1], 1 best:
  /// \f$ e^{-D/\tau} \cdot C \cdot (1 - F) \f$ times \f$ e^{-R/\tau} \f$ with a reverse map and
  /// \f$ e^{-L/\lambda} \f$ with landmarks, for `distortion` D, `coverage` C, `flipped_fraction`
  /// F, `reverse_distance` R, `landmark_distance` L and \f$ \lambda \f$ the
  /// `landmark_distance_scale` of the settings (`maximum_area_ratio` is reported, not scored)
  double score = 0;
  /// the verdict: the worst level that `score` and each measure reach against the thresholds
  /// of `Map_quality_settings`, or that `report()` set
  Map_verdict verdict = Map_verdict::good;
  /// why the verdict is not `good`, in words (for example "42% of the target is not reached"),
  /// the worst first
  std::vector<std::string> reasons;
  /// the number K of source samples
  std::size_t number_of_samples = 0;
  /// the time, in seconds, of the heat factorisations and source samples of the evaluator (0
  /// for an evaluator built on given solvers and samples); shared by every map it evaluates
  double preparation_seconds = 0;
  /// the time, in seconds, of the evaluation of this map
  double evaluation_seconds = 0;

  /// \brief records a reason for a verdict at least as bad as `level` (a check the measures do
  /// not make, such as `judge_pair_plausibility()`); the reasons stay ordered worst first.
  /// \param level the verdict the reason calls for
  /// \param reason the reason, in words
  void report(Map_verdict level, const std::string& reason)
  {
    if (level == Map_verdict::good)
      return;
    auto at = reasons.end();
    if (level == Map_verdict::failed) // after the other failed reasons, before the doubtful ones
      at = reasons.begin() + std::ptrdiff_t(number_of_failed_reasons++);
    reasons.insert(at, reason);
    if (level > verdict)
      verdict = level;
  }

private:
  std::size_t number_of_failed_reasons = 0;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief Measures the quality (`Map_quality`) of dense maps from one surface to another.
///
/// The construction factors the heat method on both meshes (or takes solvers already built),
/// and solves the distance fields of the K farthest-point samples of the source; each
/// evaluation then solves the fields of the samples' images on the target (the three corners of
/// each image face, in one parallel batch) and reads everything else from them. Evaluations are
/// `const`, may run in parallel, and give the same values whatever the number of threads.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles, the mesh type of
///         `Surface_map`
/// \tparam Solver the solver type, `Geodesic_distance_solver<TriangleMesh>` by default; the
///         other measures read the meshes' `CGAL::vertex_point` property
template <class TriangleMesh, class Solver = Geodesic_distance_solver<TriangleMesh>>
class Map_quality_evaluator
{
public:
  /// the maps evaluated
  using Map = Surface_map<TriangleMesh>;

  /// \brief prepares the evaluation of maps from `source` to `target`: one heat factorisation
  /// per mesh (one when they are the same object), and the source samples.
  /// \param source the source mesh, which must outlive the evaluator
  /// \param target the target mesh, which must outlive the evaluator
  /// \param settings the settings
  /// \pre the meshes are as `Geodesic_distance_solver` requires
  Map_quality_evaluator(const TriangleMesh& source, const TriangleMesh& target,
                        const Map_quality_settings& settings = Map_quality_settings())
    : m_settings(settings)
  {
    CGAL::Real_timer timer;
    timer.start();
    m_own_source.reset(new Solver(source));
    m_source_solver = m_own_source.get();
    if (&target == &source)
      m_target_solver = m_source_solver;
    else {
      m_own_target.reset(new Solver(target));
      m_target_solver = m_own_target.get();
    }
    initialize(nullptr);
    m_preparation_seconds = timer.time();
  }

  /// \brief prepares the evaluation of maps from the mesh of `source_solver` to that of
  /// `target_solver` with these solvers, which must outlive the evaluator (no factorisation).
  /// \param source_solver the solver of the source mesh
  /// \param target_solver the solver of the target mesh
  /// \param settings the settings
  Map_quality_evaluator(const Solver& source_solver, const Solver& target_solver,
                        const Map_quality_settings& settings = Map_quality_settings())
    : m_settings(settings), m_source_solver(&source_solver), m_target_solver(&target_solver)
  {
    CGAL::Real_timer timer;
    timer.start();
    initialize(nullptr);
    m_preparation_seconds = timer.time();
  }

  /// \brief as the previous constructor, with farthest-point samples of the source already
  /// computed (no distance field solved on the source).
  ///
  /// The first `number_of_quality_samples` samples of `source_samples` and their fields are
  /// used: a prefix of a farthest-point sequence is the farthest-point sequence of that length,
  /// so that the samples are those the evaluator would compute from the same first sample.
  /// \param source_solver the solver of the source mesh
  /// \param source_samples farthest-point samples of the source, by `source_solver`
  /// \param target_solver the solver of the target mesh
  /// \param settings the settings
  /// \pre `source_samples` was computed with `source_solver`
  Map_quality_evaluator(const Solver& source_solver, const Geodesic_samples& source_samples,
                        const Solver& target_solver, const Map_quality_settings& settings = Map_quality_settings())
    : m_settings(settings), m_source_solver(&source_solver), m_target_solver(&target_solver)
  {
    initialize(&source_samples);
  }

  /// not copyable: the evaluator may own solvers
  Map_quality_evaluator(const Map_quality_evaluator&) = delete;
  /// not copyable: the evaluator may own solvers
  Map_quality_evaluator& operator=(const Map_quality_evaluator&) = delete;

  /// the settings
  /// \returns the settings
  const Map_quality_settings& settings() const { return m_settings; }
  /// the number K of source samples
  /// \returns the number of samples
  std::size_t number_of_samples() const { return m_samples.size(); }
  /// the source vertex index (in `Surface_map`'s order) of each sample
  /// \returns the samples, in farthest-point order
  const std::vector<std::size_t>& samples() const { return m_samples; }

  /// \brief measures the quality of `map`.
  /// \param map a map from the evaluator's source mesh to its target mesh (the same objects)
  /// \throws std::invalid_argument when the map is between other meshes or an image has
  ///         barycentric coordinates that do not sum to a positive number
  /// \returns the measures, without `reverse_distance`
  Map_quality evaluate(const Map& map) const { return evaluate_impl(map, nullptr); }

  /// \brief measures the quality of `map`, with its consistency with the reverse map `reverse`.
  /// \param map a map from the evaluator's source mesh to its target mesh (the same objects)
  /// \param reverse a map from the target mesh to the source mesh (the same objects)
  /// \throws std::invalid_argument when a map is between other meshes or an image has
  ///         barycentric coordinates that do not sum to a positive number
  /// \returns the measures, with `reverse_distance`
  Map_quality evaluate(const Map& map, const Map& reverse) const { return evaluate_impl(map, &reverse); }

  /// \brief measures the quality of `map`, with its consistency with the reverse map `reverse`
  /// when it is not null, and its agreement with the landmark pairs `landmarks`.
  /// \param map a map from the evaluator's source mesh to its target mesh (the same objects)
  /// \param reverse a map from the target mesh to the source mesh, or null
  /// \param landmarks pairs (source vertex, target vertex) of `Surface_map` indices believed to
  ///        correspond; at most `maximum_number_of_landmarks` of them, evenly chosen, are measured
  /// \throws std::invalid_argument as the other overloads, or when a landmark is not a vertex
  /// \returns the measures, with `reverse_distance` when `reverse` is given and
  ///          `landmark_distance` when `landmarks` is not empty
  Map_quality evaluate(const Map& map, const Map* reverse,
                       const std::vector<std::pair<std::size_t, std::size_t>>& landmarks) const
  {
    return evaluate_impl(map, reverse, &landmarks);
  }

private:
  void initialize(const Geodesic_samples* given)
  {
    const TriangleMesh& source = m_source_solver->triangle_mesh();
    m_source.reset(new internal::Quality_surface(source));
    m_target.reset(new internal::Quality_surface(m_target_solver->triangle_mesh()));
    // the target's fields are read by Surface_map's target indices
    std::size_t j = 0;
    for (auto v : vertices(m_target_solver->triangle_mesh()))
      if (m_target_solver->index(v) != j++)
        throw std::invalid_argument("Map_quality_evaluator: the target's vertex indices must follow vertices()");
    const std::size_t n = m_source->number_of_vertices();
    // solver index -> Surface_map index
    std::vector<std::size_t> position(n, 0), solver_index;
    for (auto v : vertices(source)) {
      position[m_source_solver->index(v)] = solver_index.size();
      solver_index.push_back(m_source_solver->index(v));
    }
    Geodesic_samples computed;
    if (given == nullptr) {
      Geodesic_feature_settings<typename Solver::vertex_descriptor> fps;
      fps.number_of_samples = (std::max)(std::size_t(1), m_settings.number_of_quality_samples);
      computed = compute_farthest_point_samples(*m_source_solver, fps);
      given = &computed;
    }
    const std::size_t k_count = (std::min)(given->samples.size(), (std::max)(std::size_t(1), m_settings.number_of_quality_samples));
    m_samples.resize(k_count);
    m_source_fields.assign(k_count, std::vector<double>(n));
    for (std::size_t k = 0; k < k_count; ++k) {
      if (given->distances[k].size() != n)
        throw std::invalid_argument("Map_quality_evaluator: the samples are not of the source solver");
      m_samples[k] = position[given->samples[k]];
      for (std::size_t i = 0; i < n; ++i)
        m_source_fields[k][i] = given->distances[k][solver_index[i]];
    }
    // the geodesic Voronoi cell of each vertex among the K samples (smallest k on ties)
    m_cell.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 1; k < k_count; ++k)
        if (m_source_fields[k][i] < m_source_fields[m_cell[i]][i])
          m_cell[i] = k;
  }

  Map_quality evaluate_impl(const Map& map, const Map* reverse,
                            const std::vector<std::pair<std::size_t, std::size_t>>* landmarks = nullptr) const
  {
    if (&map.source_mesh() != &m_source_solver->triangle_mesh() ||
        &map.target_mesh() != &m_target_solver->triangle_mesh())
      throw std::invalid_argument("Map_quality_evaluator: the map is not between the evaluator's meshes");
    if (reverse != nullptr && (&reverse->source_mesh() != &map.target_mesh() ||
                               &reverse->target_mesh() != &map.source_mesh()))
      throw std::invalid_argument("Map_quality_evaluator: the reverse map is not from the target to the source");
    CGAL::Real_timer timer;
    timer.start();
    const internal::Quality_surface& a = *m_source;
    const internal::Quality_surface& b = *m_target;
    const double sa = std::sqrt(a.area), sb = std::sqrt(b.area), tau = m_settings.quality_distortion_scale;
    const std::vector<internal::Quality_image> images = internal::quality_images(map, b);
    std::vector<internal::Quality_image> sample_images;
    for (std::size_t s : m_samples)
      sample_images.push_back(images[s]);
    const std::vector<std::vector<double>> target_fields =
      internal::image_distance_fields(*m_target_solver, b, sample_images);

    Map_quality q;
    q.number_of_samples = m_samples.size();
    q.vertex_distortion = internal::vertex_distortions(m_source_fields, target_fields, images, sa, sb);
    for (std::size_t v = 0; v < images.size(); ++v)
      q.distortion += a.vertex_areas[v] * q.vertex_distortion[v];
    q.distortion /= a.area;
    internal::Image_orientation orientation = internal::image_orientation(a, b, images);
    q.flipped_fraction = orientation.flipped_fraction;
    q.vertex_flipped_fraction = std::move(orientation.vertex_flipped_fraction);
    q.coverage = internal::target_coverage(a, b, images, m_settings.coverage_share);
    q.maximum_area_ratio =
      internal::maximum_area_ratio(a, orientation.image_face_areas, b.area, m_cell, m_samples.size());
    q.score = std::exp(-q.distortion / tau) * q.coverage * (1.0 - q.flipped_fraction);
    if (reverse != nullptr) {
      std::vector<internal::Quality_image> returned;
      for (std::size_t s : m_samples)
        returned.push_back(internal::quality_image(*reverse, map.nearest_target_vertex(s), a));
      q.reverse_distance = internal::reverse_distance(m_source_fields, returned, sa);
      q.score *= std::exp(-*q.reverse_distance / tau);
    }
    if (landmarks != nullptr && !landmarks->empty()) {
      q.landmark_distance = internal::landmark_distance(*m_target_solver, images, *landmarks,
                                                        m_settings.maximum_number_of_landmarks) / sb;
      q.score *= std::exp(-*q.landmark_distance / m_settings.landmark_distance_scale);
    }
    q.vertex_quality.resize(images.size());
    for (std::size_t v = 0; v < images.size(); ++v)
      q.vertex_quality[v] = std::exp(-q.vertex_distortion[v] / tau) * (1.0 - q.vertex_flipped_fraction[v]);
    internal::judge_map_quality(m_settings, q);
    q.preparation_seconds = m_preparation_seconds;
    q.evaluation_seconds = timer.time();
    return q;
  }

  Map_quality_settings m_settings;
  std::unique_ptr<Solver> m_own_source, m_own_target;
  const Solver* m_source_solver = nullptr;
  const Solver* m_target_solver = nullptr;
  std::unique_ptr<internal::Quality_surface> m_source, m_target;
  std::vector<std::size_t> m_samples;                   // Surface_map indices of the source samples
  std::vector<std::vector<double>> m_source_fields;     // d_A(p_k, .), by Surface_map index
  std::vector<std::size_t> m_cell;                      // the sample cell of each source vertex
  double m_preparation_seconds = 0;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief measures the quality of `map` without ground truth (see `Map_quality`).
///
/// It builds a `Map_quality_evaluator` on the map's meshes (a heat factorisation of each) and
/// evaluates the map; to evaluate several maps between the same meshes, or with solvers already
/// built, use the evaluator.
///
/// \tparam TriangleMesh the mesh type of the map
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param map the map, for example one read by `read_surface_map()`
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_quality_samples}
///     \cgalParamDescription{the number K of farthest-point samples of the source (a parameter of
///       `CGAL::Symmetry_axis_correspondence::parameters`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{48}
///   \cgalParamNEnd
///   \cgalParamNBegin{coverage_share}
///     \cgalParamDescription{the fraction of its fair share of the images a target vertex must
///       receive to be reached (a parameter of `CGAL::Symmetry_axis_correspondence::parameters`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.25}
///   \cgalParamNEnd
///   \cgalParamNBegin{quality_distortion_scale}
///     \cgalParamDescription{the distortion, over sqrt(area), at which the distortion factor of
///       the scores is 1/e (a parameter of `CGAL::Symmetry_axis_correspondence::parameters`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the measures, without `reverse_distance`
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Map_quality evaluate_map_quality(const Surface_map<TriangleMesh>& map,
                                 const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  const Map_quality_evaluator<TriangleMesh> evaluator(map.source_mesh(), map.target_mesh(),
                                                      Map_quality_settings::from_named_parameters(np));
  return evaluator.evaluate(map);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief measures the quality of `map` and its consistency with the reverse map `reverse`
/// (see `Map_quality::reverse_distance`), with the named parameters of the previous overload.
/// \tparam TriangleMesh the mesh type of the maps
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param map the map from a source to a target mesh
/// \param reverse a map from the same target mesh to the same source mesh
/// \param np an optional sequence of named parameters (those of the previous overload)
/// \returns the measures, with `reverse_distance`
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Map_quality evaluate_map_quality(const Surface_map<TriangleMesh>& map, const Surface_map<TriangleMesh>& reverse,
                                 const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  const Map_quality_evaluator<TriangleMesh> evaluator(map.source_mesh(), map.target_mesh(),
                                                      Map_quality_settings::from_named_parameters(np));
  return evaluator.evaluate(map, reverse);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief the map between the work meshes of `source_work` and `target_work` that follows `map`, a map
/// between their input meshes (one read from a file, made by another program): so that it is
/// measured as the pipeline's own maps are, on the work meshes.
///
/// Each work vertex of the source, at its location on the source's input
/// (`Work_mesh::work_vertex_location()`), takes the barycentric interpolation of the images of
/// that input face's corners, a point near the target's input, located at its closest point on
/// the target's work mesh.
/// \tparam TriangleMesh the mesh type of the map and of the work meshes
/// \param map a map from `source_work.input_mesh()` to `target_work.input_mesh()`
/// \param source_work the work mesh of the map's source
/// \param target_work the work mesh of the map's target
/// \throws std::invalid_argument when `map` is not between the two work meshes' inputs
/// \returns the map from `source_work.mesh()` to `target_work.mesh()`
template <class TriangleMesh>
Surface_map<TriangleMesh> work_mesh_map(const Surface_map<TriangleMesh>& map, const Work_mesh<TriangleMesh>& source_work,
                                        const Work_mesh<TriangleMesh>& target_work)
{
  if (&map.source_mesh() != &source_work.input_mesh() || &map.target_mesh() != &target_work.input_mesh())
    throw std::invalid_argument("work_mesh_map: the map is not between the inputs of the work meshes");
  const TriangleMesh& input = source_work.input_mesh();
  const auto vim = CGAL::get_initialized_vertex_index_map(input);
  std::vector<std::array<double, 3>> points(num_vertices(source_work.mesh()));
  for (std::size_t w = 0; w < points.size(); ++w) {
    const auto& loc = source_work.work_vertex_location(w);
    auto h = halfedge(loc.first, input);
    std::array<double, 3> x{{0.0, 0.0, 0.0}};
    for (int k = 0; k < 3; ++k) { // the corners in the order of the barycentric coordinates
      const auto p = target_work.point_on_input_mesh(map.image(std::size_t(get(vim, source(h, input)))));
      for (int d = 0; d < 3; ++d)
        x[d] += loc.second[k] * CGAL::to_double(p[d]);
      h = next(h, input);
    }
    points[w] = x;
  }
  return internal::locate_on_work_mesh(points, source_work.mesh(), target_work.mesh());
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MAP_QUALITY_H
