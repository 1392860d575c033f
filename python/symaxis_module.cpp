// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module `symaxis` (pybind11): the package's entry points on NumPy arrays.
//
// Conventions (the manual's page "Using the package from Python", doc/.../python.txt):
// - a mesh is a (V, F) tuple, or an `Analysis`; `read_mesh()` returns read-only V and F arrays
//   that keep the mesh `read_input()` built, which is then reused as it is, so that a map of
//   `read_mesh()` results is the map `symaxis map` computes on the same files, bit for bit;
// - every vertex index the module takes or returns is a vertex of the file (row of V);
// - keyword arguments are the C++ named parameters, their defaults those of the settings structs
//   (`Work_mesh_settings`, `Dense_map_settings`, ...) read at run time, never written here;
// - the computations run with the GIL released; `threads=N` bounds TBB's threads as the CLI's
//   `--threads N` does.

#include "symaxis/command_transfer.h"
#include "symaxis/file_vertices.h"
#include "symaxis/map_quality_output.h"
#include "symaxis/map_summary.h"
#include "symaxis/output.h"

#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis_io.h>
#include <CGAL/Symmetry_axis_correspondence/evaluate_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/align_symmetry_axes.h>
#include <CGAL/blended_intrinsic_map.h>
#include <CGAL/extract_symmetry_axes.h>
#include <CGAL/find_surface_correspondence.h>

#include <CGAL/Real_timer.h>
#include <CGAL/version.h>

#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <tbb/global_control.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <memory>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#ifndef SYMAXIS_VERSION
#define SYMAXIS_VERSION "unknown"
#endif

namespace py = pybind11;
namespace SAC = CGAL::Symmetry_axis_correspondence;

namespace {

using symaxis::Mesh;
using symaxis::Point;
using Index = std::int64_t;
using Vertex_pairs = std::vector<std::pair<std::size_t, std::size_t>>;
using Timings = std::vector<std::pair<std::string, double>>;

// --- meshes -------------------------------------------------------------------------------------

// A mesh as read_input() builds it, with the file's points and the mesh's faces in file ids.
struct Mesh_data
{
  std::string name; // the file read, empty for arrays
  Mesh mesh;
  SAC::Input_report report;
  std::vector<Index> faces; // 3 per face of `mesh`, in faces() order, corners in
                            // vertices_around_face(halfedge(f)) order, as file vertex ids
  std::size_t number_of_file_vertices() const { return report.input_points.size(); }
  const std::vector<std::size_t>& file_ids() const { return report.mesh_vertex_to_input_vertex; }
  std::size_t mesh_vertex(std::size_t file_vertex) const
  {
    return symaxis::mesh_vertex_of_file_vertex(report, mesh, file_vertex);
  }
};
using Mesh_ptr = std::shared_ptr<const Mesh_data>;

constexpr const char* mesh_capsule_name = "symaxis.mesh";

void fill_faces(Mesh_data& m)
{
  m.faces.clear();
  m.faces.reserve(3 * num_faces(m.mesh));
  const std::vector<std::size_t>& ids = m.file_ids();
  for (auto f : m.mesh.faces())
    for (auto v : vertices_around_face(m.mesh.halfedge(f), m.mesh))
      m.faces.push_back(Index(ids[v.idx()]));
}

// The Python class of InputError and NoSymmetryError (created at import, never freed).
PyObject* input_error_class = nullptr;
PyObject* no_symmetry_error_class = nullptr;

// raises InputError(message, file, line, problem) for an error that names no C++ exception
[[noreturn]] void raise_input_error(const std::string& file, SAC::Input_problem problem, const std::string& message)
{
  throw SAC::Input_error(file, problem, message);
}

// The arrays of a read mesh: read-only views of its memory, owned by a capsule that keeps the
// mesh alive; `mesh_of()` recognises them.
py::capsule mesh_capsule(const Mesh_ptr& m)
{
  return py::capsule(new Mesh_ptr(m), mesh_capsule_name, [](PyObject* o) {
    delete static_cast<Mesh_ptr*>(PyCapsule_GetPointer(o, mesh_capsule_name));
  });
}

void make_read_only(py::array& a) { py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_; }

// a read-only array over `data` (rows x columns, C order) kept alive by `base`
template <class T>
py::array view(const T* data, py::ssize_t rows, py::ssize_t columns, py::handle base)
{
  std::vector<py::ssize_t> shape{rows}, strides{py::ssize_t(sizeof(T)) * std::max<py::ssize_t>(columns, 1)};
  if (columns > 0) {
    shape.push_back(columns);
    strides.push_back(sizeof(T));
  }
  if (rows == 0 || data == nullptr) {
    py::array empty(py::dtype::of<T>(), shape);
    return empty;
  }
  py::array a(py::dtype::of<T>(), shape, strides, data, base);
  make_read_only(a);
  return a;
}
template <class T>
py::array view(const std::vector<T>& v, py::ssize_t columns, py::handle base)
{
  const py::ssize_t rows = columns > 0 ? py::ssize_t(v.size()) / columns : py::ssize_t(v.size());
  return view(v.data(), rows, columns, base);
}

py::tuple mesh_arrays(const Mesh_ptr& m)
{
  py::capsule owner = mesh_capsule(m);
  py::array V = view(&m->report.input_points.front()[0], py::ssize_t(m->number_of_file_vertices()), 3, owner);
  py::array F = view(m->faces, 3, owner);
  return py::make_tuple(V, F);
}

// the Mesh_data behind an array made by mesh_arrays(), or null
const Mesh_ptr* capsule_mesh(py::handle a)
{
  if (!py::isinstance<py::array>(a))
    return nullptr;
  py::handle base(py::detail::array_proxy(a.ptr())->base);
  if (!base || !PyCapsule_CheckExact(base.ptr()) || std::strcmp(PyCapsule_GetName(base.ptr()), mesh_capsule_name) != 0)
    return nullptr;
  return static_cast<const Mesh_ptr*>(PyCapsule_GetPointer(base.ptr(), mesh_capsule_name));
}

// whether `a` is exactly the array `mesh_arrays()` made over `data` (not a slice of it)
bool is_whole_view(py::handle h, const void* data, py::ssize_t rows, py::dtype dtype)
{
  py::array a = py::reinterpret_borrow<py::array>(h);
  return a.data() == data && a.ndim() == 2 && a.shape(0) == rows && a.shape(1) == 3 &&
         (a.flags() & py::array::c_style) && a.itemsize() == dtype.itemsize() && a.dtype().kind() == dtype.kind();
}

std::string path_string(py::handle path)
{
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

Mesh_ptr read_mesh_file(const std::string& file, const std::string& name)
{
  auto m = std::make_shared<Mesh_data>();
  m->name = name;
  m->report = SAC::read_input(file, m->mesh);
  fill_faces(*m);
  return m;
}

// A mesh made of arrays, the way read_input() makes one of a file: the soup goes through the
// reader (written to a temporary OFF file with every digit of its coordinates: read_input() reads
// files only), so that the same repair applies and its errors are the same.
Mesh_ptr mesh_from_arrays(py::handle V_in, py::handle F_in)
{
  if (const Mesh_ptr* m = capsule_mesh(V_in)) {
    const Mesh_ptr* mf = capsule_mesh(F_in);
    if (mf != nullptr && mf->get() == m->get() &&
        is_whole_view(V_in, (*m)->report.input_points.data(), py::ssize_t((*m)->number_of_file_vertices()),
                      py::dtype::of<double>()) &&
        is_whole_view(F_in, (*m)->faces.data(), py::ssize_t((*m)->faces.size() / 3), py::dtype::of<Index>()))
      return *m;
  }
  auto V = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(V_in);
  auto F = py::array_t<Index, py::array::c_style | py::array::forcecast>::ensure(F_in);
  if (!V || V.ndim() != 2 || V.shape(1) != 3)
    throw py::value_error("V must be an n x 3 array of vertex coordinates");
  if (!F || F.ndim() != 2 || F.shape(1) != 3)
    throw py::value_error("F must be an m x 3 array of vertex indices (triangles)");
  const std::size_t n = std::size_t(V.shape(0)), m = std::size_t(F.shape(0));
  const double* v = V.data();
  const Index* f = F.data();
  // the errors read_input() gives for a file, about the arrays
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(v[3 * i + k]))
        raise_input_error("", SAC::Input_problem::invalid_coordinate,
                          "vertex " + std::to_string(i) + " has a non-finite coordinate");
  if (m == 0)
    raise_input_error("", SAC::Input_problem::no_faces, "V has " + std::to_string(n) + " points but F no faces");
  for (std::size_t j = 0; j < m; ++j)
    for (int k = 0; k < 3; ++k)
      if (f[3 * j + k] < 0 || std::size_t(f[3 * j + k]) >= n)
        raise_input_error("", SAC::Input_problem::index_out_of_range,
                          "face " + std::to_string(j) + " refers to vertex " + std::to_string(f[3 * j + k]) +
                            " but V has " + std::to_string(n) + " vertices");
  static std::atomic<unsigned long> counter{0};
  const std::filesystem::path file =
    std::filesystem::temp_directory_path() /
    ("symaxis-python-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".off");
  py::gil_scoped_release release;
  {
    std::ofstream out(file, std::ios::binary);
    out << "OFF\n" << n << ' ' << m << " 0\n" << std::setprecision(17);
    for (std::size_t i = 0; i < n; ++i)
      out << v[3 * i] << ' ' << v[3 * i + 1] << ' ' << v[3 * i + 2] << '\n';
    for (std::size_t j = 0; j < m; ++j)
      out << "3 " << f[3 * j] << ' ' << f[3 * j + 1] << ' ' << f[3 * j + 2] << '\n';
    if (!out)
      throw std::runtime_error("cannot write the temporary file " + file.string());
  }
  struct Remove
  {
    std::filesystem::path p;
    ~Remove()
    {
      std::error_code ec;
      std::filesystem::remove(p, ec);
    }
  } remove{file};
  try {
    auto mesh = std::make_shared<Mesh_data>();
    mesh->report = SAC::read_input(file.string(), mesh->mesh);
    mesh->report.file.clear();
    fill_faces(*mesh);
    return mesh;
  } catch (const SAC::Input_error& e) {
    // about the arrays, not the temporary file
    std::string what = e.what();
    const std::string prefix = file.string() + ": ";
    if (what.compare(0, prefix.size(), prefix) == 0)
      what = what.substr(prefix.size());
    throw SAC::Input_error("", e.problem(), what);
  }
}

// --- named parameters ---------------------------------------------------------------------------

using Features = SAC::Geodesic_feature_settings<boost::graph_traits<Mesh>::vertex_descriptor>;

// Every stage's settings, default-constructed: the defaults of the keyword arguments.
struct Params
{
  SAC::Work_mesh_settings work;
  Features features;
  SAC::Symmetry_axes_settings axes;
  SAC::Axis_descriptor_settings descriptors;
  SAC::Axis_alignment_settings alignment;
  SAC::Dense_map_settings dense;
  SAC::Blended_intrinsic_map_settings bim;
  SAC::Extrapolation_settings extrapolation;
  SAC::Correspondence_settings correspondence;
  std::optional<long> threads;
};

// the stages a keyword argument belongs to
enum Group : unsigned {
  g_work = 1u << 0,       // Work_mesh_settings
  g_features = 1u << 1,   // Geodesic_feature_settings (Conformal_surface)
  g_axes = 1u << 2,       // Symmetry_axes_settings
  g_descriptors = 1u << 3, // Axis_descriptor_settings
  g_alignment = 1u << 4,  // Axis_alignment_settings (and the landmark alignment)
  g_dense = 1u << 5,      // Dense_map_settings
  g_bim = 1u << 6,        // Blended_intrinsic_map_settings
  g_extrapolation = 1u << 7, // Extrapolation_settings
  g_correspondence = 1u << 8 // Correspondence_settings
};
constexpr unsigned g_analysis = g_work | g_features | g_axes | g_descriptors;
constexpr unsigned g_pair = g_alignment | g_dense | g_bim | g_extrapolation | g_correspondence;

// The keyword arguments: name (that of the named parameter), stages, settings member. The one
// list from which the parser, the defaults, the docstrings and the named-parameter chain are
// made. Not exposed: first_sample (a work-mesh vertex), plane_candidates_output and
// timings_output (C++ output iterators; the results carry the timings).
#define SYMAXIS_PYTHON_PARAMETERS(X)                                                          \
  X(number_of_work_vertices, g_work, work.number_of_work_vertices)                            \
  X(work_mesh_tolerance, g_work, work.work_mesh_tolerance)                                    \
  X(fill_holes, g_work, work.fill_holes)                                                      \
  X(allow_higher_genus, g_work, work.allow_higher_genus)                                      \
  X(number_of_remeshing_iterations, g_work, work.number_of_remeshing_iterations)              \
  X(maximum_remeshing_growth, g_work, work.maximum_remeshing_growth)                          \
  X(wrap_mode, g_work, work.wrap_mode)                                                        \
  X(wrap_method, g_work, work.wrap_method)                                                    \
  X(wrap_resolution, g_work, work.wrap_resolution)                                            \
  X(number_of_samples, g_features, features.number_of_samples)                                \
  X(maximum_number_of_features, g_features, features.maximum_number_of_features)              \
  X(feature_radius, g_features, features.feature_radius)                                      \
  X(symmetry_kind_selection, g_axes, axes.symmetry_kind_selection)                            \
  X(symmetry_threshold, g_axes, axes.symmetry_threshold)                                      \
  X(relative_symmetry_threshold, g_axes, axes.relative_symmetry_threshold)                    \
  X(number_of_symmetry_samples, g_axes, axes.number_of_symmetry_samples)                      \
  X(maximum_number_of_symmetry_maps, g_axes, axes.maximum_number_of_symmetry_maps)            \
  X(number_of_symmetry_eigenvectors, g_axes, axes.number_of_symmetry_eigenvectors)            \
  X(number_of_axis_samples, g_descriptors | g_alignment, descriptors.number_of_axis_samples)  \
  X(histogram_weight, g_descriptors, descriptors.histogram_weight)                            \
  X(axis_curvature_weight, g_descriptors, descriptors.axis_curvature_weight)                  \
  X(surface_curvature_weight, g_descriptors, descriptors.surface_curvature_weight)            \
  X(gap_cost, g_alignment, alignment.gap_cost)                                                \
  X(axis_quality_exponent, g_alignment, alignment.axis_quality_exponent)                      \
  X(cyclic_alignment, g_alignment, alignment.cyclic_alignment)                                \
  X(curvature_direction_margin, g_alignment, alignment.curvature_direction_margin)            \
  X(maximum_number_of_blended_maps, g_axes | g_dense, dense.maximum_number_of_blended_maps)   \
  X(consistency_radius, g_axes | g_dense, dense.consistency_radius)                           \
  X(agreement_radius, g_dense, dense.agreement_radius)                                        \
  X(maximum_disagreement, g_dense, dense.maximum_disagreement)                                \
  X(confidence_smoothing_iterations, g_dense, dense.confidence_smoothing_iterations)          \
  X(number_of_refinement_iterations, g_dense, dense.number_of_refinement_iterations)          \
  X(number_of_refinement_landmarks, g_dense, dense.number_of_refinement_landmarks)            \
  X(refinement_radius, g_dense, dense.refinement_radius)                                      \
  X(refinement_scale_stiffness, g_dense, dense.refinement_scale_stiffness)                    \
  X(refinement_scale_radius, g_dense, dense.refinement_scale_radius)                          \
  X(extremity_refit_radius, g_dense, dense.extremity_refit_radius)                            \
  X(maximum_number_of_candidate_maps, g_bim, bim.maximum_number_of_candidate_maps)            \
  X(number_of_screened_candidate_maps, g_bim, bim.number_of_screened_candidate_maps)          \
  X(feature_persistence, g_extrapolation, extrapolation.feature_persistence)                  \
  X(maximum_number_of_axis_features, g_extrapolation, extrapolation.maximum_number_of_axis_features) \
  X(maximum_feature_pair_cost, g_extrapolation, extrapolation.maximum_feature_pair_cost)      \
  X(feature_persistence_ratio_weight, g_extrapolation, extrapolation.feature_persistence_ratio_weight) \
  X(feature_break_radius, g_extrapolation, extrapolation.feature_break_radius)                \
  X(on_plane_feature_distance, g_extrapolation, extrapolation.on_plane_feature_distance)      \
  X(number_of_triplet_axis_points, g_extrapolation, extrapolation.number_of_triplet_axis_points) \
  X(triplet_axis_spacing, g_extrapolation, extrapolation.triplet_axis_spacing)                \
  X(given_feature_pairs, g_extrapolation, extrapolation.given_feature_pairs)                  \
  X(blended_intrinsic_map_fallback, g_correspondence, correspondence.blended_intrinsic_map_fallback) \
  X(fallback_disagreement, g_correspondence, correspondence.fallback_disagreement)            \
  X(axis_landmarks, g_correspondence, correspondence.axis_landmarks)

// The names of the values of the enumerations taken as strings (to_string() where it exists).
template <class E>
struct Enum_names;
template <>
struct Enum_names<SAC::Wrap_mode>
{
  static std::vector<std::pair<std::string, SAC::Wrap_mode>> get()
  {
    std::vector<std::pair<std::string, SAC::Wrap_mode>> out;
    for (SAC::Wrap_mode m : {SAC::Wrap_mode::never, SAC::Wrap_mode::automatic, SAC::Wrap_mode::always})
      out.emplace_back(SAC::to_string(m), m);
    return out;
  }
};
template <>
struct Enum_names<SAC::Wrap_method>
{
  static std::vector<std::pair<std::string, SAC::Wrap_method>> get()
  {
    std::vector<std::pair<std::string, SAC::Wrap_method>> out;
    for (SAC::Wrap_method m : {SAC::Wrap_method::shrink_wrap, SAC::Wrap_method::alpha_wrap, SAC::Wrap_method::best})
      out.emplace_back(SAC::to_string(m), m);
    return out;
  }
};
template <>
struct Enum_names<SAC::Symmetry_kind_selection>
{
  // the values of the CLI's --kind
  static std::vector<std::pair<std::string, SAC::Symmetry_kind_selection>> get()
  {
    return {{"auto", SAC::Symmetry_kind_selection::automatic},
            {"extrinsic", SAC::Symmetry_kind_selection::extrinsic},
            {"intrinsic", SAC::Symmetry_kind_selection::intrinsic}};
  }
};
template <>
struct Enum_names<SAC::Cyclic_alignment>
{
  static std::vector<std::pair<std::string, SAC::Cyclic_alignment>> get()
  {
    return {{"divide_and_conquer", SAC::Cyclic_alignment::divide_and_conquer},
            {"every_start", SAC::Cyclic_alignment::every_start}};
  }
};

[[noreturn]] void bad_value(const char* name, const std::string& expected, py::handle h)
{
  throw py::value_error(std::string(name) + " expects " + expected + ", got " + py::repr(h).cast<std::string>());
}

bool is_integer(py::handle h)
{
  if (PyBool_Check(h.ptr()))
    return false;
  return PyLong_Check(h.ptr()) || py::isinstance(h, py::module_::import("numbers").attr("Integral"));
}

long long to_integer(py::handle h, const char* name, long long lowest)
{
  if (!is_integer(h))
    bad_value(name, "an integer", h);
  const long long x = py::int_(py::reinterpret_borrow<py::object>(h)).cast<long long>();
  if (x < lowest)
    bad_value(name, "an integer >= " + std::to_string(lowest), h);
  return x;
}

void from_python(py::handle h, std::size_t& x, const char* name) { x = std::size_t(to_integer(h, name, 0)); }
void from_python(py::handle h, unsigned int& x, const char* name)
{
  const long long v = to_integer(h, name, 0);
  if (v > std::numeric_limits<unsigned int>::max())
    bad_value(name, "a smaller integer", h);
  x = static_cast<unsigned int>(v);
}
void from_python(py::handle h, int& x, const char* name)
{
  const long long v = to_integer(h, name, std::numeric_limits<int>::min());
  if (v > std::numeric_limits<int>::max())
    bad_value(name, "a smaller integer", h);
  x = int(v);
}
void from_python(py::handle h, double& x, const char* name)
{
  if (PyBool_Check(h.ptr()) || !py::isinstance(h, py::module_::import("numbers").attr("Real")))
    bad_value(name, "a number", h);
  x = py::float_(py::reinterpret_borrow<py::object>(h)).cast<double>();
  if (std::isnan(x))
    bad_value(name, "a number", h);
}
void from_python(py::handle h, bool& x, const char* name)
{
  if (!PyBool_Check(h.ptr()) && !py::isinstance(h, py::module_::import("numpy").attr("bool_")))
    bad_value(name, "True or False", h);
  x = py::bool_(py::reinterpret_borrow<py::object>(h)).cast<bool>();
}
template <class E>
std::enable_if_t<std::is_enum<E>::value> from_python(py::handle h, E& x, const char* name)
{
  std::string expected;
  for (const auto& [n, v] : Enum_names<E>::get()) {
    expected += (expected.empty() ? "'" : ", '") + n + "'";
    if (py::isinstance<py::str>(h) && h.cast<std::string>() == n) {
      x = v;
      return;
    }
  }
  bad_value(name, "one of " + expected, h);
}
// pairs of file vertex ids (source, target): a k x 2 array of integers
void from_python(py::handle h, Vertex_pairs& x, const char* name)
{
  py::array a;
  try {
    a = py::module_::import("numpy").attr("asarray")(h);
  } catch (py::error_already_set&) {
    bad_value(name, "a k x 2 array of vertex ids", h);
  }
  if (a.size() == 0) {
    x.clear();
    return;
  }
  if (a.ndim() != 2 || a.shape(1) != 2 || !py::module_::import("numpy").attr("issubdtype")(a.dtype(), py::module_::import("numpy").attr("integer")).cast<bool>())
    bad_value(name, "a k x 2 array of integer vertex ids", h);
  auto ids = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
  x.clear();
  for (py::ssize_t k = 0; k < ids.shape(0); ++k) {
    const long long s = ids.at(k, 0), t = ids.at(k, 1);
    if (s < 0 || t < 0)
      bad_value(name, "non-negative vertex ids", h);
    x.emplace_back(std::size_t(s), std::size_t(t));
  }
}

py::object to_python(std::size_t x) { return py::int_(x); }
py::object to_python(unsigned int x) { return py::int_(x); }
py::object to_python(int x) { return py::int_(x); }
py::object to_python(double x) { return py::float_(x); }
py::object to_python(bool x) { return py::bool_(x); }
template <class E>
std::enable_if_t<std::is_enum<E>::value, py::object> to_python(E x)
{
  for (const auto& [n, v] : Enum_names<E>::get())
    if (v == x)
      return py::str(n);
  return py::none();
}
py::object to_python(const Vertex_pairs& x)
{
  py::list out;
  for (const auto& p : x)
    out.append(py::make_tuple(p.first, p.second));
  return out;
}

template <class T>
std::string type_name(const T*)
{
  if constexpr (std::is_same<T, bool>::value)
    return "bool";
  else if constexpr (std::is_enum<T>::value) {
    std::string s;
    for (const auto& [n, v] : Enum_names<T>::get())
      s += (s.empty() ? "" : "|") + n;
    return "str: " + s;
  } else if constexpr (std::is_integral<T>::value)
    return "int";
  else if constexpr (std::is_floating_point<T>::value)
    return "float";
  else
    return "k x 2 array of file vertex ids (source, target)";
}

struct Parameter
{
  const char* name;
  unsigned groups;
  std::function<void(Params&, py::handle)> set;
  std::function<py::object(const Params&)> get;
  std::string type;
};

const std::vector<Parameter>& parameter_table()
{
#define SYMAXIS_PYTHON_ENTRY(name, groups, field)                                                  \
  Parameter{#name, groups, [](Params& p, py::handle h) { from_python(h, p.field, #name); },         \
            [](const Params& p) { return to_python(p.field); },                                      \
            type_name(static_cast<const std::decay_t<decltype(Params().field)>*>(nullptr))},
  static const std::vector<Parameter> table{SYMAXIS_PYTHON_PARAMETERS(SYMAXIS_PYTHON_ENTRY)};
#undef SYMAXIS_PYTHON_ENTRY
  return table;
}

// The keyword arguments of one call: `allowed` the stages the function has; `analysis_only`,
// when A and B are analyses already, the stages that are not run again.
Params parse_parameters(const py::kwargs& kw, unsigned allowed, const char* function, unsigned analysis_only = 0)
{
  Params p;
  for (const auto& item : kw) {
    const std::string name = py::str(item.first);
    if (name == "threads") {
      if (!item.second.is_none()) {
        const long long n = to_integer(item.second, "threads", 1);
        p.threads = long(n);
      }
      continue;
    }
    const Parameter* found = nullptr;
    for (const Parameter& e : parameter_table())
      if (name == e.name)
        found = &e;
    if (found == nullptr || (found->groups & (allowed | analysis_only)) == 0)
      throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" + name +
                           "' (symaxis.parameters('" + function + "') lists the ones it takes)");
    if ((found->groups & allowed) == 0)
      throw py::value_error(name + " is a parameter of the per-surface analysis: A and B are analyses already (give it "
                                   "to analyze(), or pass (V, F) tuples)");
    found->set(p, item.second);
  }
  return p;
}

// The named-parameter chain of every keyword argument, each with its value in `p`: the library
// reads it into its settings structs exactly as the CLI's shorter chains (an absent parameter and
// one given its default are the same).
template <class F>
decltype(auto) with_named_parameters(const Params& p, F&& f)
{
#define SYMAXIS_PYTHON_OPEN(name, groups, field) SAC::parameters::name(p.field,
#define SYMAXIS_PYTHON_CLOSE(name, groups, field) )
  const auto np = SYMAXIS_PYTHON_PARAMETERS(SYMAXIS_PYTHON_OPEN) CGAL::parameters::default_values()
    SYMAXIS_PYTHON_PARAMETERS(SYMAXIS_PYTHON_CLOSE);
#undef SYMAXIS_PYTHON_OPEN
#undef SYMAXIS_PYTHON_CLOSE
  return f(np);
}

// file-id pairs to mesh-vertex pairs
Vertex_pairs to_mesh_pairs(const Vertex_pairs& file_pairs, const Mesh_data& a, const Mesh_data& b, const char* name)
{
  Vertex_pairs out;
  for (const auto& [s, t] : file_pairs) {
    if (s >= a.number_of_file_vertices() || t >= b.number_of_file_vertices())
      throw py::value_error(std::string(name) + ": the pair (" + std::to_string(s) + ", " + std::to_string(t) +
                            ") is outside the meshes (" + std::to_string(a.number_of_file_vertices()) + " and " +
                            std::to_string(b.number_of_file_vertices()) + " vertices)");
    out.emplace_back(a.mesh_vertex(s), b.mesh_vertex(t));
  }
  return out;
}

// runs `f` with the GIL released and at most `threads` TBB threads
template <class F>
decltype(auto) compute(const std::optional<long>& threads, F&& f)
{
  std::optional<tbb::global_control> limit;
  if (threads)
    limit.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(*threads));
  py::gil_scoped_release release;
  return f();
}

py::dict timings_dict(const Timings& t)
{
  py::dict d;
  for (const auto& [label, seconds] : t) {
    py::str key(label);
    d[key] = (d.contains(key) ? d[key].cast<double>() : 0.0) + seconds;
  }
  return d;
}

// --- analyses, axes, alignments, correspondences ------------------------------------------------

struct Analysis_data
{
  Mesh_ptr mesh;
  std::unique_ptr<SAC::Surface_analysis<Mesh>> analysis;
  Params params;
};
using Analysis_ptr = std::shared_ptr<Analysis_data>;

struct Axis_data
{
  SAC::Symmetry_kind kind;
  double quality = 0, length = 0;
  std::optional<SAC::Symmetry_plane> plane;
  std::vector<double> points;      // 3 per polyline point
  std::vector<Index> vertices;     // the loop, as file vertex ids (axes.json's input_vertex_ids)
  std::vector<Index> symmetry_map; // image of each file vertex (symmetry_map.txt)
};
using Axis_ptr = std::shared_ptr<Axis_data>;

Axis_ptr make_axis(const SAC::Symmetry_axis<Point>& a, const SAC::Work_mesh<Mesh>& work, const Mesh_data& m)
{
  auto out = std::make_shared<Axis_data>();
  out->kind = a.kind;
  out->quality = a.quality;
  out->length = a.length;
  out->plane = a.plane;
  for (const Point& q : a.polyline)
    out->points.insert(out->points.end(), {CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())});
  // as `symaxis axes` writes them
  const std::vector<std::size_t>& ids = m.file_ids();
  for (std::size_t w : a.loop) {
    const Index id = Index(ids[work.input_vertex(w)]);
    if (out->vertices.empty() || out->vertices.back() != id)
      out->vertices.push_back(id);
  }
  while (out->vertices.size() > 1 && out->vertices.front() == out->vertices.back())
    out->vertices.pop_back();
  const std::size_t n = m.number_of_file_vertices();
  out->symmetry_map.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    out->symmetry_map[i] = Index(ids[a.input_map[m.mesh_vertex(i)]]);
  return out;
}

py::list axes_list(const std::vector<Axis_ptr>& axes)
{
  py::list out;
  for (const Axis_ptr& a : axes)
    out.append(py::cast(a));
  return out;
}

struct Alignment_data
{
  SAC::Axis_alignment alignment;
  std::vector<Index> vertex_pairs, sample_pairs; // 2 per pair; vertex pairs in file vertex ids
  Axis_ptr axis_a, axis_b;
};
using Alignment_ptr = std::shared_ptr<Alignment_data>;

Alignment_ptr make_alignment(SAC::Axis_alignment al, const Analysis_data& a, const Analysis_data& b)
{
  auto out = std::make_shared<Alignment_data>();
  for (const auto& [s, t] : al.vertex_pairs)
    out->vertex_pairs.insert(out->vertex_pairs.end(), {Index(a.mesh->file_ids()[s]), Index(b.mesh->file_ids()[t])});
  for (const auto& [s, t] : al.sample_pairs)
    out->sample_pairs.insert(out->sample_pairs.end(), {Index(s), Index(t)});
  out->axis_a = make_axis(a.analysis->axes()[al.axis_1], a.analysis->work_mesh(), *a.mesh);
  out->axis_b = make_axis(b.analysis->axes()[al.axis_2], b.analysis->work_mesh(), *b.mesh);
  out->alignment = std::move(al);
  return out;
}

struct Correspondence_data
{
  Mesh_ptr a, b;
  Analysis_ptr analysis_a, analysis_b; // the symmetry-axis method's; null for blended_intrinsic_map()
  std::unique_ptr<SAC::Surface_correspondence<Mesh>> symaxis;
  std::unique_ptr<SAC::Blended_map<Mesh>> bim;
  // the work meshes and conformal analyses of blended_intrinsic_map() on meshes (the map's
  // quality is measured on them); empty otherwise
  struct Bim_surfaces
  {
    std::optional<SAC::Work_mesh<Mesh>> work_a, work_b;
    std::optional<SAC::Conformal_surface<Mesh>> surface_a, surface_b;
  };
  std::unique_ptr<Bim_surfaces> bim_surfaces;
  symaxis::Map_quality_report quality;
  Timings timings;
  std::size_t given_axis_pairs = 0, given_feature_pairs = 0;
  std::vector<Index> p2p, faces, feature_pairs, axis_pairs;
  std::vector<double> barycentric, feature_pair_costs;
  Axis_ptr axis_a, axis_b;

  const SAC::Surface_map<Mesh>& map() const { return symaxis ? symaxis->map : bim->map; }

  // the columns of map.txt, by file vertex of A, as `symaxis map` writes them
  void fill()
  {
    const SAC::Surface_map<Mesh>& m = map();
    const std::vector<std::size_t>& ids_b = b->file_ids();
    const std::size_t n = a->number_of_file_vertices();
    p2p.resize(n);
    faces.resize(n);
    barycentric.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t v = a->mesh_vertex(i);
      const auto& loc = m.image(v);
      const std::array<double, 3> w = SAC::Surface_map<Mesh>::weights_in_face_order(loc);
      p2p[i] = Index(ids_b[m.nearest_target_vertex(v)]);
      faces[i] = Index(loc.first.idx());
      for (int k = 0; k < 3; ++k)
        barycentric[3 * i + k] = w[k];
    }
    if (symaxis) {
      const SAC::Surface_correspondence<Mesh>& r = *symaxis;
      for (std::size_t k = 0; k < r.feature_pairs.size(); ++k) {
        feature_pairs.push_back(Index(a->file_ids()[r.features_1[r.feature_pairs[k].first].vertex]));
        feature_pairs.push_back(Index(ids_b[r.features_2[r.feature_pairs[k].second].vertex]));
        feature_pair_costs.push_back(r.feature_pair_costs[k]);
      }
      for (const auto& [s, t] : r.alignment.vertex_pairs)
        axis_pairs.insert(axis_pairs.end(), {Index(a->file_ids()[s]), Index(ids_b[t])});
      axis_a = make_axis(analysis_a->analysis->axes()[r.alignment.axis_1], analysis_a->analysis->work_mesh(), *a);
      axis_b = make_axis(analysis_b->analysis->axes()[r.alignment.axis_2], analysis_b->analysis->work_mesh(), *b);
    }
  }

  std::string summary_json() const
  {
    const symaxis::Mapped_pair p{a->name, b->name, a->mesh, a->report, b->mesh, b->report};
    if (symaxis)
      return symaxis::symaxis_summary_json(p, *analysis_a->analysis, *analysis_b->analysis, *symaxis, given_axis_pairs,
                                           given_feature_pairs, symaxis::quality_json(quality), timings);
    return symaxis::bim_summary_json(p, *bim, symaxis::quality_json(quality), timings);
  }

  // the quality per file vertex of A, as vertex_quality.txt holds it
  std::vector<double> file_vertex_quality() const
  {
    std::vector<double> out(a->number_of_file_vertices());
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = quality.vertex_quality[a->mesh_vertex(i)];
    return out;
  }
};
using Correspondence_ptr = std::shared_ptr<Correspondence_data>;

// a mesh argument: a (V, F) tuple or an Analysis
Mesh_ptr mesh_of(py::handle h, const char* what)
{
  if (py::isinstance<Analysis_data>(h))
    return h.cast<const Analysis_data&>().mesh;
  if ((py::isinstance<py::tuple>(h) || py::isinstance<py::list>(h)) && py::len(h) == 2) {
    py::sequence s = py::reinterpret_borrow<py::sequence>(h);
    return mesh_from_arrays(s[0], s[1]);
  }
  throw py::type_error(std::string(what) + " must be a (V, F) tuple or a symaxis.Analysis, got " +
                       py::repr(py::type::handle_of(h)).cast<std::string>());
}

// analyze(V, F) and analyze((V, F))
Mesh_ptr mesh_argument(py::handle first, py::handle second, const char* what)
{
  if (second.is_none())
    return mesh_of(first, what);
  return mesh_from_arrays(first, second);
}

Analysis_ptr analyze_mesh(const Mesh_ptr& mesh, const Params& p)
{
  auto out = std::make_shared<Analysis_data>();
  out->mesh = mesh;
  out->params = p;
  compute(p.threads, [&] {
    with_named_parameters(p, [&](const auto& np) {
      out->analysis = std::make_unique<SAC::Surface_analysis<Mesh>>(mesh->mesh, np);
      return 0;
    });
  });
  return out;
}

// the source hash of an analysis made from arrays: the bytes of its vertices and faces as given
std::uint64_t arrays_hash(const Mesh_data& m)
{
  const std::uint64_t points = SAC::analysis_source_hash(m.report.input_points.data(),
                                                         m.report.input_points.size() * sizeof(m.report.input_points[0]));
  return SAC::analysis_source_hash(m.faces.data(), m.faces.size() * sizeof(Index), points);
}

// Analysis.save(path): written under a temporary name, renamed when whole
void save_analysis(const Analysis_data& a, const std::string& path)
{
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    if (!out)
      throw std::runtime_error("cannot write " + path);
    SAC::write_surface_analysis(out, *a.analysis, arrays_hash(*a.mesh));
    out.close();
    if (!out)
      throw std::runtime_error("cannot write " + path + " (disk full or file system error)");
  }
  std::filesystem::rename(partial, path);
}

Analysis_ptr load_analysis(const std::string& path, const Mesh_ptr& mesh, const Params& p)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw py::value_error(path + ": cannot be opened");
  auto out = std::make_shared<Analysis_data>();
  out->mesh = mesh;
  out->params = p;
  try {
    with_named_parameters(p, [&](const auto& np) {
      out->analysis = SAC::read_surface_analysis(in, mesh->mesh, np, arrays_hash(*mesh));
      return 0;
    });
  } catch (const SAC::Analysis_file_error& e) {
    throw py::value_error(path + ": " + e.what() + " (" + SAC::to_string(e.problem()) + ")");
  }
  return out;
}

// both analyses of a pair: the given ones, or both computed at once (as the CLI does)
std::pair<Analysis_ptr, Analysis_ptr> analyses_of(py::handle A, py::handle B, const Params& p)
{
  const bool given_a = py::isinstance<Analysis_data>(A), given_b = py::isinstance<Analysis_data>(B);
  Analysis_ptr a = given_a ? A.cast<Analysis_ptr>() : nullptr;
  Analysis_ptr b = given_b ? B.cast<Analysis_ptr>() : nullptr;
  if (given_a && given_b)
    return {a, b};
  const Mesh_ptr ma = given_a ? a->mesh : mesh_of(A, "A");
  const Mesh_ptr mb = given_b ? b->mesh : mesh_of(B, "B");
  if (!given_a)
    (a = std::make_shared<Analysis_data>())->mesh = ma;
  if (!given_b)
    (b = std::make_shared<Analysis_data>())->mesh = mb;
  if (!given_a)
    a->params = p;
  if (!given_b)
    b->params = p;
  compute(p.threads, [&] {
    with_named_parameters(p, [&](const auto& np) {
      SAC::run_both([&] { if (!given_a) a->analysis = std::make_unique<SAC::Surface_analysis<Mesh>>(ma->mesh, np); },
                    [&] { if (!given_b) b->analysis = std::make_unique<SAC::Surface_analysis<Mesh>>(mb->mesh, np); });
      return 0;
    });
  });
  return {a, b};
}

void require_axes(const Analysis_data& a, const Analysis_data& b)
{
  if (a.analysis->axes().empty())
    throw SAC::No_symmetry_error(0, "the source surface has no reflective symmetry axis (blended_intrinsic_map() needs none)");
  if (b.analysis->axes().empty())
    throw SAC::No_symmetry_error(1, "the target surface has no reflective symmetry axis (blended_intrinsic_map() needs none)");
}

unsigned pair_groups(py::handle A, py::handle B, unsigned pair, unsigned analysis)
{
  const bool both_given = py::isinstance<Analysis_data>(A) && py::isinstance<Analysis_data>(B);
  return both_given ? pair : pair | analysis;
}

Correspondence_ptr correspond(py::object A, py::object B, const py::kwargs& kw)
{
  const unsigned allowed = pair_groups(A, B, g_pair, g_analysis);
  Params p = parse_parameters(kw, allowed, "find_surface_correspondence", g_analysis);
  Analysis_ptr a, b;
  std::tie(a, b) = analyses_of(A, B, p);
  auto out = std::make_shared<Correspondence_data>();
  out->a = a->mesh;
  out->b = b->mesh;
  out->analysis_a = a;
  out->analysis_b = b;
  const Vertex_pairs axis_files = p.correspondence.axis_landmarks, feature_files = p.extrapolation.given_feature_pairs;
  p.correspondence.axis_landmarks = to_mesh_pairs(axis_files, *a->mesh, *b->mesh, "axis_landmarks");
  p.extrapolation.given_feature_pairs = to_mesh_pairs(feature_files, *a->mesh, *b->mesh, "given_feature_pairs");
  out->given_axis_pairs = axis_files.size();
  out->given_feature_pairs = feature_files.size();
  compute(p.threads, [&] {
    with_named_parameters(p, [&](const auto& np) {
      out->symaxis = std::make_unique<SAC::Surface_correspondence<Mesh>>(
        SAC::find_surface_correspondence(*a->analysis, *b->analysis, np));
      const SAC::Surface_analysis<Mesh>& sa = *a->analysis;
      const SAC::Surface_analysis<Mesh>& sb = *b->analysis;
      out->quality = symaxis::work_map_quality(sa.work_mesh(), sa.conformal_surface(), sb.work_mesh(),
                                               sb.conformal_surface(), *out->symaxis->work_map, nullptr,
                                               symaxis::paired_feature_fraction(*out->symaxis),
                                               out->symaxis->alignment.work_vertex_pairs);
      return 0;
    });
  });
  for (const auto* s : {a.get(), b.get()})
    for (const auto& t : s->analysis->timings())
      out->timings.emplace_back((s == a.get() ? "A: " : "B: ") + t.first, t.second);
  out->timings.insert(out->timings.end(), out->symaxis->timings.begin(), out->symaxis->timings.end());
  out->timings.emplace_back("quality", out->quality.quality.evaluation_seconds);
  out->fill();
  return out;
}

Correspondence_ptr blend(py::object A, py::object B, const py::kwargs& kw)
{
  const bool given_a = py::isinstance<Analysis_data>(A), given_b = py::isinstance<Analysis_data>(B);
  const unsigned allowed = (given_a && given_b) ? (g_dense | g_bim) : (g_work | g_features | g_dense | g_bim);
  const Params p = parse_parameters(kw, allowed, "blended_intrinsic_map", g_work | g_features);
  auto out = std::make_shared<Correspondence_data>();
  out->a = mesh_of(A, "A");
  out->b = mesh_of(B, "B");
  compute(p.threads, [&] {
    with_named_parameters(p, [&](const auto& np) {
      const SAC::Work_mesh<Mesh>* wa = nullptr;
      const SAC::Work_mesh<Mesh>* wb = nullptr;
      const SAC::Conformal_surface<Mesh>* sa = nullptr;
      const SAC::Conformal_surface<Mesh>* sb = nullptr;
      if (given_a && given_b) {
        const SAC::Surface_analysis<Mesh>& xa = *A.cast<const Analysis_data&>().analysis;
        const SAC::Surface_analysis<Mesh>& xb = *B.cast<const Analysis_data&>().analysis;
        wa = &xa.work_mesh(), wb = &xb.work_mesh(), sa = &xa.conformal_surface(), sb = &xb.conformal_surface();
      } else { // as blended_intrinsic_map() on meshes, keeping the work meshes for the quality
        out->bim_surfaces = std::make_unique<Correspondence_data::Bim_surfaces>();
        Correspondence_data::Bim_surfaces& k = *out->bim_surfaces;
        CGAL::Real_timer timer;
        timer.start();
        SAC::run_both([&] { k.work_a.emplace(out->a->mesh, np); }, [&] { k.work_b.emplace(out->b->mesh, np); });
        out->timings.emplace_back("work meshes", timer.time());
        timer.reset();
        SAC::run_both([&] { k.surface_a.emplace(k.work_a->mesh(), np); },
                      [&] { k.surface_b.emplace(k.work_b->mesh(), np); });
        out->timings.emplace_back("geodesics and flattening", timer.time());
        wa = &*k.work_a, wb = &*k.work_b, sa = &*k.surface_a, sb = &*k.surface_b;
      }
      out->bim = std::make_unique<SAC::Blended_map<Mesh>>(SAC::blended_intrinsic_map(*wa, *sa, *wb, *sb, np));
      out->quality = symaxis::work_map_quality(*wa, *sa, *wb, *sb, *out->bim->work_map, nullptr, std::nullopt);
      return 0;
    });
  });
  out->timings.insert(out->timings.end(), out->bim->timings.begin(), out->bim->timings.end());
  out->timings.emplace_back("quality", out->quality.quality.evaluation_seconds);
  out->fill();
  return out;
}

// --- transfer and evaluation --------------------------------------------------------------------

py::object transfer(const Correspondence_data& c, py::object values, const std::string& mode, bool pull)
{
  if (mode != "interpolate" && mode != "nearest")
    throw py::value_error("mode expects 'interpolate' or 'nearest', got '" + mode + "'");
  const Mesh_data& from = pull ? *c.b : *c.a;
  const Mesh_data& to = pull ? *c.a : *c.b;
  py::array in = py::module_::import("numpy").attr("asarray")(values);
  if (in.ndim() < 1 || std::size_t(in.shape(0)) != from.number_of_file_vertices())
    throw py::value_error(std::string("values must have one row per vertex of the ") + (pull ? "target" : "source") +
                          " (" + std::to_string(from.number_of_file_vertices()) + "), got shape " +
                          py::repr(py::getattr(in, "shape")).cast<std::string>());
  const SAC::Surface_map<Mesh>& map = c.map();
  const std::size_t n_to = to.number_of_file_vertices();
  if (mode == "nearest") {
    // the file vertex of `from` whose value each file vertex of `to` takes
    std::vector<Index> pick(n_to);
    {
      py::gil_scoped_release release;
      std::vector<std::size_t> ids(num_vertices(from.mesh));
      for (std::size_t v = 0; v < ids.size(); ++v)
        ids[v] = from.file_ids()[v];
      const std::vector<std::size_t> carried = pull ? map.pull_back_nearest(ids) : map.push_forward(ids);
      for (std::size_t i = 0; i < n_to; ++i)
        pick[i] = Index(carried[to.mesh_vertex(i)]);
    }
    py::array idx = py::array_t<Index>(py::ssize_t(n_to), pick.data());
    return in.attr("take")(idx, py::arg("axis") = 0);
  }
  auto data = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(in);
  if (!data)
    throw py::value_error("mode 'interpolate' needs numbers");
  std::size_t dim = 1;
  for (py::ssize_t k = 1; k < data.ndim(); ++k)
    dim *= std::size_t(data.shape(k));
  std::vector<py::ssize_t> shape(data.shape(), data.shape() + data.ndim());
  shape[0] = py::ssize_t(n_to);
  py::array_t<double> out(shape);
  const double* src = data.data();
  double* dst = out.mutable_data();
  {
    py::gil_scoped_release release;
    // the values by mesh vertex of `from` (symaxis transfer's by_mesh_vertex)
    const std::size_t nv = num_vertices(from.mesh);
    std::vector<double> by_vertex(nv * dim);
    for (std::size_t v = 0; v < nv; ++v)
      for (std::size_t k = 0; k < dim; ++k)
        by_vertex[v * dim + k] = src[from.file_ids()[v] * dim + k];
    std::vector<double> carried;
    if (pull) {
      // Surface_map::pull_back(), one component at a time
      carried.resize(num_vertices(to.mesh) * dim);
      std::vector<double> component(nv);
      for (std::size_t k = 0; k < dim; ++k) {
        for (std::size_t v = 0; v < nv; ++v)
          component[v] = by_vertex[v * dim + k];
        const std::vector<double> r = map.pull_back(component);
        for (std::size_t v = 0; v < r.size(); ++v)
          carried[v * dim + k] = r[v];
      }
    } else // as `symaxis transfer` pushes colours and scalars: in the images of the source's triangles
      carried = symaxis::transfer_detail::interpolate(by_vertex, dim, symaxis::transfer_detail::locate_on_source(map));
    for (std::size_t i = 0; i < n_to; ++i) {
      const std::size_t v = to.mesh_vertex(i);
      for (std::size_t k = 0; k < dim; ++k)
        dst[i * dim + k] = carried[v * dim + k];
    }
  }
  return std::move(out);
}

py::dict error_summary(const SAC::Error_summary& s)
{
  py::dict d;
  d["mean"] = s.mean;
  d["median"] = s.median;
  py::dict f;
  for (const char* t : {"0.025", "0.05", "0.1", "0.25"})
    f[t] = s.fraction_below(std::stod(t));
  d["fraction_below"] = f;
  std::vector<double> curve;
  for (const auto& [t, fraction] : s.curve())
    curve.insert(curve.end(), {t, fraction});
  d["curve"] = py::array_t<double>({py::ssize_t(curve.size() / 2), py::ssize_t(2)}, curve.data());
  return d;
}

bool is_path(py::handle h)
{
  return py::isinstance<py::str>(h) || py::isinstance(h, py::module_::import("os").attr("PathLike"));
}

std::vector<long long> index_vector(py::handle h, const char* name)
{
  py::array a = py::module_::import("numpy").attr("asarray")(h);
  if (a.ndim() != 1 || (a.size() > 0 && !py::module_::import("numpy").attr("issubdtype")(a.dtype(), py::module_::import("numpy").attr("integer")).cast<bool>()))
    throw py::value_error(std::string(name) + " must be a 1-D array of integer vertex ids");
  auto ids = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
  return std::vector<long long>(ids.data(), ids.data() + ids.size());
}

py::dict evaluate(py::object m, py::object A, py::object B, py::object ground_truth, const std::string& pairs,
                  const std::string& geodesics, py::object sym_info, py::object sym_map, std::optional<long> threads)
{
  if (pairs != "all" && pairs != "400" && pairs != "400-truncated")
    throw py::value_error("pairs expects 'all', '400' or '400-truncated', got '" + pairs + "'");
  if (geodesics != "heat" && geodesics != "dijkstra")
    throw py::value_error("geodesics expects 'heat' or 'dijkstra', got '" + geodesics + "'");
  if (!sym_info.is_none() && !sym_map.is_none())
    throw py::value_error("give sym_info or sym_map, not both");
  if (threads && *threads < 1)
    throw py::value_error("threads expects an integer >= 1");
  Correspondence_ptr corr = py::isinstance<Correspondence_data>(m) ? m.cast<Correspondence_ptr>() : nullptr;
  Mesh_ptr a, b;
  if (corr) {
    a = A.is_none() ? corr->a : mesh_of(A, "A");
    b = B.is_none() ? corr->b : mesh_of(B, "B");
    if (a != corr->a || b != corr->b)
      throw py::value_error("A and B must be the meshes of the correspondence (or be left out)");
  } else {
    if (A.is_none() || B.is_none())
      throw py::type_error("evaluate() of a p2p array needs the meshes A and B");
    a = mesh_of(A, "A");
    b = mesh_of(B, "B");
  }
  const std::size_t ns = a->number_of_file_vertices(), nt = b->number_of_file_vertices();
  // the map: the correspondence's, or that of a p2p array read as `symaxis eval` reads p2p.txt
  std::optional<SAC::Surface_map<Mesh>> own;
  if (!corr) {
    const std::vector<long long> p2p = index_vector(m, "p2p");
    if (p2p.size() != ns)
      throw py::value_error("p2p has " + std::to_string(p2p.size()) + " entries for " + std::to_string(ns) +
                            " source vertices");
    std::ostringstream text;
    for (long long t : p2p) {
      if (t < 0 || std::size_t(t) >= nt)
        throw py::value_error("p2p maps to vertex " + std::to_string(t) + ", outside [0, " + std::to_string(nt) + ")");
      text << t << '\n';
    }
    std::istringstream in(text.str());
    own.emplace(SAC::read_surface_map(in, a->mesh, b->mesh, a->report.input_vertex_to_mesh_vertex,
                                      b->report.input_vertex_to_mesh_vertex, std::string("p2p")));
  }
  const SAC::Surface_map<Mesh>& map = corr ? corr->map() : *own;

  std::string kind;
  SAC::Ground_truth gt;
  py::list files;
  if (ground_truth.is_none() || (py::isinstance<py::str>(ground_truth) && ground_truth.cast<std::string>() == "identity")) {
    if (ns != nt)
      throw py::value_error("the meshes have " + std::to_string(ns) + " and " + std::to_string(nt) +
                            " vertices, so the identity ground truth does not apply: give ground_truth=FILE (a "
                            "vertex map), (ROWS_A, ROWS_B) or an array");
    kind = "identity";
    gt = SAC::identity_ground_truth(ns);
  } else if (is_path(ground_truth)) {
    kind = "vertex_map";
    files.append(path_string(ground_truth));
    gt = SAC::read_vertex_map_ground_truth(path_string(ground_truth), ns, nt);
  } else if ((py::isinstance<py::tuple>(ground_truth) || py::isinstance<py::list>(ground_truth)) &&
             py::len(ground_truth) == 2 && is_path(py::object(ground_truth[py::int_(0)])) &&
             is_path(py::object(ground_truth[py::int_(1)]))) {
    kind = "rows";
    const std::string fa = path_string(py::object(ground_truth[py::int_(0)]));
    const std::string fb = path_string(py::object(ground_truth[py::int_(1)]));
    files.append(fa);
    files.append(fb);
    gt = SAC::read_row_ground_truth(fa, fb, ns, nt);
  } else {
    py::array arr = py::module_::import("numpy").attr("asarray")(ground_truth);
    if (arr.ndim() == 1) {
      kind = "vertex_map";
      const std::vector<long long> v = index_vector(arr, "ground_truth");
      if (v.size() > ns)
        throw py::value_error("ground_truth has " + std::to_string(v.size()) + " entries for " + std::to_string(ns) +
                              " source vertices");
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (v[i] < 0 || std::size_t(v[i]) >= nt)
          throw py::value_error("ground_truth maps vertex " + std::to_string(i) + " to " + std::to_string(v[i]) +
                                ", outside [0, " + std::to_string(nt) + ")");
        SAC::Ground_truth_pair q;
        q.source = i;
        q.target = std::size_t(v[i]);
        gt.pairs.push_back(q);
      }
    } else if (arr.ndim() == 2 && arr.shape(1) == 2) {
      kind = "pairs";
      Vertex_pairs v;
      from_python(arr, v, "ground_truth");
      for (const auto& [s, t] : v) {
        if (s >= ns || t >= nt)
          throw py::value_error("ground_truth pair (" + std::to_string(s) + ", " + std::to_string(t) +
                                ") is outside the meshes");
        SAC::Ground_truth_pair q;
        q.source = s;
        q.target = t;
        gt.pairs.push_back(q);
      }
    } else
      throw py::value_error("ground_truth must be 'identity', a vertex-map file, (ROWS_A, ROWS_B) files, a 1-D vertex "
                            "map or a k x 2 array of vertex pairs");
  }
  if (!sym_info.is_none()) {
    if (kind != "rows")
      throw py::value_error("sym_info names rows of the ground_truth=(ROWS_A, ROWS_B) files; with a dense ground "
                            "truth give the target's symmetry as sym_map");
    SAC::read_symmetry_ground_truth(path_string(sym_info), gt);
  }
  if (!sym_map.is_none()) {
    if (is_path(sym_map))
      SAC::read_symmetry_map(path_string(sym_map), gt, nt);
    else {
      const std::vector<long long> mirror = index_vector(sym_map, "sym_map");
      if (mirror.size() != nt)
        throw py::value_error("sym_map has " + std::to_string(mirror.size()) + " entries for " + std::to_string(nt) +
                              " target vertices");
      for (long long x : mirror)
        if (x < 0 || std::size_t(x) >= nt)
          throw py::value_error("sym_map has vertex " + std::to_string(x) + ", outside [0, " + std::to_string(nt) + ")");
      for (SAC::Ground_truth_pair& q : gt.pairs)
        q.mirror = std::size_t(mirror[q.target]);
    }
  }
  const std::size_t number_of_ground_truth_pairs = gt.size();
  if (pairs == "400")
    gt = SAC::evenly_chosen_pairs(gt, 400);
  else if (pairs == "400-truncated")
    gt = SAC::evenly_chosen_pairs(gt, 400, SAC::Index_rounding::truncated);
  const SAC::Ground_truth chosen = gt;
  std::vector<std::size_t> kept;
  std::size_t dropped = 0;
  gt = SAC::to_mesh_vertices(chosen, a->report.input_vertex_to_mesh_vertex, b->report.input_vertex_to_mesh_vertex,
                             &dropped, &kept);
  const SAC::Correspondence_errors errors = compute(threads, [&] {
    return geodesics == "heat" ? SAC::correspondence_errors(map, gt, SAC::Heat_method_geodesics())
                               : SAC::correspondence_errors(map, gt, SAC::Edge_graph_dijkstra());
  });
  const SAC::Error_summary summary = SAC::summarize_errors(errors.errors);

  py::dict out;
  out["ground_truth"] = kind;
  out["ground_truth_files"] = files;
  out["pairs"] = pairs;
  out["geodesics"] = geodesics;
  out["number_of_ground_truth_pairs"] = number_of_ground_truth_pairs;
  out["number_of_pairs"] = summary.number_of_pairs;
  out["dropped_pairs"] = dropped;
  out["sqrt_target_area"] = errors.sqrt_target_area;
  for (auto item : error_summary(summary))
    out[item.first] = item.second;
  out["errors"] = py::array_t<double>(py::ssize_t(errors.errors.size()), errors.errors.data());
  std::vector<Index> evaluated;
  for (std::size_t k : kept)
    evaluated.insert(evaluated.end(), {Index(chosen.pairs[k].source), Index(chosen.pairs[k].target)});
  out["evaluated_pairs"] = py::array_t<Index>({py::ssize_t(kept.size()), py::ssize_t(2)}, evaluated.data());
  if (!errors.flip_tolerant_errors.empty()) {
    py::dict flip = error_summary(SAC::summarize_errors(errors.flip_tolerant_errors));
    flip["errors"] = py::array_t<double>(py::ssize_t(errors.flip_tolerant_errors.size()), errors.flip_tolerant_errors.data());
    out["flip_tolerant"] = flip;
  }
  return out;
}

// --- documentation ------------------------------------------------------------------------------

std::string parameter_doc(unsigned groups)
{
  std::ostringstream s;
  const Params defaults;
  for (const Parameter& e : parameter_table())
    if (e.groups & groups)
      s << "    " << e.name << "=" << py::repr(e.get(defaults)).cast<std::string>() << "  (" << e.type << ")\n";
  s << "    threads=None  (int: at most this many threads, as the CLI's --threads; None: every core)\n";
  return s.str();
}

std::string with_parameters(const std::string& text, unsigned groups, const std::string& note = "")
{
  return text + "\nKeyword arguments (the C++ named parameters; defaults from the settings structs" + note + "):\n" +
         parameter_doc(groups);
}

} // namespace

PYBIND11_MODULE(symaxis, m)
{
  m.doc() =
    "symaxis: dense correspondences between two surfaces through their reflective symmetry axis curves\n"
    "(Liu, Kim and Funkhouser, SGP 2012), the Python interface of the CGAL package\n"
    "Symmetry_axis_correspondence.\n\n"
    "    V, F = symaxis.read_mesh('camel.off')\n"
    "    c = symaxis.find_surface_correspondence(symaxis.read_mesh('camel.off'), symaxis.read_mesh('cow.off'))\n"
    "    c.p2p          # the cow vertex of each camel vertex (as symaxis map's p2p.txt)\n\n"
    "Meshes are (V, F) tuples (float64 n x 3, int64 m x 3) or Analysis objects; every vertex index taken or\n"
    "returned is a vertex of the file (a row of V). Keyword arguments are the C++ named parameters with the\n"
    "defaults of the settings structs (symaxis.parameters() lists them). The manual's page \"Using the\n"
    "package from Python\" describes every function.";
  m.attr("__version__") = SYMAXIS_VERSION;
  m.attr("cgal_version") = CGAL_VERSION_STR;

  // the exceptions: InputError(ValueError) with file, line, problem; NoSymmetryError(RuntimeError)
  py::dict scope;
  scope["__name__"] = "symaxis";
  py::exec(R"(
class InputError(ValueError):
    """An input that cannot be used: the exception of the C++ Input_error, with its message.

    file: the file at fault (None for arrays); line: the 1-based line of the file at fault, or None;
    problem: the kind of problem, the name of its Input_problem ('missing_file', 'unreadable_file',
    'unknown_format', 'no_faces', 'invalid_coordinate', 'index_out_of_range', 'invalid_face', 'zero_area',
    'unsupported_surface')."""
    def __init__(self, message, file=None, line=None, problem=None):
        super().__init__(message)
        self.file = file
        self.line = line
        self.problem = problem

class NoSymmetryError(RuntimeError):
    """A surface has no reflective symmetry axis (the C++ No_symmetry_error; symaxis map's exit code 3).

    surface: 0 for the source, 1 for the target. blended_intrinsic_map() maps such surfaces."""
    def __init__(self, message, surface=None):
        super().__init__(message)
        self.surface = surface
)",
           scope);
  scope["InputError"].attr("__module__") = "symaxis";
  scope["NoSymmetryError"].attr("__module__") = "symaxis";
  m.attr("InputError") = scope["InputError"];
  m.attr("NoSymmetryError") = scope["NoSymmetryError"];
  input_error_class = py::object(scope["InputError"]).release().ptr();
  no_symmetry_error_class = py::object(scope["NoSymmetryError"]).release().ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p)
        std::rethrow_exception(p);
    } catch (const SAC::Input_error& e) {
      std::string message = e.what();
      if (!e.file().empty() && message.compare(0, e.file().size() + 2, e.file() + ": ") == 0)
        message = message.substr(e.file().size() + 2);
      py::object line = py::none();
      std::smatch match;
      static const std::regex at_line("^line ([0-9]+)[: ]");
      if (std::regex_search(message, match, at_line))
        line = py::int_(std::stoll(match[1].str()));
      py::object file = e.file().empty() ? py::object(py::none()) : py::object(py::str(e.file()));
      py::object error = py::reinterpret_borrow<py::object>(input_error_class)(e.what(), file, line,
                                                                               SAC::to_string(e.problem()));
      PyErr_SetObject(input_error_class, error.ptr());
    } catch (const SAC::No_symmetry_error& e) {
      py::object error = py::reinterpret_borrow<py::object>(no_symmetry_error_class)(e.what(), e.surface());
      PyErr_SetObject(no_symmetry_error_class, error.ptr());
    }
  });

  // --- classes
  py::class_<Axis_data, Axis_ptr>(m, "Axis",
                                  "A reflective symmetry axis of a surface, as `symaxis axes` writes it in axes.json.\n\n"
                                  "kind: 'extrinsic' (a plane) or 'intrinsic'; quality: QAxis; length: of the polyline;\n"
                                  "plane: None or a dict (normal, offset, delta, delta_before_refinement, accepted);\n"
                                  "points: the closed polyline (k x 3, first point not repeated); vertices: the loop as\n"
                                  "file vertex ids (axes.json's input_vertex_ids); symmetry_map: the image of every file\n"
                                  "vertex under the axis's self-map (symmetry_map.txt).")
    .def_property_readonly("kind", [](const Axis_data& a) { return std::string(SAC::to_string(a.kind)); })
    .def_property_readonly("quality", [](const Axis_data& a) { return a.quality; })
    .def_property_readonly("length", [](const Axis_data& a) { return a.length; })
    .def_property_readonly("plane",
                           [](const Axis_data& a) -> py::object {
                             if (!a.plane)
                               return py::none();
                             py::dict d;
                             d["normal"] = py::array_t<double>(3, a.plane->normal.data());
                             d["offset"] = a.plane->offset;
                             d["delta"] = a.plane->delta;
                             d["delta_before_refinement"] = a.plane->delta_before_refinement;
                             d["accepted"] = a.plane->accepted;
                             return std::move(d);
                           })
    .def_property_readonly("points", [](py::object self) { return view(self.cast<const Axis_data&>().points, 3, self); })
    .def_property_readonly("vertices", [](py::object self) { return view(self.cast<const Axis_data&>().vertices, 0, self); })
    .def_property_readonly("symmetry_map",
                           [](py::object self) { return view(self.cast<const Axis_data&>().symmetry_map, 0, self); })
    .def("__repr__", [](const Axis_data& a) {
      std::ostringstream s;
      s << "<symaxis.Axis " << SAC::to_string(a.kind) << ", quality " << a.quality << ", " << a.vertices.size()
        << " vertices>";
      return s.str();
    });

  py::class_<Analysis_data, Analysis_ptr>(
    m, "Analysis",
    "The per-surface part of the method (C++ Surface_analysis): work mesh, geodesics, features, flattening,\n"
    "symmetry axes and their descriptors, computed once by analyze() and reused for every pair the surface\n"
    "is in. save(path) writes it to a file that load_analysis() reads back, for this surface and these\n"
    "parameters only (the file records a hash of the arrays and every per-surface parameter).")
    .def("save", &save_analysis, py::arg("path"),
         "save(path): writes the analysis (the package's binary format of saved analyses, as symaxis analyze)")
    .def_property_readonly("mesh", [](const Analysis_data& a) { return mesh_arrays(a.mesh); },
                           "the (V, F) arrays of the surface")
    .def_property_readonly("name", [](const Analysis_data& a) { return a.mesh->name; })
    .def_property_readonly("axes",
                           [](const Analysis_data& a) {
                             std::vector<Axis_ptr> axes;
                             for (const auto& x : a.analysis->axes())
                               axes.push_back(make_axis(x, a.analysis->work_mesh(), *a.mesh));
                             return axes_list(axes);
                           },
                           "the symmetry axes, best first (Axis objects)")
    .def_property_readonly("number_of_work_vertices",
                           [](const Analysis_data& a) { return num_vertices(a.analysis->work_mesh().mesh()); })
    .def_property_readonly("timings", [](const Analysis_data& a) { return timings_dict(a.analysis->timings()); },
                           "seconds of each step")
    .def_property_readonly("parameters",
                           [](const Analysis_data& a) {
                             py::dict d;
                             for (const Parameter& e : parameter_table())
                               if (e.groups & g_analysis)
                                 d[e.name] = e.get(a.params);
                             return d;
                           },
                           "the per-surface parameters it was computed with")
    .def("__repr__", [](const Analysis_data& a) {
      std::ostringstream s;
      s << "<symaxis.Analysis " << (a.mesh->name.empty() ? std::string("(arrays)") : a.mesh->name) << ": "
        << a.mesh->number_of_file_vertices() << " vertices, work mesh " << num_vertices(a.analysis->work_mesh().mesh())
        << ", " << a.analysis->axes().size() << (a.analysis->axes().size() == 1 ? " axis>" : " axes>");
      return s.str();
    });

  py::class_<Alignment_data, Alignment_ptr>(
    m, "Alignment",
    "The alignment of a symmetry axis of each surface (C++ Axis_alignment): axis_a and axis_b (their\n"
    "positions among the analyses' axes), reversed, turned_by_curvature (the direction chosen by the\n"
    "curvature profiles, curvature_direction_margin), start, cost (the edit distance D), score (Q),\n"
    "sample_pairs (k x 2 axis samples), vertex_pairs (the axis correspondences as file vertex ids, k x 2),\n"
    "axes (the two Axis objects), candidates (the best alignment of every pair of axes) and timings.")
    .def_property_readonly("axis_a", [](const Alignment_data& a) { return a.alignment.axis_1; })
    .def_property_readonly("axis_b", [](const Alignment_data& a) { return a.alignment.axis_2; })
    .def_property_readonly("reversed", [](const Alignment_data& a) { return a.alignment.reversed; })
    .def_property_readonly("turned_by_curvature", [](const Alignment_data& a) { return a.alignment.turned_by_curvature; })
    .def_property_readonly("start", [](const Alignment_data& a) { return a.alignment.start; })
    .def_property_readonly("cost", [](const Alignment_data& a) { return a.alignment.cost; })
    .def_property_readonly("score", [](const Alignment_data& a) { return a.alignment.score; })
    .def_property_readonly("number_of_samples",
                           [](const Alignment_data& a) {
                             return py::make_tuple(a.alignment.number_of_samples_1, a.alignment.number_of_samples_2);
                           })
    .def_property_readonly("sample_pairs",
                           [](py::object self) { return view(self.cast<const Alignment_data&>().sample_pairs, 2, self); })
    .def_property_readonly("vertex_pairs",
                           [](py::object self) { return view(self.cast<const Alignment_data&>().vertex_pairs, 2, self); })
    .def_property_readonly("axes", [](const Alignment_data& a) { return py::make_tuple(a.axis_a, a.axis_b); })
    .def_property_readonly("candidates",
                           [](const Alignment_data& a) {
                             py::list out;
                             for (const auto& c : a.alignment.candidates) {
                               py::dict d;
                               d["axis_a"] = c.axis_1;
                               d["axis_b"] = c.axis_2;
                               d["reversed"] = c.reversed;
                               d["start"] = c.start;
                               d["cost"] = c.cost;
                               d["score"] = c.score;
                               out.append(d);
                             }
                             return out;
                           })
    .def_property_readonly("timings", [](const Alignment_data& a) { return timings_dict(a.alignment.timings); })
    .def("__repr__", [](const Alignment_data& a) {
      std::ostringstream s;
      s << "<symaxis.Alignment axis " << a.alignment.axis_1 << " with axis " << a.alignment.axis_2
        << (a.alignment.reversed ? " backwards" : " forwards") << ", cost " << a.alignment.cost << ", "
        << a.vertex_pairs.size() / 2 << " vertex pairs>";
      return s.str();
    });

  py::class_<Correspondence_data, Correspondence_ptr>(
    m, "Correspondence",
    "A dense map from the source surface A to the target B, by file vertex of A (the columns of symaxis\n"
    "map's map.txt):\n"
    "  p2p          int64 (n_A,): the target vertex nearest to the image of each source vertex (p2p.txt)\n"
    "  faces        int64 (n_A,): the target face of the image, a row of B's F\n"
    "  barycentric  float64 (n_A, 3): the weights of the image in that face, in the order of the row of F\n"
    "  method       'symaxis' or 'bim': the method whose map was kept\n"
    "  confidence   its confidence; symmetry_axis_confidence, bim_confidence (None when not computed)\n"
    "  map_disagreement  the mean distance between the two maps' images over sqrt(area) (None when not both)\n"
    "  axes         (Axis of A, Axis of B) aligned by the symmetry-axis method, or None\n"
    "  axis_correspondences, feature_pairs  k x 2 file vertex ids (A, B); feature_pair_costs\n"
    "  timings      dict: seconds of each step ('A: ...' and 'B: ...' per surface)\n"
    "  summary()    the dict of symaxis map's summary.json\n"
    "  verdict      'good', 'doubtful' or 'failed': how far the map can be trusted; reasons, its reasons\n"
    "  quality      the quality object of summary.json (score, measures, verdict, reasons)\n"
    "  vertex_quality  float64 (n_A,): the reliability of each source vertex in [0, 1] (vertex_quality.txt)")
    .def_property_readonly("verdict",
                           [](const Correspondence_data& c) { return std::string(SAC::map_verdict_name(c.quality.quality.verdict)); })
    .def_property_readonly("reasons", [](const Correspondence_data& c) { return c.quality.quality.reasons; })
    .def_property_readonly("quality",
                           [](const Correspondence_data& c) {
                             return py::module_::import("json").attr("loads")(symaxis::quality_json(c.quality));
                           })
    .def_property_readonly("vertex_quality",
                           [](const Correspondence_data& c) {
                             const std::vector<double> q = c.file_vertex_quality();
                             py::array_t<double> out(py::ssize_t(q.size()));
                             std::copy(q.begin(), q.end(), out.mutable_data());
                             return out;
                           })
    .def_property_readonly("p2p", [](py::object self) { return view(self.cast<const Correspondence_data&>().p2p, 0, self); })
    .def_property_readonly("faces",
                           [](py::object self) { return view(self.cast<const Correspondence_data&>().faces, 0, self); })
    .def_property_readonly("barycentric",
                           [](py::object self) { return view(self.cast<const Correspondence_data&>().barycentric, 3, self); })
    .def_property_readonly("method",
                           [](const Correspondence_data& c) {
                             return std::string(c.symaxis ? SAC::to_string(c.symaxis->method) : "bim");
                           })
    .def_property_readonly("confidence",
                           [](const Correspondence_data& c) { return c.symaxis ? c.symaxis->confidence : c.bim->mean_confidence; })
    .def_property_readonly("symmetry_axis_confidence",
                           [](const Correspondence_data& c) -> py::object {
                             if (!c.symaxis)
                               return py::none();
                             return py::float_(c.symaxis->symmetry_axis_confidence);
                           })
    .def_property_readonly("bim_confidence",
                           [](const Correspondence_data& c) -> py::object {
                             if (!c.symaxis)
                               return py::float_(c.bim->mean_confidence);
                             if (c.symaxis->blended_intrinsic_map_confidence < 0)
                               return py::none();
                             return py::float_(c.symaxis->blended_intrinsic_map_confidence);
                           })
    .def_property_readonly("map_disagreement",
                           [](const Correspondence_data& c) -> py::object {
                             if (!c.symaxis || c.symaxis->map_disagreement < 0)
                               return py::none();
                             return py::float_(c.symaxis->map_disagreement);
                           })
    .def_property_readonly("axes",
                           [](const Correspondence_data& c) -> py::object {
                             if (!c.symaxis)
                               return py::none();
                             return py::make_tuple(c.axis_a, c.axis_b);
                           })
    .def_property_readonly("axis_correspondences",
                           [](py::object self) { return view(self.cast<const Correspondence_data&>().axis_pairs, 2, self); })
    .def_property_readonly("feature_pairs",
                           [](py::object self) {
                             const auto& c = self.cast<const Correspondence_data&>();
                             if (c.feature_pairs.empty())
                               return py::array(py::array_t<Index>(std::vector<py::ssize_t>{0, 2}));
                             return view(c.feature_pairs, 2, self);
                           })
    .def_property_readonly("feature_pair_costs",
                           [](py::object self) {
                             return view(self.cast<const Correspondence_data&>().feature_pair_costs, 0, self);
                           })
    .def_property_readonly("timings", [](const Correspondence_data& c) { return timings_dict(c.timings); })
    .def_property_readonly("source", [](const Correspondence_data& c) { return mesh_arrays(c.a); },
                           "the (V, F) arrays of the source")
    .def_property_readonly("target", [](const Correspondence_data& c) { return mesh_arrays(c.b); },
                           "the (V, F) arrays of the target")
    .def("summary",
         [](const Correspondence_data& c) {
           return py::module_::import("json").attr("loads")(c.summary_json());
         },
         "The dict of summary.json as `symaxis map` writes it (the same builder), without the CLI's own steps\n"
         "'read' and 'write' in its timings; source and target are the files read (empty for arrays).")
    .def("__len__", [](const Correspondence_data& c) { return c.p2p.size(); })
    .def("__repr__", [](const Correspondence_data& c) {
      std::ostringstream s;
      s << "<symaxis.Correspondence " << (c.symaxis ? SAC::to_string(c.symaxis->method) : "bim") << ", confidence "
        << std::setprecision(3) << (c.symaxis ? c.symaxis->confidence : c.bim->mean_confidence) << ", " << c.p2p.size()
        << " -> " << c.b->number_of_file_vertices() << " vertices>";
      return s.str();
    });

  // --- functions
  m.def(
    "read_mesh",
    [](py::object path) {
      const std::string file = path_string(path);
      Mesh_ptr mesh;
      {
        py::gil_scoped_release release;
        mesh = read_mesh_file(file, file);
      }
      return mesh_arrays(mesh);
    },
    py::arg("path"),
    "read_mesh(path) -> (V, F)\n\n"
    "Reads an OFF, OBJ, PLY or STL mesh or polygon soup with the package's reader read_input(): V (float64\n"
    "n x 3) the file's points in file order, F (int64 m x 3) the triangles of the mesh read (polygons\n"
    "triangulated, degenerate and duplicate faces dropped, oriented, outward for a closed surface), as file\n"
    "vertex ids; a split non-manifold vertex keeps its file id. Both arrays are read-only views of the mesh\n"
    "read, which the other functions reuse as it is (np.array(V) makes a copy that is read again).\n"
    "Raises InputError (file, line, problem) with read_input()'s message on bad input.");

  m.def(
    "analyze",
    [](py::object V, py::object F, py::kwargs kw) {
      const Params p = parse_parameters(kw, g_analysis, "analyze");
      return analyze_mesh(mesh_argument(V, F, "V"), p);
    },
    py::arg("V"), py::arg("F") = py::none(),
    with_parameters("analyze(V, F, **params) -> Analysis   (or analyze((V, F), **params))\n\n"
                    "The per-surface part of the method (C++ Surface_analysis), reusable across pairs: give the\n"
                    "Analysis to find_surface_correspondence(), align_symmetry_axes() or blended_intrinsic_map().\n"
                    "Analysis.save(path) and load_analysis(path, V, F) keep it in a file.\n",
                    g_analysis)
      .c_str());

  m.def(
    "load_analysis",
    [](const std::string& path, py::object V, py::object F, py::kwargs kw) {
      const Params p = parse_parameters(kw, g_analysis, "load_analysis");
      return load_analysis(path, mesh_argument(V, F, "V"), p);
    },
    py::arg("path"), py::arg("V"), py::arg("F") = py::none(),
    with_parameters("load_analysis(path, V, F, **params) -> Analysis   (or load_analysis(path, (V, F), **params))\n\n"
                    "The Analysis that Analysis.save(path) wrote, for the same arrays and parameters: the maps\n"
                    "found from it are those of the analysis saved, bit for bit. Raises ValueError when the file\n"
                    "is not an analysis, of another version, truncated, corrupted, made with other parameters\n"
                    "or from other arrays.\n",
                    g_analysis)
      .c_str());

  m.def(
    "extract_symmetry_axes",
    [](py::object V, py::object F, py::kwargs kw) {
      const Params p = parse_parameters(kw, g_work | g_features | g_axes, "extract_symmetry_axes");
      const Mesh_ptr mesh = mesh_argument(V, F, "V");
      std::vector<Axis_ptr> axes = compute(p.threads, [&] {
        return with_named_parameters(p, [&](const auto& np) {
          const SAC::Surface_symmetry_axes<Mesh> found = symaxis::naming_file(
            mesh->name, [&] { return SAC::extract_surface_symmetry_axes(mesh->mesh, np); });
          std::vector<Axis_ptr> out;
          for (const auto& a : found.axes)
            out.push_back(make_axis(a, *found.work_mesh, *mesh));
          return out;
        });
      });
      return axes_list(axes);
    },
    py::arg("V"), py::arg("F") = py::none(),
    with_parameters("extract_symmetry_axes(V, F, **params) -> list of Axis, best first\n\n"
                    "The reflective symmetry axes of a surface, as `symaxis axes` finds them (C++\n"
                    "extract_surface_symmetry_axes(): planes, or intrinsic self-maps when no plane is accepted;\n"
                    "a surface of higher genus is searched again on its genus-zero wrap). Empty when the surface\n"
                    "has no reflective symmetry.\n",
                    g_work | g_features | g_axes)
      .c_str());

  m.def(
    "align_symmetry_axes",
    [](py::object A, py::object B, py::kwargs kw) {
      const unsigned allowed = pair_groups(A, B, g_alignment, g_analysis);
      for (const char* name : {"blended_intrinsic_map_fallback", "fallback_disagreement"})
        if (kw.contains(name))
          throw py::type_error(std::string("align_symmetry_axes() got an unexpected keyword argument '") + name + "'");
      Params p = parse_parameters(kw, allowed | g_correspondence, "align_symmetry_axes", g_analysis);
      Analysis_ptr a, b;
      std::tie(a, b) = analyses_of(A, B, p);
      require_axes(*a, *b);
      const Vertex_pairs landmarks = to_mesh_pairs(p.correspondence.axis_landmarks, *a->mesh, *b->mesh, "axis_landmarks");
      SAC::Axis_alignment al = compute(p.threads, [&] {
        return with_named_parameters(p, [&](const auto& np) {
          return landmarks.empty() ? SAC::align_symmetry_axes(*a->analysis, *b->analysis, np)
                                   : SAC::align_symmetry_axes_through_landmarks(*a->analysis, *b->analysis, landmarks, np);
        });
      });
      return make_alignment(std::move(al), *a, *b);
    },
    py::arg("A"), py::arg("B"),
    with_parameters("align_symmetry_axes(A, B, **params) -> Alignment\n\n"
                    "The optimal alignment of a symmetry axis of A with one of B (C++ align_symmetry_axes() on\n"
                    "the analyses' descriptors; with axis_landmarks, k x 2 file vertex ids of points on the\n"
                    "axes, align_symmetry_axes_through_landmarks()). A and B: (V, F) tuples or Analysis objects.\n"
                    "Raises NoSymmetryError when a surface has no axis.\n",
                    g_alignment | g_analysis,
                    "; those of analyze() only when A and B are (V, F) tuples; axis_landmarks=[]")
      .c_str());

  m.def("find_surface_correspondence", &correspond, py::arg("A"), py::arg("B"),
        with_parameters("find_surface_correspondence(A, B, **params) -> Correspondence\n\n"
                        "The dense map from A to B by the symmetry-axis method (C++ find_surface_correspondence()):\n"
                        "the analyses (computed at once unless A and B are Analysis objects), the alignment of the\n"
                        "axes, their extrapolation, and the pair's Blended Intrinsic Maps kept instead when more\n"
                        "confident (blended_intrinsic_map_fallback). On read_mesh() results it is the map of\n"
                        "`symaxis map A B` (p2p equals its p2p.txt). axis_landmarks and given_feature_pairs are\n"
                        "k x 2 arrays of file vertex ids (A, B). Raises NoSymmetryError when a surface has no axis,\n"
                        "InputError when it cannot have a genus-zero work mesh.\n",
                        g_analysis | g_pair, "; those of analyze() only when A and B are (V, F) tuples")
          .c_str());

  m.def("blended_intrinsic_map", &blend, py::arg("A"), py::arg("B"),
        with_parameters("blended_intrinsic_map(A, B, **params) -> Correspondence (method 'bim')\n\n"
                        "The Blended Intrinsic Maps of Kim, Lipman and Funkhouser (C++ blended_intrinsic_map()),\n"
                        "which need no symmetry: `symaxis map A B --method bim`. A and B: (V, F) tuples (work meshes\n"
                        "and conformal analyses built, no axes) or Analysis objects (theirs reused).\n",
                        g_work | g_features | g_dense | g_bim, "; those of the work mesh only for (V, F) tuples")
          .c_str());

  m.def(
    "transfer",
    [](const Correspondence_data& c, py::object values, const std::string& mode, bool pull) {
      return transfer(c, values, mode, pull);
    },
    py::arg("correspondence"), py::arg("values"), py::arg("mode") = "interpolate", py::arg("pull") = false,
    "transfer(correspondence, values, mode='interpolate', pull=False) -> array\n\n"
    "Carries per-vertex values (one row per file vertex: scalars, colours, labels, any trailing shape)\n"
    "through the map, as `symaxis transfer` does:\n"
    "  pull=False: values of the source onto the target (one row per target vertex).\n"
    "    'interpolate': each target vertex is located in the images of the source's triangles and takes\n"
    "    the interpolated value there (symaxis transfer --colors/--scalars); 'nearest': it takes the value\n"
    "    of the source vertex whose image is nearest (C++ Surface_map::push_forward()).\n"
    "  pull=True: values of the target back onto the source (one row per source vertex).\n"
    "    'interpolate': the barycentric interpolation at each image (Surface_map::pull_back());\n"
    "    'nearest': the value of the target vertex nearest to the image (Surface_map::pull_back_nearest()).\n"
    "'interpolate' returns float64; 'nearest' keeps the dtype of values (labels stay integers).");

  m.def("evaluate", &evaluate, py::arg("map"), py::arg("A") = py::none(), py::arg("B") = py::none(),
        py::arg("ground_truth") = py::none(), py::arg("pairs") = "400", py::arg("geodesics") = "heat",
        py::arg("sym_info") = py::none(), py::arg("sym_map") = py::none(), py::arg("threads") = py::none(),
        "evaluate(map, A=None, B=None, ground_truth=None, pairs='400', geodesics='heat', sym_info=None,\n"
        "         sym_map=None, threads=None) -> dict\n\n"
        "The errors of a map under the Surface Correspondence Benchmark's protocol, as `symaxis eval`:\n"
        "for each ground-truth pair (p, q), the geodesic distance on B between the image of p and q over\n"
        "sqrt(area(B)). map: a Correspondence (A and B then default to its meshes) or a p2p array (one\n"
        "target vertex per source vertex, read as symaxis eval reads p2p.txt). ground_truth: None or\n"
        "'identity' (vertex i <-> i; the default when A and B have as many vertices), a vertex-map file (line\n"
        "i: the target of source vertex i, --gt-map), (ROWS_A, ROWS_B) files of corresponding rows (--gt-rows,\n"
        "e.g. the benchmark's .vts), a 1-D vertex-map array or a k x 2 array of vertex pairs. pairs: 'all',\n"
        "'400' (400 evenly chosen, the protocol) or '400-truncated'; geodesics: 'heat' or 'dijkstra';\n"
        "sym_info (a .sym.info over the rows) or sym_map (the target's symmetry, a file or an array) add\n"
        "the flip-tolerant errors. Returns the fields of eval.json (mean, median, fraction_below, ...), with\n"
        "'errors', 'evaluated_pairs' (file vertex ids) and 'curve' (threshold, fraction) as arrays.");

  m.def(
    "parameters",
    [](py::object function) {
      unsigned groups = g_analysis | g_pair;
      if (!function.is_none()) {
        const std::string f = function.cast<std::string>();
        if (f == "analyze")
          groups = g_analysis;
        else if (f == "extract_symmetry_axes")
          groups = g_work | g_features | g_axes;
        else if (f == "align_symmetry_axes")
          groups = g_analysis | g_alignment;
        else if (f == "blended_intrinsic_map")
          groups = g_work | g_features | g_dense | g_bim;
        else if (f != "find_surface_correspondence")
          throw py::value_error("no function '" + f + "' takes named parameters");
      }
      const Params defaults;
      py::dict d;
      for (const Parameter& e : parameter_table())
        if (e.groups & groups)
          d[e.name] = e.get(defaults);
      if (function.is_none() || function.cast<std::string>() == "align_symmetry_axes")
        if (!d.contains("axis_landmarks"))
          d["axis_landmarks"] = to_python(defaults.correspondence.axis_landmarks);
      return d;
    },
    py::arg("function") = py::none(),
    "parameters(function=None) -> dict\n\n"
    "The keyword arguments a function takes (all of them when function is None) with their defaults, read\n"
    "from the C++ settings structs; `threads` is taken by every computing function besides.");
}
