// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_WORK_MESH_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_WORK_MESH_H

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Mesh_classification.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/inner_vertex_interpolation.h>
#include <CGAL/Symmetry_axis_correspondence/internal/nearest_vertex.h>
#include <CGAL/Symmetry_axis_correspondence/internal/remesh_to_vertex_count.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>
#include <CGAL/wrap_genus_zero.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

/// \file Work_mesh.h
/// The mesh every stage works on (`Work_mesh`), its settings (`Work_mesh_settings`) and when it
/// is a genus-zero wrap of the input (`Wrap_mode`).

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// When `Work_mesh` works on a genus-zero wrap of its input rather than on the input itself.
enum class Wrap_mode {
  never,     ///< never: inputs that are not usable as they are raise `Input_error`
  automatic, ///< when the input is not usable as it is (not a closed connected manifold of genus
             ///< zero, after filling small holes; of any genus with `allow_higher_genus`)
  always     ///< always, even for closed genus-zero manifolds
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// A short name of `m` ("never", "auto", "always").
/// \param m the wrap mode
/// \returns the name, a string literal
inline const char* to_string(Wrap_mode m)
{
  switch (m) {
  case Wrap_mode::never: return "never";
  case Wrap_mode::automatic: return "auto";
  case Wrap_mode::always: return "always";
  }
  return "unknown";
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The settings of `Work_mesh`, each member initialized to its default: those of the
/// genus-zero wrap (the base `Wrap_settings`, whose `number_of_work_vertices` is the vertex
/// count of the work mesh, wrapped or not) and the following.
///
/// `from_named_parameters()` reads them from the named parameters of the `Work_mesh`
/// constructor.
struct Work_mesh_settings : Wrap_settings
{
  /// inputs within this relative difference of `number_of_work_vertices` are used untouched
  /// (named parameter `work_mesh_tolerance`)
  double work_mesh_tolerance = 0.3;
  /// iterations of each isotropic remeshing pass of the work mesh (named parameter
  /// `number_of_remeshing_iterations`)
  unsigned int number_of_remeshing_iterations = 3;
  /// whether a connected manifold genus-zero input with holes has them filled (named parameter
  /// `fill_holes`)
  bool fill_holes = true;
  /// whether a closed connected manifold of genus above zero is accepted as it is (named
  /// parameter `allow_higher_genus`)
  bool allow_higher_genus = false;
  /// when the work mesh is the genus-zero wrap of the input (named parameter `wrap_mode`)
  Wrap_mode wrap_mode = Wrap_mode::automatic;
  /// the work budget of each isotropic remeshing pass of the work mesh: a pass is stopped when
  /// its mesh grows past this many times the larger of the vertex counts of the surface remeshed
  /// and of `number_of_work_vertices` (a spiky surface can otherwise grow quadratically), and
  /// counts as too fine; when every pass is stopped, the work mesh is the surface unremeshed
  /// (named parameter `maximum_remeshing_growth`)
  double maximum_remeshing_growth = internal::default_maximum_remeshing_growth;

  /// reads the named parameters of `Work_mesh` (those of `Wrap_settings::from_named_parameters()`
  /// too), each default being the member's initial value.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
  /// \param np the named parameters
  /// \returns the settings
  template <class NamedParameters>
  static Work_mesh_settings from_named_parameters(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Work_mesh_settings s;
    static_cast<Wrap_settings&>(s) = Wrap_settings::from_named_parameters(np);
    s.work_mesh_tolerance =
      choose_parameter(get_parameter(np, internal_np::work_mesh_tolerance), s.work_mesh_tolerance);
    s.number_of_remeshing_iterations = choose_parameter(
      get_parameter(np, internal_np::number_of_remeshing_iterations), s.number_of_remeshing_iterations);
    s.fill_holes = choose_parameter(get_parameter(np, internal_np::fill_holes), s.fill_holes);
    s.allow_higher_genus =
      choose_parameter(get_parameter(np, internal_np::allow_higher_genus), s.allow_higher_genus);
    s.wrap_mode = choose_parameter(get_parameter(np, internal_np::wrap_mode), s.wrap_mode);
    s.maximum_remeshing_growth =
      choose_parameter(get_parameter(np, internal_np::maximum_remeshing_growth), s.maximum_remeshing_growth);
    return s;
  }
};

namespace internal {
template <class TriangleMesh>
struct Analysis_io;
struct Loading_tag {};
} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The mesh every stage of the pipeline works on, with the correspondence between its
/// points and the user's input mesh in both directions.
///
/// For a closed, connected, manifold, genus-zero input, the work mesh is a copy isotropically
/// remeshed (`CGAL::Polygon_mesh_processing::isotropic_remeshing()`) to about
/// `number_of_work_vertices` vertices, or the untouched copy when the input already has within
/// `work_mesh_tolerance` of that many vertices. An input of more than 50000 vertices and more
/// than 5 times `number_of_work_vertices` is first coarsened by edge collapses (shortest first,
/// keeping its topology) to 3 times `number_of_work_vertices`, so that making the work mesh
/// takes time and memory linear in the input. Each input vertex is located on the work mesh
/// (face and barycentric coordinates: exact for an untouched copy, the closest point otherwise)
/// and each work vertex on the input, so maps found on the work mesh can be reported on the
/// user's own vertices. A connected manifold genus-zero input with holes (as many scans, e.g.
/// the TOSCA meshes, are) has its holes filled first, keeping its vertices, provided the filling
/// adds less than 10% to its area. Other inputs (polygon soups of several components, open or
/// non-manifold surfaces, higher genus unless `allow_higher_genus`) are replaced by their
/// genus-zero wrap (`wrap_genus_zero()`, remeshed to about `number_of_work_vertices`) under the
/// default `wrap_mode` `Wrap_mode::automatic`; each input vertex is then located at its
/// closest point on the wrap and each wrap vertex at its closest point on the input, so that
/// maps and axes found on the wrap are reported on the input's own vertices. With
/// `Wrap_mode::never` such inputs are refused with an `Input_error` of kind
/// `Input_problem::unsupported_surface`; `Wrap_mode::always` wraps every input.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `MutableFaceGraph` with an internal
///   vertex point property map; the work mesh has the same type.
template <class TriangleMesh>
class Work_mesh
{
public:
  /// vertex descriptor of the meshes
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// face descriptor of the meshes
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// a point on a mesh: a face and barycentric coordinates in it
  using Face_location = CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, double>;
  /// the point type
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;

  /// \brief builds the work mesh of `input`.
  /// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters".
  /// \param input the input mesh (a reference is kept: it must outlive this object)
  /// \param np optional named parameters among the following (read into a
  ///   `Work_mesh_settings`):
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{number_of_work_vertices}
  ///     \cgalParamDescription{the number of vertices to remesh to}
  ///     \cgalParamType{`std::size_t`}
  ///     \cgalParamDefault{10000}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{work_mesh_tolerance}
  ///     \cgalParamDescription{inputs within this relative difference of the target vertex
  ///       count are used untouched}
  ///     \cgalParamType{`double`}
  ///     \cgalParamDefault{0.3}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{fill_holes}
  ///     \cgalParamDescription{whether a connected manifold genus-zero input with boundary
  ///       loops (a scan with holes) has its holes triangulated and refined
  ///       (`CGAL::Polygon_mesh_processing::triangulate_and_refine_hole()`) to become closed}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`true`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{allow_higher_genus}
  ///     \cgalParamDescription{whether a closed connected manifold of genus above zero is
  ///       accepted as it is (enough for extrinsic symmetry; the conformal stages need genus zero)}
  ///     \cgalParamType{`bool`}
  ///     \cgalParamDefault{`false`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{number_of_remeshing_iterations}
  ///     \cgalParamDescription{iterations of each isotropic remeshing pass}
  ///     \cgalParamType{`unsigned int`}
  ///     \cgalParamDefault{3}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{maximum_remeshing_growth}
  ///     \cgalParamDescription{the work budget of each remeshing pass: a pass is stopped when its
  ///       mesh grows past this many times the larger of the vertex counts of the surface remeshed
  ///       and of the target; when every pass is stopped, the work mesh is the surface unremeshed}
  ///     \cgalParamType{`double`}
  ///     \cgalParamDefault{10}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{wrap_mode}
  ///     \cgalParamDescription{when the work mesh is the genus-zero wrap of the input}
  ///     \cgalParamType{`Wrap_mode`}
  ///     \cgalParamDefault{`Wrap_mode::automatic`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{wrap_method, wrap_resolution}
  ///     \cgalParamDescription{passed to `wrap_genus_zero()`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  /// \throws Input_error when `input` is not usable as it is and `wrap_mode` is
  ///   `Wrap_mode::never`, or when no valid wrap is found.
  template <class CGAL_NP_TEMPLATE_PARAMETERS>
  explicit Work_mesh(const TriangleMesh& input,
                     const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
    : Work_mesh(input, Work_mesh_settings::from_named_parameters(np))
  {}

  /// \brief builds the work mesh of `input` with the settings `settings`; see the constructor
  /// with named parameters.
  /// \param input the input mesh (a reference is kept: it must outlive this object)
  /// \param settings the settings
  /// \throws Input_error when `input` is not usable as it is and `settings.wrap_mode` is
  ///   `Wrap_mode::never`, or when no valid wrap is found.
  Work_mesh(const TriangleMesh& input, const Work_mesh_settings& settings)
    : m_input(input), m_settings(settings)
  {
    CGAL::Real_timer timer;
    timer.start();
    const Mesh_classification c = classify_mesh(input);
    m_genus = c.genus;
    const bool usable = usable_as_it_is(c);
    if (m_settings.wrap_mode == Wrap_mode::always ||
        (m_settings.wrap_mode == Wrap_mode::automatic && !usable)) {
      build_wrap();
      return;
    }
    if (!usable)
      throw Input_error("", Input_problem::unsupported_surface,
                        "the surface is not a connected manifold of genus zero (" +
                          std::to_string(c.number_of_components) + " components, " +
                          std::to_string(c.number_of_boundary_edges) + " boundary edges, " +
                          std::to_string(c.number_of_non_manifold_edges) +
                          " non-manifold edges, genus " + std::to_string(c.genus) +
                          "): it needs the genus-zero shrink-wrap");
    m_area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(input));
    // the tree on the input (serial, a few seconds on millions of faces) is built on another
    // thread while the work mesh is made (serial too)
    tbb::task_group input_tree_task;
    input_tree_task.run([this] { input_tree(); });

    // The closed surface: the input, with its holes (if any) triangulated and refined. The
    // input's vertices stay where they are, so their locations remain exact.
    Closed_surface closed;
    copy_input(closed);
    if (!c.is_closed() && !fill_holes(closed.mesh, timer)) {
      input_tree_task.wait();
      build_wrap();
      return;
    }
    const std::size_t closed_size = num_vertices(closed.mesh);
    const double ratio = double(closed_size) / double(m_settings.number_of_work_vertices);
    const bool remesh = std::abs(ratio - 1.0) > m_settings.work_mesh_tolerance &&
                        m_settings.number_of_work_vertices >= 4;
    std::vector<std::pair<vertex_descriptor, vertex_descriptor>> closed_to_work;
    if (remesh) {
      // a triangle folded onto itself (coincident vertices) breaks the isotropic remeshing:
      // such a surface is wrapped, or refused
      const std::optional<Point> fold = internal::folded_edge_point(closed.mesh);
      if (fold) {
        input_tree_task.wait();
        if (m_settings.wrap_mode == Wrap_mode::never) {
          std::ostringstream at;
          at << fold->x() << " " << fold->y() << " " << fold->z();
          throw Input_error("", Input_problem::unsupported_surface,
                            "two faces are folded flat onto each other at the edge through (" + at.str() +
                              "): the surface cannot be remeshed; it needs the genus-zero shrink-wrap");
        }
        build_wrap();
        return;
      }
    }
    if (remesh && closed_size > coarsening_threshold()) {
      m_timings.emplace_back("copy", timer.time());
      timer.reset();
      coarsen_and_remesh(closed, timer);
    } else {
      copy_untouched(closed.mesh, closed_to_work);
      m_timings.emplace_back("copy", timer.time());
      timer.reset();
      if (remesh) {
        remesh_to_target(closed.mesh, closed_to_work);
        m_timings.emplace_back("remesh", timer.time());
        timer.reset();
      }
    }
    input_tree_task.wait();
    locate_both_ways(closed, closed_to_work);
    m_timings.emplace_back("locate", timer.time());
  }

  /// the work mesh.
  /// \returns the work mesh
  const TriangleMesh& mesh() const { return m_work; }
  /// the input mesh it was built from (a reference: it must outlive this object).
  /// \returns the input mesh it was built from (a reference: it must outlive this object)
  const TriangleMesh& input_mesh() const { return m_input; }
  /// true when the work mesh was remeshed (or is a wrap), false when it is an untouched copy
  /// of the input.
  /// \returns `true` if the work mesh is not the input itself
  bool is_remeshed() const { return m_remeshed; }
  /// true when the work mesh is the genus-zero wrap of the input (`wrap_genus_zero()`).
  /// \returns `true` when the work mesh is the genus-zero wrap of the input (`wrap_genus_zero()`)
  bool is_wrapped() const { return m_wrapped; }
  /// what `wrap_genus_zero()` reported (meaningful when `is_wrapped()`).
  /// \returns what `wrap_genus_zero()` reported (meaningful when `is_wrapped()`)
  const Wrap_report& wrap_report() const { return m_wrap_report; }
  /// the requested number of vertices.
  /// \returns the requested number of vertices
  std::size_t target_number_of_vertices() const { return m_settings.number_of_work_vertices; }
  /// the settings it was built with.
  /// \returns the settings it was built with
  const Work_mesh_settings& settings() const { return m_settings; }
  /// the edge length of the last remeshing pass (0 when not remeshed).
  /// \returns the edge length of the last remeshing pass (0 when not remeshed)
  double target_edge_length() const { return m_edge_length; }
  /// the largest distance from an input vertex to the work mesh (0 when not remeshed): the
  /// remeshing tolerance of the locations.
  /// \returns the largest distance, in the input's units
  double deviation() const { return m_deviation; }
  /// the genus of the work mesh (0 unless `allow_higher_genus` was set).
  /// \returns the genus of the work mesh (0 unless `allow_higher_genus` was set)
  int genus() const { return m_genus; }
  /// the number of holes of the input that were filled (0 for a closed input).
  /// \returns the number of holes of the input that were filled (0 for a closed input)
  std::size_t number_of_holes_filled() const { return m_holes_filled; }
  /// the area of the faces that fill the holes, in the input's units.
  /// \returns the area of the faces that fill the holes, in the input's units
  double filled_area() const { return m_filled_area; }
  /// total area of the input.
  /// \returns total area of the input
  double input_area() const { return m_area; }

  /// location on the work mesh of the input vertex of index `i` (in `vertices(input)` order).
  /// \param i an input vertex index
  /// \returns a face of the work mesh and barycentric coordinates in it
  const Face_location& input_vertex_location(std::size_t i) const { return m_input_on_work[i]; }
  /// location on the input mesh of the work vertex of index `i` (in `vertices(mesh())` order).
  /// \param i a work vertex index
  /// \returns a face of the input mesh and barycentric coordinates in it
  const Face_location& work_vertex_location(std::size_t i) const { return m_work_on_input[i]; }

  /// \brief the input vertex of the work vertex of index `w`: the corner of largest barycentric
  /// weight of its location on the input (`work_vertex_location()`).
  ///
  /// The one rule by which every result found on the work mesh (axis points, features,
  /// triplets, vertex pairs) is reported on the input's vertices.
  /// \param w a work vertex index (in `vertices(mesh())` order)
  /// \returns an input vertex index (in `vertices(input_mesh())` order)
  std::size_t input_vertex(std::size_t w) const
  {
    return std::size_t(get(CGAL::get_initialized_vertex_index_map(m_input),
                           internal::nearest_corner(m_work_on_input[w], m_input)));
  }
  /// \brief the work vertex of the input vertex of index `i`: the corner of largest barycentric
  /// weight of its location on the work mesh (`input_vertex_location()`).
  /// \param i an input vertex index (in `vertices(input_mesh())` order)
  /// \returns a work vertex index (in `vertices(mesh())` order)
  std::size_t work_vertex(std::size_t i) const
  {
    return std::size_t(get(CGAL::get_initialized_vertex_index_map(m_work),
                           internal::nearest_corner(m_input_on_work[i], m_work)));
  }
  /// \brief the location on the input mesh of the input point closest to `p` (through
  /// `input_tree()`): how points found on or near the work mesh (the images of a map) reach
  /// the input.
  /// \param p a point
  /// \returns a face of the input mesh and barycentric coordinates in it
  Face_location locate_on_input(const Point& p) const
  {
    return CGAL::Polygon_mesh_processing::locate_with_AABB_tree(p, input_tree(), m_input);
  }

  /// the point of the work mesh at `loc`.
  /// \param loc a face of the work mesh and barycentric coordinates in it
  /// \returns the point
  Point point_on_work_mesh(const Face_location& loc) const
  {
    return CGAL::Polygon_mesh_processing::construct_point(loc, m_work);
  }
  /// the point of the input mesh at `loc`.
  /// \param loc a face of the input mesh and barycentric coordinates in it
  /// \returns the point
  Point point_on_input_mesh(const Face_location& loc) const
  {
    return CGAL::Polygon_mesh_processing::construct_point(loc, m_input);
  }

  /// \brief carries values given at the work vertices (e.g. the images of a map, as points) to
  /// the input vertices.
  ///
  /// An input vertex takes the barycentric interpolation of the values at its location on the
  /// work mesh. On a wrap, the closest point of an input vertex that lies far inside it (an
  /// inner face of a soup, farther than `ambiguity_distance` from the wrap) is ambiguous: such
  /// vertices take instead the radial-basis-function interpolation (kernel r, with a linear
  /// polynomial) of the values of their 12 nearest unambiguous input vertices, so that the
  /// values vary smoothly through the inside rather than jumping between opposite sides.
  /// \param values one value per work vertex, in `vertices(mesh())` order.
  /// \param ambiguity_distance the distance beyond which a location is ambiguous; negative
  ///   (the default) for twice the mean edge length of the wrap.
  /// \returns one value per input vertex, in `vertices(input)` order.
  template <std::size_t D>
  std::vector<std::array<double, D>> carry_to_input(const std::vector<std::array<double, D>>& values,
                                                    double ambiguity_distance = -1) const
  {
    if (values.size() != num_vertices(m_work))
      throw std::invalid_argument("carry_to_input: " + std::to_string(values.size()) +
                                  " values for " + std::to_string(num_vertices(m_work)) +
                                  " work vertices");
    auto vim = CGAL::get_initialized_vertex_index_map(m_work);
    const std::size_t n = m_input_on_work.size();
    std::vector<std::array<double, D>> out(n);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
      const Face_location& loc = m_input_on_work[i];
      auto h = halfedge(loc.first, m_work);
      std::array<double, D> x;
      x.fill(0.0);
      for (int k = 0; k < 3; ++k) {
        const std::size_t w = std::size_t(get(vim, source(h, m_work)));
        for (std::size_t d = 0; d < D; ++d)
          x[d] += loc.second[k] * values[w][d];
        h = next(h, m_work);
      }
      out[i] = x;
    });
    if (!m_wrapped)
      return out;
    const double tau = ambiguity_distance >= 0 ? ambiguity_distance : 2.0 * m_edge_length;
    std::vector<Point> positions(n);
    for (auto v : vertices(m_input)) {
      const std::size_t i = std::size_t(get(CGAL::get_initialized_vertex_index_map(m_input), v));
      positions[i] = get(CGAL::vertex_point, m_input, v);
    }
    internal::interpolate_inner_values(positions, m_input_distance, tau, out);
    return out;
  }

  /// the number of input vertices farther than `distance` from the wrap (ambiguous locations:
  /// inner faces of a soup); 0 when the work mesh is no wrap.
  /// \param distance a distance in the input's units
  /// \returns the number of vertices
  std::size_t number_of_inner_input_vertices(double distance) const
  {
    std::size_t count = 0;
    if (m_wrapped)
      for (double d : m_input_distance)
        count += d > distance ? 1 : 0;
    return count;
  }

  /// seconds of each construction step (fill holes, copy, coarsen, remesh, locate; or wrap,
  /// locate).
  /// \returns seconds of each construction step (fill holes, copy, coarsen, remesh, locate; or
  ///   wrap, locate)
  const std::vector<std::pair<std::string, double>>& timings() const { return m_timings; }

private:
  using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type;
  using GT = typename CGAL::Kernel_traits<Point>::Kernel;
  using Tree = CGAL::AABB_tree<
    CGAL::AABB_traits<GT, CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VPM>>>;

  // The input's faces, copied: the surface that is closed, then remeshed or copied untouched.
  struct Closed_surface
  {
    TriangleMesh mesh;
    std::vector<std::pair<vertex_descriptor, vertex_descriptor>> input_to_closed; // every input vertex, its copy
    std::vector<char> isolated; // by input vertex index: of no face (not in `mesh`)
  };

  // whether the input, classified `c`, can be the work mesh without the wrap (once its holes
  // are filled)
  bool usable_as_it_is(const Mesh_classification& c) const
  {
    const bool fillable = m_settings.fill_holes && c.number_of_faces > 0 && c.is_connected() &&
                          c.is_manifold() && c.genus == 0;
    const bool closed_manifold_of_some_genus = m_settings.allow_higher_genus &&
                                               c.number_of_faces > 0 && c.is_closed() &&
                                               c.is_connected() && c.is_manifold() && c.genus > 0;
    return c.is_closed_genus_zero_manifold() || fillable || closed_manifold_of_some_genus;
  }

  // copies the input into `closed` (a reference: the vertex pairs point into its mesh)
  void copy_input(Closed_surface& closed) const
  {
    CGAL::copy_face_graph(m_input, closed.mesh, CGAL::parameters::vertex_to_vertex_output_iterator(
                                                  std::back_inserter(closed.input_to_closed)));
    // vertices of no face have no place on a surface: drop them from the work mesh (they are
    // located by closest point)
    closed.isolated.assign(num_vertices(m_input), 0);
    auto vim_in = CGAL::get_initialized_vertex_index_map(m_input);
    for (const auto& p : closed.input_to_closed)
      if (halfedge(p.first, m_input) == boost::graph_traits<TriangleMesh>::null_halfedge()) {
        closed.isolated[get(vim_in, p.first)] = 1;
        remove_vertex(p.second, closed.mesh);
      }
  }

  // Triangulates and refines the holes of `closed`, keeping its vertices. False when the work
  // mesh must be the wrap instead (`Wrap_mode::automatic`: the holes would add more than 10% to
  // the area, or filling them does not close the surface); throws in `Wrap_mode::never`.
  bool fill_holes(TriangleMesh& closed, CGAL::Real_timer& timer)
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    const bool automatic = m_settings.wrap_mode == Wrap_mode::automatic;
    std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor> holes;
    PMP::extract_boundary_cycles(closed, std::back_inserter(holes));
    for (auto h : holes) {
      std::vector<face_descriptor> new_faces;
      std::vector<vertex_descriptor> new_vertices;
      PMP::triangulate_and_refine_hole(closed, h, std::back_inserter(new_faces),
                                       std::back_inserter(new_vertices));
      m_filled_area += CGAL::to_double(PMP::area(new_faces, closed));
      ++m_holes_filled;
    }
    // small holes only: a surface that is mostly hole (a disc, an open shell) is not a closed
    // object with gaps, and needs the wrap
    if (m_filled_area > 0.1 * m_area && automatic) {
      m_filled_area = 0;
      m_holes_filled = 0;
      return false;
    }
    if (m_filled_area > 0.1 * m_area)
      throw Input_error("", Input_problem::unsupported_surface,
                        "its " + std::to_string(holes.size()) + " holes would add " +
                          std::to_string(int(100.0 * m_filled_area / m_area)) +
                          "% to its area (more than 10%): it needs the genus-zero shrink-wrap");
    const Mesh_classification cc = classify_mesh(closed);
    if (!cc.is_closed_genus_zero_manifold() && automatic) {
      m_filled_area = 0;
      m_holes_filled = 0;
      return false;
    }
    if (!cc.is_closed_genus_zero_manifold())
      throw Input_error("", Input_problem::unsupported_surface,
                        "filling the " + std::to_string(holes.size()) +
                          " holes did not give a closed genus-zero surface: it needs the "
                          "genus-zero shrink-wrap");
    m_timings.emplace_back("fill holes", timer.time());
    timer.reset();
    return true;
  }

  // the work mesh is an untouched copy of `closed`; `closed_to_work` pairs their vertices
  void copy_untouched(const TriangleMesh& closed,
                      std::vector<std::pair<vertex_descriptor, vertex_descriptor>>& closed_to_work)
  {
    m_work = TriangleMesh();
    closed_to_work.clear();
    CGAL::copy_face_graph(closed, m_work, CGAL::parameters::vertex_to_vertex_output_iterator(
                                            std::back_inserter(closed_to_work)));
  }

  // Surfaces of more vertices than this are coarsened by edge collapses before their remeshing
  // (`coarsen_and_remesh()`): isotropic remeshing takes time and memory in proportion to the
  // surface it starts from. Below it (every benchmark mesh), the surface is remeshed directly.
  std::size_t coarsening_threshold() const
  {
    return (std::max)(std::size_t(50000), 5 * m_settings.number_of_work_vertices);
  }

  // the search of `remesh_to_vertex_count()` for the work mesh: at most 5 passes, the first
  // within 5% ending it, each under the budget `maximum_remeshing_growth`
  internal::Vertex_count_search remeshing_search() const
  {
    internal::Vertex_count_search search;
    search.target = m_settings.number_of_work_vertices;
    search.area = m_area;
    search.number_of_passes = 5;
    search.tolerance = 0.05;
    search.number_of_iterations = m_settings.number_of_remeshing_iterations;
    search.maximum_growth = m_settings.maximum_remeshing_growth;
    return search;
  }

  // whether the remeshed `m_work` kept the topology of the input (remeshing must never change it)
  bool remeshing_kept_topology() const
  {
    if (is_empty(m_work))
      return false;
    const Mesh_classification cw = classify_mesh(m_work);
    return cw.is_closed() && cw.is_manifold() && cw.is_connected() && cw.genus == m_genus;
  }

  // The work mesh is `closed` remeshed to about `number_of_work_vertices` vertices
  // (`remesh_to_vertex_count()`); if every pass was over budget or the topology changed, the
  // untouched copy again.
  void remesh_to_target(const TriangleMesh& closed,
                        std::vector<std::pair<vertex_descriptor, vertex_descriptor>>& closed_to_work)
  {
    m_remeshed = true;
    TriangleMesh source; // a compact copy
    CGAL::copy_face_graph(closed, source);
    m_work = TriangleMesh();
    m_edge_length = internal::remesh_to_vertex_count(source, remeshing_search(), m_work);
    if (m_edge_length <= 0 || !remeshing_kept_topology()) {
      m_remeshed = false;
      m_edge_length = 0;
      copy_untouched(closed, closed_to_work);
    }
  }

  // The work mesh of a large surface: `closed` (freed here) coarsened in place by edge collapses
  // to 3 times `number_of_work_vertices` (`coarsen_by_edge_collapse()`, linear in its size), then
  // remeshed to about `number_of_work_vertices` from that compact small copy; if every pass was
  // over budget or the topology changed, the coarse copy itself. The input vertices are then
  // located by closest point, as on any remeshed work mesh.
  void coarsen_and_remesh(Closed_surface& closed, CGAL::Real_timer& timer)
  {
    m_remeshed = true;
    internal::coarsen_by_edge_collapse(closed.mesh, 3 * m_settings.number_of_work_vertices, m_area);
    TriangleMesh source; // a compact copy
    CGAL::copy_face_graph(closed.mesh, source);
    closed.mesh = TriangleMesh();
    std::vector<std::pair<vertex_descriptor, vertex_descriptor>>().swap(closed.input_to_closed);
    m_timings.emplace_back("coarsen", timer.time());
    timer.reset();
    m_work = TriangleMesh();
    m_edge_length = internal::remesh_to_vertex_count(source, remeshing_search(), m_work);
    if (m_edge_length <= 0 || !remeshing_kept_topology()) {
      m_work = std::move(source);
      m_edge_length = mean_edge_length(m_work);
    }
    m_timings.emplace_back("remesh", timer.time());
    timer.reset();
  }

  // the mean length of the edges of `tm`
  static double mean_edge_length(const TriangleMesh& tm)
  {
    double length = 0;
    std::size_t count = 0;
    for (auto e : edges(tm)) {
      length += std::sqrt(CGAL::to_double(CGAL::squared_distance(
        get(CGAL::vertex_point, tm, source(halfedge(e, tm), tm)),
        get(CGAL::vertex_point, tm, target(halfedge(e, tm), tm)))));
      ++count;
    }
    return count > 0 ? length / double(count) : 0;
  }

  // Locates the input vertices on the work mesh and the work vertices on the input: through
  // the copies for an untouched work mesh, by closest point otherwise (and for the vertices of
  // no face, and the work vertices that fill holes).
  void locate_both_ways(const Closed_surface& closed,
                        const std::vector<std::pair<vertex_descriptor, vertex_descriptor>>& closed_to_work)
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    auto vim_in = CGAL::get_initialized_vertex_index_map(m_input);
    auto vim_w = CGAL::get_initialized_vertex_index_map(m_work);
    Tree tree_w;
    start_locations(tree_w);
    std::vector<char> located(num_vertices(m_work), 0);
    if (m_remeshed) {
      locate_input_by_closest_point(tree_w);
    } else {
      std::unordered_map<vertex_descriptor, vertex_descriptor> work_of_closed(
        closed_to_work.begin(), closed_to_work.end());
      for (const auto& p : closed.input_to_closed) {
        if (closed.isolated[get(vim_in, p.first)]) {
          m_input_on_work[get(vim_in, p.first)] =
            PMP::locate_with_AABB_tree(get(CGAL::vertex_point, m_input, p.first), tree_w, m_work);
          continue;
        }
        const vertex_descriptor w = work_of_closed.at(p.second);
        m_input_on_work[get(vim_in, p.first)] = PMP::locate_vertex<double>(w, m_work);
        m_work_on_input[get(vim_w, w)] = PMP::locate_vertex<double>(p.first, m_input);
        located[get(vim_w, w)] = 1;
      }
    }
    locate_work_by_closest_point(located);
  }

  // builds the input tree and `tree_w` (on the work mesh), and sizes the locations
  void start_locations(Tree& tree_w)
  {
    m_input_on_work.resize(num_vertices(m_input));
    m_work_on_input.resize(num_vertices(m_work));
    input_tree();
    CGAL::Polygon_mesh_processing::build_AABB_tree(m_work, tree_w);
    tree_w.accelerate_distance_queries(); // built now: parallel queries are then read-only
  }

  // every input vertex located at its closest point on the work mesh (tree `tree_w`); the
  // distances of those of a face kept, the largest as the deviation
  void locate_input_by_closest_point(const Tree& tree_w)
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    auto vim_in = CGAL::get_initialized_vertex_index_map(m_input);
    const std::vector<vertex_descriptor> vin(vertices(m_input).begin(), vertices(m_input).end());
    std::vector<double> distance(vin.size(), 0.0);
    tbb::parallel_for(std::size_t(0), vin.size(), [&](std::size_t k) {
      const Point& p = get(CGAL::vertex_point, m_input, vin[k]);
      const auto loc = PMP::locate_with_AABB_tree(p, tree_w, m_work);
      m_input_on_work[get(vim_in, vin[k])] = loc;
      if (halfedge(vin[k], m_input) != boost::graph_traits<TriangleMesh>::null_halfedge())
        distance[k] = std::sqrt(CGAL::to_double(
          CGAL::squared_distance(p, PMP::construct_point(loc, m_work))));
    });
    m_input_distance.assign(vin.size(), 0.0);
    for (std::size_t k = 0; k < vin.size(); ++k)
      m_input_distance[get(vim_in, vin[k])] = distance[k];
    for (double d : distance)
      m_deviation = (std::max)(m_deviation, d);
  }

  // every work vertex not `located` (by index) located at its closest point on the input
  void locate_work_by_closest_point(const std::vector<char>& located)
  {
    auto vim_w = CGAL::get_initialized_vertex_index_map(m_work);
    const Tree& tree_in = input_tree();
    const std::vector<vertex_descriptor> vw(vertices(m_work).begin(), vertices(m_work).end());
    tbb::parallel_for(std::size_t(0), vw.size(), [&](std::size_t k) {
      const vertex_descriptor w = vw[k];
      if (!located[get(vim_w, w)])
        m_work_on_input[get(vim_w, w)] = CGAL::Polygon_mesh_processing::locate_with_AABB_tree(
          get(CGAL::vertex_point, m_work, w), tree_in, m_input);
    });
  }

  // The work mesh is the genus-zero wrap of the input (`wrap_genus_zero()`); its vertices and
  // the input's are located at their closest points on the other surface.
  void build_wrap()
  {
    CGAL::Real_timer timer;
    timer.start();
    m_wrapped = true;
    m_remeshed = true;
    m_genus = 0;
    m_area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(m_input));
    m_work = TriangleMesh();
    const Wrap_settings& wrap_settings = m_settings;
    m_wrap_report = wrap_genus_zero(m_input, m_work, wrap_settings);
    m_timings.emplace_back("wrap", timer.time());
    timer.reset();
    m_edge_length = mean_edge_length(m_work);
    Tree tree_w;
    start_locations(tree_w);
    locate_input_by_closest_point(tree_w);
    locate_work_by_closest_point(std::vector<char>(num_vertices(m_work), 0));
    m_timings.emplace_back("locate", timer.time());
  }

public:
  /// the type of `input_tree()`.
  using Input_tree = Tree;
  /// an AABB tree on the faces of the input mesh, its distance queries accelerated, built once,
  /// when first asked for (to locate the work vertices on the input, or the map carried to the
  /// input), and shared by the copies of the work mesh. Safe to call from several threads.
  /// \returns the tree
  const Input_tree& input_tree() const
  {
    std::call_once(m_input_tree->built, [this] {
      // isolated: while this thread waits for its own parallel work, it must not take up a
      // task that waits for the tree
      tbb::this_task_arena::isolate([this] {
        CGAL::Polygon_mesh_processing::build_AABB_tree(m_input, m_input_tree->tree);
        m_input_tree->tree.accelerate_distance_queries(); // built now: parallel queries are then read-only
      });
    });
    return m_input_tree->tree;
  }

private:
  struct Input_tree_holder
  {
    std::once_flag built;
    Tree tree;
  };

  template <class>
  friend struct internal::Analysis_io;
  // an empty work mesh of `input`, for `internal::Analysis_io` to fill from a saved analysis
  Work_mesh(const TriangleMesh& input, const Work_mesh_settings& settings, internal::Loading_tag)
    : m_input(input), m_settings(settings)
  {}

  // shared: the work mesh stays copyable
  std::shared_ptr<Input_tree_holder> m_input_tree = std::make_shared<Input_tree_holder>();
  const TriangleMesh& m_input;
  Work_mesh_settings m_settings;
  TriangleMesh m_work;
  bool m_remeshed = false;
  bool m_wrapped = false;
  std::vector<double> m_input_distance; // input vertex to work mesh (remeshed or wrapped only)
  Wrap_report m_wrap_report;
  double m_edge_length = 0;
  double m_area = 0;
  double m_deviation = 0;
  int m_genus = 0;
  std::size_t m_holes_filled = 0;
  double m_filled_area = 0;
  std::vector<Face_location> m_input_on_work;
  std::vector<Face_location> m_work_on_input;
  std::vector<std::pair<std::string, double>> m_timings;
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_WORK_MESH_H
