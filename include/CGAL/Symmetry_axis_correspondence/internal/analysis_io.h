// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANALYSIS_IO_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANALYSIS_IO_H

// The binary file of a saved `Surface_analysis` (`write_surface_analysis()`,
// `read_surface_analysis()`):
//
//   header   "SYMAXIS-ANALYSIS" (16 bytes), u32 format version, u32 0x01020304 (byte order),
//            u64 payload size, u64 hash of the payload (`word_hash()`)
//   payload  the parameters text, the source hash, the input's size and geometry hash; the work
//            mesh (its halfedge structure by index, locations both ways, figures, wrap report); the
//            geodesic features and feature distances; the state of the geodesic solver's factored
//            engine (`Factored_heat_state`) and the flattening's harmonic function; the axes; the
//            axis descriptors; the timings
//
// Every integer is a little-endian u64 (u32 in the header, the work mesh's halfedge structure
// and the engine's index arrays), every real an IEEE double, every vector its u64 size then its
// elements, every string its u64 size then its bytes. With the factors saved, loading makes no
// factorisation: it reads the file once, the large fields straight into their vectors, and
// rebuilds the meshes, the solver's face coefficients and the flattening's midpoint images, which
// are cheap. Nothing read is used before the whole payload has matched its hash.

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/internal/canonical_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/geodesics_heat_engines.h>
#include <CGAL/Symmetry_axis_correspondence/internal/vertex_neighbours.h>

#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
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
constexpr std::uint32_t analysis_format_version = 2;
constexpr std::uint32_t analysis_byte_order = 0x01020304u;
constexpr std::size_t analysis_header_size = 16 + 4 + 4 + 8 + 8;
constexpr std::size_t analysis_block_size = std::size_t(1) << 16; // the reader's buffer

// murmur3's 64-bit finaliser, a bijection that spreads every bit over the word
inline std::uint64_t mix64(std::uint64_t x)
{
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ull;
  x ^= x >> 33;
  return x;
}

// A 64-bit hash of a byte stream, eight bytes at a time on four independent lanes (h = (h ^ word)
// * prime, a bijection of h for a given word, so that a change of any one word always changes the
// hash), then the zero-padded tail, the length and the lanes mixed. The bytes may come in pieces
// of any size. An integrity check against accidents, not against an adversary; about 8 bytes per
// cycle.
class Word_hash
{
public:
  explicit Word_hash(std::uint64_t seed = 0)
    : m_seed(seed), m_h{seed ^ 0x9e3779b97f4a7c15ull, seed ^ 0xbf58476d1ce4e5b9ull, seed ^ 0x94d049bb133111ebull,
                        seed ^ 0xcbf29ce484222325ull}
  {}
  void update(const void* data, std::size_t n)
  {
    const unsigned char* b = static_cast<const unsigned char*>(data);
    m_length += n;
    if (m_pending > 0) { // complete the stride begun by the last piece
      const std::size_t k = (std::min)(n, sizeof m_stride - m_pending);
      if (k > 0)
        std::memcpy(m_stride + m_pending, b, k);
      m_pending += k;
      b += k;
      n -= k;
      if (m_pending < sizeof m_stride)
        return;
      stride(m_stride);
      m_pending = 0;
    }
    for (; n >= sizeof m_stride; b += sizeof m_stride, n -= sizeof m_stride)
      stride(b);
    if (n > 0) // b may be null when n is 0
      std::memcpy(m_stride, b, n);
    m_pending = n;
  }
  std::uint64_t digest() const
  {
    std::uint64_t h[4] = {m_h[0], m_h[1], m_h[2], m_h[3]};
    for (std::size_t i = 0, k = 0; i < m_pending; i += 8, ++k) {
      std::uint64_t w = 0;
      std::memcpy(&w, m_stride + i, (std::min)(std::size_t(8), m_pending - i));
      h[k] = (h[k] ^ w) * prime;
    }
    std::uint64_t r = mix64(m_length ^ m_seed);
    for (std::uint64_t x : h)
      r = (r ^ mix64(x)) * prime;
    return mix64(r);
  }

private:
  static constexpr std::uint64_t prime = 1099511628211ull; // FNV's 64-bit prime
  void stride(const unsigned char* b)
  {
    for (int k = 0; k < 4; ++k) {
      std::uint64_t w;
      std::memcpy(&w, b + 8 * k, 8);
      m_h[k] = (m_h[k] ^ w) * prime;
    }
  }
  std::uint64_t m_seed;
  std::uint64_t m_h[4];
  unsigned char m_stride[32];
  std::size_t m_pending = 0;
  std::uint64_t m_length = 0;
};

// the `Word_hash` of `n` bytes, continued from `seed`
inline std::uint64_t word_hash(const void* data, std::size_t n, std::uint64_t seed = 0)
{
  Word_hash h(seed);
  h.update(data, n);
  return h.digest();
}

// The hash of a mesh's geometry and connectivity: its canonical soup
template <class TriangleMesh>
std::uint64_t mesh_hash(const TriangleMesh& tm)
{
  const Triangle_soup soup = canonical_soup(tm);
  std::vector<std::uint64_t> corners;
  corners.reserve(3 * soup.triangles.size());
  for (const auto& t : soup.triangles)
    for (std::size_t v : t)
      corners.push_back(v);
  return word_hash(corners.data(), corners.size() * sizeof(std::uint64_t),
                   word_hash(soup.points.data(), soup.points.size() * sizeof(soup.points[0])));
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
  // `n` items of `item_size` bytes each, as they are in memory, after their count
  void items(const void* p, std::size_t n, std::size_t item_size)
  {
    u(n);
    raw(p, n * item_size);
  }
  void iv(const std::vector<int>& x) { items(x.data(), x.size(), sizeof(int)); }
  // `n` element indices as u32, `none` as 0xffffffff
  void indices(const std::size_t* p, std::size_t n, std::size_t none = std::size_t(-1))
  {
    std::vector<std::uint32_t> x(n);
    for (std::size_t i = 0; i < n; ++i) { // p may be null when n is 0
      if (p[i] != none && p[i] >= 0xffffffffu)
        throw std::length_error("write_surface_analysis: a work mesh of more than 2^32 - 2 elements");
      x[i] = p[i] == none ? 0xffffffffu : std::uint32_t(p[i]);
    }
    items(x.data(), n, sizeof(std::uint32_t));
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

static_assert(sizeof(int) == 4, "the engine's index arrays are saved as 32-bit integers");
static_assert(sizeof(std::size_t) == 8, "indices are saved as 64-bit integers and read in place");

// Reads a payload of a known size from a stream, hashing its bytes as they arrive: the small
// fields through a buffer, the large ones straight into their place.
class Byte_reader
{
public:
  Byte_reader(std::istream& in, std::uint64_t size) : m_in(in), m_left(size), m_buffer(new char[analysis_block_size]) {}
  void raw(void* out, std::size_t n)
  {
    if (n > remaining())
      throw Analysis_file_error(Analysis_file_problem::corrupted, "the payload ends inside a field");
    char* o = static_cast<char*>(out);
    std::size_t k = (std::min)(n, m_size - m_pos);
    if (k > 0) { // out may be null when n is 0
      std::memcpy(o, m_buffer.get() + m_pos, k);
      m_pos += k;
      o += k;
      n -= k;
    }
    if (n >= analysis_block_size) {
      from_stream(o, n);
      return;
    }
    while (n > 0) {
      m_size = std::size_t((std::min)(std::uint64_t(analysis_block_size), m_left));
      m_pos = 0;
      from_stream(m_buffer.get(), m_size);
      k = (std::min)(n, m_size);
      std::memcpy(o, m_buffer.get(), k);
      m_pos = k;
      o += k;
      n -= k;
    }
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
    if (n > remaining() / (std::max)(std::size_t(1), item_size))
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
  // a vector of trivially copyable items, as `Byte_writer::items()` wrote it
  template <class T>
  std::vector<T> items()
  {
    std::vector<T> x(count(sizeof(T)));
    raw(x.data(), x.size() * sizeof(T));
    return x;
  }
  std::vector<double> dv() { return items<double>(); }
  std::vector<int> iv() { return items<int>(); }
  // what `Byte_writer::indices()` wrote, in `k`-tuples
  template <std::size_t k>
  std::vector<std::array<std::size_t, k>> indices(std::size_t none = std::size_t(-1))
  {
    const std::vector<std::uint32_t> x = items<std::uint32_t>();
    if (x.size() % k != 0)
      throw Analysis_file_error(Analysis_file_problem::corrupted, "a table of indices of another width");
    std::vector<std::array<std::size_t, k>> out(x.size() / k);
    for (std::size_t i = 0; i < x.size(); ++i)
      out[i / k][i % k] = x[i] == 0xffffffffu ? none : std::size_t(x[i]);
    return out;
  }
  std::vector<std::size_t> uv() { return items<std::size_t>(); } // u64 on disk and in memory
  std::vector<std::pair<std::string, double>> timings()
  {
    std::vector<std::pair<std::string, double>> t(count(16));
    for (auto& x : t) {
      x.first = s();
      x.second = d();
    }
    return t;
  }
  // after the last field: the payload read to its end and matching `hash`
  void finish(std::uint64_t hash) const
  {
    if (remaining() != 0)
      throw Analysis_file_error(Analysis_file_problem::corrupted, "bytes after the analysis");
    if (m_hash.digest() != hash)
      throw Analysis_file_error(Analysis_file_problem::corrupted, "its bytes do not match their hash");
  }

private:
  std::uint64_t remaining() const { return m_left + (m_size - m_pos); }
  void from_stream(char* out, std::size_t n)
  {
    m_in.read(out, std::streamsize(n));
    if (std::size_t(m_in.gcount()) != n)
      throw Analysis_file_error(Analysis_file_problem::truncated, "the file ends inside its payload");
    m_hash.update(out, n);
    m_left -= n;
  }

  std::istream& m_in;
  std::uint64_t m_left;
  std::unique_ptr<char[]> m_buffer;
  std::size_t m_size = 0, m_pos = 0;
  Word_hash m_hash;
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
    w.indices(hs.vertex_halfedge.data(), hs.vertex_halfedge.size());
    w.indices(reinterpret_cast<const std::size_t*>(hs.edge_halfedges.data()), 2 * hs.edge_halfedges.size());
    w.indices(reinterpret_cast<const std::size_t*>(hs.halfedges.data()), 3 * hs.halfedges.size(),
              Halfedge_structure::no_face);
    w.indices(hs.face_halfedge.data(), hs.face_halfedge.size());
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
    // the solver's factored engine and the flattening
    const Factored_heat_state heat = cs.m_solver.heat_state();
    w.items(heat.corners.data(), heat.corners.size(), sizeof(heat.corners[0]));
    w.items(heat.coords.data(), heat.coords.size(), sizeof(heat.coords[0]));
    // the two matrices have one sparsity pattern, hence (same ordering) factors of one pattern
    auto same = [](const int* a, const int* b, Eigen::Index n) { return n == 0 || std::equal(a, a + n, b); };
    const auto &lh = heat.heat.lower, &lp = heat.poisson.lower;
    const bool one_pattern = lh.cols() == lp.cols() && lh.nonZeros() == lp.nonZeros() &&
                             same(lh.outerIndexPtr(), lp.outerIndexPtr(), lh.cols() + 1) &&
                             same(lh.innerIndexPtr(), lp.innerIndexPtr(), lh.nonZeros()) &&
                             heat.heat.permutation == heat.poisson.permutation;
    w.b(one_pattern);
    for (const Factored_heat_state::Factor* f : {&heat.heat, &heat.poisson}) {
      const auto& l = f->lower;
      if (f == &heat.heat || !one_pattern) {
        w.items(l.outerIndexPtr(), std::size_t(l.cols()) + 1, sizeof(int));
        w.items(l.innerIndexPtr(), std::size_t(l.nonZeros()), sizeof(int));
        w.iv(f->permutation);
      }
      w.items(l.valuePtr(), std::size_t(l.nonZeros()), sizeof(double));
      w.dv(f->diagonal);
    }
    w.dv(cs.m_flattening.harmonic_function());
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

  // Location tables as saved: face indices and barycentric coordinates, resolved once the mesh
  // they are on exists.
  struct Saved_locations
  {
    std::vector<std::uint64_t> faces;
    std::vector<std::array<double, 3>> coordinates;
  };
  static Saved_locations saved_locations(Byte_reader& r)
  {
    Saved_locations l;
    const std::size_t n = r.count(32);
    l.faces.resize(n);
    l.coordinates.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      l.faces[i] = r.u();
      for (double& c : l.coordinates[i])
        c = r.d();
    }
    return l;
  }
  static std::vector<Face_location> resolve(const Saved_locations& l, const TriangleMesh& on)
  {
    const auto fim = CGAL::get_initialized_face_index_map(on);
    std::vector<face_descriptor> by_index(num_faces(on));
    for (auto f : faces(on))
      by_index[get(fim, f)] = f;
    std::vector<Face_location> out(l.faces.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (l.faces[i] >= by_index.size())
        throw Analysis_file_error(Analysis_file_problem::corrupted, "a location on a face that does not exist");
      out[i].first = by_index[std::size_t(l.faces[i])];
      for (int k = 0; k < 3; ++k)
        out[i].second[k] = l.coordinates[i][k];
    }
    return out;
  }

  // The analysis that `r` holds, of `input`, checked against `parameters`, `source_hash` (when
  // given) and the payload's `hash`. Every field is read first; nothing is checked against the
  // input or built before the payload has matched its hash.
  static std::unique_ptr<Analysis> read(Byte_reader& r, std::uint64_t hash, const TriangleMesh& input,
                                        const std::string& parameters, const Work_mesh_settings& work_settings,
                                        std::optional<std::uint64_t> source_hash)
  {
    std::unique_ptr<Analysis> a(new Analysis());
    a->m_parameters = r.s();
    const std::uint64_t saved_source = r.u();
    const std::uint64_t nv = r.u(), nf = r.u(), input_hash = r.u();
    a->m_work.reset(new Work(input, work_settings, Loading_tag()));
    Work& wm = *a->m_work;
    Halfedge_structure hs;
    hs.points.resize(r.count(24));
    for (auto& p : hs.points)
      for (double& c : p)
        c = r.d();
    for (const auto& x : r.indices<1>())
      hs.vertex_halfedge.push_back(x[0]);
    hs.edge_halfedges = r.indices<2>();
    hs.halfedges = r.indices<3>(Halfedge_structure::no_face);
    for (const auto& x : r.indices<1>())
      hs.face_halfedge.push_back(x[0]);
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
    const Saved_locations input_on_work = saved_locations(r);
    const Saved_locations work_on_input = saved_locations(r);
    wm.m_timings = r.timings();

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
    Factored_heat_state heat;
    heat.corners = r.items<std::array<int, 3>>();
    heat.coords = r.items<std::array<std::array<double, 3>, 3>>();
    const bool one_pattern = r.b();
    for (Factored_heat_state::Factor* f : {&heat.heat, &heat.poisson}) {
      auto& l = f->lower;
      if (f == &heat.heat || !one_pattern) {
        const std::vector<int> outer = r.iv();
        if (outer.empty())
          throw Analysis_file_error(Analysis_file_problem::corrupted, "a factor of no column");
        const std::size_t nnz = r.count(sizeof(int));
        l.resize(Eigen::Index(outer.size() - 1), Eigen::Index(outer.size() - 1));
        l.resizeNonZeros(Eigen::Index(nnz));
        std::copy(outer.begin(), outer.end(), l.outerIndexPtr());
        r.raw(l.innerIndexPtr(), nnz * sizeof(int)); // straight into the matrix: no copy
        f->permutation = r.iv();
      } else {
        l = heat.heat.lower;
        f->permutation = heat.heat.permutation;
      }
      if (r.count(sizeof(double)) != std::size_t(l.nonZeros()))
        throw Analysis_file_error(Analysis_file_problem::corrupted, "a factor of other sizes");
      r.raw(l.valuePtr(), std::size_t(l.nonZeros()) * sizeof(double));
      f->diagonal = r.dv();
    }
    const std::vector<double> harmonic = r.dv();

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
    }
    a->m_timings = r.timings();
    r.finish(hash);

    // the bytes are those written: now what they say
    if (a->m_parameters != parameters) {
      // the first setting that differs, in words
      const std::string& saved = a->m_parameters;
      std::size_t i = 0;
      while (i < saved.size() && i < parameters.size() && saved[i] == parameters[i])
        ++i;
      const std::size_t b = saved.rfind(' ', i) == std::string::npos ? 0 : saved.rfind(' ', i) + 1;
      throw Analysis_file_error(Analysis_file_problem::other_parameters,
                                "made with other settings (" + saved.substr(b, saved.find(' ', b) - b) + " in the file)");
    }
    if (source_hash && saved_source != *source_hash)
      throw Analysis_file_error(Analysis_file_problem::other_input, "made from another input file");
    if (nv != num_vertices(input) || nf != num_faces(input) || input_hash != mesh_hash(input))
      throw Analysis_file_error(Analysis_file_problem::other_input,
                                "made from another mesh (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
                                  " faces; this one has " + std::to_string(num_vertices(input)) + " and " +
                                  std::to_string(num_faces(input)) + ")");
    // a closed genus-zero triangle mesh with finite points and proper triangles, as every work mesh
    // is (the hash guards against accidents; this, against a file written to break the program)
    for (const auto& p : hs.points)
      for (double c : p)
        if (!std::isfinite(c))
          throw Analysis_file_error(Analysis_file_problem::corrupted, "a work-mesh point is not finite");
    const long euler = long(hs.points.size()) - long(hs.edge_halfedges.size()) + long(hs.face_halfedge.size());
    if (euler != 2 || !mesh_from_halfedge_structure(hs, wm.m_work) || !CGAL::is_valid_polygon_mesh(wm.m_work) ||
        !CGAL::is_closed(wm.m_work) || !CGAL::is_triangle_mesh(wm.m_work))
      throw Analysis_file_error(Analysis_file_problem::corrupted, "the work mesh is not a closed genus-zero triangle mesh");
    for (auto f : faces(wm.m_work))
      if (CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, wm.m_work))
        throw Analysis_file_error(Analysis_file_problem::corrupted, "the work mesh has a degenerate triangle");
    wm.m_input_on_work = resolve(input_on_work, wm.m_work);
    wm.m_work_on_input = resolve(work_on_input, input);
    const std::size_t nw = num_vertices(wm.m_work);
    if (wm.m_input_on_work.size() != num_vertices(input) || wm.m_work_on_input.size() != nw)
      throw Analysis_file_error(Analysis_file_problem::corrupted, "the locations do not match the meshes");

    auto in_range = [nw](const std::vector<std::size_t>& v) {
      for (std::size_t x : v)
        if (x >= nw)
          return false;
      return true;
    };
    const std::size_t ni = num_vertices(input), ns = gs.samples.size();
    if ((!wm.m_input_distance.empty() || wm.m_wrapped) && wm.m_input_distance.size() != ni)
      throw Analysis_file_error(Analysis_file_problem::corrupted, "the input distances do not match the input");
    bool sizes = features.minimum < nw && features.agd.size() == nw && in_range(gs.samples) &&
                 in_range(features.features) && gs.nearest_sample.size() == nw && gs.distances.size() == ns &&
                 gs.covering_radii.size() == ns && gs.voronoi_areas.size() == ns &&
                 feature_distances.size() == features.features.size();
    for (std::size_t j : gs.nearest_sample)
      sizes = sizes && j < ns;
    for (const auto& field : gs.distances)
      sizes = sizes && field.size() == nw;
    for (const auto& field : feature_distances)
      sizes = sizes && field.size() == nw;
    if (!sizes)
      throw Analysis_file_error(Analysis_file_problem::corrupted, "the geodesic features do not match the work mesh");
    if (!heat.fits(nw) || heat.corners.size() != num_faces(wm.m_work))
      throw Analysis_file_error(Analysis_file_problem::corrupted, "the geodesic solver does not match the work mesh");
    bool finite = harmonic.size() == nw;
    for (double x : harmonic)
      finite = finite && std::isfinite(x);
    if (!finite)
      throw Analysis_file_error(Analysis_file_problem::corrupted, "the flattening does not match the work mesh");
    for (const Symmetry_axis<Point>& x : a->m_axes) {
      bool fits = in_range(x.loop) && in_range(x.work_map) && x.work_map.size() == nw &&
                  (x.image_distance.empty() || x.image_distance.size() == nw) &&
                  (x.input_map.empty() || x.input_map.size() == ni);
      for (std::size_t i : x.input_map)
        fits = fits && i < ni;
      if (!fits)
        throw Analysis_file_error(Analysis_file_problem::corrupted, "an axis does not match the meshes");
    }
    for (const Sampled_axis<Point>& x : a->m_descriptors.axes)
      if (!in_range(x.nearest_vertex) || x.nearest_vertex.size() != x.points.size() ||
          x.descriptors.size() != x.points.size() * Axis_descriptors<Point>::dimension)
        throw Analysis_file_error(Analysis_file_problem::corrupted, "an axis descriptor does not match its axis");
    try { // the flattening refuses a degenerate surface
      a->m_surface.reset(new Surface(wm.m_work, std::move(heat), std::move(features), harmonic,
                                     std::move(feature_distances), std::move(surface_timings)));
    } catch (const std::exception& e) {
      throw Analysis_file_error(Analysis_file_problem::corrupted,
                                std::string("the work mesh cannot be analysed again: ") + e.what());
    }
    a->m_neighbours = vertex_neighbours(wm.m_work);
    return a;
  }
};

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANALYSIS_IO_H
