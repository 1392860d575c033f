// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_GEODESICS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_GEODESICS_H

#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>
#include <vector>

/// \file surface_geodesics.h
/// One-shot functions for heat-method geodesic distances, farthest-point samples, the average
/// geodesic distance (AGD) and AGD feature points. Each builds a `Geodesic_distance_solver`
/// (intrinsic Delaunay mode), so a caller that needs several of them on one mesh should build
/// the solver once and use `geodesic_features.h` instead.

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The solver of the one-shot functions and what they read of their named parameters: the
// vertex point map and the settings of the geodesic features.
template <class TriangleMesh, class NamedParameters>
struct One_shot_geodesics
{
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vertex_point_map;
  typedef Geodesic_distance_solver<TriangleMesh, CGAL::Heat_method_3::Intrinsic_Delaunay, Vertex_point_map> Solver;
  typedef Geodesic_feature_settings<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> Feature_settings;

  Vertex_point_map vertex_point_map;
  Feature_settings features;

  static One_shot_geodesics from_named_parameters(const TriangleMesh& tm, const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    return {choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                             get_const_property_map(CGAL::vertex_point, tm)),
            Feature_settings::from_named_parameters(np)};
  }
};

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the heat-method geodesic distance from `source` to every vertex of `tm`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` with triangle faces
/// \tparam VertexDistanceMap a model of `WritablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and `double` as value
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
///
/// \param tm the mesh
/// \param source the source vertex
/// \param distances receives the distance of every vertex
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and a CGAL kernel
///       point as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \pre `tm` is a non-empty triangle mesh and an oriented 2-manifold
/// \sa `Geodesic_distance_solver`
template <class TriangleMesh, class VertexDistanceMap, class CGAL_NP_TEMPLATE_PARAMETERS>
void geodesic_distances_from_vertex(const TriangleMesh& tm,
                                    typename boost::graph_traits<TriangleMesh>::vertex_descriptor source,
                                    VertexDistanceMap distances,
                                    const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using One_shot = internal::One_shot_geodesics<TriangleMesh, CGAL_NP_CLASS>;
  const One_shot in = One_shot::from_named_parameters(tm, np);
  typename One_shot::Solver solver(tm, in.vertex_point_map);
  solver.copy_to(solver.distances_from(source), distances);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the heat-method geodesic distance from the vertex set `sources` to every
/// vertex of `tm` (one multiple-source heat solve, see
/// `Geodesic_distance_solver::distances_from_vertices()`).
///
/// \tparam VertexRange a range of `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \pre `sources` is not empty
/// \param tm the triangle mesh
/// \param sources the source vertices
/// \param distances receives the distance of every vertex to the nearest source
/// \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
template <class TriangleMesh, class VertexRange, class VertexDistanceMap, class CGAL_NP_TEMPLATE_PARAMETERS>
void geodesic_distances_from_vertices(const TriangleMesh& tm, const VertexRange& sources,
                                      VertexDistanceMap distances,
                                      const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using One_shot = internal::One_shot_geodesics<TriangleMesh, CGAL_NP_CLASS>;
  const One_shot in = One_shot::from_named_parameters(tm, np);
  typename One_shot::Solver solver(tm, in.vertex_point_map);
  solver.copy_to(solver.distances_from_vertices(sources), distances);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes farthest-point samples of `tm` in the heat-method geodesic metric and puts
/// them, in the order they are chosen, into `out`.
///
/// \tparam OutputIterator an output iterator accepting
///         `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_samples}
///     \cgalParamDescription{the number of samples}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{256, or the number of vertices if smaller}
///   \cgalParamNEnd
///   \cgalParamNBegin{first_sample}
///     \cgalParamDescription{the first sample}
///     \cgalParamType{`boost::graph_traits<TriangleMesh>::%vertex_descriptor`}
///     \cgalParamDefault{the vertex of index 0 of `CGAL::get_initialized_vertex_index_map(tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the output iterator past the last sample
/// \sa `compute_farthest_point_samples()`
/// \param tm the triangle mesh
/// \param out receives the sample vertices, in sampling order
/// \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
template <class TriangleMesh, class OutputIterator, class CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator farthest_point_samples(const TriangleMesh& tm, OutputIterator out,
                                      const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using One_shot = internal::One_shot_geodesics<TriangleMesh, CGAL_NP_CLASS>;
  const One_shot in = One_shot::from_named_parameters(tm, np);
  typename One_shot::Solver solver(tm, in.vertex_point_map);
  const Geodesic_samples samples = compute_farthest_point_samples(solver, in.features);
  for (std::size_t i : samples.samples)
    *out++ = solver.vertex(i);
  return out;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the average geodesic distance (AGD) of every vertex of `tm`, normalised to
/// be scale-invariant (see `compute_average_geodesic_distance()`).
///
/// \tparam VertexAgdMap a model of `WritablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and `double` as value
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_samples}
///     \cgalParamDescription{the number of farthest-point samples the AGD integrates over}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{256}
///   \cgalParamNEnd
///   \cgalParamNBegin{first_sample}
///     \cgalParamDescription{the first sample}
///     \cgalParamType{`boost::graph_traits<TriangleMesh>::%vertex_descriptor`}
///     \cgalParamDefault{the vertex of index 0}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the vertex of smallest AGD
/// \param tm the triangle mesh
/// \param agd_map receives the AGD of every vertex
/// \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
template <class TriangleMesh, class VertexAgdMap, class CGAL_NP_TEMPLATE_PARAMETERS>
typename boost::graph_traits<TriangleMesh>::vertex_descriptor
average_geodesic_distance(const TriangleMesh& tm, VertexAgdMap agd_map,
                          const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using One_shot = internal::One_shot_geodesics<TriangleMesh, CGAL_NP_CLASS>;
  const One_shot in = One_shot::from_named_parameters(tm, np);
  typename One_shot::Solver solver(tm, in.vertex_point_map);
  const std::vector<double> agd =
    compute_average_geodesic_distance(compute_farthest_point_samples(solver, in.features));
  solver.copy_to(agd, agd_map);
  return solver.vertex(agd_minimum(agd));
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief computes the AGD feature points of `tm` (maxima of the AGD that dominate a geodesic
/// ball, see `compute_agd_feature_points()`) and puts them, by decreasing AGD, into `out`.
///
/// \tparam OutputIterator an output iterator accepting
///         `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_samples}
///     \cgalParamDescription{the number of farthest-point samples of the AGD}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{256}
///   \cgalParamNEnd
///   \cgalParamNBegin{first_sample}
///     \cgalParamDescription{the first sample}
///     \cgalParamType{`boost::graph_traits<TriangleMesh>::%vertex_descriptor`}
///     \cgalParamDefault{the vertex of index 0}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_radius}
///     \cgalParamDescription{radius a feature dominates, as a fraction of sqrt(area)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_number_of_features}
///     \cgalParamDescription{the largest number of features}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{10}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the output iterator past the last feature
/// \param tm the triangle mesh
/// \param out receives the feature vertices
/// \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
template <class TriangleMesh, class OutputIterator, class CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator agd_feature_points(const TriangleMesh& tm, OutputIterator out,
                                  const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using One_shot = internal::One_shot_geodesics<TriangleMesh, CGAL_NP_CLASS>;
  const One_shot in = One_shot::from_named_parameters(tm, np);
  typename One_shot::Solver solver(tm, in.vertex_point_map);
  const Geodesic_features f = compute_geodesic_features(solver, in.features);
  for (std::size_t i : f.features)
    *out++ = solver.vertex(i);
  return out;
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_GEODESICS_H
