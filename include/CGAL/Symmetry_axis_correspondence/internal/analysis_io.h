// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANALYSIS_IO_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANALYSIS_IO_H

// The binary file of a saved `Surface_analysis` (`write_surface_analysis()`,
// `read_surface_analysis()`):
//
//   header   "SYMAXIS-ANALYSIS" (16 bytes), u32 format version, u32 0x01020304 (byte order),
//            u64 payload size, u64 FNV-1a hash of the payload
//   payload  the parameters text, the source hash, the input's size and geometry hash; the work
//            mesh (its halfedge structure by index, locations both ways, figures, wrap report); the geodesic
//            features and feature distances; the axes; the axis descriptors; the timings
//
// Every integer is a little-endian u64 (u32 in the header), every real an IEEE double, every
// vector its u64 size then its elements, every string its u64 size then its bytes. The solver
// and the flattening are built again on load from the work mesh (a factorisation each, a small
// part of the analysis), so that the file holds only what is costly to compute.

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/internal/canonical_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/vertex_neighbours.h>

#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

namespace internal {

constexpr char analysis_magic[16] = {'S', 'Y', 'M', 'A', 'X', 'I', 'S', '-', 'A', 'N', 'A', 'L', 'Y', 'S', 'I', 'S'};
constexpr std::uint32_t analysis_format_version = 1;
constexpr std::uint32_t analysis_byte_order = 0x01020304u;
constexpr std::size_t analysis_header_size = 16 + 4 + 4 + 8 + 8;

// 64-bit FNV-1a, continued from `h`
inline std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 14695981039346656037ull)
{
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

// The hash of a mesh's geometry and connectivity: its canonical soup
template <class TriangleMesh>
std::uint64_t mesh_hash(const TriangleMesh& tm)
{
  const Triangle_soup soup = canonical_soup(tm);
  std::uint64_t h = fnv1a(soup.points.data(), soup.points.size() * sizeof(soup.points[0]));
  for (const auto& t : soup.triangles)
    for (std::size_t v : t) {
      const std::uint64_t x = v;
      h = fnv1a(&x, sizeof x, h);
    }
  return h;
}

class Byte_writer
{
public:
  std::vector<char> bytes;
  void raw(const void* p, std::size_t n)
  {
    if (n > 0) // the data of an empty vector may be null
      bytes.insert(bytes.end(), static_cast<const char*>(p), static_cast<const char*>(p) + n);
  }
  void u(std::uint64_t x) { raw(&x, sizeof x); }
  void d(double x) { raw(&x, sizeof x); }
  void b(bool x) { u(x ? 1 : 0); }
  void s(const std::string& x) { u(x.size()); raw(x.data(), x.size()); }
  void dv(const std::vector<double>& x) { u(x.size()); raw(x.data(), x.size() * sizeof(double)); }
  void uv(const std::vector<std::size_t>& x)
  {
    u(x.size());
    for (std::size_t v : x)
      u(v);
  }
  void timings(const std::vector<std::pair<std::string, double>>& t)
  {
    u(t.size());
    for (const auto& x : t) {
      s(x.first);
      d(x.second);
    }
  }
};

class Byte_reader
{
public:
  Byte_reader(const char* p, std::size_t n) : m_p(p), m_end(p + n) {}
  void raw(void* out, std::size_t n)
  {
    if (std::size_t(m_end - m_p) < n)
      throw Analysis_file_error(Analysis_file_problem::corrupted, "the payload ends inside a field");
    if (n == 0) // the data of an empty vector may be null
      return;
    std::memcpy(out, m_p, n);
    m_p += n;
  }
  std::uint64_t u()
  {
    std::uint64_t x;
    raw(&x, sizeof x);
    return x;
  }
  // a count of items of `item_size` bytes each, at most what is left
  std::size_t count(std::size_t item_size)
  {
    const std::uint64_t n = u();
    if (n > std::uint64_t(m_end - m_p) / std::max<std::size_t>(1, item_size))
      throw Analysis_file_error(Analysis_file_problem::corrupted, "a size larger than the file");
    return std::size_t(n);
  }
  double d()
  {
    double x;
    raw(&x, sizeof x);
    return x;
  }
  bool b() { return u() != 0; }
  std::string s()
  {
    std::string x(count(1), '\0');
    raw(x.data(), x.size());
    return x;
  }
  std::vector<double> dv()
  {
    std::vector<double> x(count(sizeof(double)));
    raw(x.data(), x.size() * sizeof(double));
    return x;
  }
  std::vector<std::size_t> uv()
  {
    std::vector<std::size_t> x(count(8));
    for (std::size_t& v : x)
      v = std::size_t(u());
    return x;
  }
  std::vector<std::pair<std::string, double>> timings()
  {
    std::vector<std::pair<std::string, double>> t(count(16));
    for (auto& x : t) {
      x.first = s();
      x.second = d();
    }
    return t;
  }
  bool at_end() const { return m_p == m_end; }

private:
  const char* m_p;
  const char* m_end;
};

template <class TriangleMesh>
struct Analysis_io
{
  using Analysis = Surface_analysis<TriangleMesh>;
  using Work = Work_mesh<TriangleMesh>;
  using Surface = Conformal_surface<TriangleMesh>;
  using Point = typename Work::Point;
  using Face_location = typename Work::Face_location;
  using face_descriptor = typename Work::face_descriptor;

  static void point(Byte_writer& w, const Point& p)
  {
    w.d(CGAL::to_double(p.x()));
    w.d(CGAL::to_double(p.y()));
    w.d(CGAL::to_double(p.z()));
  }
  static Point point(Byte_reader& r)
  {
    const double x = r.d(), y = r.d(), z = r.d();
    return Point(x, y, z);
  }
  static void locations(Byte_writer& w, const std::vector<Face_location>& l, const TriangleMesh& on)
  {
    const auto fim = CGAL::get_initialized_face_index_map(on);
    w.u(l.size());
    for (const Face_location& x : l) {
      w.u(get(fim, x.first));
      for (double c : x.second)
        w.d(c);
    }
  }
  static std::vector<Face_location> locations(Byte_reader& r, const TriangleMesh& on)
  {
    const auto fim = CGAL::get_initialized_face_index_map(on);
    std::vector<face_descriptor> by_index(num_faces(on));
    for (auto f : faces(on))
      by_index[get(fim, f)] = f;
    std::vector<Face_location> l(r.count(32));
    for (Face_location& x : l) {
      const std::uint64_t f = r.u();
      if (f >= by_index.size())
        throw Analysis_file_error(Analysis_file_problem::corrupted, "a location on a face that does not exist");
      x.first = by_index[std::size_t(f)];
      for (double& c : x.second)
        c = r.d();
    }
    return l;
  }

  static void write(Byte_writer& w, const Analysis& a, std::uint64_t source_hash)
  {
    const Work& wm = *a.m_work;
    w.s(a.m_parameters);
    w.u(source_hash);
    w.u(num_vertices(wm.m_input));
    w.u(num_faces(wm.m_input));
    w.u(mesh_hash(wm.m_input));
    // the work mesh
    const Halfedge_structure hs = halfedge_structure(wm.m_work);
    w.u(hs.points.size());
    for (const auto& p : hs.points)
      for (double c : p)
        w.d(c);
    w.uv(hs.vertex_halfedge);
    w.u(hs.edge_halfedges.size());
    for (const auto& e : hs.edge_halfedges)
      for (std::size_t h : e)
        w.u(h);
    w.u(hs.halfedges.size());
    for (const auto& h : hs.halfedges)
      for (std::size_t x : h)
        w.u(x);
    w.uv(hs.face_halfedge);
    w.b(wm.m_remeshed);
    w.b(wm.m_wrapped);
    w.dv(wm.m_input_distance);
    const Wrap_report& wr = wm.m_wrap_report;
    w.u(std::uint64_t(wr.method));
    w.u(wr.number_of_vertices);
    w.u(wr.number_of_faces);
    w.u(std::uint64_t(wr.euler_characteristic));
    w.u(std::uint64_t(std::int64_t(wr.genus)));
    w.b(wr.self_intersecting);
    for (double x : {wr.distance, wr.bounding_box_diagonal, wr.enclosed_fraction, wr.visible_distance, wr.seconds})
      w.d(x);
    w.u(wr.candidates.size());
    for (const Wrap_candidate& c : wr.candidates) {
      w.u(std::uint64_t(c.method));
      w.b(c.valid);
      w.u(c.number_of_vertices);
      w.u(std::uint64_t(c.euler_characteristic));
      w.u(std::uint64_t(std::int64_t(c.genus)));
      w.d(c.distance);
      w.d(c.parameter);
      w.d(c.seconds);
    }
    w.timings(wr.timings);
    for (double x : {wm.m_edge_length, wm.m_area, wm.m_deviation, wm.m_filled_area})
      w.d(x);
    w.u(std::uint64_t(std::int64_t(wm.m_genus)));
    w.u(wm.m_holes_filled);
    locations(w, wm.m_input_on_work, wm.m_work);
    locations(w, wm.m_work_on_input, wm.m_input);
    w.timings(wm.m_timings);
    // the geodesic features
    const Surface& cs = *a.m_surface;
    const Geodesic_samples& gs = cs.m_features.samples;
    w.uv(gs.samples);
    w.dv(gs.covering_radii);
    w.u(gs.distances.size());
    for (const auto& field : gs.distances)
      w.dv(field);
    w.uv(gs.nearest_sample);
    w.dv(gs.voronoi_areas);
    w.d(gs.total_area);
    w.u(gs.number_of_solved_fields);
    w.u(gs.number_of_predicted_samples);
    w.dv(cs.m_features.agd);
    w.uv(cs.m_features.features);
    w.u(cs.m_features.minimum);
    w.u(cs.m_feature_distances.size());
    for (const auto& field : cs.m_feature_distances)
      w.dv(field);
    w.timings(cs.m_timings);
    // the axes and their descriptors
    w.u(a.m_axes.size());
    for (const Symmetry_axis<Point>& x : a.m_axes) {
      w.u(std::uint64_t(x.kind));
      w.b(bool(x.plane));
      if (x.plane) {
        for (double c : x.plane->normal)
          w.d(c);
        w.d(x.plane->offset);
        w.d(x.plane->delta);
        w.d(x.plane->delta_before_refinement);
        w.b(x.plane->accepted);
      }
      w.uv(x.loop);
      w.u(x.polyline.size());
      for (const Point& p : x.polyline)
        point(w, p);
      w.uv(x.work_map);
      w.uv(x.input_map);
      w.dv(x.image_distance);
      w.d(x.length);
      w.d(x.quality);
    }
    w.d(a.m_descriptors.area);
    w.u(a.m_descriptors.axes.size());
    for (const Sampled_axis<Point>& x : a.m_descriptors.axes) {
      w.u(x.points.size());
      for (const Point& p : x.points)
        point(w, p);
      w.dv(x.descriptors);
      w.uv(x.nearest_vertex);
      w.d(x.length);
      w.d(x.quality);
    }
    w.timings(a.m_timings);
  }

  // `r` read onto `input`; the parameters and the source are checked against `parameters`
  // and `source_hash` (when given)
  static std::unique_ptr<Analysis> read(Byte_reader& r, const TriangleMesh& input, const std::string& parameters,
                                        const Work_mesh_settings& work_settings, std::optional<std::uint64_t> source_hash)
  {
    std::unique_ptr<Analysis> a(new Analysis());
    a->m_parameters = r.s();
    if (a->m_parameters != parameters) {
      // the first setting that differs, in words
      std::string saved = a->m_parameters, asked = parameters, what;
      std::size_t i = 0;
      while (i < saved.size() && i < asked.size() && saved[i] == asked[i])
        ++i;
      const std::size_t b = saved.rfind(' ', i) == std::string::npos ? 0 : saved.rfind(' ', i) + 1;
      what = saved.substr(b, saved.find(' ', b) - b);
      throw Analysis_file_error(Analysis_file_problem::other_parameters,
                                "made with other settings (" + what + " in the file)");
    }
    const std::uint64_t saved_source = r.u();
    if (source_hash && saved_source != *source_hash)
      throw Analysis_file_error(Analysis_file_problem::other_input, "made from another input file");
    const std::uint64_t nv = r.u(), nf = r.u(), h = r.u();
    if (nv != num_vertices(input) || nf != num_faces(input) || h != mesh_hash(input))
      throw Analysis_file_error(Analysis_file_problem::other_input,
                                "made from another mesh (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
                                  " faces; this one has " + std::to_string(num_vertices(input)) + " and " +
                                  std::to_string(num_faces(input)) + ")");
    a->m_work.reset(new Work(input, work_settings, Loading_tag()));
    Work& wm = *a->m_work;
    Halfedge_structure hs;
    hs.points.resize(r.count(24));
    for (auto& p : hs.points)
      for (double& c : p) {
        c = r.d();
        if (!std::isfinite(c))
          throw Analysis_file_error(Analysis_file_problem::corrupted, "a work-mesh point is not finite");
      }
    hs.vertex_halfedge = r.uv();
    hs.edge_halfedges.resize(r.count(16));
    for (auto& x : hs.edge_halfedges)
      for (std::size_t& h : x)
        h = std::size_t(r.u());
    hs.halfedges.resize(r.count(24));
    for (auto& x : hs.halfedges)
      for (std::size_t& h : x)
        h = std::size_t(r.u());
    hs.face_halfedge = r.uv();
    // a closed genus-zero triangle mesh, as every work mesh is (the hash guards against accidents;
    // this, against a file written to break the program)
    const long euler = long(hs.points.size()) - long(hs.edge_halfedges.size()) + long(hs.face_halfedge.size());
    if (euler != 2 || !mesh_from_halfedge_structure(hs, wm.m_work) || !CGAL::is_valid_polygon_mesh(wm.m_work) ||
        !CGAL::is_closed(wm.m_work) || !CGAL::is_triangle_mesh(wm.m_work))
      throw Analysis_file_error(Analysis_file_problem::corrupted, "the work mesh is not a closed genus-zero triangle mesh");
    for (auto f : faces(wm.m_work)) // the intrinsic Delaunay flips of the solver need proper triangles
      if (CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, wm.m_work))
        throw Analysis_file_error(Analysis_file_problem::corrupted, "the work mesh has a degenerate triangle");
    wm.m_remeshed = r.b();
    wm.m_wrapped = r.b();
    wm.m_input_distance = r.dv();
    Wrap_report& wr = wm.m_wrap_report;
    wr.method = Wrap_method(r.u());
    wr.number_of_vertices = std::size_t(r.u());
    wr.number_of_faces = std::size_t(r.u());
    wr.euler_characteristic = long(std::int64_t(r.u()));
    wr.genus = int(std::int64_t(r.u()));
    wr.self_intersecting = r.b();
    for (double* x : {&wr.distance, &wr.bounding_box_diagonal, &wr.enclosed_fraction, &wr.visible_distance, &wr.seconds})
      *x = r.d();
    wr.candidates.resize(r.count(64));
    for (Wrap_candidate& c : wr.candidates) {
      c.method = Wrap_method(r.u());
      c.valid = r.b();
      c.number_of_vertices = std::size_t(r.u());
      c.euler_characteristic = long(std::int64_t(r.u()));
      c.genus = int(std::int64_t(r.u()));
      c.distance = r.d();
      c.parameter = r.d();
      c.seconds = r.d();
    }
    wr.timings = r.timings();
    for (double* x : {&wm.m_edge_length, &wm.m_area, &wm.m_deviation, &wm.m_filled_area})
      *x = r.d();
    wm.m_genus = int(std::int64_t(r.u()));
    wm.m_holes_filled = std::size_t(r.u());
    wm.m_input_on_work = locations(r, wm.m_work);
    wm.m_work_on_input = locations(r, input);
    wm.m_timings = r.timings();
    const std::size_t nw = num_vertices(wm.m_work);
    if (wm.m_input_on_work.size() != num_vertices(input) || wm.m_work_on_input.size() != nw)
      throw Analysis_file_error(Analysis_file_problem::corrupted, "the locations do not match the meshes");
    wm.build_input_tree();

    Geodesic_features features;
    Geodesic_samples& gs = features.samples;
    gs.samples = r.uv();
    gs.covering_radii = r.dv();
    gs.distances.resize(r.count(8));
    for (auto& field : gs.distances)
      field = r.dv();
    gs.nearest_sample = r.uv();
    gs.voronoi_areas = r.dv();
    gs.total_area = r.d();
    gs.number_of_solved_fields = std::size_t(r.u());
    gs.number_of_predicted_samples = std::size_t(r.u());
    features.agd = r.dv();
    features.features = r.uv();
    features.minimum = std::size_t(r.u());
    std::vector<std::vector<double>> feature_distances(r.count(8));
    for (auto& field : feature_distances)
      field = r.dv();
    std::vector<std::pair<std::string, double>> surface_timings = r.timings();
    auto in_range = [nw](const std::vector<std::size_t>& v) {
      for (std::size_t x : v)
        if (x >= nw)
          return false;
      return true;
    };
    bool sizes = features.minimum < nw && features.agd.size() == nw && in_range(gs.samples) &&
                 in_range(features.features) && gs.nearest_sample.size() == nw &&
                 feature_distances.size() == features.features.size();
    for (const auto& field : gs.distances)
      sizes = sizes && field.size() == nw;
    for (const auto& field : feature_distances)
      sizes = sizes && field.size() == nw;
    if (!sizes)
      throw Analysis_file_error(Analysis_file_problem::corrupted, "the geodesic features do not match the work mesh");
    try { // the solver and the flattening refuse a degenerate surface
      a->m_surface.reset(new Surface(wm.m_work, std::move(features), std::move(feature_distances),
                                     std::move(surface_timings)));
    } catch (const std::exception& e) {
      throw Analysis_file_error(Analysis_file_problem::corrupted,
                                std::string("the work mesh cannot be analysed again: ") + e.what());
    }

    a->m_axes.resize(r.count(64));
    for (Symmetry_axis<Point>& x : a->m_axes) {
      x.kind = Symmetry_kind(r.u());
      if (r.b()) {
        Symmetry_plane p;
        for (double& c : p.normal)
          c = r.d();
        p.offset = r.d();
        p.delta = r.d();
        p.delta_before_refinement = r.d();
        p.accepted = r.b();
        x.plane = p;
      }
      x.loop = r.uv();
      x.polyline.resize(r.count(24));
      for (Point& p : x.polyline)
        p = point(r);
      x.work_map = r.uv();
      x.input_map = r.uv();
      x.image_distance = r.dv();
      x.length = r.d();
      x.quality = r.d();
      if (!in_range(x.loop) || !in_range(x.work_map) || x.work_map.size() != nw)
        throw Analysis_file_error(Analysis_file_problem::corrupted, "an axis does not match the work mesh");
    }
    a->m_descriptors.area = r.d();
    a->m_descriptors.axes.resize(r.count(64));
    for (Sampled_axis<Point>& x : a->m_descriptors.axes) {
      x.points.resize(r.count(24));
      for (Point& p : x.points)
        p = point(r);
      x.descriptors = r.dv();
      x.nearest_vertex = r.uv();
      x.length = r.d();
      x.quality = r.d();
      if (!in_range(x.nearest_vertex) ||
          x.descriptors.size() != x.points.size() * Axis_descriptors<Point>::dimension)
        throw Analysis_file_error(Analysis_file_problem::corrupted, "an axis descriptor does not match its axis");
    }
    a->m_timings = r.timings();
    if (!r.at_end())
      throw Analysis_file_error(Analysis_file_problem::corrupted, "bytes after the analysis");
    a->m_neighbours = vertex_neighbours(wm.m_work);
    return a;
  }
};

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANALYSIS_IO_H
