// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_READ_INPUT_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_READ_INPUT_H

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Mesh_classification.h>
#include <CGAL/Symmetry_axis_correspondence/internal/input_diagnosis.h>
#include <CGAL/Symmetry_axis_correspondence/internal/soup_repair.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief What `read_input()` found in a file and what it changed to make a triangle mesh.
struct Input_report
{
  /// value of `input_vertex_to_mesh_vertex` for an input point that no face uses.
  static constexpr std::size_t no_vertex = std::numeric_limits<std::size_t>::max();

  std::string file;                          ///< the file read
  std::string format;                        ///< "OFF", "OBJ", "PLY" or "STL"
  std::size_t number_of_input_points = 0;    ///< points in the file
  std::size_t number_of_input_polygons = 0;  ///< polygons in the file
  std::size_t number_of_polygons_triangulated = 0; ///< polygons of more than 3 vertices split
  std::size_t number_of_merged_points = 0;   ///< points merged with an identical earlier point
  std::size_t number_of_degenerate_faces_removed = 0; ///< faces with repeated or collinear corners
  std::size_t number_of_duplicate_faces_removed = 0;  ///< faces on the same corners as another
  std::size_t number_of_points_duplicated = 0; ///< points split to orient a non-manifold soup
  bool consistently_orientable = true;        ///< the soup could be oriented without splitting
  double area = 0;                            ///< total area of the triangles
  Mesh_classification classification;         ///< topology of the cleaned triangle soup
  /// Topology of the mesh built from it: the same, except that non-manifold vertices were
  /// split into one vertex per fan (a closed surface pinched at a vertex becomes manifold).
  Mesh_classification mesh_classification;
  /// For input point `i` (0-based, in file order): the index of the mesh vertex at its position
  /// (`get(CGAL::vertex_index, tm, v)` order), or `no_vertex` when no face uses it.
  std::vector<std::size_t> input_vertex_to_mesh_vertex;
  /// For mesh vertex `v` (`get(CGAL::vertex_index, tm, v)` order): the 0-based id in the file
  /// of its point, always valid: the first of the file points merged into it, and for a copy
  /// made when a non-manifold vertex was split, the id of the file point it was made from.
  std::vector<std::size_t> mesh_vertex_to_input_vertex;
  /// Coordinates of every input point, in file order (needed for unreferenced points).
  std::vector<std::array<double, 3>> input_points;
  /// Wall-clock seconds of each step, in order.
  std::vector<std::pair<std::string, double>> timings;

  /// true when the mesh can be used as a work mesh without shrink-wrapping.
  /// \returns `true` when the mesh can be used as a work mesh without shrink-wrapping
  bool is_closed_genus_zero_manifold() const
  {
    return mesh_classification.is_closed_genus_zero_manifold();
  }
};

namespace internal {

inline std::string lower_extension(const std::string& file)
{
  std::string ext = std::filesystem::path(file).extension().string();
  if (!ext.empty() && ext[0] == '.')
    ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// The largest number of corners of one polygon read from a file.
constexpr std::size_t max_polygon_corners = std::size_t(1) << 16;

// The allocator of a polygon's corners, whose max_size() is max_polygon_corners: CGAL's readers
// resize a polygon to the corner count a file announces before reading the corners, so that a
// corrupt count (a binary OFF face of 2^31 corners) throws std::length_error instead of
// allocating gigabytes.
template <class T>
struct Capped_allocator : std::allocator<T>
{
  template <class U>
  struct rebind
  {
    using other = Capped_allocator<U>;
  };
  Capped_allocator() = default;
  template <class U>
  Capped_allocator(const Capped_allocator<U>&) noexcept
  {}
  std::size_t max_size() const noexcept { return max_polygon_corners; }
};

using Polygon = std::vector<std::size_t, Capped_allocator<std::size_t>>;

// Reads `filename` when it is an ASCII OFF file of the plainest layout: the line "OFF", the line
// of the three counts, then one line of three coordinates per vertex and one line "n i_1 ... i_n"
// per face (3 <= n <= max_polygon_corners, indices in range), blank lines allowed, nothing else
// (no comment, colour, normal, sign '+', inf or nan). Those files read here in one pass over the
// file in memory (`std::from_chars`, correctly rounded as CGAL's stream reading is) to the same
// points and polygons as `CGAL::IO::read_polygon_soup()`, many times faster on large files.
// Returns false, `points` and `polygons` empty, for any other file: CGAL's reader reads it then.
template <class Point>
bool read_plain_off(const std::string& filename, std::vector<Point>& points,
                    std::vector<Polygon>& polygons)
{
  std::ifstream in(filename, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (!in || size < 4)
    return false;
  in.seekg(0);
  std::string text(std::size_t(size), '\0');
  if (!in.read(&text[0], size))
    return false;
  const char* p = text.data();
  const char* const end = p + text.size();
  auto skip_blanks = [&] {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r'))
      ++p;
  };
  auto end_of_line = [&] { // true at a line end (consumed) or the end of the file
    skip_blanks();
    if (p == end)
      return true;
    if (*p != '\n')
      return false;
    ++p;
    return true;
  };
  auto skip_blank_lines = [&] {
    for (;;) {
      const char* line = p;
      skip_blanks();
      if (p < end && *p == '\n') {
        ++p;
        continue;
      }
      p = line;
      return;
    }
  };
  auto read_count = [&](std::size_t& x) {
    skip_blanks();
    const auto r = std::from_chars(p, end, x);
    if (r.ec != std::errc() || r.ptr == p)
      return false;
    p = r.ptr;
    return true;
  };
  auto read_coordinate = [&](double& x) {
    skip_blanks();
    const char* digits = (p < end && *p == '-') ? p + 1 : p;
    if (digits == end || !(std::isdigit(static_cast<unsigned char>(*digits)) || *digits == '.'))
      return false; // inf, nan, '+' or no number
    const auto r = std::from_chars(p, end, x);
    if (r.ec != std::errc() || r.ptr == p)
      return false;
    p = r.ptr;
    return true;
  };
  auto give_up = [&] {
    points.clear();
    polygons.clear();
    return false;
  };
  if (text.compare(0, 3, "OFF") != 0)
    return false;
  p += 3;
  std::size_t nv = 0, nf = 0, ne = 0;
  if (!end_of_line())
    return false;
  skip_blank_lines();
  if (!read_count(nv) || !read_count(nf) || !read_count(ne) || !end_of_line())
    return false;
  // each vertex and face takes at least 6 characters: larger counts are CGAL's to diagnose
  if (nv > text.size() / 6 || nf > text.size() / 6)
    return false;
  points.reserve(nv);
  polygons.reserve(nf);
  for (std::size_t i = 0; i < nv; ++i) {
    double x, y, z;
    skip_blank_lines();
    if (!read_coordinate(x) || !read_coordinate(y) || !read_coordinate(z) || !end_of_line())
      return give_up();
    points.emplace_back(x, y, z);
  }
  for (std::size_t f = 0; f < nf; ++f) {
    std::size_t n = 0;
    skip_blank_lines();
    if (!read_count(n) || n < 3 || n > max_polygon_corners)
      return give_up();
    Polygon polygon(n);
    for (std::size_t k = 0; k < n; ++k)
      if (!read_count(polygon[k]) || polygon[k] >= nv)
        return give_up();
    if (!end_of_line())
      return give_up();
    polygons.push_back(std::move(polygon));
  }
  skip_blank_lines();
  skip_blanks();
  if (p != end)
    return give_up();
  return true;
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief reads a mesh or polygon soup from an OFF, OBJ, PLY or STL file into `tm`, validates
/// it, repairs what can be repaired and classifies the result.
///
/// Reading goes through `CGAL::IO::read_polygon_soup()` (ASCII OFF files of the plainest layout
/// through a faster reader that gives the same soup). Bad input throws `Input_error` whose
/// message names the file, the problem and the offending element: missing or unreadable file,
/// unknown format, counts or declarations that the file cannot back (a header announcing more
/// elements than its size holds, a face of more than 65536 vertices, a malformed colour of a
/// COFF file, a PLY property of an unknown type), no faces, NaN or infinite coordinates,
/// out-of-range indices, faces of fewer than three vertices, zero total area. Points with
/// identical coordinates are merged, polygons are triangulated (quads along their shorter
/// diagonal, polygons of up to 100 vertices by
/// `CGAL::Polygon_mesh_processing::triangulate_hole_polyline()`, larger ones and those through
/// the same point twice as a fan), and faces with repeated or collinear corners and duplicated
/// faces are dropped; the report counts each. The soup is then
/// oriented (`CGAL::Polygon_mesh_processing::orient_polygon_soup()`, which splits non-manifold
/// vertices; skipped when the soup is a consistently oriented manifold already) and built into
/// `tm`; a closed connected manifold is oriented outward. Time and memory are linear in the size
/// of the file but for sorts of its edges.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph`.
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters".
/// \param filename the file to read; the format is taken from its extension.
/// \param tm the output mesh; it is cleared first.
/// \param np optional named parameters among the following:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `WritablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the report of what was read, repaired and found.
/// \throws Input_error on bad input.
template <class TriangleMesh, class CGAL_NP_TEMPLATE_PARAMETERS>
Input_report read_input(const std::string& filename, TriangleMesh& tm,
                        const CGAL_NP_CLASS& np = CGAL::parameters::default_values())
{
  using VPM = typename CGAL::GetVertexPointMap<TriangleMesh, CGAL_NP_CLASS>::type;
  using Point = typename boost::property_traits<VPM>::value_type;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  namespace PMP = CGAL::Polygon_mesh_processing;

  Input_report report;
  report.file = filename;
  CGAL::Real_timer timer;
  timer.start();
  auto lap = [&](const char* step) {
    report.timings.emplace_back(step, timer.time());
    timer.reset();
  };
  auto fail = [&](Input_problem p, const std::string& message) -> void {
    throw Input_error(filename, p, message);
  };

  std::error_code ec;
  if (!std::filesystem::exists(filename, ec))
    fail(Input_problem::missing_file, "no such file");
  if (!std::filesystem::is_regular_file(filename, ec))
    fail(Input_problem::unreadable_file, "not a regular file");
  {
    std::ifstream probe(filename, std::ios::binary);
    if (!probe)
      fail(Input_problem::unreadable_file, "cannot open the file for reading");
    if (probe.peek() == std::ifstream::traits_type::eof())
      fail(Input_problem::unreadable_file, "the file is empty");
  }
  const std::string ext = internal::lower_extension(filename);
  if (ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
    fail(Input_problem::unknown_format,
         "unknown format '" + ext + "' (supported: .off, .obj, .ply, .stl)");
  report.format = ext;
  std::transform(report.format.begin(), report.format.end(), report.format.begin(),
                 [](unsigned char c) { return char(std::toupper(c)); });

  // counts and declarations that CGAL's readers would trust blindly are checked first
  const std::uintmax_t size = std::filesystem::file_size(filename, ec);
  if (auto d = internal::check_before_reading(filename, ext, ec ? 0 : size))
    fail(d->problem, d->message);
  std::vector<Point> points;
  std::vector<internal::Polygon> polygons;
  bool read_ok = false;
  try {
    read_ok = (ext == "off" && internal::read_plain_off(filename, points, polygons)) ||
              CGAL::IO::read_polygon_soup(filename, points, polygons, CGAL::parameters::verbose(false));
  } catch (const std::length_error&) { // a polygon longer than max_polygon_corners
    fail(Input_problem::unreadable_file, "a face has more than " +
                                           std::to_string(internal::max_polygon_corners) + " vertices");
  } catch (const std::bad_alloc&) {
    fail(Input_problem::unreadable_file, "the file announces more data than the memory can hold");
  }
  if (!read_ok) {
    if (auto d = internal::diagnose_text_file(filename, ext))
      fail(d->problem, d->message);
    if (ext == "stl")
      if (auto d = internal::diagnose_binary_stl(filename, ec ? 0 : size))
        fail(d->problem, d->message);
    fail(Input_problem::unreadable_file, "CGAL cannot parse the file as " + report.format);
  }
  lap("read");

  report.number_of_input_points = points.size();
  report.number_of_input_polygons = polygons.size();
  if (polygons.empty())
    fail(Input_problem::no_faces, "the file has " + std::to_string(points.size()) +
                                    " points but no faces");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(CGAL::to_double(p[k])))
        fail(Input_problem::invalid_coordinate,
             "vertex " + std::to_string(i) + " has a non-finite coordinate");
  }
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    if (polygons[f].size() < 3)
      fail(Input_problem::invalid_face, "face " + std::to_string(f) + " has " +
                                          std::to_string(polygons[f].size()) +
                                          " vertices (at least 3 needed)");
    for (std::size_t id : polygons[f])
      if (id >= points.size())
        fail(Input_problem::index_out_of_range,
             "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) +
               " but the file has " + std::to_string(points.size()) + " vertices");
  }
  report.input_points.reserve(points.size());
  for (const Point& p : points)
    report.input_points.push_back(
      {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  if (points.size() >= (std::size_t(1) << 32))
    fail(Input_problem::unreadable_file, "the file has " + std::to_string(points.size()) +
                                           " points (at most 2^32 - 1 are supported)");
  lap("validate");

  std::vector<Point> clean_points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> point_map;
  const internal::Soup_repair_counts counts =
    internal::repair_soup(points, polygons, clean_points, triangles, point_map);
  const std::size_t number_of_points = points.size();
  std::vector<Point>().swap(points); // the file's soup is not needed any more: free it now
  std::vector<internal::Polygon>().swap(polygons);
  report.number_of_merged_points = counts.merged_points;
  report.number_of_polygons_triangulated = counts.triangulated_polygons;
  report.number_of_degenerate_faces_removed = counts.degenerate_faces;
  report.number_of_duplicate_faces_removed = counts.duplicate_faces;
  if (triangles.empty())
    fail(Input_problem::no_faces, "all " + std::to_string(report.number_of_input_polygons) +
                                    " faces are degenerate (repeated or collinear vertices)");
  for (const auto& t : triangles)
    report.area += std::sqrt(CGAL::to_double(
      K().compute_squared_area_3_object()(clean_points[t[0]], clean_points[t[1]], clean_points[t[2]])));
  if (!(report.area > 0))
    fail(Input_problem::zero_area, "the total surface area is zero");
  lap("repair");

  report.classification = classify_triangle_soup(clean_points.size(), triangles);
  lap("classify");

  // Orient (splitting non-manifold vertices if needed) and build the mesh from used points. A
  // manifold soup whose faces are already consistently oriented is left as it is:
  // `orient_polygon_soup()` would change nothing in it.
  const std::size_t before = clean_points.size();
  const bool oriented_manifold =
    report.classification.is_manifold() && internal::soup_is_consistently_oriented(triangles);
  if (!oriented_manifold)
    report.consistently_orientable = PMP::orient_polygon_soup(clean_points, triangles);
  report.number_of_points_duplicated = clean_points.size() - before;
  std::vector<std::size_t> compact(clean_points.size(), Input_report::no_vertex);
  for (const auto& t : triangles)
    for (std::size_t id : t)
      compact[id] = 0;
  clear(tm);
  VPM vpm = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
    get_property_map(CGAL::vertex_point, tm));
  std::vector<vertex_descriptor> vertex_of;
  {
    std::size_t used = 0;
    for (std::size_t c : compact)
      used += c == Input_report::no_vertex ? 0 : 1;
    vertex_of.reserve(used);
    reserve(tm, typename boost::graph_traits<TriangleMesh>::vertices_size_type(used),
            typename boost::graph_traits<TriangleMesh>::edges_size_type(used + triangles.size() + 2),
            typename boost::graph_traits<TriangleMesh>::faces_size_type(triangles.size()));
  }
  for (std::size_t i = 0; i < clean_points.size(); ++i) {
    if (compact[i] == Input_report::no_vertex)
      continue;
    compact[i] = vertex_of.size();
    vertex_descriptor v = add_vertex(tm);
    put(vpm, v, clean_points[i]);
    vertex_of.push_back(v);
  }
  for (const auto& t : triangles) {
    const std::array<vertex_descriptor, 3> vs = {vertex_of[compact[t[0]]], vertex_of[compact[t[1]]],
                                                 vertex_of[compact[t[2]]]};
    if (CGAL::Euler::add_face(vs, tm) == boost::graph_traits<TriangleMesh>::null_face())
      fail(Input_problem::unsupported_surface,
           "cannot build a polygon mesh from the oriented soup (face of vertices " +
             std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) + ")");
  }
  std::vector<std::array<std::size_t, 3>>().swap(triangles);
  if (oriented_manifold) { // the mesh is the soup, without its isolated points
    report.mesh_classification = report.classification;
    report.mesh_classification.number_of_isolated_vertices = 0;
  } else {
    report.mesh_classification = classify_mesh(tm);
  }
  const Mesh_classification& mc = report.mesh_classification;
  if (mc.is_closed() && mc.is_connected() && mc.is_manifold() && !PMP::is_outward_oriented(tm, np))
    PMP::reverse_face_orientations(tm);

  report.input_vertex_to_mesh_vertex.resize(number_of_points);
  for (std::size_t i = 0; i < number_of_points; ++i)
    report.input_vertex_to_mesh_vertex[i] = compact[point_map[i]];
  // the file point of every cleaned point: the first merged into it; a copy that
  // orient_polygon_soup() appended when it split a non-manifold vertex (an exact copy of a
  // point before it) takes its original's
  std::vector<std::size_t> file_point(clean_points.size(), Input_report::no_vertex);
  for (std::size_t i = number_of_points; i-- > 0;)
    file_point[point_map[i]] = i;
  if (clean_points.size() > before) {
    std::map<std::array<double, 3>, std::size_t> original;
    auto key = [&](std::size_t c) {
      const Point& p = clean_points[c];
      return std::array<double, 3>{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    };
    for (std::size_t c = 0; c < before; ++c)
      original.emplace(key(c), c);
    for (std::size_t c = before; c < clean_points.size(); ++c) {
      const auto it = original.find(key(c));
      if (it != original.end())
        file_point[c] = file_point[it->second];
    }
  }
  report.mesh_vertex_to_input_vertex.assign(vertex_of.size(), Input_report::no_vertex);
  for (std::size_t c = 0; c < clean_points.size(); ++c)
    if (compact[c] != Input_report::no_vertex)
      report.mesh_vertex_to_input_vertex[compact[c]] = file_point[c];
  for (std::size_t v = 0; v < vertex_of.size(); ++v)
    if (report.mesh_vertex_to_input_vertex[v] == Input_report::no_vertex)
      fail(Input_problem::unsupported_surface,
           "mesh vertex " + std::to_string(v) + " comes from no point of the file (an internal error of the reader)");
  lap("build mesh");
  return report;
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_READ_INPUT_H
