// symaxis transfer MAP A B: per-vertex data (colours, labels, scalars, texture coordinates) of A
// carried onto B through a dense map from A to B, or of B onto A with --pull.
#ifndef SYMAXIS_COMMAND_TRANSFER_H
#define SYMAXIS_COMMAND_TRANSFER_H

#include "common.h"
#include "file_vertices.h"
#include "output.h"
#include "render.h"

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_map.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace symaxis {

namespace transfer_detail {

namespace SAC = CGAL::Symmetry_axis_correspondence;

/// The data a transfer carries.
enum class Data_kind { colours, labels, scalars, uv };

/// A point of a mesh as three of its vertices (mesh vertex indices) and their weights.
struct Corner_weights
{
  std::array<std::size_t, 3> vertex;
  std::array<double, 3> weight;
};

/// The text of a `--labels` or `--scalars` file: one value per file vertex of the mesh of
/// `report`, separated by blanks or newlines, '#' starting a comment. Labels must be integers.
/// \throws Input_error naming the file and the line of a bad value or of a wrong count
inline std::vector<double> read_vertex_values(const std::string& file, const SAC::Input_report& report,
                                              bool integers)
{
  std::ifstream in(file);
  if (!in)
    throw SAC::Input_error(file, SAC::Input_problem::missing_file, "cannot open the file for reading");
  const std::size_t expected = report.input_points.size();
  std::vector<double> values;
  std::size_t count = 0, line = 0, excess_line = 0;
  std::string text;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream ls(text.substr(0, text.find('#')));
    std::string token;
    while (ls >> token) {
      char* end = nullptr;
      errno = 0;
      double x = 0;
      if (integers) {
        const long long n = std::strtoll(token.c_str(), &end, 10);
        x = double(n);
        if (*end != '\0' || errno == ERANGE || std::llabs(n) > (1LL << 31))
          throw SAC::Input_error(file, SAC::Input_problem::unreadable_file,
                                 "line " + std::to_string(line) + ": '" + token + "' is not an integer label");
      } else {
        x = std::strtod(token.c_str(), &end);
        if (*end != '\0' || !std::isfinite(x))
          throw SAC::Input_error(file, SAC::Input_problem::invalid_coordinate,
                                 "line " + std::to_string(line) + ": '" + token + "' is not a finite number");
      }
      if (++count == expected + 1)
        excess_line = line;
      if (count <= expected)
        values.push_back(x);
    }
  }
  if (count != expected)
    throw SAC::Input_error(file, SAC::Input_problem::unreadable_file,
                           "line " + std::to_string(count > expected ? excess_line : std::max<std::size_t>(line, 1)) +
                             ": " + std::to_string(count) + " values, the mesh has " + std::to_string(expected) +
                             " vertices (one value per vertex of " + report.file + ")");
  return values;
}

/// The texture coordinates of an OBJ file, one (u, v) per file vertex (`v` record): those of
/// the `f v/vt` corners of the vertex, or, when no face corner names a `vt`, the i-th `vt` for
/// the i-th `v`. Vertices no face uses get (0, 0).
/// \throws Input_error naming the file (and the line) when the file is not an OBJ, has no
/// texture coordinates, names a `vt` that does not exist, or gives a vertex two different
/// texture coordinates (a texture seam: the transfer takes one per vertex)
inline std::vector<std::array<double, 2>> read_obj_texture_coordinates(const std::string& file,
                                                                       const SAC::Input_report& report)
{
  auto fail = [&](std::size_t line, const std::string& what) {
    throw SAC::Input_error(file, SAC::Input_problem::unreadable_file,
                           (line ? "line " + std::to_string(line) + ": " : std::string()) + what);
  };
  if (report.format != "OBJ")
    fail(0, "--uv reads texture coordinates from an OBJ file with vt records, not " + report.format);
  std::ifstream in(file);
  if (!in)
    throw SAC::Input_error(file, SAC::Input_problem::missing_file, "cannot open the file for reading");
  std::vector<std::array<double, 2>> vt;
  std::vector<std::size_t> vt_line;
  std::vector<long long> corner_vertex, corner_vt; // every face corner, in file order
  std::vector<std::size_t> corner_line;
  std::size_t n_vertices = 0, line = 0;
  std::string text;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream ls(text.substr(0, text.find('#')));
    std::string kind;
    if (!(ls >> kind))
      continue;
    if (kind == "v")
      ++n_vertices;
    else if (kind == "vt") {
      double u = 0, v = 0;
      if (!(ls >> u))
        fail(line, "a vt record without coordinates");
      if (!(ls >> v))
        v = 0; // a one-dimensional texture coordinate
      if (!std::isfinite(u) || !std::isfinite(v))
        fail(line, "a non-finite texture coordinate");
      vt.push_back({u, v});
      vt_line.push_back(line);
    } else if (kind == "f") {
      std::string corner;
      while (ls >> corner) {
        // v, v/vt, v//vn or v/vt/vn; negative indices count back from the last record
        const std::size_t slash = corner.find('/');
        const long long vi = std::atoll(corner.substr(0, slash).c_str());
        long long ti = 0;
        if (slash != std::string::npos && slash + 1 < corner.size() && corner[slash + 1] != '/')
          ti = std::atoll(corner.substr(slash + 1).c_str());
        corner_vertex.push_back(vi < 0 ? (long long)n_vertices + vi : vi - 1);
        corner_vt.push_back(ti == 0 ? -1 : (ti < 0 ? (long long)vt.size() + ti : ti - 1));
        corner_line.push_back(line);
      }
    }
  }
  if (n_vertices != report.input_points.size())
    fail(0, "has " + std::to_string(n_vertices) + " v records, but the mesh reader found " +
              std::to_string(report.input_points.size()) + " points");
  if (vt.empty())
    fail(0, "has no vt records: --uv needs texture coordinates");
  std::vector<std::array<double, 2>> uv(n_vertices, {0.0, 0.0});
  const bool faces_name_vt =
    std::any_of(corner_vt.begin(), corner_vt.end(), [](long long t) { return t >= 0; });
  if (!faces_name_vt) {
    if (vt.size() != n_vertices)
      fail(0, "has " + std::to_string(vt.size()) + " vt records for " + std::to_string(n_vertices) +
                " vertices and its faces name none: give one vt per v, or f v/vt corners");
    return vt;
  }
  std::vector<long long> source(n_vertices, -1); // the vt of each vertex, for the seam message
  for (std::size_t k = 0; k < corner_vertex.size(); ++k) {
    const long long v = corner_vertex[k], t = corner_vt[k];
    if (v < 0 || v >= (long long)n_vertices)
      continue; // read_input() has reported it
    if (t < 0)
      fail(corner_line[k], "a face corner of vertex " + std::to_string(v + 1) +
                             " has no texture coordinate (f v/vt expected on every corner)");
    if (t >= (long long)vt.size())
      fail(corner_line[k], "a face corner names vt " + std::to_string(t + 1) + " but the file has " +
                             std::to_string(vt.size()) + " before it");
    if (source[v] < 0) {
      source[v] = t;
      uv[v] = vt[t];
    } else if (vt[t] != uv[v])
      fail(corner_line[k], "vertex " + std::to_string(v + 1) + " has two texture coordinates (vt " +
                             std::to_string(source[v] + 1) + " and vt " + std::to_string(t + 1) +
                             "): a texture seam; --uv takes one texture coordinate per vertex");
  }
  return uv;
}

/// Mesh vertex `v` of the mesh of `report` takes the value of its file vertex: `file_values`
/// (`dim` numbers per file vertex) by mesh vertex index.
inline std::vector<double> by_mesh_vertex(const std::vector<double>& file_values, std::size_t dim,
                                          const SAC::Input_report& report)
{
  const std::vector<std::size_t>& file_of = report.mesh_vertex_to_input_vertex;
  std::vector<double> out(file_of.size() * dim);
  for (std::size_t v = 0; v < file_of.size(); ++v)
    for (std::size_t k = 0; k < dim; ++k)
      out[v * dim + k] = file_values[file_of[v] * dim + k];
  return out;
}

/// The weights of point `p` at the point of triangle (a, b, c) closest to it, for a, b and c
/// (Ericson, Real-Time Collision Detection, 5.1.5: one of seven regions).
inline std::array<double, 3> closest_point_weights(const Point& p, const Point& a, const Point& b, const Point& c)
{
  using V = Kernel::Vector_3;
  const V ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab * ap, d2 = ac * ap;
  if (d1 <= 0 && d2 <= 0)
    return {1, 0, 0};
  const V bp = p - b;
  const double d3 = ab * bp, d4 = ac * bp;
  if (d3 >= 0 && d4 <= d3)
    return {0, 1, 0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double t = d1 / (d1 - d3);
    return {1 - t, t, 0};
  }
  const V cp = p - c;
  const double d5 = ab * cp, d6 = ac * cp;
  if (d6 >= 0 && d5 <= d6)
    return {0, 0, 1};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return {1 - t, 0, t};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0, 1 - t, t};
  }
  const double sum = va + vb + vc;
  if (!(sum > 0))
    return {1, 0, 0};
  return {va / sum, vb / sum, vc / sum};
}

/// Where each vertex of the map's target lies on its source: the map carries every source
/// triangle to the triangle of its corners' images; a target vertex is located in the image
/// triangle nearest to it, with the weights of its closest point there. Returns one
/// `Corner_weights` of source mesh vertices per target mesh vertex. Images of triangles that the
/// map collapses are skipped; when all are, each target vertex takes the source vertex whose
/// image is nearest (`Surface_map::push_forward()`).
inline std::vector<Corner_weights> locate_on_source(const SAC::Surface_map<Mesh>& map)
{
  const Mesh& source = map.source_mesh();
  const Mesh& target = map.target_mesh();
  std::vector<Point> image(map.size());
  for (std::size_t i = 0; i < map.size(); ++i)
    image[i] = map.image_point(i);
  std::vector<Kernel::Triangle_3> triangles;
  std::vector<std::array<std::size_t, 3>> corners;
  for (auto f : source.faces()) {
    std::array<std::size_t, 3> c{};
    int k = 0;
    for (auto v : vertices_around_face(source.halfedge(f), source))
      if (k < 3)
        c[k++] = v.idx();
    if (k != 3 || CGAL::collinear(image[c[0]], image[c[1]], image[c[2]]))
      continue;
    triangles.emplace_back(image[c[0]], image[c[1]], image[c[2]]);
    corners.push_back(c);
  }
  std::vector<Corner_weights> out(num_vertices(target));
  if (triangles.empty()) {
    std::vector<std::size_t> ids(map.size());
    std::iota(ids.begin(), ids.end(), std::size_t(0));
    const std::vector<std::size_t> nearest = map.push_forward(ids);
    for (std::size_t j = 0; j < out.size(); ++j)
      out[j] = {{nearest[j], nearest[j], nearest[j]}, {1, 0, 0}};
    return out;
  }
  using Iterator = std::vector<Kernel::Triangle_3>::const_iterator;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, Iterator>>>;
  Tree tree(triangles.cbegin(), triangles.cend());
  tree.accelerate_distance_queries();
  for (std::size_t j = 0; j < out.size(); ++j) {
    const Point& p = target.point(map.target_vertex(j));
    const std::size_t t = std::size_t(tree.closest_point_and_primitive(p).second - triangles.cbegin());
    const auto& tri = triangles[t];
    out[j] = {corners[t], closest_point_weights(p, tri[0], tri[1], tri[2])};
  }
  return out;
}

/// The location of every source vertex's image as `Corner_weights` of target mesh vertices
/// (the corners of `Surface_map::Face_location`).
inline std::vector<Corner_weights> image_corners(const SAC::Surface_map<Mesh>& map)
{
  const Mesh& target = map.target_mesh();
  std::vector<Corner_weights> out(map.size());
  for (std::size_t i = 0; i < map.size(); ++i) {
    const auto& loc = map.image(i);
    const auto h = target.halfedge(loc.first);
    out[i] = {{map.target_index(target.source(h)), map.target_index(target.target(h)),
               map.target_index(target.target(target.next(h)))},
              loc.second};
  }
  return out;
}

/// `values` (`dim` numbers per vertex of the data's mesh) interpolated at `where`.
inline std::vector<double> interpolate(const std::vector<double>& values, std::size_t dim,
                                       const std::vector<Corner_weights>& where)
{
  std::vector<double> out(where.size() * dim, 0.0);
  for (std::size_t j = 0; j < where.size(); ++j)
    for (int c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < dim; ++k)
        out[j * dim + k] += where[j].weight[c] * values[where[j].vertex[c] * dim + k];
  return out;
}

/// The label of largest total weight among the corners of each of `where` (a tie: the corner
/// listed first among them).
inline std::vector<double> majority_labels(const std::vector<double>& labels, const std::vector<Corner_weights>& where)
{
  std::vector<double> out(where.size());
  for (std::size_t j = 0; j < where.size(); ++j) {
    double best_weight = -1;
    for (int c = 0; c < 3; ++c) {
      const double label = labels[where[j].vertex[c]];
      double total = 0;
      for (int d = 0; d < 3; ++d)
        if (labels[where[j].vertex[d]] == label)
          total += where[j].weight[d];
      if (total > best_weight) {
        best_weight = total;
        out[j] = label;
      }
    }
  }
  return out;
}

/// The colour of the `rank`-th label (hues spaced by the golden angle: the colours of labels of
/// neighbouring ranks differ clearly however many labels there are).
inline std::array<int, 3> label_colour(std::size_t rank)
{
  const double h = 6.0 * std::fmod(0.1 + 0.618033988749895 * double(rank), 1.0);
  const double s = 0.7, v = 0.95, c = v * s, x = c * (1 - std::fabs(std::fmod(h, 2.0) - 1)), m = v - c;
  const int sector = std::min(5, int(h));
  const std::array<std::array<double, 3>, 6> rgb{
    {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}}};
  return {int(std::lround(255 * (rgb[sector][0] + m))), int(std::lround(255 * (rgb[sector][1] + m))),
          int(std::lround(255 * (rgb[sector][2] + m)))};
}

/// The result's mesh in its file's vertex order: PLY (`colours`, and `labels` or `quality` when
/// given) or, with `uv`, OBJ. Faces are those of the repaired mesh, their corners renamed to
/// file vertex ids; file points no face uses are written too, so that vertex i of the file
/// written is file vertex i.
inline void write_result_mesh(std::ostream& out, const Mesh& mesh, const SAC::Input_report& report,
                              const std::string& comment, const std::vector<std::array<int, 3>>& colours,
                              const std::vector<double>* labels, const std::vector<double>* quality,
                              const std::vector<double>* uv)
{
  const std::size_t n = report.input_points.size();
  const std::vector<std::size_t>& file_of = report.mesh_vertex_to_input_vertex;
  out << std::setprecision(17);
  if (uv != nullptr) {
    out << "# " << comment << "\n";
    for (std::size_t i = 0; i < n; ++i)
      out << "v " << report.input_points[i][0] << " " << report.input_points[i][1] << " " << report.input_points[i][2]
          << "\n";
    for (std::size_t i = 0; i < n; ++i)
      out << "vt " << (*uv)[2 * i] << " " << (*uv)[2 * i + 1] << "\n";
    for (auto f : mesh.faces()) {
      out << "f";
      for (auto v : vertices_around_face(mesh.halfedge(f), mesh))
        out << " " << file_of[v.idx()] + 1 << "/" << file_of[v.idx()] + 1;
      out << "\n";
    }
    return;
  }
  const bool binary = binary_ply(n);
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\ncomment " << comment
      << "\nelement vertex " << n
      << "\nproperty double x\nproperty double y\nproperty double z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  if (labels != nullptr)
    out << "property int label\n";
  if (quality != nullptr)
    out << "property float quality\n";
  out << "element face " << mesh.number_of_faces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  if (binary) {
    std::string buffer;
    for (std::size_t i = 0; i < n; ++i) {
      for (double x : report.input_points[i])
        append_little_endian(buffer, x);
      for (int k = 0; k < 3; ++k)
        append_little_endian(buffer, static_cast<unsigned char>(colours[i][k]));
      if (labels != nullptr)
        append_little_endian(buffer, static_cast<std::int32_t>((*labels)[i]));
      if (quality != nullptr)
        append_little_endian(buffer, float((*quality)[i]));
    }
    for (auto f : mesh.faces()) {
      append_little_endian(buffer, static_cast<unsigned char>(mesh.degree(f)));
      for (auto v : vertices_around_face(mesh.halfedge(f), mesh))
        append_little_endian(buffer, static_cast<std::int32_t>(file_of[v.idx()]));
    }
    out.write(buffer.data(), std::streamsize(buffer.size()));
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = report.input_points[i];
    out << p[0] << " " << p[1] << " " << p[2] << " " << colours[i][0] << " " << colours[i][1] << " " << colours[i][2];
    if (labels != nullptr)
      out << " " << (long long)(*labels)[i];
    if (quality != nullptr)
      out << " " << std::setprecision(9) << float((*quality)[i]) << std::setprecision(17);
    out << "\n";
  }
  for (auto f : mesh.faces()) {
    out << mesh.degree(f);
    for (auto v : vertices_around_face(mesh.halfedge(f), mesh))
      out << " " << file_of[v.idx()];
    out << "\n";
  }
}

inline std::string lower(std::string s)
{
  for (char& c : s)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

} // namespace transfer_detail

/// The command line of `symaxis transfer`.
inline const Command_spec& transfer_spec()
{
  static const Command_spec spec = [] {
    std::vector<Option> options{
      {"colors", "", "", "the position colours of A (those of symaxis map), interpolated"},
      {"labels", "FILE", "", "one integer label per vertex of A, carried by majority"},
      {"scalars", "FILE", "", "one number per vertex of A, interpolated"},
      {"uv", "", "", "the texture coordinates of A (an OBJ with vt records), interpolated"},
      {"pull", "", "", "carry data of B onto A instead (--labels/--scalars: per vertex of B)"},
      binary_option(),
      {"out", "FILE", "B.transferred.ply, B.transferred.obj for --uv, A.transferred.* with --pull",
       "the result (.ply, or .obj for --uv); default in the current folder", 'o'}};
    for (const Option& o : picture_options(true))
      options.push_back(o);
    return Command_spec{
      "transfer", "MAP A B", "carry per-vertex data of A onto B through a map from A to B (or of B onto A)",
      options, 3, 3,
      "Give one of --colors, --labels FILE, --scalars FILE and --uv.\n"
      "\n"
      "MAP is the map.txt of 'symaxis map A B': one line per vertex of A's file, 'target_vertex face w0\n"
      "w1 w2' (a vertex and a face of B, the weights of the face's corners), or one vertex of B per line\n"
      "(the .map files of the original Blended Intrinsic Maps program).\n"
      "\n"
      "Every vertex id is a vertex of a mesh file, 0-based in file order. A --labels or --scalars FILE\n"
      "holds one value per vertex of the file of the data's mesh (A; B with --pull), separated by blanks\n"
      "or newlines, '#' starting a comment. --uv reads the texture coordinates of that mesh, an OBJ: one\n"
      "per vertex, the vt named by its 'f v/vt' corners (a vertex whose corners name different\n"
      "coordinates, a texture seam, is an error), or the i-th vt for the i-th v when no corner names one.\n"
      "\n"
      "Onto B (default): each vertex of B is located on A in the nearest of the images of A's triangles;\n"
      "values are interpolated there, labels take the label of largest total weight among the triangle's\n"
      "corners. With --pull, each vertex of A takes the values of B interpolated at its image, and the\n"
      "label of the image's nearest vertex.\n"
      "\n"
      "The result has one value per vertex of the result's mesh file (B; A with --pull), in file order:\n"
      "  --colors   a PLY with vertex colours\n"
      "  --scalars  a PLY with 'property float quality' and a colour ramp from the least to the\n"
      "             greatest value, and FILE.txt: the values, one per line (B.transferred.txt)\n"
      "  --labels   a PLY with 'property int label' and a colour per label (by its rank among the\n"
      "             data's labels), and FILE.txt likewise\n"
      "  --uv       an OBJ with one vt per v\n"
      "FILE.txt is the output's name with the extension .txt, ready for numpy.loadtxt."};
  }();
  return spec;
}

/// `symaxis transfer MAP A B (--colors | --labels FILE | --scalars FILE | --uv) [--pull]
/// [--out FILE] [--png]`: carries per-vertex data of A onto B through a map from A to B (of B
/// onto A with --pull) and writes the result's mesh with them (see `transfer_spec()`).
inline int run_transfer(const std::vector<std::string>& argv)
{
  using namespace transfer_detail;
  const Arguments args(argv, transfer_spec());
  std::vector<Data_kind> kinds;
  if (args.has("colors"))
    kinds.push_back(Data_kind::colours);
  if (args.has("labels"))
    kinds.push_back(Data_kind::labels);
  if (args.has("scalars"))
    kinds.push_back(Data_kind::scalars);
  if (args.has("uv"))
    kinds.push_back(Data_kind::uv);
  if (kinds.size() != 1)
    throw Usage_error(std::string(kinds.empty() ? "give one of" : "give only one of") +
                      " --colors, --labels FILE, --scalars FILE and --uv (see symaxis transfer --help)");
  const Data_kind kind = kinds.front();
  const bool pull = args.has("pull");
  Pictures pictures(args); // checks --size, --view and --up before reading
  const std::string map_file = args.positional()[0], file_a = args.positional()[1], file_b = args.positional()[2];
  const std::string& data_file = pull ? file_b : file_a;
  const std::string& result_file = pull ? file_a : file_b;
  const std::string extension = kind == Data_kind::uv ? ".obj" : ".ply";
  const std::filesystem::path out = args.get(
    "out", std::filesystem::path(result_file).stem().string() + ".transferred" + extension);
  if (lower(out.extension().string()) != extension)
    throw Usage_error("--out must end in " + extension + (kind == Data_kind::uv ? " (--uv writes an OBJ)" : ""));
  const bool with_text = kind == Data_kind::labels || kind == Data_kind::scalars;
  const std::filesystem::path text_out = std::filesystem::path(out).replace_extension(".txt");

  Mesh mesh_a, mesh_b;
  const auto reports = read_two_inputs(file_a, mesh_a, file_b, mesh_b);
  const SAC::Input_report& report_a = reports.first;
  const SAC::Input_report& report_b = reports.second;
  const SAC::Input_report& data_report = pull ? report_b : report_a;
  const SAC::Input_report& result_report = pull ? report_a : report_b;
  const Mesh& data_mesh = pull ? mesh_b : mesh_a;
  const Mesh& result_mesh = pull ? mesh_a : mesh_b;

  // the data, by mesh vertex of the data's mesh: dim numbers per vertex
  std::size_t dim = 1;
  std::vector<double> data;
  const char* what = "";
  switch (kind) {
  case Data_kind::colours: {
    dim = 3;
    what = "position colours";
    for (const auto& c : position_colours(data_mesh))
      data.insert(data.end(), {double(c[0]), double(c[1]), double(c[2])});
    break;
  }
  case Data_kind::labels:
    what = "labels";
    data = by_mesh_vertex(read_vertex_values(args.get("labels", ""), data_report, true), 1, data_report);
    break;
  case Data_kind::scalars:
    what = "scalars";
    data = by_mesh_vertex(read_vertex_values(args.get("scalars", ""), data_report, false), 1, data_report);
    break;
  case Data_kind::uv: {
    dim = 2;
    what = "texture coordinates";
    std::vector<double> flat;
    for (const auto& t : read_obj_texture_coordinates(data_file, data_report))
      flat.insert(flat.end(), {t[0], t[1]});
    data = by_mesh_vertex(flat, 2, data_report);
    break;
  }
  }
  const SAC::Surface_map<Mesh> map = read_map_file(map_file, mesh_a, mesh_b, report_a, report_b);

  // carried onto the result's mesh vertices, then by file vertex of the result's mesh
  const std::vector<Corner_weights> where = pull ? image_corners(map) : locate_on_source(map);
  std::vector<double> carried;
  if (kind != Data_kind::labels)
    carried = interpolate(data, dim, where);
  else if (pull)
    carried = map.pull_back_nearest(data);
  else
    carried = majority_labels(data, where);
  const std::size_t n_file = result_report.input_points.size();
  std::vector<double> values(n_file * dim);
  for (std::size_t i = 0; i < n_file; ++i) {
    const std::size_t v = mesh_vertex_of_file_vertex(result_report, result_mesh, i);
    for (std::size_t k = 0; k < dim; ++k)
      values[i * dim + k] = carried[v * dim + k];
  }

  std::vector<std::array<int, 3>> colours(n_file, std::array<int, 3>{200, 200, 200});
  double lo = 0, hi = 0;
  std::set<long long> distinct;
  if (kind == Data_kind::colours)
    for (std::size_t i = 0; i < n_file; ++i)
      for (int k = 0; k < 3; ++k)
        colours[i][k] = int(std::lround(std::min(255.0, std::max(0.0, values[3 * i + k]))));
  if (kind == Data_kind::scalars && n_file > 0) {
    lo = *std::min_element(values.begin(), values.end());
    hi = *std::max_element(values.begin(), values.end());
    for (std::size_t i = 0; i < n_file; ++i)
      colours[i] = ramp_colour(hi > lo ? (values[i] - lo) / (hi - lo) : 0.5);
  }
  if (kind == Data_kind::labels) {
    // a colour per label by its rank among the data's labels: the same for every result of
    // one labelling
    std::map<long long, std::size_t> rank;
    for (double x : data)
      rank.emplace((long long)x, 0);
    std::size_t k = 0;
    for (auto& r : rank)
      r.second = k++;
    for (std::size_t i = 0; i < n_file; ++i) {
      colours[i] = label_colour(rank.at((long long)values[i]));
      distinct.insert((long long)values[i]);
    }
  }

  if (!out.parent_path().empty())
    create_output_directory(out.parent_path());
  const std::string comment = std::string("symaxis transfer: ") + what + " of " + data_file + " through " + map_file;
  write_output_file(out, [&](std::ostream& s) {
    write_result_mesh(s, result_mesh, result_report, comment, colours, kind == Data_kind::labels ? &values : nullptr,
                      kind == Data_kind::scalars ? &values : nullptr, kind == Data_kind::uv ? &values : nullptr);
  });
  if (with_text)
    write_output_file(text_out, [&](std::ostream& s) {
      s << std::setprecision(17);
      for (double x : values)
        if (kind == Data_kind::labels)
          s << (long long)x << "\n";
        else
          s << x << "\n";
    });

  console() << what << " of " << data_file << " carried onto " << result_file << " through " << map_file
            << (pull ? " (pulled back)" : "") << ": " << n_file << " vertices";
  if (kind == Data_kind::labels)
    console() << ", " << distinct.size() << (distinct.size() == 1 ? " label" : " labels");
  if (kind == Data_kind::scalars)
    console() << ", values in [" << lo << ", " << hi << "]";
  console() << "\n  wrote " << out.string() << (with_text ? ", " + text_out.string() : std::string()) << "\n";
  pictures.add(out, result_mesh);
  pictures.draw();
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_TRANSFER_H
