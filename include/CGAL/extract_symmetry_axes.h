// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_EXTRACT_SYMMETRY_AXES_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_EXTRACT_SYMMETRY_AXES_H

#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>
#include <CGAL/Symmetry_axis_correspondence/internal/intrinsic_symmetry.h>
#include <CGAL/Symmetry_axis_correspondence/internal/reflection_planes.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

namespace internal {

// The output iterators among the named parameters of extract_symmetry_axes(): the candidate
// planes and the seconds of each step.
template <class NamedParameters>
struct Symmetry_axes_outputs
{
  typename CGAL::internal_np::Lookup_named_param_def<internal_np::plane_candidates_output_t, NamedParameters,
                                                     CGAL::Emptyset_iterator>::type plane_candidates;
  typename CGAL::internal_np::Lookup_named_param_def<internal_np::timings_output_t, NamedParameters,
                                                     CGAL::Emptyset_iterator>::type timings;

  static Symmetry_axes_outputs from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    return {choose_parameter(get_parameter(np, internal_np::plane_candidates_output), CGAL::Emptyset_iterator()),
            choose_parameter(get_parameter(np, internal_np::timings_output), CGAL::Emptyset_iterator())};
  }
};

// The symmetry axes of `work` (see extract_symmetry_axes()): the intrinsic ones reuse `cs`, or
// build the conformal analysis with `features` when `cs` is null.
template <class TriangleMesh, class OutputIterator, class PlaneOutputIterator, class TimingOutputIterator>
OutputIterator
symmetry_axes(const Work_mesh<TriangleMesh>& work, const Conformal_surface<TriangleMesh>* cs, OutputIterator out,
              const Symmetry_axes_settings& s,
              const Geodesic_feature_settings<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& features,
              PlaneOutputIterator& candidates_out, TimingOutputIterator& timings_out)
{
  const Symmetry_kind_selection kind = s.symmetry_kind_selection;
  if (cs != nullptr && &cs->mesh() != &work.mesh())
    throw std::invalid_argument("extract_symmetry_axes: the Conformal_surface is not that of work.mesh()");
  std::size_t count = 0;
  if (kind != Symmetry_kind_selection::intrinsic) {
    out = extrinsic_symmetry_axes(work, out, s, candidates_out, timings_out, count);
    if (count > 0 || kind == Symmetry_kind_selection::extrinsic)
      return out;
  }
  if constexpr (!Supports_intrinsic_symmetry<TriangleMesh>::value) {
    if (kind == Symmetry_kind_selection::intrinsic)
      throw std::invalid_argument("extract_symmetry_axes: intrinsic symmetries need a mesh with edge indices "
                                  "(Surface_mesh, or Polyhedron_3 with Polyhedron_items_with_id_3)");
    return out;
  } else {
  if (work.genus() != 0) {
    if (kind == Symmetry_kind_selection::intrinsic)
      throw std::invalid_argument("extract_symmetry_axes: intrinsic symmetries need a genus-zero work mesh (genus " +
                                  std::to_string(work.genus()) + ")");
    return out;
  }
  if (cs != nullptr)
    return intrinsic_symmetry_axes(work, *cs, out, s, timings_out);
  CGAL::Real_timer timer;
  timer.start();
  const Conformal_surface<TriangleMesh> surface(work.mesh(), features);
  *timings_out++ = std::make_pair(std::string("conformal surface"), timer.time());
  return intrinsic_symmetry_axes(work, surface, out, s, timings_out);
  }
}

// Whether a surface whose work mesh (of genus `genus`) gave no axis is searched again on its
// genus-zero wrap: a closed surface of higher genus has its planes searched as it is, and
// intrinsic self-maps need genus zero.
inline bool search_again_on_wrap(bool found, int genus, Wrap_mode wrap, Symmetry_kind_selection kind)
{
  return !found && genus > 0 && wrap == Wrap_mode::automatic && kind != Symmetry_kind_selection::extrinsic;
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief finds the reflective symmetries of a work mesh and their axis curves: extrinsic
/// (symmetry planes) and intrinsic (isometric self-maps).
///
/// <b>Extrinsic symmetries.</b> The surface is centred and rotated to its principal axes; the three principal planes and ten
/// extra starting planes (the 45-degree bisectors of the principal axes, for surfaces whose
/// principal axes are degenerate or misaligned) are scored by delta, the mean distance between
/// reflected uniform surface samples and the surface (AABB tree) over sqrt(area). The two best
/// starts and every other start below the threshold are refined by reflective ICP (reflect,
/// match closest points, refit the plane to the pairs; the refinement is kept only if it lowers
/// delta), deduplicated, and every plane whose delta is below
/// `symmetry_threshold` and either at most `relative_symmetry_threshold` times the best delta or
/// below 0.4 times the threshold gives an axis. (CGAL's elephant, in a walking pose with its trunk to one side, has no plane below
/// 0.03, no better than a scalene tetrahedron: it is left to the intrinsic symmetries.) For
/// each: its symmetry map r (each vertex to the vertex nearest to
/// its reflection), f(v) = |v - r(v)|, and the closed simple vertex loop along the valley of f
/// with a smooth polyline through it. QAxis is the polyline's length over sqrt(area).
///
/// <b>Intrinsic symmetries</b> (by default only when no plane is accepted; see
/// `symmetry_kind_selection`). Self-triplets (a -> a, b -> c, c -> b) are formed from the AGD
/// feature points of `Conformal_surface`: b and c are features alike in AGD and in their
/// profile of geodesic distances to the farthest-point samples (mirror images share both), and
/// a is a feature point or one of the first 64 farthest-point samples nearly equidistant from
/// b and c (the hypothesis that a lies on the axis). Each triplet gives an orientation-reversing
/// conformal self-map (the flattening conjugated), evaluated at the farthest-point samples
/// (area-distortion confidence). Each of the top `number_of_symmetry_eigenvectors` eigenvectors
/// of their consistency matrix gives one candidate map: at each sample, the blend of its maps of
/// entry at least half the largest (at most `maximum_number_of_blended_maps`), weighted by entry
/// times confidence, around the weighted mode of the images, sent to the nearest work vertex;
/// candidates that agree with a better one on 90% of the samples' area are dropped. Every work
/// vertex starts from the image of its nearest sample and descends, over mesh neighbours, to the
/// vertex that best keeps its geodesic distances to 64 landmarks (the first samples) as distances
/// to their images (two rounds, the landmark images updated in between). f(v) is the
/// geodesic d(v, r(v)), estimated from below by the largest of the bounds
/// |d(s, v) - d(r(s), v)| over the 64 landmarks s (for an isometric reflection
/// d(r(s), v) = d(s, r(v)), and the triangle inequality bounds the difference by d(v, r(v)));
/// the estimate is 0 on the axis and depends on the map only through the landmark images, so
/// its valley is smooth. The axis curve is extracted from it as for the extrinsic axes, and QAxis = Length / sqrt(area) *
/// (avg c - 0.5) / (1 - 0.5), with avg c the area-weighted mean confidence of the blend; a
/// candidate of negative QAxis is dropped. Intrinsic axes have no plane; their input map sends
/// each input vertex through its work-mesh location to the input vertex nearest to the blended
/// image.
///
/// \tparam TriangleMesh a model of `FaceListGraph`.
/// \tparam OutputIterator an output iterator accepting `Symmetry_axis<Point>`.
/// \param work the work mesh (and through it the input mesh, for the map on input vertices).
/// \param out receives the axes: extrinsic ones best (lowest delta) first, then intrinsic
///   ones best first: by decreasing QAxis, which weighs the mean confidence avg c of the map
///   by the length of its loop (the most confident map alone is more often a wrong one).
/// \param np optional named parameters among the following:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{symmetry_kind_selection}
///     \cgalParamDescription{which kinds of symmetry are searched: `automatic` (planes first,
///       intrinsic maps only when no plane is accepted), `extrinsic` or `intrinsic`}
///     \cgalParamType{`Symmetry_kind_selection`}
///     \cgalParamDefault{`Symmetry_kind_selection::automatic`}
///   \cgalParamNEnd
///   \cgalParamNBegin{symmetry_threshold}
///     \cgalParamDescription{acceptance threshold on delta (over sqrt(area))}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.012, calibrated on the benchmark meshes: the true planes of SCAPE,
///       TOSCA, SHREC'07, CGAL's and Oded Stein's animals score 0.0003 to 0.005, the best wrong
///       planes 0.0176 (SHREC'07 1) and 0.0184 (SCAPE mesh000), and a scalene tetrahedron 0.019}
///   \cgalParamNEnd
///   \cgalParamNBegin{relative_symmetry_threshold}
///     \cgalParamDescription{a plane is accepted only if its delta is at most this times the
///       best plane's delta}
///     \cgalParamType{`double`}
///     \cgalParamDefault{2.0}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_symmetry_samples}
///     \cgalParamDescription{surface samples of the reflective ICP; the final delta uses three
///       times as many}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{1500}
///   \cgalParamNEnd
///   \cgalParamNBegin{plane_candidates_output}
///     \cgalParamDescription{receives every refined candidate plane with its delta}
///     \cgalParamType{an output iterator accepting `Symmetry_plane`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_number_of_symmetry_maps}
///     \cgalParamDescription{the largest number of self-triplet maps evaluated (intrinsic)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{300}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_symmetry_eigenvectors}
///     \cgalParamDescription{top eigenvectors of the consistency matrix, one candidate
///       intrinsic map each}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{5}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_number_of_blended_maps}
///     \cgalParamDescription{the largest number of triplet maps blended into one intrinsic candidate}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{25}
///   \cgalParamNEnd
///   \cgalParamNBegin{consistency_radius}
///     \cgalParamDescription{sigma of the consistency matrix, as a fraction of sqrt(area); the
///       blend averages the images within twice that of the mode}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.05}
///   \cgalParamNEnd
///   \cgalParamNBegin{timings_output}
///     \cgalParamDescription{receives the seconds of each step}
///     \cgalParamType{an output iterator accepting `std::pair<std::string, double>`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// The named parameters other than the two output iterators are read into a
/// `Symmetry_axes_settings`, whose members hold their defaults.
/// The `Conformal_surface` of the work mesh (and its named parameters, e.g. `number_of_samples`)
/// is built only when intrinsic symmetries are searched; the overload taking one reuses it.
/// \returns `out` past the last axis written.
/// \throws std::invalid_argument when intrinsic symmetries are forced on a work mesh of genus
/// above zero, or on a `Polyhedron_3` without ids (the flattening needs edge indices; the
/// automatic search then returns the extrinsic axes only). The output does not depend on the number of threads.
template <class TriangleMesh, class OutputIterator, class CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator extract_symmetry_axes(const Work_mesh<TriangleMesh>& work, OutputIterator out,
                                     const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using Features = Geodesic_feature_settings<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>;
  auto outputs = internal::Symmetry_axes_outputs<CGAL_NP_CLASS>::from_named_parameters(np);
  return internal::symmetry_axes(work, static_cast<const Conformal_surface<TriangleMesh>*>(nullptr), out,
                                 Symmetry_axes_settings::from_named_parameters(np),
                                 Features::from_named_parameters(np), outputs.plane_candidates, outputs.timings);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief finds the reflective symmetries of a work mesh as the overload above, reusing the
/// conformal analysis `surface` of `work.mesh()` for the intrinsic symmetries.
/// \param work the work mesh
/// \param surface the `Conformal_surface` of `work.mesh()` (of that very mesh object)
/// \param out receives the axes (see the overload above)
/// \param np the named parameters of the overload above
/// \throws std::invalid_argument when `surface` is not that of `work.mesh()`
/// \returns the output iterator past the last axis
template <class TriangleMesh, class OutputIterator, class CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator extract_symmetry_axes(const Work_mesh<TriangleMesh>& work, const Conformal_surface<TriangleMesh>& surface,
                                     OutputIterator out, const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using Features = Geodesic_feature_settings<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>;
  auto outputs = internal::Symmetry_axes_outputs<CGAL_NP_CLASS>::from_named_parameters(np);
  return internal::symmetry_axes(work, &surface, out, Symmetry_axes_settings::from_named_parameters(np),
                                 Features::from_named_parameters(np), outputs.plane_candidates, outputs.timings);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The symmetry axes of a surface given as its input mesh (`extract_surface_symmetry_axes()`),
/// with the work mesh they lie on.
/// \tparam TriangleMesh a model of `FaceListGraph`
template <class TriangleMesh>
struct Surface_symmetry_axes
{
  /// the point type of the meshes
  using Point = typename Work_mesh<TriangleMesh>::Point;
  /// the work mesh the axes lie on: that of the surface, or its genus-zero wrap when the search
  /// went on there (`searched_on_wrap`)
  std::unique_ptr<Work_mesh<TriangleMesh>> work_mesh;
  /// the axes, best first, as `extract_symmetry_axes()` finds them on `*work_mesh`; their
  /// `input_map` refers to the input mesh
  std::vector<Symmetry_axis<Point>> axes;
  /// every candidate plane of the search on `*work_mesh`, accepted or not
  std::vector<Symmetry_plane> plane_candidates;
  /// the genus of the work mesh made of the surface itself (before any wrap)
  int surface_genus = 0;
  /// whether no axis was found on that work mesh and the search went on on the genus-zero wrap
  bool searched_on_wrap = false;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief builds the work mesh of `tm` and finds its symmetry axes with `extract_symmetry_axes()`.
///
/// The work mesh is built with `allow_higher_genus`: the planes of a closed surface of higher
/// genus are searched on the surface itself. Intrinsic self-maps need genus zero, so when no
/// axis is found there (and `wrap_mode` is `Wrap_mode::automatic`, `symmetry_kind_selection` not
/// `extrinsic`) the search goes on on its genus-zero wrap (`Wrap_mode::always`), which the result
/// then holds. When only intrinsic symmetries are asked for, a surface of higher genus goes to
/// its wrap at once.
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param tm the input triangle mesh, which must outlive the result
/// \param np the named parameters of `Work_mesh` and of `extract_symmetry_axes()`;
///   `plane_candidates_output` receives the candidates of every search, `timings_output` also the
///   seconds of the steps "work mesh" and "genus-zero wrap"
/// \throws Input_error when the surface has no work mesh (see `Work_mesh`), or when only
///   intrinsic symmetries are asked for on a surface of higher genus with `Wrap_mode::never`
/// \returns the axes, their work mesh and the candidate planes
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Surface_symmetry_axes<TriangleMesh>
extract_surface_symmetry_axes(const TriangleMesh& tm, const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using Features = Geodesic_feature_settings<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>;
  const Symmetry_axes_settings settings = Symmetry_axes_settings::from_named_parameters(np);
  const Features features = Features::from_named_parameters(np);
  const Work_mesh_settings work_settings = Work_mesh_settings::from_named_parameters(np);
  auto outputs = internal::Symmetry_axes_outputs<CGAL_NP_CLASS>::from_named_parameters(np);
  Surface_symmetry_axes<TriangleMesh> result;
  auto search = [&]() {
    std::vector<Symmetry_plane> candidates;
    auto candidates_out = std::back_inserter(candidates);
    internal::symmetry_axes(*result.work_mesh, static_cast<const Conformal_surface<TriangleMesh>*>(nullptr),
                            std::back_inserter(result.axes), settings, features, candidates_out, outputs.timings);
    for (const Symmetry_plane& p : candidates)
      *outputs.plane_candidates++ = p;
    result.plane_candidates = std::move(candidates);
  };
  CGAL::Real_timer timer;
  timer.start();
  Work_mesh_settings own = work_settings;
  own.allow_higher_genus = true;
  result.work_mesh = std::make_unique<Work_mesh<TriangleMesh>>(tm, own);
  *outputs.timings++ = std::make_pair(std::string("work mesh"), timer.time());
  result.surface_genus = result.work_mesh->genus();
  const bool intrinsic_only = settings.symmetry_kind_selection == Symmetry_kind_selection::intrinsic;
  if (intrinsic_only && result.surface_genus > 0 && work_settings.wrap_mode == Wrap_mode::never)
    throw Input_error("", Input_problem::unsupported_surface,
                      "intrinsic symmetries need a surface of genus zero; this one has genus " +
                        std::to_string(result.surface_genus) + " and its genus-zero wrap is refused (wrap never)");
  if (!(intrinsic_only && result.surface_genus > 0))
    search(); // intrinsic self-maps only exist on genus zero: the wrap below
  if (internal::search_again_on_wrap(!result.axes.empty(), result.surface_genus, work_settings.wrap_mode,
                                     settings.symmetry_kind_selection)) {
    timer.reset();
    result.work_mesh.reset();
    Work_mesh_settings wrap = work_settings;
    wrap.wrap_mode = Wrap_mode::always;
    result.work_mesh = std::make_unique<Work_mesh<TriangleMesh>>(tm, wrap);
    *outputs.timings++ = std::make_pair(std::string("genus-zero wrap"), timer.time());
    result.searched_on_wrap = true;
    search();
  }
  return result;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief builds the work mesh of `tm` and finds its symmetry axes, searching again on its
/// genus-zero wrap when needed: `extract_surface_symmetry_axes()`, whose axes are written to
/// `out`. The axes' `input_map` refers to `tm`.
/// \param tm the input triangle mesh
/// \param out receives the axes, as in the overload taking a `Work_mesh`
/// \param np the named parameters of `Work_mesh` and of the overload taking a `Work_mesh`
/// \returns the output iterator past the last axis
template <class TriangleMesh, class OutputIterator, class CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator extract_symmetry_axes(const TriangleMesh& tm, OutputIterator out,
                                     const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  Surface_symmetry_axes<TriangleMesh> result = extract_surface_symmetry_axes(tm, np);
  return std::move(result.axes.begin(), result.axes.end(), out);
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_EXTRACT_SYMMETRY_AXES_H
