// Scenes built for pictures only, never written as outputs: each mesh seen twice from its
// symmetry plane (from above and from below, so that the axis curve faces the camera over most
// of its length instead of running along the silhouette), its axis as a tube and marked points
// (feature points) as spheres. The scene is laid out for a camera on +Z looking down -Z with +Y
// up (`scene_camera()`).
#ifndef SYMAXIS_PICTURE_SCENES_H
#define SYMAXIS_PICTURE_SCENES_H

#include "common.h"

#include <CGAL/Bbox_3.h>
#include <CGAL/Default_diagonalize_traits.h>
#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace symaxis {

using Colour = std::array<int, 3>;

/// A triangle soup with a colour per vertex: what a picture is drawn from.
struct Scene
{
  std::vector<std::array<double, 3>> points;
  std::vector<Colour> colours;
  std::vector<std::array<std::size_t, 3>> triangles;

  /// The bounding box of the points.
  CGAL::Bbox_3 bbox() const
  {
    CGAL::Bbox_3 box;
    for (const auto& p : points)
      box += CGAL::Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
    return box;
  }
};

/// The axis drawn on the pictures where one colour marks it.
constexpr Colour axis_tube_colour{255, 0, 255};

namespace scene_detail {

using Vec = std::array<double, 3>;

inline Vec vec(const Point& p) { return {p.x(), p.y(), p.z()}; }
inline Vec operator+(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec operator-(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec operator*(double s, const Vec& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec cross(const Vec& a, const Vec& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Vec normalized(const Vec& a)
{
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? (1.0 / n) * a : Vec{1, 0, 0};
}

/// A unit vector orthogonal to the unit vector `t` (across the coordinate axis least along it).
inline Vec orthogonal(const Vec& t)
{
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(t[i]) < std::abs(t[k]))
      k = i;
  Vec e{0, 0, 0};
  e[k] = 1;
  return normalized(cross(t, e));
}

/// The eigenvector of least (`least`) or largest eigenvalue of the weighted covariance of `points`.
inline Vec principal_direction(const std::vector<std::pair<Vec, double>>& points, bool least)
{
  Vec c{0, 0, 0};
  double total = 0;
  for (const auto& [p, w] : points) {
    c = c + w * p;
    total += w;
  }
  if (total <= 0)
    return {0, 0, 1};
  c = (1.0 / total) * c;
  std::array<double, 6> cov{0, 0, 0, 0, 0, 0};
  for (const auto& [p, w] : points) {
    const Vec d = p - c;
    cov[0] += w * d[0] * d[0];
    cov[1] += w * d[0] * d[1];
    cov[2] += w * d[0] * d[2];
    cov[3] += w * d[1] * d[1];
    cov[4] += w * d[1] * d[2];
    cov[5] += w * d[2] * d[2];
  }
  std::array<double, 3> values;
  std::array<double, 9> vectors;
  CGAL::Default_diagonalize_traits<double, 3>::diagonalize_selfadjoint_covariance_matrix(cov, values, vectors);
  const int k = least ? 0 : 2; // eigenvalues in increasing order
  return normalized({vectors[3 * k], vectors[3 * k + 1], vectors[3 * k + 2]});
}

/// q = scale * R (p - centre) + shift, R given by its rows: how a copy of a mesh is turned and
/// placed in a scene.
struct Placement
{
  std::array<Vec, 3> rows;
  Vec centre{0, 0, 0};
  double scale = 1;
  Vec shift{0, 0, 0};
  Vec operator()(const Vec& p) const
  {
    const Vec d = p - centre;
    return {scale * dot(rows[0], d) + shift[0], scale * dot(rows[1], d) + shift[1],
            scale * dot(rows[2], d) + shift[2]};
  }
};

inline void add_triangle(Scene& s, std::size_t a, std::size_t b, std::size_t c) { s.triangles.push_back({a, b, c}); }

/// Adds `mesh` in `colours` (by vertex index), placed by `at`; polygons are split into fans.
inline void add_mesh(Scene& s, const Mesh& mesh, const std::vector<Colour>& colours, const Placement& at)
{
  std::map<std::size_t, std::size_t> index; // mesh vertex -> scene point
  for (auto v : mesh.vertices()) {
    index[v.idx()] = s.points.size();
    s.points.push_back(at(vec(mesh.point(v))));
    s.colours.push_back(v.idx() < colours.size() ? colours[v.idx()] : Colour{190, 190, 190});
  }
  for (auto f : mesh.faces()) {
    std::vector<std::size_t> vs;
    for (auto v : vertices_around_face(mesh.halfedge(f), mesh))
      vs.push_back(index.at(v.idx()));
    for (std::size_t i = 1; i + 1 < vs.size(); ++i)
      add_triangle(s, vs[0], vs[i], vs[i + 1]);
  }
}

/// Adds the closed polyline `loop` (points already placed) as a tube of radius `r`: a 6-sided
/// prism per segment, each a little longer than its segment so that bends show no gap;
/// `colours` gives one colour per point, or a single one.
inline void add_tube(Scene& s, const std::vector<Vec>& loop, double r, const std::vector<Colour>& colours)
{
  const std::size_t n = loop.size();
  constexpr int sides = 6;
  for (std::size_t i = 0; n >= 2 && i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const Vec d = loop[j] - loop[i];
    const double length = std::sqrt(dot(d, d));
    if (!(length > 0))
      continue;
    const Vec t = (1.0 / length) * d, u = orthogonal(t), w = cross(t, u);
    const Vec ends[2] = {loop[i] - (0.5 * r) * t, loop[j] + (0.5 * r) * t};
    const std::size_t base = s.points.size();
    for (int e = 0; e < 2; ++e)
      for (int k = 0; k < sides; ++k) {
        const double a = 2.0 * 3.14159265358979 * k / sides;
        s.points.push_back(ends[e] + r * (std::cos(a) * u + std::sin(a) * w));
        s.colours.push_back(colours.size() == n ? colours[e == 0 ? i : j] : colours.at(0));
      }
    // (u, w, t) is right-handed: these triangles face outwards
    for (int k = 0; k < sides; ++k) {
      const std::size_t a0 = base + k, a1 = base + (k + 1) % sides, b0 = a0 + sides, b1 = a1 + sides;
      add_triangle(s, a0, a1, b1);
      add_triangle(s, a0, b1, b0);
    }
  }
}

/// Adds a sphere (an icosahedron divided once, 80 faces) of radius `r` around `centre`.
inline void add_sphere(Scene& s, const Vec& centre, double r, const Colour& colour)
{
  static const std::pair<std::vector<Vec>, std::vector<std::array<std::size_t, 3>>> unit = [] {
    const double g = (1 + std::sqrt(5.0)) / 2;
    std::vector<Vec> p = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                          {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    const std::vector<std::array<std::size_t, 3>> ico = {
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
      {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> middle;
    auto mid = [&](std::size_t a, std::size_t b) {
      const auto key = std::minmax(a, b);
      auto it = middle.find(key);
      if (it != middle.end())
        return it->second;
      p.push_back(0.5 * (p[a] + p[b]));
      return middle[key] = p.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> faces;
    for (const auto& f : ico) {
      const std::size_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      for (const std::array<std::size_t, 3>& t : {std::array<std::size_t, 3>{f[0], ab, ca}, {ab, f[1], bc},
                                                  {ca, bc, f[2]}, {ab, bc, ca}})
        faces.push_back(t);
    }
    for (Vec& q : p)
      q = normalized(q);
    for (auto& f : faces) // outwards
      if (dot(cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]), p[f[0]]) < 0)
        std::swap(f[1], f[2]);
    return std::make_pair(p, faces);
  }();
  const std::size_t base = s.points.size();
  for (const Vec& q : unit.first) {
    s.points.push_back(centre + r * q);
    s.colours.push_back(colour);
  }
  for (const auto& f : unit.second)
    add_triangle(s, base + f[0], base + f[1], base + f[2]);
}

} // namespace scene_detail

/// One mesh of an axis picture: the mesh in its colours, one of its symmetry axes drawn as a
/// tube, and marked points drawn as spheres.
struct Axis_figure
{
  /// A sphere at `point`, `size` times the standard radius (1.5% of the bounding-box diagonal).
  struct Marker
  {
    Point point;
    Colour colour;
    double size = 1;
  };
  const Mesh* mesh = nullptr;
  std::vector<Colour> colours;      ///< by mesh vertex index; grey where missing
  std::vector<Point> axis;          ///< the axis: a closed polyline, the first point not repeated
  std::optional<CGAL::Symmetry_axis_correspondence::Symmetry_plane> plane; ///< of an extrinsic axis
  std::vector<Colour> axis_colours{axis_tube_colour}; ///< one per axis point, or one for all
  std::vector<Marker> markers;
};

/// The two views of a mesh from its symmetry plane: `along` (L) is the picture's horizontal,
/// the direction of the plane along which the axis curve shows most of its length; `towards`
/// (U = n x L, n the plane's normal) points to the camera of the first view ("from above").
struct View_frame
{
  std::array<double, 3> along, towards;
};

/// The view frame of `f`. The plane is the axis's own for an extrinsic axis, otherwise the one
/// fitted to the axis polyline (normal: its direction of least variance). L maximises the sum of
/// |segment . L| over the axis (the axis's length in sight from U; the mesh's extent when the
/// axis has no length), sampled every degree; its largest coordinate is made positive. U is
/// turned to the world's up: +Y or +Z, whichever it is closer to.
inline View_frame view_frame(const Axis_figure& f)
{
  using namespace scene_detail;
  const std::size_t n_axis = f.axis.size();
  std::vector<std::pair<Vec, double>> samples; // segment midpoints, weighted by length
  double axis_length = 0;
  for (std::size_t i = 0; n_axis >= 2 && i < n_axis; ++i) {
    const Vec a = vec(f.axis[i]), b = vec(f.axis[(i + 1) % n_axis]);
    const double l = std::sqrt(dot(b - a, b - a));
    samples.emplace_back(0.5 * (a + b), l);
    axis_length += l;
  }
  std::vector<std::pair<Vec, double>> vertices;
  for (auto v : f.mesh->vertices())
    vertices.emplace_back(vec(f.mesh->point(v)), 1.0);
  const Vec normal = f.plane ? normalized(Vec{f.plane->normal[0], f.plane->normal[1], f.plane->normal[2]})
                     : axis_length > 0 && n_axis >= 3 ? principal_direction(samples, true)
                                                      : principal_direction(vertices, true);
  const Vec e1 = orthogonal(normal), e2 = cross(normal, e1);
  Vec along = e1;
  double best = -1;
  for (int degree = 0; degree < 180; ++degree) {
    const double a = degree * 3.14159265358979 / 180.0;
    const Vec l = std::cos(a) * e1 + std::sin(a) * e2;
    double score = 0;
    if (axis_length > 0) {
      for (std::size_t i = 0; i < n_axis; ++i)
        score += std::abs(dot(vec(f.axis[(i + 1) % n_axis]) - vec(f.axis[i]), l));
    } else {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (const auto& v : vertices) {
        lo = std::min(lo, dot(v.first, l));
        hi = std::max(hi, dot(v.first, l));
      }
      score = hi - lo;
    }
    if (score > best + 1e-12 * std::abs(best)) {
      best = score;
      along = l;
    }
  }
  int largest = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(along[i]) > std::abs(along[largest]) + 1e-12)
      largest = i;
  if (along[largest] < 0)
    along = -1.0 * along;
  Vec towards = cross(normal, along);
  const int up = std::abs(towards[1]) >= std::abs(towards[2]) ? 1 : 2;
  if (towards[up] < 0)
    towards = -1.0 * towards;
  return {along, towards};
}

/// A colour per point of `axis`: that of the nearest of the mesh vertices `vertices`, which
/// have `colours` (the colours of aligned vertex pairs carried onto the axis tube).
inline std::vector<Colour> nearest_colours(const std::vector<Point>& axis, const Mesh& mesh,
                                           const std::vector<std::size_t>& vertices,
                                           const std::vector<Colour>& colours)
{
  if (vertices.empty())
    return {axis_tube_colour};
  std::vector<Colour> out;
  for (const Point& p : axis) {
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      const double d = CGAL::squared_distance(p, mesh.point(Mesh::Vertex_index(Mesh::size_type(vertices[k]))));
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    out.push_back(colours[best]);
  }
  return out;
}

/// How the two views of each mesh are laid out in an axis picture.
enum class View_layout
{
  side_by_side, ///< a row per mesh: from above on the left, from below on the right
  stacked       ///< a column per mesh: from above on top, from below underneath
};

/// The scene of an axis picture and its layout.
struct Axis_views
{
  Scene scene;
  View_layout layout = View_layout::side_by_side;
};

/// Each of `figures` (one or two meshes) seen from above (along -U) and from below (along +U),
/// L horizontal, for the camera of `scene_camera()`. The views of a mesh are side by side, or
/// stacked when that draws them larger in a picture of width / height `aspect` (one mesh only:
/// two are always a row each). Every mesh is scaled to the bounding-box diagonal of the first;
/// the tube's radius is 0.6% of it. `pairs` (vertex of the first mesh, vertex of the second)
/// turn the second mesh's L to run the way of the first's.
inline Axis_views axis_views(const std::vector<Axis_figure>& figures,
                             const std::vector<std::pair<std::size_t, std::size_t>>& pairs, double aspect)
{
  using namespace scene_detail;
  Axis_views out;
  if (figures.empty())
    return out;
  auto diagonal = [](const Mesh& m) {
    CGAL::Bbox_3 b;
    for (auto v : m.vertices())
      b += m.point(v).bbox();
    const Vec d{b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin()};
    return std::sqrt(dot(d, d));
  };
  const double diag = diagonal(*figures[0].mesh) > 0 ? diagonal(*figures[0].mesh) : 1.0;
  const double tube = 0.006 * diag, sphere = 0.015 * diag;

  // the placement of each view of each figure, centred on the origin for now
  std::vector<std::array<Placement, 2>> at(figures.size());
  std::vector<View_frame> frames;
  for (std::size_t k = 0; k < figures.size(); ++k) {
    const Axis_figure& f = figures[k];
    View_frame fr = view_frame(f);
    if (k == 1 && !pairs.empty()) { // run like the first: the pairs' positions along L agree
      Vec ca{0, 0, 0}, cb{0, 0, 0};
      for (const auto& [i, j] : pairs) {
        ca = ca + vec(figures[0].mesh->point(Mesh::Vertex_index(Mesh::size_type(i))));
        cb = cb + vec(f.mesh->point(Mesh::Vertex_index(Mesh::size_type(j))));
      }
      ca = (1.0 / double(pairs.size())) * ca;
      cb = (1.0 / double(pairs.size())) * cb;
      double agreement = 0;
      for (const auto& [i, j] : pairs)
        agreement += dot(frames[0].along, vec(figures[0].mesh->point(Mesh::Vertex_index(Mesh::size_type(i)))) - ca) *
                     dot(fr.along, vec(f.mesh->point(Mesh::Vertex_index(Mesh::size_type(j)))) - cb);
      if (agreement < 0)
        fr.along = -1.0 * fr.along;
    }
    frames.push_back(fr);
    const Vec l = fr.along, u = fr.towards, side = cross(u, l);
    CGAL::Bbox_3 b;
    for (auto v : f.mesh->vertices())
      b += f.mesh->point(v).bbox();
    const double d = diagonal(*f.mesh);
    for (int view = 0; view < 2; ++view) {
      Placement& p = at[k][view];
      // rows (L, U x L, U) turn U to +Z, towards the camera; the second view is the first
      // turned half a turn about L
      p.rows = view == 0 ? std::array<Vec, 3>{l, side, u} : std::array<Vec, 3>{l, -1.0 * side, -1.0 * u};
      p.centre = {0.5 * (b.xmin() + b.xmax()), 0.5 * (b.ymin() + b.ymax()), 0.5 * (b.zmin() + b.zmax())};
      p.scale = d > 0 ? diag / d : 1.0;
    }
  }
  // the box of each view so placed (the view below is the one above turned about x)
  std::vector<CGAL::Bbox_3> boxes;
  double cell_w = 0, cell_h = 0;
  for (std::size_t k = 0; k < figures.size(); ++k) {
    CGAL::Bbox_3 b;
    for (auto v : figures[k].mesh->vertices()) {
      const Vec q = at[k][0](vec(figures[k].mesh->point(v)));
      b += CGAL::Bbox_3(q[0], q[1], q[2], q[0], q[1], q[2]);
    }
    for (const auto& m : figures[k].markers) {
      const Vec q = at[k][0](vec(m.point));
      const double r = sphere * m.size;
      b += CGAL::Bbox_3(q[0] - r, q[1] - r, q[2] - r, q[0] + r, q[1] + r, q[2] + r);
    }
    boxes.push_back(b);
    cell_w = std::max(cell_w, b.xmax() - b.xmin());
    cell_h = std::max(cell_h, b.ymax() - b.ymin());
  }
  const double gap = 0.06 * diag;
  // the size at which a grid of rows x cols cells fits the picture
  auto fit = [&](double rows, double cols) {
    const double w = cols * cell_w + (cols - 1) * gap, h = rows * cell_h + (rows - 1) * gap;
    return std::min(aspect / w, 1.0 / h);
  };
  const double meshes = double(figures.size());
  out.layout = figures.size() == 1 && fit(2, meshes) > fit(meshes, 2) ? View_layout::stacked
                                                                       : View_layout::side_by_side;
  const std::size_t rows = out.layout == View_layout::side_by_side ? figures.size() : 2;
  const std::size_t cols = out.layout == View_layout::side_by_side ? 2 : figures.size();

  for (std::size_t k = 0; k < figures.size(); ++k) {
    const Axis_figure& f = figures[k];
    for (int view = 0; view < 2; ++view) {
      const std::size_t row = out.layout == View_layout::side_by_side ? k : std::size_t(view);
      const std::size_t col = out.layout == View_layout::side_by_side ? std::size_t(view) : k;
      const Vec cell{(double(col) - 0.5 * double(cols - 1)) * (cell_w + gap),
                     (0.5 * double(rows - 1) - double(row)) * (cell_h + gap), 0};
      // the box of the view below: the one above with y and z negated
      const CGAL::Bbox_3& b = boxes[k];
      const double sign = view == 0 ? 1.0 : -1.0;
      const Vec box_centre{0.5 * (b.xmin() + b.xmax()), sign * 0.5 * (b.ymin() + b.ymax()),
                           sign * 0.5 * (b.zmin() + b.zmax())};
      Placement p = at[k][view];
      p.shift = cell - box_centre;
      add_mesh(out.scene, *f.mesh, f.colours, p);
      std::vector<Vec> loop;
      for (const Point& q : f.axis)
        loop.push_back(p(vec(q)));
      add_tube(out.scene, loop, tube, f.axis_colours);
      for (const auto& m : f.markers)
        add_sphere(out.scene, p(vec(m.point)), sphere * m.size, m.colour);
    }
  }
  return out;
}

/// The caption of an axis picture of the meshes `names` (one or two) laid out as `layout`:
/// which mesh is where, `what` is shown, and which view is which (a line each for two meshes).
inline std::string axis_views_caption(const std::vector<std::string>& names, View_layout layout,
                                      const std::string& what)
{
  const bool rows = layout == View_layout::side_by_side;
  const std::string views = std::string(" along the symmetry plane: from above") + (rows ? " (left)" : " (top)") +
                            ", from below" + (rows ? " (right)" : " (bottom)");
  if (names.size() != 2)
    return (names.empty() ? std::string() : names[0]) + ": " + what + "\nseen" + views;
  return names[0] + (rows ? " (top row), " : " (left), ") + names[1] + (rows ? " (bottom row)" : " (right)") +
         "\n" + what + "\neach seen" + views;
}

} // namespace symaxis

#endif // SYMAXIS_PICTURE_SCENES_H
