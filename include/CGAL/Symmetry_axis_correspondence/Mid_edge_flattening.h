// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MID_EDGE_FLATTENING_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MID_EDGE_FLATTENING_H

#include <CGAL/Default.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>
#include <CGAL/Symmetry_axis_correspondence/internal/planar_kd_tree.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <memory>
#include <queue>
#include <stdexcept>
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
///
/// \brief The mid-edge uniformization of a closed genus-zero triangle mesh: a discrete conformal
/// map of the mesh, punctured at one face, to the complex plane (Lipman and Funkhouser 2009,
/// used by Blended Intrinsic Maps).
///
/// The puncture face is removed; `u` is the cotangent-harmonic function on the vertices with
/// two corners of the puncture fixed at -1 and +1, and `v` its discrete harmonic conjugate on
/// edge midpoints (the Crouzeix-Raviart function whose gradient in every face is the gradient of
/// `u` turned by 90 degrees). Edge midpoint `e` goes to `u(e) + i v(e)`. The result is a dipole
/// map: the neighbourhood of the puncture spreads over the unit square, the far side of the
/// surface shrinks towards the origin; Möbius transformations absorb the difference.
///
/// In every face the map is affine on the mid-edge triangle and extended affinely to the whole
/// face: a point with barycentric coordinates `b` goes to `S - 2 sum_k b_k Z_k`, with `Z_k`
/// the image of the midpoint opposite corner `k` and `S` the sum of the three. `locate()`
/// inverts it. Images are made orientation-preserving (counterclockwise faces seen from their
/// normal go to counterclockwise triangles); `reflect()` (complex conjugation) composes with a
/// reflection, as intrinsic symmetry maps need.
///
/// The construction factors one sparse matrix. Queries are `const` and may run in parallel.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` (closed, triangles)
/// \tparam VertexPointMap a readable vertex point map; default: the `vertex_point` property
template <class TriangleMesh, class VertexPointMap = CGAL::Default>
class Mid_edge_flattening
{
  using VPM = typename CGAL::Default::Get<
    VertexPointMap, typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::type;

public:
  /// a complex number (a point of the plane)
  using Complex = std::complex<double>;
  /// vertex descriptor of the mesh
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// face descriptor of the mesh
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  /// a point of the mesh: face and barycentric coordinates (`CGAL::Polygon_mesh_processing` order)
  using Face_location = CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, double>;

  /// flattens `tm` punctured at face `puncture`, with the point map `vpm`.
  /// \throws std::invalid_argument when the mesh has fewer than 4 faces or the puncture is not
  /// one of its faces, std::runtime_error when the sparse factorisation fails
  /// \param tm a closed genus-zero triangle mesh, which must outlive the flattening
  /// \param puncture the face removed before flattening
  /// \param vpm the vertex point map of `tm`
  Mid_edge_flattening(const TriangleMesh& tm, face_descriptor puncture, VPM vpm) : m_tm(tm), m_vpm(vpm)
  {
    build(puncture);
  }

  /// flattens `tm` punctured at face `puncture`
  /// \param tm a closed genus-zero triangle mesh, which must outlive the flattening
  /// \param puncture the face removed before flattening
  Mid_edge_flattening(const TriangleMesh& tm, face_descriptor puncture)
    : m_tm(tm), m_vpm(get(CGAL::vertex_point, tm))
  {
    build(puncture);
  }

  /// flattens `tm` punctured at a face incident to vertex `v` (the face of `halfedge(v)`)
  /// \param tm a closed genus-zero triangle mesh, which must outlive the flattening
  /// \param v a vertex next to the puncture
  Mid_edge_flattening(const TriangleMesh& tm, vertex_descriptor v)
    : m_tm(tm), m_vpm(get(CGAL::vertex_point, tm))
  {
    auto h = halfedge(v, tm);
    if (is_border(h, tm))
      h = opposite(h, tm);
    build(face(h, tm));
  }

  Mid_edge_flattening(const Mid_edge_flattening&) = delete;
  Mid_edge_flattening& operator=(const Mid_edge_flattening&) = delete;

  /// the mesh
  /// \returns the mesh
  const TriangleMesh& mesh() const { return m_tm; }
  /// the puncture face
  /// \returns the puncture face
  face_descriptor puncture() const { return m_faces[m_puncture]; }
  /// the number of vertices
  /// \returns the number of vertices
  std::size_t number_of_vertices() const { return m_vertex_image.size(); }

  /// the image of the vertex of index `i`: the mean over its faces of the affine extensions
  /// (the map is not conforming at vertices)
  /// \param i a vertex index
  /// \returns the image of the vertex in the plane
  Complex vertex_image(std::size_t i) const { return m_vertex_image[i]; }
  /// the image of the vertex `v`
  /// \param v a vertex of the mesh
  /// \returns its image in the plane
  Complex vertex_image(vertex_descriptor v) const { return m_vertex_image[get(m_vim, v)]; }
  /// the image of the midpoint of the edge of index `e`
  /// \param e an edge index
  /// \returns the image of its midpoint
  Complex edge_image(std::size_t e) const { return m_edge_image[e]; }

  /// the image of a point of the mesh (affine in its face)
  /// \param loc a face and barycentric coordinates on the mesh
  /// \returns its image in the plane
  Complex image(const Face_location& loc) const
  {
    const std::size_t f = get(m_fim, loc.first);
    const std::array<Complex, 3> Z = cr_triangle(f);
    const Complex S = Z[0] + Z[1] + Z[2];
    return S - 2.0 * (loc.second[0] * Z[0] + loc.second[1] * Z[1] + loc.second[2] * Z[2]);
  }

  /// complex conjugation: the reflection of the plane that turns this flattening into an
  /// orientation-reversing one
  /// \param z a point of the plane
  /// \returns its complex conjugate
  static Complex reflect(const Complex& z) { return std::conj(z); }

  /// \brief the point of the mesh whose image is `w`: the face whose mid-edge triangle contains
  /// `w` when there is one among the faces near `w`, otherwise the face whose affine extension
  /// comes closest to containing it, with the coordinates clamped into the face.
  ///
  /// \param inside_image set, when not null, to whether `w` is in the image of the punctured mesh
  /// (in a face or its affine extension, up to a quarter of a face); a point outside is in the
  /// puncture, and the face returned is only the nearest one.
  /// \param w a point of the plane
  /// \returns the face and the barycentric coordinates of the point
  Face_location locate(const Complex& w, bool* inside_image = nullptr) const
  {
    std::array<double, 3> best_b{{1.0, 0.0, 0.0}};
    std::size_t best_f = m_puncture == 0 ? 1 : 0;
    double best_score = -std::numeric_limits<double>::infinity();
    bool inside = false;
    // The faces around the 8 midpoint images nearest to w, then, when w is in none of their
    // mid-edge triangles (the vertex polygons of the mid-edge mesh, most of the plane), around
    // the next 24 of the 32 nearest. One search for the 32 serves both rounds: most queries
    // take the second, and its first 8 are those of the first round, in the same order. A face
    // is scored once.
    std::array<std::size_t, 32> near;
    std::array<std::size_t, 64> seen;
    std::size_t n_seen = 0;
    const std::size_t found = m_tree.nearest(w.real(), w.imag(), near.size(), near.data());
    for (std::size_t q = 0; q < found; ++q) {
      if (q == 8 && inside)
        break;
      for (std::size_t f : m_edge_faces[near[q]]) {
        if (f == m_puncture || std::find(seen.begin(), seen.begin() + n_seen, f) != seen.begin() + n_seen)
          continue;
        if (n_seen < seen.size())
          seen[n_seen++] = f;
        const std::array<double, 3> alpha = cr_coordinates(f, w);
        const double min_alpha = (std::min)({alpha[0], alpha[1], alpha[2]});
        const double max_alpha = (std::max)({alpha[0], alpha[1], alpha[2]});
        // inside a mid-edge triangle: category 1, scored by its smallest coordinate;
        // otherwise scored by the smallest face coordinate (1 - alpha) / 2
        const bool in = min_alpha >= -1e-12;
        const double score = in ? min_alpha : (1.0 - max_alpha) / 2.0;
        if ((in && !inside) || ((in == inside) && score > best_score)) {
          inside = in;
          best_score = score;
          best_f = f;
          for (int c = 0; c < 3; ++c)
            best_b[c] = (1.0 - alpha[c]) / 2.0;
        }
      }
    }
    if (inside_image != nullptr)
      *inside_image = inside || best_score >= -0.25;
    double sum = 0.0;
    for (double& b : best_b) {
      b = (std::max)(b, 0.0);
      sum += b;
    }
    for (double& b : best_b)
      b = sum > 0.0 ? b / sum : 1.0 / 3.0;
    return Face_location{m_faces[best_f], best_b};
  }

  /// \brief the logarithm of the conformal factor at a point of the mesh: the ratio of the
  /// area element of the plane to that of the surface measured as a fraction of its total area,
  /// averaged per vertex over the incident faces and interpolated in the face.
  /// \param loc a face and barycentric coordinates on the mesh
  /// \returns the logarithm of the factor
  double log_conformal_factor(const Face_location& loc) const
  {
    const std::array<std::size_t, 3>& c = m_corners[get(m_fim, loc.first)];
    return loc.second[0] * m_vertex_log_factor[c[0]] + loc.second[1] * m_vertex_log_factor[c[1]] +
           loc.second[2] * m_vertex_log_factor[c[2]];
  }
  /// the logarithm of the conformal factor at the vertex of index `i`
  /// \param i a vertex index
  /// \returns the logarithm of the factor
  double log_conformal_factor(std::size_t i) const { return m_vertex_log_factor[i]; }

  /// the number of faces whose mid-edge triangle is flipped (should be 0 on a good mesh)
  /// \returns the number of faces whose mid-edge triangle is flipped (should be 0 on a good mesh)
  std::size_t number_of_fold_overs() const { return m_fold_overs; }
  /// the number of edges with a negative cotangent weight (non-Delaunay edges)
  /// \returns the number of edges with a negative cotangent weight (non-Delaunay edges)
  std::size_t number_of_non_delaunay_edges() const { return m_non_delaunay; }
  /// the largest disagreement of the harmonic conjugate between the two faces of an edge (a
  /// measure of how harmonic the solved `u` is; around 1e-12 relative)
  /// \returns the largest disagreement, relative to the size of the image
  double conjugate_residual() const { return m_conjugate_residual; }
  /// the vertex index map used
  /// \returns the vertex index map used
  const typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type& vertex_index_map() const
  {
    return m_vim;
  }

private:
  using Vec = std::array<double, 3>;

  static Vec sub(const Vec& a, const Vec& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
  static double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static Vec cross(const Vec& a, const Vec& b)
  {
    return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  }

  std::array<Complex, 3> cr_triangle(std::size_t f) const
  {
    const std::array<std::size_t, 3>& e = m_opposite_edges[f];
    return {{m_edge_image[e[0]], m_edge_image[e[1]], m_edge_image[e[2]]}};
  }

  // barycentric coordinates of w in the mid-edge triangle of face f
  std::array<double, 3> cr_coordinates(std::size_t f, const Complex& w) const
  {
    const std::array<Complex, 3> Z = cr_triangle(f);
    const Complex d1 = Z[1] - Z[0], d2 = Z[2] - Z[0], q = w - Z[0];
    const double det = d1.real() * d2.imag() - d1.imag() * d2.real();
    if (det == 0.0)
      return {{-1.0, -1.0, 3.0}}; // degenerate: never preferred
    const double a1 = (q.real() * d2.imag() - q.imag() * d2.real()) / det;
    const double a2 = (d1.real() * q.imag() - d1.imag() * q.real()) / det;
    return {{1.0 - a1 - a2, a1, a2}};
  }

  template <class>
  friend class Conformal_surface;
  template <class>
  friend struct internal::Analysis_io;

  // the flattening punctured next to `v` from its saved harmonic function (`harmonic_function()`),
  // which must have a finite value per vertex: the same flattening without the factorisation
  Mid_edge_flattening(const TriangleMesh& tm, vertex_descriptor v, const std::vector<double>& harmonic)
    : m_tm(tm), m_vpm(get(CGAL::vertex_point, tm))
  {
    auto h = halfedge(v, tm);
    if (is_border(h, tm))
      h = opposite(h, tm);
    build(face(h, tm), &harmonic);
  }

  // the real part u of the flattening at every vertex index (-1 and +1 at two corners of the
  // puncture), the solution of the one linear system of the construction
  const std::vector<double>& harmonic_function() const { return m_harmonic; }

  // u of the cotangent Laplacian of the punctured mesh (edge weights `edge_weight`, edge
  // endpoints `ends`), -1 at `fixed_a`, +1 at `fixed_b`, natural elsewhere
  static std::vector<double> solve_harmonic(std::size_t nv, std::size_t fixed_a, std::size_t fixed_b,
                                            const std::vector<double>& edge_weight,
                                            const std::vector<std::array<std::size_t, 2>>& ends)
  {
    const std::size_t ne = edge_weight.size();
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(ne * 4);
    std::vector<double> u(nv, 0.0);
    u[fixed_a] = -1.0;
    u[fixed_b] = 1.0;
    std::vector<std::ptrdiff_t> unknown(nv, -1);
    std::ptrdiff_t n_unknowns = 0;
    for (std::size_t i = 0; i < nv; ++i)
      if (i != fixed_a && i != fixed_b)
        unknown[i] = n_unknowns++;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_unknowns);
    for (std::size_t e = 0; e < ne; ++e) {
      const double w = edge_weight[e];
      if (w == 0.0)
        continue;
      const std::size_t i = ends[e][0], j = ends[e][1];
      const std::ptrdiff_t ui = unknown[i], uj = unknown[j];
      if (ui >= 0) {
        entries.emplace_back(ui, ui, w);
        if (uj >= 0)
          entries.emplace_back(ui, uj, -w);
        else
          rhs[ui] += w * u[j];
      }
      if (uj >= 0) {
        entries.emplace_back(uj, uj, w);
        if (ui >= 0)
          entries.emplace_back(uj, ui, -w);
        else
          rhs[uj] += w * u[i];
      }
    }
    Eigen::SparseMatrix<double> L(n_unknowns, n_unknowns);
    L.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
    if (solver.info() != Eigen::Success)
      throw std::runtime_error("Mid_edge_flattening: the cotangent Laplacian could not be factored");
    const Eigen::VectorXd x = solver.solve(rhs);
    for (std::size_t i = 0; i < nv; ++i)
      if (unknown[i] >= 0)
        u[i] = x[unknown[i]];
    return u;
  }

  void build(face_descriptor puncture, const std::vector<double>* harmonic = nullptr)
  {
    const TriangleMesh& tm = m_tm;
    m_vim = CGAL::get_initialized_vertex_index_map(tm);
    m_fim = CGAL::get_initialized_face_index_map(tm);
    const auto eim = CGAL::get_initialized_edge_index_map(tm);
    const std::size_t nv = static_cast<std::size_t>(std::distance(vertices(tm).begin(), vertices(tm).end()));
    const std::size_t ne = static_cast<std::size_t>(std::distance(edges(tm).begin(), edges(tm).end()));
    m_faces.assign(faces(tm).begin(), faces(tm).end());
    const std::size_t nf = m_faces.size();
    if (nf < 4)
      throw std::invalid_argument("Mid_edge_flattening: the mesh needs at least 4 faces");
    std::vector<Vec> p(nv);
    for (vertex_descriptor v : vertices(tm)) {
      const auto& q = get(m_vpm, v);
      p[get(m_vim, v)] = {{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}};
    }
    m_puncture = nf;
    m_corners.resize(nf);
    m_opposite_edges.resize(nf);
    m_edge_faces.assign(ne, {});
    for (std::size_t f = 0; f < nf; ++f) {
      if (get(m_fim, m_faces[f]) != f)
        throw std::invalid_argument("Mid_edge_flattening: face indices must follow faces()");
      if (m_faces[f] == puncture)
        m_puncture = f;
      const auto h = halfedge(m_faces[f], tm);
      const auto h1 = next(h, tm), h2 = next(h1, tm);
      if (next(h2, tm) != h)
        throw std::invalid_argument("Mid_edge_flattening: the mesh must be a triangle mesh");
      m_corners[f] = {{get(m_vim, source(h, tm)), get(m_vim, target(h, tm)), get(m_vim, target(h1, tm))}};
      // corner 0 = source(h) faces the edge of h1, corner 1 = target(h) that of h2, corner 2 that of h
      m_opposite_edges[f] = {{get(eim, edge(h1, tm)), get(eim, edge(h2, tm)), get(eim, edge(h, tm))}};
      for (std::size_t e : m_opposite_edges[f])
        m_edge_faces[e].push_back(f);
    }
    if (m_puncture == nf)
      throw std::invalid_argument("Mid_edge_flattening: the puncture is not a face of the mesh");

    // cotangent Laplacian of the punctured mesh
    std::vector<double> edge_weight(ne, 0.0);
    std::vector<double> face_area(nf, 0.0);
    double total_area = 0.0;
    for (std::size_t f = 0; f < nf; ++f) {
      const auto& c = m_corners[f];
      face_area[f] = 0.5 * std::sqrt(dot(cross(sub(p[c[1]], p[c[0]]), sub(p[c[2]], p[c[0]])),
                                         cross(sub(p[c[1]], p[c[0]]), sub(p[c[2]], p[c[0]]))));
      total_area += face_area[f];
      if (f == m_puncture)
        continue;
      for (int k = 0; k < 3; ++k) {
        const Vec a = sub(p[c[(k + 1) % 3]], p[c[k]]), b = sub(p[c[(k + 2) % 3]], p[c[k]]);
        const double s = std::sqrt(dot(cross(a, b), cross(a, b)));
        const double cot = s > 0.0 ? dot(a, b) / s : 0.0;
        edge_weight[m_opposite_edges[f][k]] += 0.5 * cot;
      }
    }
    if (!(total_area > 0.0))
      throw std::invalid_argument("Mid_edge_flattening: the mesh has zero area");
    // edge endpoints
    std::vector<std::array<std::size_t, 2>> ends(ne);
    for (auto e : edges(tm))
      ends[get(eim, e)] = {{get(m_vim, source(halfedge(e, tm), tm)), get(m_vim, target(halfedge(e, tm), tm))}};
    m_non_delaunay = 0;
    for (std::size_t e = 0; e < ne; ++e)
      if (edge_weight[e] < 0.0)
        ++m_non_delaunay;

    // Dirichlet u = -1, +1 at two corners of the puncture; the third stays free (natural condition)
    const std::size_t fixed_a = m_corners[m_puncture][0], fixed_b = m_corners[m_puncture][1];
    if (harmonic) {
      if (harmonic->size() != nv)
        throw std::invalid_argument("Mid_edge_flattening: a harmonic function of another mesh");
      m_harmonic = *harmonic;
    } else
      m_harmonic = solve_harmonic(nv, fixed_a, fixed_b, edge_weight, ends);
    const std::vector<double>& u = m_harmonic;

    // harmonic conjugate on edge midpoints, propagated face to face from one face
    std::vector<double> v(ne, 0.0);
    std::vector<char> known(ne, 0);
    std::vector<char> visited(nf, 0);
    m_conjugate_residual = 0.0;
    auto conjugate_step = [&](std::size_t f, int from, int to) {
      // v(M_to) - v(M_from) = (n x grad u) . (M_to - M_from), with n x grad u = -sum_k u_k e_k / (2A)
      const auto& c = m_corners[f];
      const Vec n2 = cross(sub(p[c[1]], p[c[0]]), sub(p[c[2]], p[c[0]])); // |n2| = 2A
      const double two_a = std::sqrt(dot(n2, n2));
      if (!(two_a > 0.0))
        return 0.0;
      Vec rot{{0.0, 0.0, 0.0}};
      for (int k = 0; k < 3; ++k) {
        const Vec ek = sub(p[c[(k + 2) % 3]], p[c[(k + 1) % 3]]);
        for (int d = 0; d < 3; ++d)
          rot[d] -= u[c[k]] * ek[d] / two_a;
      }
      // M_to - M_from = (p_from - p_to) / 2 for midpoints opposite corners `from` and `to`
      const Vec dm = sub(p[c[from]], p[c[to]]);
      return 0.5 * dot(rot, dm);
    };
    std::size_t start = m_puncture == 0 ? 1 : 0;
    std::queue<std::size_t> queue;
    known[m_opposite_edges[start][0]] = 1;
    visited[start] = 1;
    queue.push(start);
    while (!queue.empty()) {
      const std::size_t f = queue.front();
      queue.pop();
      const auto& oe = m_opposite_edges[f];
      int from = -1;
      for (int k = 0; k < 3 && from < 0; ++k)
        if (known[oe[k]])
          from = k;
      for (int k = 0; k < 3; ++k) {
        if (k == from)
          continue;
        const double value = v[oe[from]] + conjugate_step(f, from, k);
        if (known[oe[k]])
          m_conjugate_residual = (std::max)(m_conjugate_residual, std::abs(value - v[oe[k]]));
        else {
          v[oe[k]] = value;
          known[oe[k]] = 1;
        }
      }
      for (int k = 0; k < 3; ++k)
        for (std::size_t g : m_edge_faces[oe[k]])
          if (g != m_puncture && !visited[g]) {
            visited[g] = 1;
            queue.push(g);
          }
    }
    m_edge_image.resize(ne);
    for (std::size_t e = 0; e < ne; ++e)
      m_edge_image[e] = Complex(0.5 * (u[ends[e][0]] + u[ends[e][1]]), v[e]);

    // orientation: counterclockwise faces to counterclockwise triangles
    std::vector<double> signed_area(nf, 0.0);
    std::size_t negative = 0;
    for (std::size_t f = 0; f < nf; ++f) {
      if (f == m_puncture)
        continue;
      const std::array<Complex, 3> Z = cr_triangle(f);
      const Complex d1 = Z[1] - Z[0], d2 = Z[2] - Z[0];
      signed_area[f] = 0.5 * (d1.real() * d2.imag() - d1.imag() * d2.real());
      if (signed_area[f] < 0.0)
        ++negative;
    }
    if (2 * negative > nf - 1) {
      for (Complex& z : m_edge_image)
        z = std::conj(z);
      for (double& a : signed_area)
        a = -a;
      negative = nf - 1 - negative;
    }
    m_fold_overs = negative;

    // conformal factors: plane area of the extended face (4 x mid-edge triangle) over the
    // surface area fraction; averaged per vertex in the log domain
    m_vertex_log_factor.assign(nv, 0.0);
    std::vector<double> weight(nv, 0.0);
    for (std::size_t f = 0; f < nf; ++f) {
      if (f == m_puncture || !(face_area[f] > 0.0))
        continue;
      const double plane = 4.0 * std::abs(signed_area[f]);
      if (!(plane > 0.0))
        continue;
      const double lf = std::log(plane / (face_area[f] / total_area));
      for (std::size_t c : m_corners[f]) {
        m_vertex_log_factor[c] += face_area[f] * lf;
        weight[c] += face_area[f];
      }
    }
    for (std::size_t i = 0; i < nv; ++i)
      if (weight[i] > 0.0)
        m_vertex_log_factor[i] /= weight[i];

    // vertex images: the mean of the affine extensions of the incident faces
    m_vertex_image.assign(nv, Complex(0.0));
    std::vector<int> count(nv, 0);
    for (std::size_t f = 0; f < nf; ++f) {
      if (f == m_puncture)
        continue;
      const std::array<Complex, 3> Z = cr_triangle(f);
      const Complex S = Z[0] + Z[1] + Z[2];
      for (int k = 0; k < 3; ++k) {
        m_vertex_image[m_corners[f][k]] += S - 2.0 * Z[k];
        ++count[m_corners[f][k]];
      }
    }
    for (std::size_t i = 0; i < nv; ++i)
      if (count[i] > 0)
        m_vertex_image[i] /= static_cast<double>(count[i]);

    // kd-tree over the midpoint images
    std::vector<double> ex(ne), ey(ne);
    for (std::size_t e = 0; e < ne; ++e) {
      ex[e] = m_edge_image[e].real();
      ey[e] = m_edge_image[e].imag();
    }
    m_tree = internal::Planar_kd_tree(ex, ey);
  }

  const TriangleMesh& m_tm;
  VPM m_vpm;
  typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type m_vim;
  typename CGAL::GetInitializedFaceIndexMap<TriangleMesh>::const_type m_fim;
  std::vector<face_descriptor> m_faces;
  std::size_t m_puncture = 0;
  std::vector<std::array<std::size_t, 3>> m_corners;
  std::vector<std::array<std::size_t, 3>> m_opposite_edges;
  std::vector<std::vector<std::size_t>> m_edge_faces;
  std::vector<Complex> m_edge_image;
  std::vector<Complex> m_vertex_image;
  std::vector<double> m_vertex_log_factor;
  std::vector<double> m_harmonic;
  internal::Planar_kd_tree m_tree;
  std::size_t m_fold_overs = 0;
  std::size_t m_non_delaunay = 0;
  double m_conjugate_residual = 0.0;
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MID_EDGE_FLATTENING_H
