// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_GEODESIC_DISTANCE_SOLVER_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_GEODESIC_DISTANCE_SOLVER_H

#include <CGAL/Symmetry_axis_correspondence/internal/geodesics_heat_engines.h>
#include <CGAL/Symmetry_axis_correspondence/internal/geodesics_location.h>
#include <CGAL/Symmetry_axis_correspondence/internal/geodesics_mesh_copy.h>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Default.h>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

template <class TriangleMesh>
class Conformal_surface;
namespace internal {
template <class TriangleMesh>
struct Analysis_io;
} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief Implementation tag of `Geodesic_distance_solver` (the default): CGAL's heat-method
/// discretisation (the intrinsic Delaunay triangulation of
/// `CGAL::Heat_method_3::Intrinsic_Delaunay_triangulation_3`, the same cotangent and mass
/// matrices, time step and regularisation as `CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3`),
/// with the per-face gradient and divergence coefficients precomputed and the two sparse
/// \f$ LDL^T \f$ factorisations computed once and shared, read-only, by all threads. Its fields
/// agree with those of `Per_thread_cgal_solvers` to rounding (relative difference below 1e-13 in
/// the tests) and a query is about four times faster (0.8 ms instead of 3.3 ms on a 9,770-vertex
/// mesh), with one factorisation in memory whatever the number of threads. `distances_from_many()`
/// solves up to 8 fields per pass over the factors, about twice as fast per field again, with
/// values bit-identical to single queries.
struct Factored_heat_operators
{};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief Implementation tag of `Geodesic_distance_solver`: one
/// `CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3` per thread that runs queries (CGAL's
/// class is not thread-safe), each factored lazily on the thread's first query, on its own copy
/// of the mesh. It costs one factorisation and its memory per thread.
struct Per_thread_cgal_solvers
{};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief A stateful geodesic distance solver: the heat method of `CGAL::Heat_method_3`, factored
/// once per mesh, queried many times, and in parallel.
///
/// The class answers distance queries from one vertex, from a set of vertices, from a surface
/// point given as a `CGAL::Polygon_mesh_processing::Face_location`, and from many vertices at
/// once (`distances_from_many()`, solved in parallel with TBB). Every distance field is returned
/// as a `std::vector<double>` indexed by the vertex index of the input mesh
/// (`CGAL::get_initialized_vertex_index_map(tm)`, i.e. `get(vertex_index, tm)` for a
/// `Surface_mesh`), and can be copied into a vertex property map with `copy_to()`.
///
/// <b>How it is built on `Heat_method_3`.</b> The solver keeps a private `CGAL::Surface_mesh`
/// copy of the input whose vertex of index `i` is the input vertex of index `i` (points read
/// through the vertex point map), and runs the heat method of `Heat_method_3` on it in one of two
/// implementations chosen by a tag. `Per_thread_cgal_solvers` runs
/// `CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Surface_mesh, Mode>` itself; that class
/// is not thread-safe (a query mutates its buffers), so there is one instance per TBB worker
/// thread that runs queries (`tbb::enumerable_thread_specific`), each built lazily, on its own
/// mesh copy, on that thread's first query. `Factored_heat_operators` (the default) uses CGAL's
/// intrinsic Delaunay triangulation and CGAL's discretisation but precomputes the per-face
/// operators and shares one pair of factorisations between all threads. Either way the
/// factorisation of \f$ M + tL \f$ and of the cotangent Laplacian happens in the constructor
/// (and, for `Per_thread_cgal_solvers`, once more per additional thread), and every query
/// returns bit-identical results whichever thread answers it.
///
/// <b>Memory.</b> The mesh copy plus, per factorisation, CGAL's intrinsic Delaunay copy (in
/// `Intrinsic_Delaunay` mode, during construction only for `Factored_heat_operators`), the
/// matrices and two sparse \f$ LDL^T \f$ factors: roughly 2 KB per vertex, i.e. about 20 MB for a
/// 10,000-vertex mesh (measured figures in `benchmark/README.md`). `Per_thread_cgal_solvers`
/// multiplies the factorisation part by the number of threads that have run a query
/// (`number_of_factorisations()`), at most the TBB concurrency.
///
/// <b>Precision.</b> The heat method is an approximation (about 1-3% mean relative error on
/// well-shaped meshes of 10,000 vertices, larger close to the source); see the test suite.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` whose faces are
///         triangles, e.g. `CGAL::Surface_mesh` or `CGAL::Polyhedron_3`
/// \tparam Mode `CGAL::Heat_method_3::Intrinsic_Delaunay` (default: the heat method runs on an
///         intrinsic Delaunay triangulation of the mesh, robust to poorly shaped triangles) or
///         `CGAL::Heat_method_3::Direct` (runs on the mesh as it is; it must have no degenerate
///         faces)
/// \tparam VertexPointMap a model of `ReadablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and a point of a
///         CGAL kernel as value type. Default: `boost::property_map<TriangleMesh,
///         CGAL::vertex_point_t>::%const_type`
/// \tparam Implementation `Factored_heat_operators` (default) or `Per_thread_cgal_solvers`
template <class TriangleMesh, class Mode = CGAL::Heat_method_3::Intrinsic_Delaunay,
          class VertexPointMap = CGAL::Default, class Implementation = Factored_heat_operators>
class Geodesic_distance_solver
{
  static_assert(std::is_same<Mode, CGAL::Heat_method_3::Intrinsic_Delaunay>::value ||
                  std::is_same<Mode, CGAL::Heat_method_3::Direct>::value,
                "Mode must be CGAL::Heat_method_3::Intrinsic_Delaunay or CGAL::Heat_method_3::Direct");
  static_assert(std::is_same<Implementation, Factored_heat_operators>::value ||
                  std::is_same<Implementation, Per_thread_cgal_solvers>::value,
                "Implementation must be Factored_heat_operators or Per_thread_cgal_solvers");

public:
  /// \name Types
  /// @{

  /// The triangle mesh type.
  typedef TriangleMesh Triangle_mesh;
  /// The algorithm variant tag.
  typedef Mode Heat_mode;
  /// The vertex point map type.
  typedef typename CGAL::Default::Get<
    VertexPointMap, typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::type
    Vertex_point_map;
  /// The point type.
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point_3;
  /// The kernel of the points.
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel Geom_traits;
  /// The number type of the kernel.
  typedef typename Geom_traits::FT FT;
  /// Vertex descriptor of `TriangleMesh`.
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// Face descriptor of `TriangleMesh`.
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  /// The vertex index map: `CGAL::get_initialized_vertex_index_map(tm)`.
  typedef typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type Vertex_index_map;
  /// A surface point: a face and barycentric coordinates with respect to
  /// `source(halfedge(f))`, `target(halfedge(f))`, `target(next(halfedge(f)))`.
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT> Face_location;
  /// A distance field: one value per vertex, indexed by vertex index.
  typedef std::vector<double> Distance_field;

  /// @}

private:
  typedef CGAL::Surface_mesh<Point_3> Internal_mesh;
  typedef typename Internal_mesh::Vertex_index Internal_vertex;
  typedef typename std::conditional<std::is_same<Implementation, Factored_heat_operators>::value,
                                    internal::Geodesics_factored_engine<Point_3, Mode>,
                                    internal::Geodesics_cgal_class_engine<Point_3, Mode>>::type Engine;

public:
  /// \name Creation
  /// @{

  /// \brief builds the solver on `tm` and factors the heat-method matrices once.
  ///
  /// \param tm the mesh; it must outlive the solver and must not be modified while the solver
  ///        is in use
  /// \param vpm the vertex point map
  ///
  /// \pre `tm` is a non-empty triangle mesh, an oriented 2-manifold (with or without boundary);
  ///      distances between different connected components are meaningless
  /// \pre the vertex indices of `CGAL::get_initialized_vertex_index_map(tm)` are `0..n-1`
  ///      (a `Surface_mesh` with removed elements must be garbage-collected first)
  /// \pre in `Direct` mode, `tm` has no degenerate face
  /// \throws std::invalid_argument when a precondition that can be checked cheaply fails
  Geodesic_distance_solver(const TriangleMesh& tm, Vertex_point_map vpm)
    : m_tm(tm), m_vpm(vpm), m_vim(CGAL::get_initialized_vertex_index_map(tm))
  {
    initialize();
  }

  /// \brief builds the solver on `tm` with the vertex point map `get(CGAL::vertex_point, tm)`.
  /// \param tm the triangle mesh, which must outlive the solver
  explicit Geodesic_distance_solver(const TriangleMesh& tm)
    : m_tm(tm), m_vpm(get(CGAL::vertex_point, tm)), m_vim(CGAL::get_initialized_vertex_index_map(tm))
  {
    initialize();
  }

  /// not copyable: the solver owns its factorisations
  Geodesic_distance_solver(const Geodesic_distance_solver&) = delete;
  /// not copyable: the solver owns its factorisations
  Geodesic_distance_solver& operator=(const Geodesic_distance_solver&) = delete;

  /// @}

private:
  template <class>
  friend class Conformal_surface;
  template <class>
  friend struct internal::Analysis_io;

  // the solver of `tm` from the saved state of its factored engine, which must fit `tm`
  // (`internal::Factored_heat_state::fits()`): the same fields, without the intrinsic Delaunay
  // flips and the factorisations
  Geodesic_distance_solver(const TriangleMesh& tm, internal::Factored_heat_state&& state)
    : m_tm(tm), m_vpm(get(CGAL::vertex_point, tm)), m_vim(CGAL::get_initialized_vertex_index_map(tm))
  {
    static_assert(std::is_same<Implementation, Factored_heat_operators>::value,
                  "only the factored engine has a saved state");
    initialize(&state);
  }

  // what the factored engine is built from
  internal::Factored_heat_state heat_state() const { return m_engine->state(); }

  void initialize(internal::Factored_heat_state* state = nullptr)
  {
    const TriangleMesh& tm = m_tm;
    if (num_vertices(tm) == 0 || num_faces(tm) == 0)
      throw std::invalid_argument("Geodesic_distance_solver: the mesh is empty");
    m_by_index = internal::geodesics_indexed_vertices(tm, m_vim);
    m_mesh = internal::geodesics_surface_mesh_copy<Point_3>(tm, m_vpm, m_vim, m_by_index);
    compute_vertex_areas();
    if constexpr (std::is_same<Implementation, Factored_heat_operators>::value)
      if (state) {
        m_engine.reset(new Engine(m_by_index.size(), std::move(*state)));
        return;
      }
    m_engine.reset(new Engine(m_mesh));
  }

public:

  /// \name Access
  /// @{

  /// returns the mesh the solver was built on.
  /// \returns the mesh the solver was built on
  const TriangleMesh& triangle_mesh() const { return m_tm; }
  /// returns the vertex point map.
  /// \returns the vertex point map
  const Vertex_point_map& vertex_point_map() const { return m_vpm; }
  /// returns the vertex index map the distance fields are indexed by.
  /// \returns the vertex index map the distance fields are indexed by
  const Vertex_index_map& vertex_index_map() const { return m_vim; }
  /// returns the number of vertices, the size of every distance field.
  /// \returns the number of vertices, the size of every distance field
  std::size_t number_of_vertices() const { return m_by_index.size(); }
  /// returns the index of `v` in the distance fields.
  /// \param v a vertex of the mesh
  /// \returns its index
  std::size_t index(vertex_descriptor v) const { return static_cast<std::size_t>(get(m_vim, v)); }
  /// returns the vertex of index `i`.
  /// \param i a vertex index
  /// \returns the vertex
  vertex_descriptor vertex(std::size_t i) const { return m_by_index[i]; }
  /// returns the point of the vertex of index `i`.
  /// \param i a vertex index
  /// \returns the point
  const Point_3& point(std::size_t i) const
  {
    return m_mesh.point(Internal_vertex(static_cast<typename Internal_mesh::size_type>(i)));
  }
  /// returns the barycentric vertex areas (a third of the area of each incident face), indexed
  /// by vertex index; they sum to `total_area()`.
  /// \returns one area per vertex index
  const std::vector<double>& vertex_areas() const { return m_vertex_areas; }
  /// returns the total surface area.
  /// \returns the total surface area
  double total_area() const { return m_total_area; }
  /// returns the number of factorisations made so far: 1 for `Factored_heat_operators`, one per
  /// thread that has run a query for `Per_thread_cgal_solvers`.
  /// \returns the number of factorisations
  std::size_t number_of_factorisations() const { return m_engine->number_of_factorisations(); }

  /// @}

  /// \name Queries
  /// All queries are `const` and may be called from several threads at once.
  /// @{

  /// \brief fills `out` with the estimated geodesic distance from `source` to every vertex.
  /// \param source the source vertex
  /// \param out receives one distance per vertex index
  void distances_from(vertex_descriptor source, Distance_field& out) const
  {
    const std::size_t s = checked_index(source);
    solve_one(s, out);
  }

  /// \brief returns the estimated geodesic distance field from `source`.
  /// \param source the source vertex
  /// \returns one distance per vertex index
  Distance_field distances_from(vertex_descriptor source) const
  {
    Distance_field out;
    distances_from(source, out);
    return out;
  }

  /// \brief returns the estimated geodesic distance field from the vertex of index `source`.
  /// \param source the index of the source vertex
  /// \returns one distance per vertex index
  Distance_field distances_from_index(std::size_t source) const
  {
    if (source >= number_of_vertices())
      throw std::out_of_range("Geodesic_distance_solver: source index out of range");
    Distance_field out;
    solve_one(source, out);
    return out;
  }

  /// \brief returns the estimated geodesic distance from the set `sources` to every vertex.
  ///
  /// This is CGAL's multiple-source heat method: one heat solve with a unit of heat at every
  /// source, one Poisson solve, and for every vertex the smallest difference of the potential
  /// to the potential at a source. It costs one query whatever the number of sources; it is
  /// approximately, not exactly, the minimum of the single-source fields.
  ///
  /// \tparam VertexRange a range of `vertex_descriptor`
  /// \pre `sources` is not empty
  /// \param sources the source vertices
  /// \returns one distance per vertex index: the distance to the nearest source
  template <class VertexRange>
  Distance_field distances_from_vertices(const VertexRange& sources) const
  {
    std::vector<std::size_t> ids;
    for (vertex_descriptor v : sources)
      ids.push_back(checked_index(v));
    if (ids.empty())
      throw std::invalid_argument("Geodesic_distance_solver: empty source set");
    Distance_field out(number_of_vertices());
    m_engine->solve(ids, out.data());
    return out;
  }

  /// \brief returns the estimated geodesic distance field from a surface point.
  ///
  /// Let \f$ c_0, c_1, c_2 \f$ be the corners of the face, \f$ b_k \f$ the barycentric
  /// coordinates, \f$ p = \sum_k b_k c_k \f$, \f$ e_k = |p - c_k| \f$ (exact: the segment lies
  /// in the face) and \f$ d_k \f$ the heat field from \f$ c_k \f$ (three solves, in parallel).
  /// By the triangle inequality the true distance lies between
  /// \f$ \ell(x) = \max_k (d_k(x) - e_k) \f$ and \f$ u(x) = \min_k (d_k(x) + e_k) \f$; far from
  /// the face the distance is to first order linear in the source position,
  /// \f$ \sum_k b_k d_k(x) \f$. The returned value is that interpolation clamped to the bounds,
  /// \f$ \min(u, \max(\ell, \sum_k b_k d_k)) \f$. With exact corner fields it is exact at the
  /// corners and more accurate than the bound \f$ u \f$ alone (tested); with heat fields the heat
  /// error (about 1%) dominates either. A location whose barycentric coordinate is 1 at a corner
  /// returns that corner's field exactly. Cost: three queries, solved in parallel.
  /// \param location a face and barycentric coordinates on the mesh
  /// \returns one distance per vertex index
  Distance_field distances_from_location(const Face_location& location) const
  {
    const auto h = halfedge(location.first, m_tm);
    const std::array<std::size_t, 3> c = {checked_index(source(h, m_tm)),
                                          checked_index(target(h, m_tm)),
                                          checked_index(target(next(h, m_tm), m_tm))};
    std::array<double, 3> b;
    for (int k = 0; k < 3; ++k)
      b[k] = CGAL::to_double(location.second[k]);
    for (int k = 0; k < 3; ++k)
      if (b[k] == 1.0)
        return distances_from_index(c[k]);
    const double sum = b[0] + b[1] + b[2];
    if (!(sum > 0.0) || !std::isfinite(sum))
      throw std::invalid_argument("Geodesic_distance_solver: invalid barycentric coordinates");
    for (double& x : b)
      x /= sum;
    std::array<double, 3> p = {0.0, 0.0, 0.0};
    for (int k = 0; k < 3; ++k) {
      const Point_3& q = point(c[k]);
      p[0] += b[k] * CGAL::to_double(q.x());
      p[1] += b[k] * CGAL::to_double(q.y());
      p[2] += b[k] * CGAL::to_double(q.z());
    }
    std::array<double, 3> e;
    for (int k = 0; k < 3; ++k) {
      const Point_3& q = point(c[k]);
      const double dx = CGAL::to_double(q.x()) - p[0], dy = CGAL::to_double(q.y()) - p[1],
                   dz = CGAL::to_double(q.z()) - p[2];
      e[k] = std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    const std::vector<std::vector<double>> d = distances_from_many_indices({c[0], c[1], c[2]});
    Distance_field out;
    internal::geodesics_combine_corner_fields(b, e, {{&d[0], &d[1], &d[2]}}, out);
    return out;
  }

  /// \brief returns the distance fields from every vertex of `sources`, one row per source,
  /// solved in parallel with `tbb::parallel_for`.
  ///
  /// With `Factored_heat_operators` the sources are solved in blocks of up to 8, each block
  /// reading the factorisations once for all its fields (about half the time per field of single
  /// solves on a 12,500-vertex mesh); the blocks are solved in parallel. Every field gets exactly the values
  /// of a single-source query whatever its block, and no value depends on the order of
  /// scheduling: the result is bit-identical for any number of threads (limit it with
  /// `tbb::global_control` or `tbb::task_arena`) and row `k` equals `distances_from(sources[k])`.
  ///
  /// \tparam VertexRange a range of `vertex_descriptor`
  /// \param sources the source vertices
  /// \returns one distance field per source, in the order of `sources`
  template <class VertexRange>
  std::vector<Distance_field> distances_from_many(const VertexRange& sources) const
  {
    std::vector<std::size_t> ids;
    for (vertex_descriptor v : sources)
      ids.push_back(checked_index(v));
    return distances_from_many_indices(ids);
  }

  /// \brief same as `distances_from_many()` with sources given by vertex index.
  /// \param sources the indices of the source vertices
  /// \returns one distance field per source, in the order of `sources`
  std::vector<Distance_field> distances_from_many_indices(const std::vector<std::size_t>& sources) const
  {
    for (std::size_t s : sources)
      if (s >= number_of_vertices())
        throw std::out_of_range("Geodesic_distance_solver: source index out of range");
    const std::size_t m = sources.size();
    std::vector<Distance_field> result(m);
    if (m == 0)
      return result;
    // Blocks as large as possible while every thread gets one, and evenly filled: the grouping
    // changes the speed only, never a value.
    const std::size_t threads =
      static_cast<std::size_t>((std::max)(1, tbb::this_task_arena::max_concurrency()));
    const std::size_t rounds = (m + threads * Engine::block_size - 1) / (threads * Engine::block_size);
    const std::size_t block = (m + threads * rounds - 1) / (threads * rounds);
    const std::size_t blocks = (m + block - 1) / block;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t b = r.begin(); b != r.end(); ++b) {
                          const std::size_t first = b * block, count = (std::min)(block, m - first);
                          double* out[Engine::block_size];
                          for (std::size_t k = 0; k < count; ++k) {
                            result[first + k].resize(number_of_vertices());
                            out[k] = result[first + k].data();
                          }
                          m_engine->solve_singles(&sources[first], count, out);
                        }
                      });
    return result;
  }

  /// \brief copies a distance field into a vertex property map.
  /// \tparam VertexDistanceMap a model of `WritablePropertyMap` with `vertex_descriptor` as key
  ///         type and `double` as value type
  /// \param field a distance field, one value per vertex index
  /// \param vdm receives the value of each vertex
  template <class VertexDistanceMap>
  void copy_to(const Distance_field& field, VertexDistanceMap vdm) const
  {
    if (field.size() != number_of_vertices())
      throw std::invalid_argument("Geodesic_distance_solver: field of the wrong size");
    for (std::size_t i = 0; i < field.size(); ++i)
      put(vdm, m_by_index[i], field[i]);
  }

  /// @}

private:
  std::size_t checked_index(vertex_descriptor v) const
  {
    const std::size_t i = index(v);
    if (i >= number_of_vertices() || !(m_by_index[i] == v))
      throw std::invalid_argument("Geodesic_distance_solver: not a vertex of the mesh");
    return i;
  }

  void compute_vertex_areas()
  {
    m_vertex_areas.assign(number_of_vertices(), 0.0);
    m_total_area = 0.0;
    for (typename Internal_mesh::Face_index f : m_mesh.faces()) {
      const auto h = m_mesh.halfedge(f);
      const Internal_vertex a = m_mesh.source(h), b = m_mesh.target(h),
                            c = m_mesh.target(m_mesh.next(h));
      const double area = std::sqrt(CGAL::to_double(
        CGAL::squared_area(m_mesh.point(a), m_mesh.point(b), m_mesh.point(c))));
      m_vertex_areas[a.idx()] += area / 3.0;
      m_vertex_areas[b.idx()] += area / 3.0;
      m_vertex_areas[c.idx()] += area / 3.0;
      m_total_area += area;
    }
    if (!(m_total_area > 0.0) || !std::isfinite(m_total_area))
      throw std::invalid_argument("Geodesic_distance_solver: the mesh has no area");
  }

  // The block code with one column, so that a single field equals its row of any block.
  void solve_one(std::size_t s, Distance_field& out) const
  {
    out.resize(number_of_vertices());
    double* o = out.data();
    m_engine->solve_singles(&s, 1, &o);
  }

  const TriangleMesh& m_tm;
  Vertex_point_map m_vpm;
  Vertex_index_map m_vim;
  std::vector<vertex_descriptor> m_by_index;
  Internal_mesh m_mesh;
  std::vector<double> m_vertex_areas;
  double m_total_area = 0.0;
  std::unique_ptr<Engine> m_engine;
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_GEODESIC_DISTANCE_SOLVER_H
