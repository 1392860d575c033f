// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_EXTRACT_SYMMETRY_AXES_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_EXTRACT_SYMMETRY_AXES_H

#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/blended_intrinsic_map.h>
#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/antisymmetric_field.h>
#include <CGAL/Symmetry_axis_correspondence/internal/axis_extraction.h>
#include <CGAL/Symmetry_axis_correspondence/internal/intrinsic_symmetry.h>
#include <CGAL/Symmetry_axis_correspondence/internal/nearest_vertex.h>
#include <CGAL/Symmetry_axis_correspondence/internal/reflection_planes.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polyhedron_3_fwd.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/iterator.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// The kinds of reflective symmetry that `extract_symmetry_axes()` looks for.
enum class Symmetry_kind_selection {
  automatic, ///< the paper's order: extrinsic planes, intrinsic maps only if no plane is accepted
  extrinsic, ///< symmetry planes only
  intrinsic  ///< intrinsic self-maps only (the planes are not searched)
};

namespace internal {

// Smooth closed polyline through the loop, pulled back onto the surface.
template <class Point, class Tree>
std::vector<Point> smooth_closed_polyline(const std::vector<Point>& loop, const Tree& tree,
                                          int iterations)
{
  std::vector<Point> p = loop;
  const std::size_t n = p.size();
  if (n < 3)
    return p;
  for (int it = 0; it < iterations; ++it) {
    std::vector<Point> q(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Point& a = p[(i + n - 1) % n];
      const Point& b = p[i];
      const Point& c = p[(i + 1) % n];
      q[i] = Point((a.x() + 2 * b.x() + c.x()) / 4, (a.y() + 2 * b.y() + c.y()) / 4,
                   (a.z() + 2 * b.z() + c.z()) / 4);
    }
    p.swap(q);
  }
  for (Point& x : p)
    x = tree.closest_point(x);
  return p;
}

template <class Point>
double closed_length(const std::vector<Point>& p)
{
  double l = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    l += std::sqrt(CGAL::to_double(CGAL::squared_distance(p[i], p[(i + 1) % p.size()])));
  return l;
}

// Axis of the self-map `axis.work_map` (work-vertex indices), f = `axis.image_distance`.
// Without `g`, the halves are the watershed of f from a far vertex a and r(a) (extrinsic maps:
// exact up to the plane fit, and projected onto the plane afterwards). With `g`, the lowest
// antisymmetric eigenfunction of the map (intrinsic maps, which are noisy), they are its signs and
// the loop's points are placed at its zero crossings. Returns false when there is no loop.
template <class TriangleMesh, class Point, class Tree>
bool extract_axis_curve(const TriangleMesh& tm, const std::vector<Point>& positions,
                        const Tree& tree, Symmetry_axis<Point>& axis,
                        std::vector<double> g = std::vector<double>())
{
  const std::vector<double>& f = axis.image_distance;
  double fmax = 0;
  for (double x : f)
    fmax = (std::max)(fmax, x);
  // the seed: a vertex of largest f, compared at 1e-9 of the maximum so that rounding noise
  // does not move it (ties: the smallest index)
  std::size_t a = 0;
  for (std::size_t v = 1; v < f.size(); ++v)
    if (std::round(f[v] / fmax * 1e9) > std::round(f[a] / fmax * 1e9))
      a = v;
  const std::size_t b = axis.work_map[a];
  if (a == b)
    return false;
  Axis_loop_extractor<TriangleMesh> extractor(tm);
  std::vector<int> side;
  if (!g.empty()) {
    if (g[a] < 0)
      for (double& x : g)
        x = -x;
    side.resize(g.size());
    for (std::size_t v = 0; v < g.size(); ++v)
      side[v] = g[v] > 0 ? 0 : 1;
  } else {
    side = extractor.watershed(f, a, b);
  }
  axis.loop = extractor.boundary_loop(side);
  if (axis.loop.size() < 3)
    return false;
  const std::vector<Point> raw = g.empty() ? extractor.loop_points(axis.loop, positions)
                                           : extractor.zero_crossings(axis.loop, g, positions);
  axis.polyline = smooth_closed_polyline(raw, tree, 3);
  axis.length = closed_length(axis.polyline);
  return true;
}

} // namespace internal

namespace internal {

// The extrinsic axes (see extract_symmetry_axes()); `count` receives the number written.
template <class TriangleMesh, class OutputIterator, class NamedParameters>
OutputIterator extrinsic_symmetry_axes(const Work_mesh<TriangleMesh>& work, OutputIterator out,
                                       const NamedParameters& np, std::size_t& count)
{
  count = 0;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Point = typename Work_mesh<TriangleMesh>::Point;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type;

  internal::Plane_search_settings settings;
  settings.threshold = choose_parameter(get_parameter(np, internal_np::symmetry_threshold), 0.012);
  settings.relative_threshold =
    choose_parameter(get_parameter(np, internal_np::relative_symmetry_threshold), 2.0);
  settings.icp_samples =
    choose_parameter(get_parameter(np, internal_np::number_of_symmetry_samples), std::size_t(1500));
  settings.score_samples = 3 * settings.icp_samples;
  auto candidates_out =
    choose_parameter(get_parameter(np, internal_np::plane_candidates_output), CGAL::Emptyset_iterator());
  auto timings_out =
    choose_parameter(get_parameter(np, internal_np::timings_output), CGAL::Emptyset_iterator());

  CGAL::Real_timer timer;
  timer.start();
  auto lap = [&](const char* step) {
    *timings_out++ = std::make_pair(std::string(step), timer.time());
    timer.reset();
  };

  const TriangleMesh& tm = work.mesh();
  const TriangleMesh& input = work.input_mesh();
  VPM vpm = get(CGAL::vertex_point, tm);
  const double area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(tm));

  internal::Face_tree<TriangleMesh, VPM> tree;
  internal::build_face_tree(tm, vpm, tree);
  const std::vector<Symmetry_plane> planes =
    internal::find_reflection_planes(tm, vpm, tree, area, settings);
  for (const Symmetry_plane& p : planes)
    *candidates_out++ = p;
  lap("planes");

  std::vector<Point> positions, input_positions;
  for (auto v : vertices(tm))
    positions.push_back(get(vpm, v));
  for (auto v : vertices(input))
    input_positions.push_back(get(CGAL::vertex_point, input, v));
  bool any = false;
  for (const Symmetry_plane& p : planes)
    any = any || p.accepted;
  if (!any)
    return out;
  const internal::Nearest_point_index<K> work_index(positions);
  const internal::Nearest_point_index<K> input_index(input_positions);
  lap("spatial indices");

  for (const Symmetry_plane& p : planes) {
    if (!p.accepted)
      continue;
    const Eigen::Vector3d n(p.normal[0], p.normal[1], p.normal[2]);
    auto reflected = [&](const Point& x) {
      const Eigen::Vector3d r = internal::reflect(
        Eigen::Vector3d(CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z())), n,
        p.offset);
      return Point(r.x(), r.y(), r.z());
    };
    Symmetry_axis<Point> axis;
    axis.kind = Symmetry_kind::extrinsic;
    axis.plane = p;
    axis.work_map.resize(positions.size());
    axis.image_distance.resize(positions.size());
    axis.input_map.resize(input_positions.size());
    tbb::parallel_for(std::size_t(0), positions.size(), [&](std::size_t v) {
      axis.work_map[v] = work_index.nearest(reflected(positions[v]));
      axis.image_distance[v] =
        std::sqrt(CGAL::to_double(CGAL::squared_distance(positions[v], positions[axis.work_map[v]])));
    });
    // on the input: the extrinsic map is defined in space, so reflect the input vertices
    // directly (exact, rather than through the work-mesh locations)
    tbb::parallel_for(std::size_t(0), input_positions.size(), [&](std::size_t i) {
      axis.input_map[i] = input_index.nearest(reflected(input_positions[i]));
    });
    lap("symmetry map");
    if (internal::extract_axis_curve(tm, positions, tree, axis)) {
      // an extrinsic axis lies where the plane cuts the surface: alternate projections onto
      // the plane and the surface bring the smoothed polyline there
      for (int it = 0; it < 3; ++it)
        for (Point& x : axis.polyline) {
          const double sd = p.signed_distance(CGAL::to_double(x.x()), CGAL::to_double(x.y()),
                                              CGAL::to_double(x.z()));
          x = tree.closest_point(Point(x.x() - sd * n.x(), x.y() - sd * n.y(), x.z() - sd * n.z()));
        }
      axis.length = internal::closed_length(axis.polyline);
      axis.quality = axis.length / std::sqrt(area);
      *out++ = std::move(axis);
      ++count;
    }
    lap("axis curve");
  }
  return out;
}

} // namespace internal

namespace internal {

// The intrinsic axes of the work mesh analysed by `cs` (see extract_symmetry_axes()), best first.
template <class TriangleMesh, class OutputIterator, class NamedParameters>
OutputIterator intrinsic_symmetry_axes(const Work_mesh<TriangleMesh>& work, const Conformal_surface<TriangleMesh>& cs,
                                       OutputIterator out, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Point = typename Work_mesh<TriangleMesh>::Point;
  using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type;
  auto timings_out =
    choose_parameter(get_parameter(np, internal_np::timings_output), CGAL::Emptyset_iterator());
  Intrinsic_symmetry_settings settings;
  settings.maximum_candidate_maps = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::maximum_number_of_symmetry_maps), std::size_t(300)));
  settings.number_of_eigenvectors = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::number_of_symmetry_eigenvectors), std::size_t(5)));
  settings.maximum_blended_maps = static_cast<std::size_t>(
    choose_parameter(get_parameter(np, internal_np::maximum_number_of_blended_maps), std::size_t(25)));
  settings.consistency_radius = choose_parameter(get_parameter(np, internal_np::consistency_radius), 0.05);

  const TriangleMesh& tm = work.mesh();
  if (&cs.mesh() != &tm)
    throw std::invalid_argument("extract_symmetry_axes: the Conformal_surface is not that of work.mesh()");
  VPM vpm = get(CGAL::vertex_point, tm);
  std::vector<Point> positions;
  for (auto v : vertices(tm))
    positions.push_back(get(vpm, v));
  std::vector<std::pair<std::string, double>> steps;
  std::vector<Intrinsic_symmetry_candidate> candidates =
    intrinsic_symmetry_candidates(cs, positions, settings, steps);

  CGAL::Real_timer timer;
  timer.start();
  Face_tree<TriangleMesh, VPM> tree;
  build_face_tree(tm, vpm, tree);
  const double sqrt_area = std::sqrt(cs.area());
  // the candidates come by decreasing mean confidence; the axes are ordered by QAxis (Eq. 1),
  // which also weighs the length of the loop: on the 50 benchmark meshes it puts a right map
  // first where the most confident one is wrong (SHREC'07 4 and 14) and a wrong one first on
  // none
  std::vector<Symmetry_axis<Point>> axes;
  // the antisymmetric eigenfunctions of the candidates are independent: in parallel (each is
  // sequential, so the output does not depend on the number of threads)
  const Antisymmetric_field_solver<TriangleMesh> field_solver(cs.solver());
  std::vector<Antisymmetric_field> fields(candidates.size());
  tbb::parallel_for(std::size_t(0), candidates.size(),
                    [&](std::size_t k) { fields[k] = field_solver.field(candidates[k].work_map); });
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const Intrinsic_symmetry_candidate& c = candidates[k];
    // a map that admits no antisymmetric function is no reflection
    if (fields[k].antisymmetry > settings.maximum_antisymmetry)
      continue;
    Symmetry_axis<Point> axis;
    axis.kind = Symmetry_kind::intrinsic;
    axis.work_map = c.work_map;
    axis.image_distance = landmark_image_distance(cs, axis.work_map, settings.number_of_landmarks);
    if (!extract_axis_curve(tm, positions, tree, axis, std::move(fields[k].values)))
      continue;
    axis.quality = axis.length / sqrt_area * (c.mean_confidence - settings.confidence_threshold) /
                   (1.0 - settings.confidence_threshold);
    if (axis.quality < 0.0)
      continue;
    axis.input_map = input_self_map(work, c.blended, axis.work_map);
    axes.push_back(std::move(axis));
  }
  std::stable_sort(axes.begin(), axes.end(), [](const Symmetry_axis<Point>& x, const Symmetry_axis<Point>& y) {
    return x.quality > y.quality;
  });
  steps.emplace_back("intrinsic axis curves", timer.time());
  for (const auto& st : steps)
    *timings_out++ = st;
  for (Symmetry_axis<Point>& a : axes)
    *out++ = std::move(a);
  return out;
}

// Whether the conformal analysis (Mid_edge_flattening, which reads edge indices) is available
// for a mesh type: not for a Polyhedron_3 whose items carry no ids.
template <class TriangleMesh>
struct Supports_intrinsic_symmetry : std::true_type
{};
template <class Gt, class Items, template <class T, class I, class A> class HDS, class Alloc>
struct Supports_intrinsic_symmetry<CGAL::Polyhedron_3<Gt, Items, HDS, Alloc>>
  : std::is_same<Items, CGAL::Polyhedron_items_with_id_3>
{};

template <class TriangleMesh, class OutputIterator, class NamedParameters>
OutputIterator symmetry_axes(const Work_mesh<TriangleMesh>& work, const Conformal_surface<TriangleMesh>* cs,
                             OutputIterator out, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const Symmetry_kind_selection kind =
    choose_parameter(get_parameter(np, internal_np::symmetry_kind_selection), Symmetry_kind_selection::automatic);
  if (cs != nullptr && &cs->mesh() != &work.mesh())
    throw std::invalid_argument("extract_symmetry_axes: the Conformal_surface is not that of work.mesh()");
  std::size_t count = 0;
  if (kind != Symmetry_kind_selection::intrinsic) {
    out = extrinsic_symmetry_axes(work, out, np, count);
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
    return intrinsic_symmetry_axes(work, *cs, out, np);
  CGAL::Real_timer timer;
  timer.start();
  const Conformal_surface<TriangleMesh> surface(work.mesh(), np);
  auto timings_out =
    choose_parameter(get_parameter(np, internal_np::timings_output), CGAL::Emptyset_iterator());
  *timings_out++ = std::make_pair(std::string("conformal surface"), timer.time());
  return intrinsic_symmetry_axes(work, surface, out, np);
  }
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
  return internal::symmetry_axes(work, static_cast<const Conformal_surface<TriangleMesh>*>(nullptr), out, np);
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
  return internal::symmetry_axes(work, &surface, out, np);
}

namespace internal {

// Whether a surface whose work mesh (of genus `genus`) gave no axis is searched again on its
// genus-zero wrap: a closed surface of higher genus has its planes searched as it is, and
// intrinsic self-maps need genus zero.
inline bool search_again_on_wrap(bool found, int genus, Wrap_mode wrap, Symmetry_kind_selection kind)
{
  return !found && genus > 0 && wrap == Wrap_mode::automatic && kind != Symmetry_kind_selection::extrinsic;
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief builds the work mesh of `tm` and finds its symmetry axes: see the overload
/// taking a `Work_mesh`. `np` is passed to both (e.g. `number_of_work_vertices`, `wrap_mode`).
/// The planes of a closed surface of higher genus are searched on the surface itself; intrinsic
/// self-maps need genus zero, so when no plane is accepted there (and `wrap_mode` is
/// `Wrap_mode::automatic`, `symmetry_kind_selection` not `extrinsic`) the search goes on on its
/// genus-zero wrap. The axes' `input_map` refers to `tm`.
/// \param tm the input triangle mesh
/// \param out receives the axes, as in the overload taking a `Work_mesh`
/// \param np the named parameters of `Work_mesh` and of the overload taking a `Work_mesh`
/// \returns the output iterator past the last axis
template <class TriangleMesh, class OutputIterator, class CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator extract_symmetry_axes(const TriangleMesh& tm, OutputIterator out,
                                     const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Point = typename Work_mesh<TriangleMesh>::Point;
  const Wrap_mode wrap = choose_parameter(get_parameter(np, internal_np::wrap_mode), Wrap_mode::automatic);
  const Symmetry_kind_selection kind =
    choose_parameter(get_parameter(np, internal_np::symmetry_kind_selection), Symmetry_kind_selection::automatic);
  std::vector<Symmetry_axis<Point>> axes;
  int genus = 0;
  {
    const Work_mesh<TriangleMesh> work(tm, parameters::allow_higher_genus(true, np));
    extract_symmetry_axes(work, std::back_inserter(axes), np);
    genus = work.genus();
  }
  if (internal::search_again_on_wrap(!axes.empty(), genus, wrap, kind)) {
    const Work_mesh<TriangleMesh> wrapped(tm, parameters::wrap_mode(Wrap_mode::always, np));
    extract_symmetry_axes(wrapped, std::back_inserter(axes), np);
  }
  return std::move(axes.begin(), axes.end(), out);
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_EXTRACT_SYMMETRY_AXES_H
