// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_AXIS_DESCRIPTORS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_AXIS_DESCRIPTORS_H

#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>
#include <CGAL/Symmetry_axis_correspondence/internal/axis_descriptors.h>
#include <CGAL/Symmetry_axis_correspondence/internal/nearest_vertex.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <tbb/parallel_for.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

/// \file Axis_descriptors.h
/// Uniform resampling of symmetry axis curves and their 52-dimensional point descriptors, computed
/// once per mesh and reused for every pair the mesh is aligned in.

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief One axis curve resampled into uniformly spaced points, each with its descriptor.
/// \tparam Point the point type of the mesh.
template <class Point>
struct Sampled_axis
{
  /// the samples, at uniform arc length from the first point of the axis polyline, in its order
  std::vector<Point> points;
  /// `descriptors[k * dimension + d]`: feature `d` of sample `k` (row-major)
  std::vector<double> descriptors;
  /// the work-mesh vertex nearest to each sample
  std::vector<std::size_t> nearest_vertex;
  /// the length of the axis polyline
  double length = 0;
  /// QAxis of the axis
  double quality = 0;
  /// the number of samples
  /// \returns the number of samples
  std::size_t size() const { return points.size(); }
  /// the descriptor of sample `k` (`dimension` values)
  /// \param k the index of a sample
  /// \param dimension the number of values of a descriptor
  /// \returns a pointer to the `dimension` values
  const double* descriptor(std::size_t k, std::size_t dimension) const
  {
    return descriptors.data() + k * dimension;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The resampled axes of one mesh with their descriptors (`compute_axis_descriptors()`).
///
/// Each descriptor has `dimension` = 52 features: 32 bins of the histogram of geodesic distances
/// from the sample to the surface, each bin standardised to zero mean and unit deviation over the
/// axis; 10 signed turning angles of the axis curve at scales 0.05 to 0.15 of its length; 10
/// signed bending angles of the surface across the curve at the same scales. Each block is
/// divided by the square root of its number of features and multiplied by its weight, so that
/// with unit weights the blocks count equally and descriptor distances are of order 1, the scale
/// of the paper's gap cost 0.5.
/// \tparam Point the point type of the mesh.
template <class Point>
struct Axis_descriptors
{
  /// number of histogram bins
  static constexpr std::size_t histogram_bins = 32;
  /// number of scales of each curvature profile
  static constexpr std::size_t curvature_scales = 10;
  /// the number of features of a descriptor (52)
  static constexpr std::size_t dimension = histogram_bins + 2 * curvature_scales;
  /// one entry per axis, in the order of the axes given
  std::vector<Sampled_axis<Point>> axes;
  /// the surface area of the mesh
  double area = 0;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The settings of the axis descriptors (`compute_axis_descriptors()`): each member's
/// initial value is the default of the named parameter of the same name.
struct Axis_descriptor_settings
{
  /// the number N of uniformly spaced samples an axis curve is resampled to
  std::size_t number_of_axis_samples = 200;
  /// the weight of the geodesic-distance histogram block
  double histogram_weight = 1.0;
  /// the weight of the curvature profile of the axis curve
  double axis_curvature_weight = 1.0;
  /// the weight of the curvature profile of the surface across the curve
  double surface_curvature_weight = 1.0;

  /// \brief reads the named parameters of the axis descriptors, each absent one taking the
  /// member's initial value.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param np the named parameters
  /// \returns the settings
  template <class NamedParameters>
  static Axis_descriptor_settings from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Axis_descriptor_settings s;
    s.number_of_axis_samples =
      choose_parameter(get_parameter(np, internal_np::number_of_axis_samples), s.number_of_axis_samples);
    s.histogram_weight = choose_parameter(get_parameter(np, internal_np::histogram_weight), s.histogram_weight);
    s.axis_curvature_weight =
      choose_parameter(get_parameter(np, internal_np::axis_curvature_weight), s.axis_curvature_weight);
    s.surface_curvature_weight =
      choose_parameter(get_parameter(np, internal_np::surface_curvature_weight), s.surface_curvature_weight);
    return s;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief resamples the axes of a work mesh and computes their descriptors.
///
/// The geodesic distances come from the distance fields of `samples` (no new solve): the
/// distance from an axis sample to a surface sample is interpolated between the two loop
/// vertices of the polyline segment it lies on, and the histogram (soft binning over
/// [0, largest distance seen from the axis], each surface sample weighted by its Voronoi area) is
/// therefore invariant to isometries and scale. Both curvature profiles are angles, hence also
/// scale-invariant. Deterministic: per-sample work runs in parallel with independent outputs.
///
/// \tparam TriangleMesh a model of `FaceListGraph`; its vertex indices are those of the distance
///   fields of `samples` (the mesh the `Geodesic_distance_solver` was built on).
/// \tparam Point the point type of the mesh.
/// \param tm the work mesh the axes were extracted on.
/// \param axes its axes (`loop` and `polyline` of the same size, as `extract_symmetry_axes()`
///   makes them; otherwise each polyline point uses its nearest vertex).
/// \param samples farthest-point samples of `tm` with their distance fields.
/// \param np optional named parameters among the following:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_axis_samples}
///     \cgalParamDescription{the number N of samples per axis}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{200}
///   \cgalParamNEnd
///   \cgalParamNBegin{histogram_weight}
///     \cgalParamDescription{weight of the geodesic-distance histogram block}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{axis_curvature_weight}
///     \cgalParamDescription{weight of the curvature profile of the axis curve}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{surface_curvature_weight}
///     \cgalParamDescription{weight of the curvature profile of the surface across the curve}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \pre every axis has a polyline of at least 3 points and `number_of_axis_samples >= 3`.
/// \returns the resampled axes and their descriptors
template <class TriangleMesh, class Point, class CGAL_NP_TEMPLATE_PARAMETERS>
Axis_descriptors<Point> compute_axis_descriptors(const TriangleMesh& tm,
                                                 const std::vector<Symmetry_axis<Point>>& axes,
                                                 const Geodesic_samples& samples,
                                                 const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  return compute_axis_descriptors(tm, axes, samples, Axis_descriptor_settings::from_named_parameters(np));
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief resamples the axes of a work mesh and computes their descriptors as the overload
/// taking named parameters, with the settings `settings`.
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam Point the point type of the mesh.
/// \param tm the work mesh the axes were extracted on.
/// \param axes its axes
/// \param samples farthest-point samples of `tm` with their distance fields.
/// \param settings the settings
/// \pre every axis has a polyline of at least 3 points and `settings.number_of_axis_samples >= 3`.
/// \returns the resampled axes and their descriptors
template <class TriangleMesh, class Point>
Axis_descriptors<Point> compute_axis_descriptors(const TriangleMesh& tm,
                                                 const std::vector<Symmetry_axis<Point>>& axes,
                                                 const Geodesic_samples& samples,
                                                 const Axis_descriptor_settings& settings)
{
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using V3 = Eigen::Vector3d;
  using Result = Axis_descriptors<Point>;
  constexpr std::size_t B = Result::histogram_bins, S = Result::curvature_scales, D = Result::dimension;

  const std::size_t N = settings.number_of_axis_samples;
  const double wh = settings.histogram_weight / std::sqrt(double(B));
  const double wc = settings.axis_curvature_weight / std::sqrt(double(S));
  const double ws = settings.surface_curvature_weight / std::sqrt(double(S));
  if (N < 3)
    throw std::invalid_argument("compute_axis_descriptors: number_of_axis_samples must be >= 3");

  // vertex positions and area-weighted normals, by vertex index
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto vpm = get(CGAL::vertex_point, tm);
  const std::size_t nv = num_vertices(tm);
  std::vector<V3> pos(nv), normal(nv, V3::Zero());
  std::vector<Point> points(nv);
  auto to_v3 = [](const Point& p) {
    return V3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  for (auto v : vertices(tm)) {
    points[get(vim, v)] = get(vpm, v);
    pos[get(vim, v)] = to_v3(get(vpm, v));
  }
  double area = 0;
  for (auto f : faces(tm)) {
    auto h = halfedge(f, tm);
    const std::size_t a = get(vim, source(h, tm)), b = get(vim, target(h, tm)),
                      c = get(vim, target(next(h, tm), tm));
    const V3 n = (pos[b] - pos[a]).cross(pos[c] - pos[a]);
    area += 0.5 * n.norm();
    normal[a] += n;
    normal[b] += n;
    normal[c] += n;
  }
  for (V3& n : normal)
    if (n.norm() > 0)
      n.normalize();
  const internal::Nearest_point_index<K> index(points);
  const std::size_t ns = samples.samples.size();
  if (ns == 0 || samples.distances.front().size() != nv)
    throw std::invalid_argument("compute_axis_descriptors: the samples do not belong to this mesh");
  std::vector<double> sample_weight(ns);
  for (std::size_t j = 0; j < ns; ++j)
    sample_weight[j] = samples.voronoi_areas[j] / samples.total_area;

  Result result;
  result.area = area;
  for (const Symmetry_axis<Point>& axis : axes) {
    if (axis.polyline.size() < 3)
      throw std::invalid_argument("compute_axis_descriptors: an axis polyline has fewer than 3 points");
    const std::size_t np_ = axis.polyline.size();
    std::vector<V3> poly(np_);
    for (std::size_t i = 0; i < np_; ++i)
      poly[i] = to_v3(axis.polyline[i]);
    std::vector<std::size_t> loop = axis.loop;
    if (loop.size() != np_) {
      loop.resize(np_);
      for (std::size_t i = 0; i < np_; ++i)
        loop[i] = index.nearest(axis.polyline[i]);
    }
    const std::vector<internal::Polyline_position> at = internal::uniform_positions(poly, N);

    Sampled_axis<Point> out;
    for (std::size_t i = 0; i < np_; ++i)
      out.length += (poly[(i + 1) % np_] - poly[i]).norm();
    out.quality = axis.quality;
    out.points.resize(N);
    out.nearest_vertex.resize(N);
    out.descriptors.assign(N * D, 0.0);
    std::vector<V3> p(N), n(N);
    for (std::size_t k = 0; k < N; ++k) {
      const auto& a = at[k];
      const std::size_t s1 = (a.seg + 1) % np_;
      p[k] = (1 - a.t) * poly[a.seg] + a.t * poly[s1];
      const V3 nk = (1 - a.t) * normal[loop[a.seg]] + a.t * normal[loop[s1]];
      n[k] = nk.norm() > 0 ? V3(nk.normalized()) : V3(0, 0, 1);
      out.points[k] = Point(p[k].x(), p[k].y(), p[k].z());
    }

    // largest distance from the axis to a surface sample: the histogram range
    double range = 0;
    for (std::size_t j = 0; j < ns; ++j)
      for (std::size_t v : loop)
        range = (std::max)(range, samples.distances[j][v]);
    if (!(range > 0))
      range = 1;

    tbb::parallel_for(std::size_t(0), N, [&](std::size_t k) {
      double* d = out.descriptors.data() + k * D;
      const auto& a = at[k];
      const std::size_t v0 = loop[a.seg], v1 = loop[(a.seg + 1) % np_];
      for (std::size_t j = 0; j < ns; ++j) {
        const double dist = (1 - a.t) * samples.distances[j][v0] + a.t * samples.distances[j][v1];
        internal::add_to_histogram(dist / range, sample_weight[j], d, B);
      }
      internal::blur_histogram(d, B, 2.0);
      out.nearest_vertex[k] = index.nearest(out.points[k]);
      // tangent and the direction across the curve in the tangent plane
      const V3 t = (p[(k + 1) % N] - p[(k + N - 1) % N]).normalized();
      V3 nn = n[k] - n[k].dot(t) * t;
      nn = nn.norm() > 0 ? V3(nn.normalized()) : n[k];
      const V3 across = nn.cross(t);
      for (std::size_t s = 0; s < S; ++s) {
        const double scale = 0.05 + 0.10 * double(s) / double(S - 1);
        const std::size_t off = (std::max)(std::size_t(1), std::size_t(std::lround(scale * double(N))));
        d[B + s] = wc * internal::signed_turning_angle(p[(k + N - off % N) % N], p[k], p[(k + off) % N], nn);
        // the surface across the curve: the vertices nearest to the points at distance
        // scale * length on either side, and their elevation above the tangent plane
        double bend = 0;
        for (int side = -1; side <= 1; side += 2) {
          const V3 q = p[k] + double(side) * scale * out.length * across;
          const V3 r = pos[index.nearest(Point(q.x(), q.y(), q.z()))] - p[k];
          bend -= std::atan2(r.dot(nn), (std::max)(std::abs(r.dot(across)), 1e-12 * out.length));
        }
        d[B + S + s] = ws * bend;
      }
    });
    internal::standardise_columns(out.descriptors, N, D, 0, B);
    for (std::size_t k = 0; k < N; ++k)
      for (std::size_t b = 0; b < B; ++b)
        out.descriptors[k * D + b] *= wh;
    result.axes.push_back(std::move(out));
  }
  return result;
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_AXIS_DESCRIPTORS_H
