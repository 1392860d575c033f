// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_MAP_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_MAP_H

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/internal/nearest_vertex.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <map>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

template <class TriangleMesh>
class Surface_map;

template <class TriangleMesh>
Surface_map<TriangleMesh> read_surface_map(std::istream& in, const TriangleMesh& source,
                                           const TriangleMesh& target,
                                           const std::vector<std::size_t>& source_input_to_mesh,
                                           const std::vector<std::size_t>& target_input_to_mesh,
                                           const std::string& file = std::string());

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief A dense map from the vertices of a source triangle mesh to points of a target
/// triangle mesh: for every source vertex, a target face and barycentric coordinates in it.
///
/// Vertices and faces are designated by their index in the iteration order of `vertices()` and
/// `faces()` (for a mesh read from a file, the file's order). Barycentric coordinates are those
/// of `CGAL::Polygon_mesh_processing::Face_location` (for the corners `source(h)`, `target(h)`,
/// `target(next(h))` of `h = halfedge(f)`).
///
/// The text format (`write()`, `read()`) has one line per source vertex,
/// `target_vertex face w0 w1 w2`: the target vertex nearest to the image, the face, and the
/// weights of the face's corners in the order of `vertices_around_face(halfedge(f))` — for a
/// mesh read from a file, the order in which the file lists the face's vertices. All indices
/// are 0-based.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles; source and target
/// have the same type
template <class TriangleMesh>
class Surface_map
{
public:
  /// vertex descriptor of the meshes
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// face descriptor of the meshes
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// a point on the target: a face and barycentric coordinates
  using Face_location = CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, double>;
  /// the point type of the meshes
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type;

  /// builds a map from `source` to `target` with every image at the first corner of the first
  /// target face; fill it with `set_image()`. The meshes must outlive the map.
  /// \param source the source mesh
  /// \param target the target mesh
  Surface_map(const TriangleMesh& source, const TriangleMesh& target)
    : m_source(&source), m_target(&target)
  {
    index_meshes();
    const Face_location first{m_target_faces.empty() ? face_descriptor() : m_target_faces[0],
                              {{1.0, 0.0, 0.0}}};
    m_images.assign(m_source_vertices.size(), first);
  }

  /// builds a map from `source` to `target` with `images[i]` the image of source vertex `i`.
  /// \pre `images.size()` is the number of vertices of `source`
  /// \param source the source mesh
  /// \param target the target mesh
  /// \param images one location on `target` per source vertex index
  Surface_map(const TriangleMesh& source, const TriangleMesh& target, std::vector<Face_location> images)
    : m_source(&source), m_target(&target), m_images(std::move(images))
  {
    index_meshes();
    if (m_images.size() != m_source_vertices.size())
      throw std::invalid_argument("Surface_map: one image per source vertex is needed");
  }

  /// the source mesh
  /// \returns the source mesh
  const TriangleMesh& source_mesh() const { return *m_source; }
  /// the target mesh
  /// \returns the target mesh
  const TriangleMesh& target_mesh() const { return *m_target; }
  /// the number of source vertices
  /// \returns the number of source vertices
  std::size_t size() const { return m_images.size(); }

  /// the image of source vertex `i`
  /// \param i a source vertex index
  /// \returns a face of the target and barycentric coordinates in it
  const Face_location& image(std::size_t i) const { return m_images[i]; }
  /// the images of all source vertices, by source vertex index
  /// \returns the images of all source vertices, by source vertex index
  const std::vector<Face_location>& images() const { return m_images; }
  /// sets the image of source vertex `i`
  /// \param i a source vertex index
  /// \param location its image: a face of the target and barycentric coordinates
  void set_image(std::size_t i, const Face_location& location) { m_images[i] = location; }

  /// the source vertex of index `i`
  /// \param i a source vertex index
  /// \returns the vertex
  vertex_descriptor source_vertex(std::size_t i) const { return m_source_vertices[i]; }
  /// the target vertex of index `i`
  /// \param i a target vertex index
  /// \returns the vertex
  vertex_descriptor target_vertex(std::size_t i) const { return m_target_vertices[i]; }
  /// the index of target vertex `v`
  /// \param v a target vertex
  /// \returns its index
  std::size_t target_index(vertex_descriptor v) const { return get(m_target_vim, v); }
  /// the index of target face `f`
  /// \param f a target face
  /// \returns its index
  std::size_t target_face_index(face_descriptor f) const { return get(m_target_fim, f); }

  /// the image of source vertex `i` as a point of the target
  /// \param i a source vertex index
  /// \returns the point of the target mesh
  Point image_point(std::size_t i) const
  {
    return CGAL::Polygon_mesh_processing::construct_point(m_images[i], *m_target);
  }

  /// the index of the target vertex of the image of source vertex `i`: the corner of largest
  /// barycentric weight of its face (the package's one rule from a surface point to a vertex)
  /// \param i a source vertex index
  /// \returns the index of the target vertex
  std::size_t nearest_target_vertex(std::size_t i) const
  {
    return target_index(internal::nearest_corner(m_images[i], *m_target));
  }

  /// \brief pulls per-vertex values of the target back to the source: the value at source
  /// vertex `i` is the barycentric interpolation of `target_values` at the image of `i`.
  /// \tparam T a type with `T + T` and `double * T` (a number, a `CGAL::Vector_3`, an `std::array`
  /// wrapper...); for labels use `pull_back_nearest()`.
  /// \pre `target_values.size()` is the number of target vertices
  /// \param target_values one value per target vertex index
  /// \returns one value per source vertex index
  template <class T>
  std::vector<T> pull_back(const std::vector<T>& target_values) const
  {
    std::vector<T> out;
    out.reserve(m_images.size());
    for (const Face_location& loc : m_images) {
      const auto h = halfedge(loc.first, *m_target);
      const T& a = target_values[target_index(source(h, *m_target))];
      const T& b = target_values[target_index(target(h, *m_target))];
      const T& c = target_values[target_index(target(next(h, *m_target), *m_target))];
      out.push_back(loc.second[0] * a + loc.second[1] * b + loc.second[2] * c);
    }
    return out;
  }

  /// pulls per-vertex values of any type (labels, colours) back to the source: source vertex
  /// `i` gets the value of `nearest_target_vertex(i)`.
  /// \param target_values one value per target vertex index
  /// \returns one value per source vertex index
  template <class T>
  std::vector<T> pull_back_nearest(const std::vector<T>& target_values) const
  {
    std::vector<T> out;
    out.reserve(m_images.size());
    for (std::size_t i = 0; i < m_images.size(); ++i)
      out.push_back(target_values[nearest_target_vertex(i)]);
    return out;
  }

  /// \brief pushes per-vertex values of the source forward to the target: target vertex `j`
  /// gets the value of the source vertex whose image is nearest to `j` (a kd-tree over the
  /// images; the map need not be onto, every target vertex gets a value).
  /// \param source_values one value per source vertex index
  /// \returns one value per target vertex index
  template <class T>
  std::vector<T> push_forward(const std::vector<T>& source_values) const
  {
    using K = typename CGAL::Kernel_traits<Point>::Kernel;
    std::vector<Point> images;
    images.reserve(m_images.size());
    for (std::size_t i = 0; i < m_images.size(); ++i)
      images.push_back(image_point(i));
    const internal::Nearest_point_index<K> index(std::move(images));
    std::vector<T> out;
    out.reserve(m_target_vertices.size());
    for (vertex_descriptor v : m_target_vertices)
      out.push_back(source_values[index.nearest(get(CGAL::vertex_point, *m_target, v))]);
    return out;
  }

  /// writes the map in the text format (one line per source vertex, see the class description)
  /// \param out the stream written to
  void write(std::ostream& out) const
  {
    out << std::setprecision(9);
    for (std::size_t i = 0; i < m_images.size(); ++i) {
      const std::array<double, 3> w = to_face_order(m_images[i].second);
      out << nearest_target_vertex(i) << ' ' << target_face_index(m_images[i].first) << ' ' << w[0]
          << ' ' << w[1] << ' ' << w[2] << '\n';
    }
  }

  /// \brief reads a map from `in` in the text format of `write()`, or with one target vertex
  /// index per line (the format of the original BIM program's `.map` files).
  /// \param file the name reported in errors
  /// \throws Input_error naming the file and the line when a line is malformed, an index is out
  /// of range or the number of lines is not the number of source vertices
  /// \param in the stream to read
  /// \param source the source mesh
  /// \param target the target mesh
  /// \returns the map
  static Surface_map read(std::istream& in, const TriangleMesh& source, const TriangleMesh& target,
                          const std::string& file = std::string())
  {
    // the meshes' own ids: identity id vectors for the general reader
    std::vector<std::size_t> s(static_cast<std::size_t>(std::distance(vertices(source).begin(), vertices(source).end())));
    std::vector<std::size_t> t(static_cast<std::size_t>(std::distance(vertices(target).begin(), vertices(target).end())));
    for (std::size_t i = 0; i < s.size(); ++i)
      s[i] = i;
    for (std::size_t i = 0; i < t.size(); ++i)
      t[i] = i;
    return read_surface_map(in, source, target, s, t, file);
  }

  /// the weights of a location's corners in the order of the text format (the order of
  /// `vertices_around_face(halfedge(f))`)
  /// \param loc a face and barycentric coordinates
  /// \returns the three weights
  static std::array<double, 3> weights_in_face_order(const Face_location& loc) { return to_face_order(loc.second); }

  /// the location of target vertex `j` (in one of its faces)
  /// \param j a target vertex index
  /// \returns a face of the target incident to `j` and barycentric coordinates
  Face_location vertex_location(std::size_t j) const
  {
    return CGAL::Polygon_mesh_processing::locate_vertex<double>(m_target_vertices[j], *m_target);
  }

private:
  using VIM = typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type;
  using FIM = typename CGAL::GetInitializedFaceIndexMap<TriangleMesh>::const_type;

  void index_meshes()
  {
    m_target_vim = CGAL::get_initialized_vertex_index_map(*m_target);
    m_target_fim = CGAL::get_initialized_face_index_map(*m_target);
    m_source_vertices.assign(vertices(*m_source).begin(), vertices(*m_source).end());
    m_target_vertices.assign(vertices(*m_target).begin(), vertices(*m_target).end());
    m_target_faces.assign(faces(*m_target).begin(), faces(*m_target).end());
    for (std::size_t j = 0; j < m_target_vertices.size(); ++j)
      if (get(m_target_vim, m_target_vertices[j]) != j)
        throw std::invalid_argument("Surface_map: the target's vertex indices must follow vertices()");
    for (std::size_t j = 0; j < m_target_faces.size(); ++j)
      if (get(m_target_fim, m_target_faces[j]) != j)
        throw std::invalid_argument("Surface_map: the target's face indices must follow faces()");
  }

  // PMP order (source(h), target(h), target(next(h))) -> face order starting at target(h)
  static std::array<double, 3> to_face_order(const std::array<double, 3>& b) { return {{b[1], b[2], b[0]}}; }

  const TriangleMesh* m_source;
  const TriangleMesh* m_target;
  VIM m_target_vim;
  FIM m_target_fim;
  std::vector<vertex_descriptor> m_source_vertices;
  std::vector<vertex_descriptor> m_target_vertices;
  std::vector<face_descriptor> m_target_faces;
  std::vector<Face_location> m_images;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief reads a map from `source` to `target` whose vertex ids are those of the files the
/// meshes were read from by `read_input()`.
///
/// The map has one non-blank line per point of the source file, in file order: either one
/// target vertex id of the target file (the `.map` files of the original BIM program), or
/// `target_vertex face w0 w1 w2` (the format of `Surface_map::write()`: a face index of `target`
/// in `faces()` order and the weights of its corners in `vertices_around_face(halfedge(f))`
/// order; the first number is not used). File points merged by `read_input()` take the image of
/// the first of them; points no face uses are skipped; the copies `read_input()` makes of a
/// non-manifold point take the image of that point.
/// \param in the map text
/// \param source,target the meshes built by `read_input()`
/// \param source_input_to_mesh,target_input_to_mesh `Input_report::input_vertex_to_mesh_vertex`
///        of the two files (identity vectors for meshes indexed as their files)
/// \param file the name reported in errors
/// \throws Input_error naming the file and the line of a malformed line or an id out of range,
///         or when the number of lines is not the number of source file points
/// \returns the map
template <class TriangleMesh>
Surface_map<TriangleMesh> read_surface_map(std::istream& in, const TriangleMesh& source,
                                           const TriangleMesh& target,
                                           const std::vector<std::size_t>& source_input_to_mesh,
                                           const std::vector<std::size_t>& target_input_to_mesh,
                                           const std::string& file)
{
  using Map = Surface_map<TriangleMesh>;
  using Face_location = typename Map::Face_location;
  const std::size_t none = std::numeric_limits<std::size_t>::max(); // Input_report::no_vertex
  const std::vector<typename Map::vertex_descriptor> tv(vertices(target).begin(), vertices(target).end());
  const std::vector<typename Map::face_descriptor> tf(faces(target).begin(), faces(target).end());
  auto fail = [&](Input_problem p, std::size_t line, const std::string& what) {
    throw Input_error(file, p, "line " + std::to_string(line) + " " + what);
  };
  auto index = [&](double x, std::size_t bound, std::size_t line, const char* what) {
    if (!(x >= 0.0) || x != std::floor(x) || x >= double(bound)) {
      // a cast of a value beyond long long (or NaN) is undefined: such values are printed as doubles
      std::ostringstream v;
      if (std::abs(x) < 9e18)
        v << static_cast<long long>(x);
      else
        v << x;
      fail(Input_problem::index_out_of_range, line,
           std::string("has ") + what + " index " + v.str() + " outside [0, " + std::to_string(bound) + ")");
    }
    return static_cast<std::size_t>(x);
  };
  std::vector<Face_location> images(num_vertices(source));
  std::vector<bool> done(images.size(), false);
  std::string text;
  std::size_t line = 0, row = 0;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream ls(text);
    std::vector<double> v;
    double x;
    while (ls >> x)
      v.push_back(x);
    if (!ls.eof())
      fail(Input_problem::unreadable_file, line, "is not a list of numbers");
    if (v.empty())
      continue;
    if (row >= source_input_to_mesh.size())
      fail(Input_problem::unreadable_file, line,
           "is one more than the " + std::to_string(source_input_to_mesh.size()) + " source vertices");
    Face_location loc;
    if (v.size() == 1) {
      const std::size_t t = target_input_to_mesh[index(v[0], target_input_to_mesh.size(), line, "vertex")];
      if (t == none || t >= tv.size())
        fail(Input_problem::index_out_of_range, line,
             "maps to target point " + std::to_string(static_cast<std::size_t>(v[0])) + ", which no face uses");
      loc = CGAL::Polygon_mesh_processing::locate_vertex<double>(tv[t], target);
    } else if (v.size() == 5) {
      const std::size_t f = index(v[1], tf.size(), line, "face");
      for (int k = 2; k < 5; ++k)
        if (!std::isfinite(v[k]))
          fail(Input_problem::invalid_coordinate, line, "has a non-finite weight");
      // face order starts at target(halfedge(f)); PMP's at source(halfedge(f))
      loc = Face_location{tf[f], {{v[4], v[2], v[3]}}};
    } else
      fail(Input_problem::unreadable_file, line,
           "has " + std::to_string(v.size()) + " numbers, expected 1 or 5");
    const std::size_t s = source_input_to_mesh[row];
    if (s != none && s < images.size() && !done[s]) {
      images[s] = loc;
      done[s] = true;
    }
    ++row;
  }
  if (row != source_input_to_mesh.size())
    throw Input_error(file, Input_problem::unreadable_file,
                      "the map has " + std::to_string(row) + " lines for " +
                        std::to_string(source_input_to_mesh.size()) + " source vertices");
  // read_input() splits a non-manifold point into one vertex per fan: the copies, which no file
  // point designates, take the image of the vertex at the same position
  const std::vector<typename Map::vertex_descriptor> sv(vertices(source).begin(), vertices(source).end());
  auto key = [&](std::size_t s) {
    const auto& p = get(CGAL::vertex_point, source, sv[s]);
    return std::array<double, 3>{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  };
  std::map<std::array<double, 3>, std::size_t> covered;
  for (std::size_t s = 0; s < done.size(); ++s)
    if (done[s])
      covered.emplace(key(s), s);
  for (std::size_t s = 0; s < done.size(); ++s)
    if (!done[s]) {
      const auto it = covered.find(key(s));
      if (it == covered.end())
        throw Input_error(file, Input_problem::unreadable_file,
                          "no line gives the image of source mesh vertex " + std::to_string(s));
      images[s] = images[it->second];
    }
  return Map(source, target, std::move(images));
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_SURFACE_MAP_H
