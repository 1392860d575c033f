// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_WRAP_GENUS_ZERO_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_WRAP_GENUS_ZERO_H

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Mesh_classification.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/alpha_wrap.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/remesh_wrap.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/samples.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/shrink_wrap.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/voxel_grid.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

/// \file wrap_genus_zero.h
/// The genus-zero wrap of polygon soups and other surfaces that are not closed connected
/// manifolds of genus zero: `wrap_genus_zero()`.

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// How `wrap_genus_zero()` builds the wrap.
enum class Wrap_method {
  shrink_wrap, ///< topology-preserving shrinking of a box onto the input, then a closest-point flow
  alpha_wrap,  ///< CGAL's `alpha_wrap_3()`, the finest alpha of genus zero among 1/5 ... 1/40 of the diagonal
  best         ///< both, keeping the valid one of smaller fit distance
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// A short name of `m` ("shrink_wrap", "alpha_wrap", "best").
/// \param m the wrap method
/// \returns the name, a string literal
inline const char* to_string(Wrap_method m)
{
  switch (m) {
  case Wrap_method::shrink_wrap: return "shrink_wrap";
  case Wrap_method::alpha_wrap: return "alpha_wrap";
  case Wrap_method::best: return "best";
  }
  return "unknown";
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// One wrap `wrap_genus_zero()` built and measured.
struct Wrap_candidate
{
  Wrap_method method = Wrap_method::shrink_wrap; ///< how it was built
  bool valid = false;            ///< closed, connected, manifold, genus zero, no self-intersection
  std::size_t number_of_vertices = 0; ///< its vertices
  long euler_characteristic = 0; ///< V - E + F (2 for a sphere)
  int genus = -1;                ///< its genus (-1 when not a connected manifold)
  double distance = -1;          ///< one-sided Hausdorff distance from the input's samples to it
  double parameter = 0;          ///< alpha (alpha wrap) or voxel size (shrink-wrap)
  double seconds = 0;            ///< time to build it
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// What `wrap_genus_zero()` built.
struct Wrap_report
{
  Wrap_method method = Wrap_method::shrink_wrap; ///< the method of the wrap returned
  std::size_t number_of_vertices = 0;  ///< vertices of the wrap
  std::size_t number_of_faces = 0;     ///< triangles of the wrap
  long euler_characteristic = 0;       ///< V - E + F of the wrap
  int genus = -1;                      ///< genus of the wrap (0)
  bool self_intersecting = false;      ///< whether the wrap intersects itself (false)
  double distance = 0;  ///< one-sided Hausdorff distance from the input's surface samples to the wrap
  double bounding_box_diagonal = 0;    ///< of the input
  /// fraction of the input's samples sealed inside it: no voxel of the shrink-wrap's grid that
  /// the outside reaches through voxels clear of the input (whatever the topology) lies within
  /// two voxels of them in sight (the segment between them crosses no input triangle). These
  /// are inner parts (faces hidden inside other parts of a soup, a closed cavity, or behind
  /// gaps narrower than a voxel) that no wrap of the outside reaches.
  double enclosed_fraction = 0;
  /// one-sided Hausdorff distance over the samples that are not sealed inside
  double visible_distance = 0;
  double seconds = 0;                  ///< total time
  std::vector<Wrap_candidate> candidates; ///< every wrap built, in order
  std::vector<std::pair<std::string, double>> timings; ///< seconds of each step
  /// the fit as a fraction of the bounding-box diagonal.
  /// \returns the fit as a fraction of the bounding-box diagonal
  double relative_distance() const
  {
    return bounding_box_diagonal > 0 ? distance / bounding_box_diagonal : 0;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The settings of `wrap_genus_zero()`, each member initialized to its default.
///
/// `from_named_parameters()` reads them from the named parameters of `wrap_genus_zero()`; the
/// members that have no named parameter are set on a `Wrap_settings` passed to the overloads
/// that take one.
struct Wrap_settings
{
  /// which construction to use (named parameter `wrap_method`)
  Wrap_method wrap_method = Wrap_method::best;
  /// voxels along the longest side of the bounding box in the shrink-wrap (named parameter
  /// `wrap_resolution`)
  int wrap_resolution = 96;
  /// the number of vertices the wrap is remeshed to (named parameter `number_of_work_vertices`;
  /// also the vertex count of a work mesh, see `Work_mesh_settings`)
  std::size_t number_of_work_vertices = 10000;
  /// iterations of the isotropic remeshing of the shrink-wrap
  unsigned int shrink_wrap_remeshing_iterations = 2;
  /// iterations of the isotropic remeshing of the alpha wrap
  unsigned int alpha_wrap_remeshing_iterations = 3;

  /// reads the named parameters `wrap_method`, `wrap_resolution` and `number_of_work_vertices`,
  /// each default being the member's initial value.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param np the named parameters
  /// \returns the settings
  template <class NamedParameters>
  static Wrap_settings from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Wrap_settings s;
    s.wrap_method = choose_parameter(get_parameter(np, internal_np::wrap_method), s.wrap_method);
    s.wrap_resolution =
      choose_parameter(get_parameter(np, internal_np::wrap_resolution), s.wrap_resolution);
    s.number_of_work_vertices = choose_parameter(
      get_parameter(np, internal_np::number_of_work_vertices), s.number_of_work_vertices);
    return s;
  }
};

namespace internal {

// Builds the genus-zero wrap of `in` (built here) into `wrap`: the candidates of
// `s.wrap_method`, each measured by its fit to samples of the input, the valid one of smaller
// fit kept.
template <class K, class TriangleMesh>
Wrap_report build_genus_zero_wrap(Wrap_input<K>& in, const Wrap_settings& s, TriangleMesh& wrap)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Mesh = CGAL::Surface_mesh<typename K::Point_3>;

  Wrap_report report;
  CGAL::Real_timer total, timer;
  total.start();
  timer.start();
  in.build();
  if (in.triangles.empty() || !(in.area > 0))
    throw Input_error("", Input_problem::zero_area, "the surface to wrap has no area");
  report.bounding_box_diagonal = in.diagonal;
  const Surface_samples<K> samples = surface_samples(in, 20000);
  report.timings.emplace_back("input tree and samples", timer.time());
  timer.reset();

  // the shrink-wrap's voxel grid, and which of its voxels the outside reaches: the samples out
  // of its sight are sealed inside the input, whatever the method
  CGAL::Real_timer shrink_timer;
  shrink_timer.start();
  Voxel_grid grid;
  Reachability reach;
  const bool gridded = voxel_distance_field(in, s.wrap_resolution, grid);
  if (gridded)
    reach = outside_reachability(grid);

  Mesh best;
  double best_distance = -1;
  // samples the outside reaches (all when no grid was built)
  std::vector<char> visible;
  auto flag_visible = [&]() {
    if (!visible.empty())
      return;
    visible.assign(samples.points.size(), 1);
    if (!reach.reached.empty())
      tbb::parallel_for(std::size_t(0), samples.points.size(), [&](std::size_t i) {
        visible[i] = reach.sees_outside(samples.points[i], in.tree) ? 1 : 0;
      });
  };
  auto consider = [&](Mesh& m, Wrap_method how, double parameter, double seconds) {
    CGAL::Real_timer mt;
    mt.start();
    Wrap_candidate c;
    c.method = how;
    c.parameter = parameter;
    c.seconds = seconds;
    const Mesh_classification mc = classify_mesh(m);
    c.number_of_vertices = mc.number_of_vertices;
    c.euler_characteristic = mc.euler_characteristic;
    c.genus = mc.genus;
    c.valid = mc.is_closed_genus_zero_manifold() &&
              !PMP::does_self_intersect<CGAL::Sequential_tag>(m);
    flag_visible();
    const std::pair<double, double> fit = sample_fit(in, samples, visible, m);
    c.distance = fit.first;
    report.candidates.push_back(c);
    if (c.valid && (best_distance < 0 || c.distance < best_distance)) {
      best_distance = c.distance;
      report.visible_distance = fit.second;
      best = std::move(m);
      report.method = how;
    }
    report.timings.emplace_back(std::string("measuring the ") + to_string(how), mt.time());
  };
  if (s.wrap_method != Wrap_method::alpha_wrap) {
    if (gridded) {
      report.timings.emplace_back("shrink-wrap: distance field", shrink_timer.time());
      Mesh m;
      if (shrink_wrap(in, grid, s.number_of_work_vertices, s.shrink_wrap_remeshing_iterations, m,
                      report.timings))
        consider(m, Wrap_method::shrink_wrap, grid.h, shrink_timer.time());
    }
    timer.reset();
  }
  if (s.wrap_method != Wrap_method::shrink_wrap) {
    CGAL::Real_timer t;
    t.start();
    Mesh m;
    double alpha = 0;
    if (alpha_wrap_genus_zero(in, m, alpha)) {
      remesh_wrap(m, s.number_of_work_vertices, s.alpha_wrap_remeshing_iterations);
      report.timings.emplace_back("alpha wrap", timer.time());
      consider(m, Wrap_method::alpha_wrap, alpha, t.time());
    } else
      report.timings.emplace_back("alpha wrap", timer.time());
    timer.reset();
  }
  if (best_distance < 0)
    throw Input_error("", Input_problem::unsupported_surface,
                      std::string("no valid genus-zero wrap was found (method ") +
                        to_string(s.wrap_method) + ")");
  const Mesh_classification mc = classify_mesh(best);
  report.number_of_vertices = mc.number_of_vertices;
  report.number_of_faces = mc.number_of_faces;
  report.euler_characteristic = mc.euler_characteristic;
  report.genus = mc.genus;
  report.self_intersecting = false;
  report.distance = best_distance;
  {
    std::size_t enclosed = 0;
    for (char v : visible)
      enclosed += v ? 0 : 1;
    report.enclosed_fraction =
      visible.empty() ? 0 : double(enclosed) / double(visible.size());
  }
  clear(wrap);
  CGAL::copy_face_graph(best, wrap);
  report.seconds = total.time();
  return report;
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief builds the genus-zero wrap of the triangle soup `points`/`triangles` with the
/// settings `settings`; see the overload with named parameters, below.
/// \tparam PointRange a random-access range of points of a CGAL kernel.
/// \tparam TriangleRange a range of triangles, each a random-access range of three indices.
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point map.
/// \param points the points of the soup
/// \param triangles the triangles of the soup, as indices into `points`
/// \param wrap receives the wrap (cleared first)
/// \param settings the settings (taken by value, so that a settings object never matches the
///   mesh parameter of another overload)
/// \returns the report
/// \throws Input_error when the input has no area or no valid wrap was found.
template <class PointRange, class TriangleRange, class TriangleMesh>
Wrap_report wrap_genus_zero(const PointRange& points, const TriangleRange& triangles,
                            TriangleMesh& wrap, Wrap_settings settings)
{
  using Point = typename std::iterator_traits<typename PointRange::const_iterator>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  internal::Wrap_input<K> in = internal::wrap_input_from_soup<K>(points, triangles);
  return internal::build_genus_zero_wrap(in, settings, wrap);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief builds the genus-zero wrap of the triangle mesh `input` with the settings
/// `settings`; see the soup overload with named parameters, below.
/// \tparam InputMesh a model of `FaceListGraph` whose faces are triangles, with an internal
///   vertex point map.
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point map.
/// \param input the triangle mesh to wrap
/// \param wrap receives the wrap (cleared first)
/// \param settings the settings (taken by value, so that a settings object never matches the
///   mesh parameter of another overload)
/// \returns the report
/// \throws Input_error when the input has no area or no valid wrap was found.
template <class InputMesh, class TriangleMesh>
Wrap_report wrap_genus_zero(const InputMesh& input, TriangleMesh& wrap, Wrap_settings settings)
{
  using VPM = typename boost::property_map<InputMesh, CGAL::vertex_point_t>::const_type;
  using Point = typename boost::property_traits<VPM>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  internal::Wrap_input<K> in = internal::wrap_input_from_mesh<K>(input);
  return internal::build_genus_zero_wrap(in, settings, wrap);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief builds a closed, connected, manifold, genus-zero triangle mesh without
/// self-intersections that hugs the triangle soup `points`/`triangles`.
///
/// Two constructions are available, and by default both are built and measured, and the one
/// of smaller one-sided Hausdorff distance from the input's surface samples to the wrap is kept:
/// - the shrink-wrap: a voxel box around the input is shrunk onto it, farthest voxels first, by
///   removing only simple voxels that keep the solid well-composed, down to the voxels that
///   touch the input; the solid therefore stays a topological ball whose boundary is a closed
///   manifold of genus zero: it follows thin parts (legs, wing tips) and spans a membrane only
///   across the input's own handles. Its boundary is smoothed, remeshed
///   (`CGAL::Polygon_mesh_processing::isotropic_remeshing()`) to about `number_of_work_vertices`
///   vertices, and flowed toward the closest points of the input (each step moves a vertex by at
///   most half its mean edge length; where a step makes the surface intersect itself, the
///   vertices around the faces involved are put back, and if a few such passes do not clear it
///   the whole step is undone and ends the flow); topology never changes.
/// - CGAL's `alpha_wrap_3()` with alpha = 1/5, 1/10, 1/20, 1/40 of the bounding-box
///   diagonal (offset alpha/30), in that order until a result is not a connected genus-zero
///   manifold (V - E + F = 2); the last one that was is kept, remeshed likewise.
///
/// \tparam PointRange a random-access range of points of a CGAL kernel.
/// \tparam TriangleRange a range of triangles, each a random-access range of three indices.
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point map.
/// \param np optional named parameters among the following:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{wrap_method}
///     \cgalParamDescription{which construction to use}
///     \cgalParamType{`Wrap_method`}
///     \cgalParamDefault{`Wrap_method::best`}
///   \cgalParamNEnd
///   \cgalParamNBegin{wrap_resolution}
///     \cgalParamDescription{voxels along the longest side of the bounding box (shrink-wrap)}
///     \cgalParamType{`int`}
///     \cgalParamDefault{96}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_work_vertices}
///     \cgalParamDescription{the number of vertices the wrap is remeshed to}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{10000}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the report: method kept, size, genus, fit and times of every candidate.
/// \throws Input_error when the input has no area or no valid wrap was found.
/// \param points the points of the soup
/// \param triangles the triangles of the soup, as indices into `points`
/// \param wrap receives the wrap (cleared first)
template <class PointRange, class TriangleRange, class TriangleMesh,
          class CGAL_NP_TEMPLATE_PARAMETERS>
Wrap_report wrap_genus_zero(const PointRange& points, const TriangleRange& triangles,
                            TriangleMesh& wrap,
                            const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  return wrap_genus_zero(points, triangles, wrap, Wrap_settings::from_named_parameters(np));
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief builds the genus-zero wrap of the triangle mesh `input` (any topology: several
/// components, boundaries, non-manifold, any genus); see the soup overload.
/// \tparam InputMesh a model of `FaceListGraph` whose faces are triangles, with an internal
///   vertex point map.
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal vertex point map.
/// \param input the triangle mesh to wrap
/// \param wrap receives the wrap (cleared first)
/// \param np the named parameters of the soup overload
/// \returns the report
/// \throws Input_error when the input has no area or no valid wrap was found.
template <class InputMesh, class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Wrap_report wrap_genus_zero(const InputMesh& input, TriangleMesh& wrap,
                            const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  return wrap_genus_zero(input, wrap, Wrap_settings::from_named_parameters(np));
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_WRAP_GENUS_ZERO_H
