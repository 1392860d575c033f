// Writers shared by the symaxis subcommands: JSON values, coloured PLY, CGAL polylines.
#ifndef SYMAXIS_OUTPUT_H
#define SYMAXIS_OUTPUT_H

#include "common.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace symaxis {

/// Creates `dir` and its parents. \throws Output_error when it cannot.
inline void create_output_directory(const std::filesystem::path& dir)
{
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw Output_error("cannot create the output folder " + dir.string() + ": " +
                       (ec ? ec.message() : std::string("a file of that name is in the way")));
}

namespace output_detail {

// The temporary files being written, removed by `remove_temporary_files()` when a signal ends the
// run: a fixed table, so that the signal handler only reads memory and calls unlink().
constexpr std::size_t max_temporary_files = 64;
inline std::array<std::array<char, 4096>, max_temporary_files>& temporary_paths()
{
  static std::array<std::array<char, 4096>, max_temporary_files> paths{};
  return paths;
}
inline std::array<std::atomic<bool>, max_temporary_files>& temporary_in_use()
{
  static std::array<std::atomic<bool>, max_temporary_files> used{};
  return used;
}

// takes a slot for `path` (none when the table is full or the path too long: the file is then
// only left behind by a signal, never given its name)
inline int register_temporary(const std::string& path)
{
  if (path.size() + 1 > temporary_paths()[0].size())
    return -1;
  for (std::size_t k = 0; k < max_temporary_files; ++k) {
    bool expected = false;
    if (temporary_in_use()[k].compare_exchange_strong(expected, true)) {
      std::memcpy(temporary_paths()[k].data(), path.c_str(), path.size() + 1);
      return int(k);
    }
  }
  return -1;
}

inline void unregister_temporary(int slot)
{
  if (slot >= 0)
    temporary_in_use()[std::size_t(slot)].store(false);
}

// a number per temporary file of the run: two files written at once under one name (a mistake
// of the caller) cannot share a temporary file
inline std::size_t next_temporary_number()
{
  static std::atomic<std::size_t> next{0};
  return next++;
}

} // namespace output_detail

/// Removes the temporary files of the `Output_file`s being written; async-signal-safe, for the
/// handlers of SIGINT and SIGTERM.
inline void remove_temporary_files()
{
  for (std::size_t k = 0; k < output_detail::max_temporary_files; ++k)
    if (output_detail::temporary_in_use()[k].load())
      ::unlink(output_detail::temporary_paths()[k].data());
}

/// One output file, written under a temporary name in its folder and renamed to its own name by
/// `commit()`: a run that stops before (an error, a signal) leaves the previous file or none,
/// never a partial one. Write through `stream()`, or give `temporary_path()` to a writer that
/// takes a file name (it keeps the extension).
class Output_file
{
public:
  explicit Output_file(std::filesystem::path path)
    : m_path(std::move(path))
    , m_temporary(m_path.parent_path() / (".partial-" + std::to_string(::getpid()) + "-" +
                                          std::to_string(output_detail::next_temporary_number()) + "-" +
                                          m_path.filename().string()))
    , m_slot(output_detail::register_temporary(m_temporary.string()))
  {
  }
  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;
  ~Output_file()
  {
    if (!m_committed) {
      std::error_code ec;
      m_stream.close();
      std::filesystem::remove(m_temporary, ec);
    }
    output_detail::unregister_temporary(m_slot);
  }
  /// The stream on the temporary file (opened on first use). \throws Output_error
  std::ofstream& stream()
  {
    if (!m_stream.is_open()) {
      m_stream.open(m_temporary, std::ios::binary);
      if (!m_stream)
        throw Output_error("cannot write " + m_path.string() + ": " + std::strerror(errno));
    }
    return m_stream;
  }
  const std::filesystem::path& temporary_path() const { return m_temporary; }
  const std::filesystem::path& path() const { return m_path; }
  /// Closes the file and gives it its name. \throws Output_error when a write failed
  void commit()
  {
    if (m_stream.is_open()) {
      m_stream.flush();
      const bool good = bool(m_stream);
      m_stream.close();
      if (!good || m_stream.fail())
        throw Output_error("cannot write " + m_path.string() + " (disk full or file system error)");
    }
    std::error_code ec;
    std::filesystem::rename(m_temporary, m_path, ec);
    if (ec)
      throw Output_error("cannot write " + m_path.string() + ": " + ec.message());
    m_committed = true;
  }

private:
  std::filesystem::path m_path, m_temporary;
  int m_slot;
  std::ofstream m_stream;
  bool m_committed = false;
};

/// Writes `file` atomically: `write(stream)` fills it, then it gets its name (`Output_file`).
template <class Writer>
void write_output_file(const std::filesystem::path& file, Writer&& write)
{
  Output_file out(file);
  write(out.stream());
  out.commit();
}

/// The version of the layout of the JSON files the CLI writes (`format_version` in each); it
/// grows when a field changes meaning or goes away, not when one is added.
constexpr int json_format_version = 2;

/// A double in JSON (non-finite values become null).
inline std::string json_number(double x)
{
  if (!std::isfinite(x))
    return "null";
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

inline std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

/// Timings of the steps of a run: "step" or "GROUP: step" ("A: work mesh" for a step on the
/// first surface), seconds.
using Timings = std::vector<std::pair<std::string, double>>;

/// Prints `timings` as a table, one step per line, seconds aligned.
inline void print_timings(std::ostream& out,
                          const std::vector<std::pair<std::string, double>>& timings,
                          const std::string& prefix)
{
  std::size_t width = 24;
  for (const auto& t : timings)
    width = std::max(width, prefix.size() + t.first.size() + 2);
  for (const auto& t : timings)
    out << "  " << std::left << std::setw(int(width)) << (prefix + t.first) << std::right << std::fixed
        << std::setprecision(3) << std::setw(8) << t.second << " s\n";
  out.unsetf(std::ios::fixed);
}

/// Prints the timings of a run on two surfaces as a table: the steps done on each surface ("A: x"
/// and "B: x") on one row with a column per surface, the others below with one value.
inline void print_pair_timings(std::ostream& out, const Timings& timings)
{
  struct Row
  {
    std::string step;
    double a = -1, b = -1, both = -1;
  };
  std::vector<Row> surface_rows, other_rows;
  double total = 0;
  for (const auto& [label, seconds] : timings) {
    total += seconds;
    const bool on_a = label.rfind("A: ", 0) == 0, on_b = label.rfind("B: ", 0) == 0;
    std::vector<Row>& rows = on_a || on_b ? surface_rows : other_rows;
    const std::string step = on_a || on_b ? label.substr(3) : label;
    auto it = std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.step == step; });
    if (it == rows.end()) {
      rows.push_back(Row{step});
      it = rows.end() - 1;
    }
    double& cell = on_a ? it->a : on_b ? it->b : it->both;
    cell = std::max(cell, 0.0) + seconds;
  }
  std::size_t width = 10;
  for (const auto* rows : {&surface_rows, &other_rows})
    for (const Row& r : *rows)
      width = std::max(width, r.step.size() + 2);
  auto cell = [](double x) { return x < 0 ? std::string(9, ' ') : format("%9.3f", x); };
  out << "  " << std::left << std::setw(int(width)) << "time (s)" << std::right << "        A        B\n";
  for (const Row& r : surface_rows)
    out << "  " << std::left << std::setw(int(width)) << r.step << std::right << cell(r.a) << cell(r.b) << "\n";
  for (const Row& r : other_rows)
    out << "  " << std::left << std::setw(int(width)) << r.step << std::right << cell(r.both) << "\n";
  out << "  " << std::left << std::setw(int(width)) << "total" << std::right << cell(total) << "\n";
}

/// A step's label as a JSON key: lower case, words joined by '_' ("work mesh" -> "work_mesh").
inline std::string json_key(const std::string& label)
{
  std::string key;
  for (char c : label) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      key += char(std::tolower(static_cast<unsigned char>(c)));
    else if (!key.empty() && key.back() != '_')
      key += '_';
  }
  while (!key.empty() && key.back() == '_')
    key.pop_back();
  return key;
}

/// Writes `"timings": {...}`: seconds per step, nested by the groups of the labels ("A: x" under
/// "source", "B: x" under "target", "fallback: x" under "fallback"), steps of one name added up;
/// and, deprecated, the flat `"timings_s"` keyed by the labels themselves.
inline void write_timings_json(std::ostream& js, const Timings& timings, const std::string& indent = "  ")
{
  struct Node
  {
    std::string key;
    double seconds = 0;
    std::vector<Node> children;
    Node& child(const std::string& k)
    {
      for (Node& c : children)
        if (c.key == k)
          return c;
      children.push_back(Node{k, 0, {}});
      return children.back();
    }
  };
  Node root;
  for (const auto& [label, seconds] : timings) {
    Node* node = &root;
    std::string rest = label;
    for (std::size_t at; (at = rest.find(": ")) != std::string::npos; rest = rest.substr(at + 2)) {
      const std::string group = rest.substr(0, at);
      node = &node->child(group == "A" ? "source" : group == "B" ? "target" : json_key(group));
    }
    node->child(json_key(rest)).seconds += seconds;
  }
  std::function<void(const Node&, const std::string&)> write = [&](const Node& n, const std::string& in) {
    js << "{";
    for (std::size_t k = 0; k < n.children.size(); ++k) {
      const Node& c = n.children[k];
      js << (k ? ", " : "") << json_string(c.key) << ": ";
      if (c.children.empty())
        js << json_number(c.seconds);
      else
        write(c, in);
    }
    js << "}";
  };
  js << indent << "\"timings\": ";
  write(root, indent);
  js << ",\n" << indent << "\"timings_s\": {";
  for (std::size_t k = 0; k < timings.size(); ++k)
    js << (k ? ", " : "") << json_string(timings[k].first) << ": " << json_number(timings[k].second);
  js << "}";
}

/// Colour of t in [0, 1] on a blue - cyan - yellow - red ramp.
inline std::array<int, 3> ramp_colour(double t)
{
  t = std::min(1.0, std::max(0.0, t));
  const double r = std::min(1.0, std::max(0.0, 2.0 * t - 0.5));
  const double g = t < 0.5 ? 2.0 * t : 2.0 - 2.0 * t + 0.25 * (1 - t);
  const double b = std::max(0.0, 1.0 - 2.0 * t);
  return {int(255 * r), int(255 * std::min(1.0, g)), int(255 * b)};
}

/// A colour per vertex by its position in the bounding box (red along x, green y, blue z).
inline std::vector<std::array<int, 3>> position_colours(const Mesh& mesh)
{
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  std::vector<std::array<int, 3>> c(num_vertices(mesh));
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    auto channel = [&](int d, double x) {
      const double lo = box.min(d), hi = box.max(d);
      return int(std::lround(255.0 * (hi > lo ? (x - lo) / (hi - lo) : 0.5)));
    };
    c[v.idx()] = {channel(0, p.x()), channel(1, p.y()), channel(2, p.z())};
  }
  return c;
}

/// Above this many vertices the PLY outputs are binary whatever `--binary` says: as text, a
/// mesh of two million triangles takes hundreds of MB and tens of seconds to write.
constexpr std::size_t binary_ply_above_vertices = 1000000;

/// Whether a PLY output of `number_of_vertices` vertices is written as binary (little-endian).
inline bool binary_ply(std::size_t number_of_vertices)
{
  return binary_ply_flag() || number_of_vertices > binary_ply_above_vertices;
}

/// The option --binary of the subcommands that write PLY files.
inline Option binary_option()
{
  return {"binary", "", "",
          "write the PLY outputs as binary little-endian PLY (always so above " +
            std::to_string(binary_ply_above_vertices) + " vertices)"};
}

/// Appends the little-endian bytes of `x` to `buffer` (binary PLY).
template <class T>
inline void append_little_endian(std::string& buffer, T x)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &x, sizeof(T));
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  std::reverse(bytes, bytes + sizeof(T));
#endif
  buffer.append(bytes, sizeof(T));
}

/// Writes `mesh` as a PLY with one colour per vertex (vertex index order) and, when given, the
/// map's quality per vertex (`property float quality`): ASCII, or binary little-endian when
/// `binary_ply()` says so, with the same header otherwise.
inline void write_coloured_ply(const std::string& file, const Mesh& mesh,
                               const std::vector<std::array<int, 3>>& colours,
                               const std::vector<double>* quality = nullptr)
{
  Output_file output(file);
  std::ofstream& out = output.stream();
  const bool binary = binary_ply(mesh.number_of_vertices());
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\nelement vertex "
      << mesh.number_of_vertices()
      << "\nproperty double x\nproperty double y\nproperty double z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << (quality ? "property float quality\n" : "") << "element face " << mesh.number_of_faces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  if (binary) {
    std::string buffer; // written in blocks of about 1 MB
    auto flush = [&](bool last) {
      if (last || buffer.size() > (1u << 20)) {
        out.write(buffer.data(), std::streamsize(buffer.size()));
        buffer.clear();
      }
    };
    for (auto v : mesh.vertices()) {
      const Point& p = mesh.point(v);
      const auto& c = colours[v.idx()];
      for (double x : {p.x(), p.y(), p.z()})
        append_little_endian(buffer, x);
      for (int k = 0; k < 3; ++k)
        append_little_endian(buffer, static_cast<unsigned char>(c[k]));
      if (quality)
        append_little_endian(buffer, static_cast<float>((*quality)[v.idx()]));
      flush(false);
    }
    for (auto f : mesh.faces()) {
      append_little_endian(buffer, static_cast<unsigned char>(mesh.degree(f)));
      for (auto v : vertices_around_face(mesh.halfedge(f), mesh))
        append_little_endian(buffer, static_cast<std::int32_t>(v.idx()));
      flush(false);
    }
    flush(true);
    output.commit();
    return;
  }
  out << std::setprecision(17);
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    const auto& c = colours[v.idx()];
    out << p.x() << " " << p.y() << " " << p.z() << " " << c[0] << " " << c[1] << " " << c[2];
    if (quality)
      out << " " << static_cast<float>((*quality)[v.idx()]);
    out << "\n";
  }
  for (auto f : mesh.faces()) {
    out << mesh.degree(f);
    for (auto v : vertices_around_face(mesh.halfedge(f), mesh))
      out << " " << v.idx();
    out << "\n";
  }
  output.commit();
}

/// Writes closed polylines in CGAL's polylines format (one per line: n x y z ..., the first
/// point repeated at the end).
inline void write_closed_polylines(const std::string& file,
                                   const std::vector<std::vector<Point>>& polylines)
{
  Output_file output(file);
  std::ofstream& out = output.stream();
  out << std::setprecision(17);
  for (const auto& pl : polylines) {
    if (pl.empty())
      continue;
    out << pl.size() + 1;
    for (std::size_t i = 0; i <= pl.size(); ++i) {
      const Point& p = pl[i % pl.size()];
      out << " " << p.x() << " " << p.y() << " " << p.z();
    }
    out << "\n";
  }
  output.commit();
}


/// Gives `colour` to vertex `v` of `mesh` and to the vertices within `rings` edges of it.
inline void paint_around(const Mesh& mesh, std::size_t v, const std::array<int, 3>& colour, int rings,
                         std::vector<std::array<int, 3>>& colours)
{
  std::vector<Mesh::Vertex_index> front{Mesh::Vertex_index(Mesh::size_type(v))};
  colours[v] = colour;
  for (int r = 0; r < rings; ++r) {
    std::vector<Mesh::Vertex_index> next;
    for (auto u : front)
      for (auto w : vertices_around_target(mesh.halfedge(u), mesh))
        if (colours[w.idx()] != colour) {
          colours[w.idx()] = colour;
          next.push_back(w);
        }
    front.swap(next);
  }
}

/// The pose of `b` that best takes its vertices onto their partners in `a` (`pairs`: vertex of
/// a, vertex of b) in the least-squares sense: a uniform scale, a translation and one of the 24
/// rotations that permute the coordinate axes (models are drawn upright along an axis, so this
/// keeps them upright where a free rotation would tilt them towards unlike proportions). The
/// identity when fewer than 3 pairs are given.
inline std::function<Point(const Point&)> pose_onto(const Mesh& a, const Mesh& b,
                                                   const std::vector<std::pair<std::size_t, std::size_t>>& pairs)
{
  using V = std::array<double, 3>;
  if (pairs.size() < 3)
    return [](const Point& p) { return p; };
  auto coords = [](const Point& p) { return V{p.x(), p.y(), p.z()}; };
  V ca{0, 0, 0}, cb{0, 0, 0};
  for (const auto& [i, j] : pairs)
    for (int k = 0; k < 3; ++k) {
      ca[k] += coords(a.point(Mesh::Vertex_index(Mesh::size_type(i))))[k] / double(pairs.size());
      cb[k] += coords(b.point(Mesh::Vertex_index(Mesh::size_type(j))))[k] / double(pairs.size());
    }
  // the sums that the fit of each rotation needs: C = sum x y^T (centred), |y|^2
  double c[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, yy = 0;
  for (const auto& [i, j] : pairs) {
    const V x = coords(a.point(Mesh::Vertex_index(Mesh::size_type(i))));
    const V y = coords(b.point(Mesh::Vertex_index(Mesh::size_type(j))));
    for (int r = 0; r < 3; ++r) {
      yy += (y[r] - cb[r]) * (y[r] - cb[r]);
      for (int k = 0; k < 3; ++k)
        c[r][k] += (x[r] - ca[r]) * (y[k] - cb[k]);
    }
  }
  // rotation R: coordinate r of the image is sign[r] * coordinate perm[r]; the best scale is
  // tr(R^T C) / |y|^2 and the residual falls as tr(R^T C)^2 / |y|^2 grows
  std::array<int, 3> perm{0, 1, 2}, best_perm{0, 1, 2};
  V best_sign{1, 1, 1};
  double best = -1;
  do {
    const bool odd = (perm[0] > perm[1]) + (perm[0] > perm[2]) + (perm[1] > perm[2]) == 1 ||
                     (perm[0] > perm[1]) + (perm[0] > perm[2]) + (perm[1] > perm[2]) == 3;
    for (int m = 0; m < 8; ++m) {
      const V sign{m & 1 ? -1.0 : 1.0, m & 2 ? -1.0 : 1.0, m & 4 ? -1.0 : 1.0};
      if ((sign[0] * sign[1] * sign[2] < 0) != odd)
        continue; // a mirror
      const double t = sign[0] * c[0][perm[0]] + sign[1] * c[1][perm[1]] + sign[2] * c[2][perm[2]];
      if (t > best) {
        best = t;
        best_perm = perm;
        best_sign = sign;
      }
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  const double scale = yy > 0 && best > 0 ? best / yy : 1.0;
  return [=](const Point& p) {
    const V y = coords(p);
    V q;
    for (int r = 0; r < 3; ++r)
      q[r] = ca[r] + scale * best_sign[r] * (y[best_perm[r]] - cb[best_perm[r]]);
    return Point(q[0], q[1], q[2]);
  };
}

/// Writes meshes `a` and `b` side by side (b beside a, a fifth of a's width apart, across the
/// direction of a's least extent, along x or z) as one coloured PLY; `colours_a` and `colours_b` are by vertex index of each mesh.
/// With corresponding vertices `pairs` (vertex of a, vertex of b), `b` is first turned and
/// scaled into `a`'s pose (`pose_onto()`), so that the two read alike in a picture.
/// Returns the mesh written (for its picture).
inline Mesh write_side_by_side_ply(const std::string& file, const Mesh& a, const Mesh& b,
                                   const std::vector<std::array<int, 3>>& colours_a,
                                   const std::vector<std::array<int, 3>>& colours_b,
                                   const std::vector<std::pair<std::size_t, std::size_t>>& pairs = {})
{
  Mesh posed = b;
  const auto onto_a = pose_onto(a, b, pairs);
  for (auto v : posed.vertices())
    posed.point(v) = onto_a(posed.point(v));
  Mesh both;
  const CGAL::Bbox_3 ba = CGAL::Polygon_mesh_processing::bbox(a);
  const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(posed);
  // the pictures look along a's least extent with +Y up (+Z when that is Y): b goes to the
  // right, along the third axis
  int view = 0;
  for (int i = 1; i < 3; ++i)
    if (ba.max(i) - ba.min(i) < ba.max(view) - ba.min(view))
      view = i;
  const int up = view == 1 ? 2 : 1, axis = 3 - view - up;
  // the camera sits on the + side of the view axis: screen right is (-view) x up
  const double right = ((view + 1) % 3 == up) ? -1.0 : 1.0;
  std::array<double, 3> shift = {0, 0, 0};
  shift[axis] = right > 0 ? ba.max(axis) - bb.min(axis) + 0.2 * (ba.max(axis) - ba.min(axis))
                          : ba.min(axis) - bb.max(axis) - 0.2 * (ba.max(axis) - ba.min(axis));
  for (auto v : a.vertices())
    both.add_vertex(a.point(v));
  for (auto v : posed.vertices())
    both.add_vertex(posed.point(v) + Kernel::Vector_3(shift[0], shift[1], shift[2]));
  auto add_faces = [&both](const Mesh& m, std::size_t offset) {
    for (auto f : m.faces()) {
      std::vector<Mesh::Vertex_index> vs;
      for (auto v : vertices_around_face(m.halfedge(f), m))
        vs.push_back(Mesh::Vertex_index(Mesh::size_type(v.idx() + offset)));
      both.add_face(vs);
    }
  };
  add_faces(a, 0);
  add_faces(posed, num_vertices(a));
  std::vector<std::array<int, 3>> colours(colours_a);
  colours.insert(colours.end(), colours_b.begin(), colours_b.end());
  write_coloured_ply(file, both, colours);
  return both;
}

} // namespace symaxis

#endif // SYMAXIS_OUTPUT_H
