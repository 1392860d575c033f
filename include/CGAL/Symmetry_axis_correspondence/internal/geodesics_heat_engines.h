// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_HEAT_ENGINES_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_HEAT_ENGINES_H

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Heat_method_3/internal/Intrinsic_Delaunay_triangulation_3.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// For every vertex i: min over the sources s of |phi_i - phi_s| (0 when equal), as CGAL's
// Surface_mesh_geodesic_distances_3::value_at_source_set().
template <class Vec>
void geodesics_value_at_sources(const Vec& phi, const std::vector<std::size_t>& sources, double* out)
{
  const std::size_t n = static_cast<std::size_t>(phi.size());
  for (std::size_t i = 0; i < n; ++i) {
    double best = (std::numeric_limits<double>::max)();
    for (std::size_t s : sources) {
      const double d = std::abs(phi[i] - phi[s]);
      if (phi[s] == phi[i])
        best = 0.0;
      if (d < best)
        best = d;
    }
    out[i] = best;
  }
}

// Engine 1: CGAL's Surface_mesh_geodesic_distances_3, one instance per thread (the class is not
// thread-safe), each built lazily on its own copy of the mesh.
template <class Point_3, class Mode>
class Geodesics_cgal_class_engine
{
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh, Mode> Heat_solver;

  struct Instance
  {
    Mesh mesh;
    Heat_solver heat;
    explicit Instance(const Mesh& m) : mesh(m), heat(mesh) {}
  };

  struct Writer
  {
    typedef Vertex key_type;
    typedef double value_type;
    typedef double reference;
    typedef boost::writable_property_map_tag category;
    double* out;
    friend void put(const Writer& w, Vertex v, double d) { w.out[v.idx()] = d; }
  };

public:
  explicit Geodesics_cgal_class_engine(const Mesh& mesh) : m_mesh(mesh) { local(); }

  void solve(const std::vector<std::size_t>& sources, double* out) const
  {
    Instance& in = local();
    in.heat.clear_sources();
    for (std::size_t s : sources)
      in.heat.add_source(Vertex(static_cast<typename Mesh::size_type>(s)));
    in.heat.estimate_geodesic_distances(Writer{out});
  }

  std::size_t number_of_factorisations() const { return m_instances.size(); }

private:
  Instance& local() const
  {
    std::unique_ptr<Instance>& slot = m_instances.local();
    if (!slot) {
      std::lock_guard<std::mutex> lock(m_mutex);
      slot.reset(new Instance(m_mesh));
    }
    return *slot;
  }

  const Mesh& m_mesh;
  mutable tbb::enumerable_thread_specific<std::unique_ptr<Instance>> m_instances;
  mutable std::mutex m_mutex;
};

// Engine 2: the same discretisation as CGAL's class (same intrinsic Delaunay triangulation, built
// by CGAL's Intrinsic_Delaunay_triangulation_3, same matrices, time step and regularisation),
// with the per-face gradient and divergence coefficients precomputed and the two factorisations
// shared read-only by all threads. A query is two sparse triangular solve pairs and two passes
// over the faces, with no allocation of CGAL matrices and no triplet assembly.
template <class Point_3, class Mode>
class Geodesics_factored_engine
{
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel Traits;
  typedef Eigen::SparseMatrix<double> Matrix;
  typedef Eigen::SimplicialLDLT<Matrix> Factor;
  typedef std::array<double, 3> V3;

  struct Face_data
  {
    std::array<int, 3> v;    // corner vertex indices i, j, k
    std::array<V3, 3> g;     // gradient of the hat function of each corner
    std::array<V3, 3> w;     // divergence weights of each corner
  };

  static V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
  static double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static V3 cross(const V3& a, const V3& b)
  {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  }
  static V3 scale(const V3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
  static double norm(const V3& a) { return std::sqrt(dot(a, a)); }
  // cotangent of the angle at q of the triangle p, q, r (as CGAL::Weights::cotangent).
  static double cotangent(const V3& p, const V3& q, const V3& r)
  {
    const V3 v1 = sub(r, q), v2 = sub(p, q);
    const double l = norm(cross(v1, v2));
    return l != 0.0 ? dot(v1, v2) / l : 0.0;
  }

public:
  explicit Geodesics_factored_engine(const Mesh& mesh)
  {
    m_n = static_cast<std::size_t>(mesh.number_of_vertices());
    // Corner indices and coordinates of every face: face-local 2D coordinates of CGAL's intrinsic
    // Delaunay triangulation, or the 3D points in Direct mode.
    std::vector<std::array<int, 3>> corners;
    std::vector<std::array<V3, 3>> coords;
    double edge_sum = 0.0;
    std::size_t edges = 0;
    collect(mesh, corners, coords, edge_sum, edges, Mode());
    double t = edge_sum / double(edges);
    t = t * t;

    std::vector<Eigen::Triplet<double>> lt, mt;
    lt.reserve(corners.size() * 15);
    mt.reserve(corners.size() * 3);
    m_faces.resize(corners.size());
    for (std::size_t f = 0; f < corners.size(); ++f) {
      const int i = corners[f][0], j = corners[f][1], k = corners[f][2];
      const V3 &pi = coords[f][0], &pj = coords[f][1], &pk = coords[f][2];
      const double cot_i = cotangent(pk, pi, pj), cot_j = cotangent(pk, pj, pi),
                   cot_k = cotangent(pj, pk, pi);
      auto add_cot = [&](int a, int b, double c) {
        lt.emplace_back(a, b, -0.5 * c);
        lt.emplace_back(b, a, -0.5 * c);
        lt.emplace_back(a, a, 0.5 * c);
        lt.emplace_back(b, b, 0.5 * c);
      };
      add_cot(j, k, cot_i);
      add_cot(i, k, cot_j);
      add_cot(i, j, cot_k);
      const V3 v_ij = sub(pj, pi), v_ik = sub(pk, pi), v_jk = sub(pk, pj);
      const V3 c = cross(v_ij, v_ik);
      const double n_cross = norm(c);
      for (int a : {i, j, k}) {
        mt.emplace_back(a, a, n_cross / 6.0);
        lt.emplace_back(a, a, 1e-8);
      }
      Face_data& fd = m_faces[f];
      fd.v = {i, j, k};
      const double area = 0.5 * n_cross;
      if (n_cross > 0.0) {
        const V3 unit = scale(c, 1.0 / n_cross);
        fd.g[0] = scale(cross(unit, v_jk), 1.0 / area);
        fd.g[1] = scale(cross(unit, sub(pi, pk)), 1.0 / area);
        fd.g[2] = scale(cross(unit, v_ij), 1.0 / area);
      } else {
        fd.g[0] = fd.g[1] = fd.g[2] = V3{0.0, 0.0, 0.0};
      }
      const V3 v_ji = scale(v_ij, -1.0), v_ki = scale(v_ik, -1.0), v_kj = scale(v_jk, -1.0);
      for (int d = 0; d < 3; ++d) {
        fd.w[0][d] = 0.5 * (v_ij[d] * cot_k + v_ik[d] * cot_j);
        fd.w[1][d] = 0.5 * (v_jk[d] * cot_i + v_ji[d] * cot_k);
        fd.w[2][d] = 0.5 * (v_ki[d] * cot_j + v_kj[d] * cot_i);
      }
    }
    const Eigen::Index n = static_cast<Eigen::Index>(m_n);
    Matrix L(n, n), M(n, n);
    L.setFromTriplets(lt.begin(), lt.end());
    M.setFromTriplets(mt.begin(), mt.end());
    const Matrix A = M + t * L;
    m_heat.compute(A);
    if (m_heat.info() != Eigen::Success)
      throw std::runtime_error("Geodesic_distance_solver: factorisation of M + tL failed");
    m_poisson.compute(L);
    if (m_poisson.info() != Eigen::Success)
      throw std::runtime_error("Geodesic_distance_solver: factorisation of L failed");
  }

  void solve(const std::vector<std::size_t>& sources, double* out) const
  {
    const Eigen::Index n = static_cast<Eigen::Index>(m_n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (std::size_t s : sources)
      rhs[static_cast<Eigen::Index>(s)] = 1.0;
    const Eigen::VectorXd u = m_heat.solve(rhs);
    Eigen::VectorXd div = Eigen::VectorXd::Zero(n);
    for (const Face_data& fd : m_faces) {
      double ui = std::abs(u[fd.v[0]]), uj = std::abs(u[fd.v[1]]), uk = std::abs(u[fd.v[2]]);
      const double r = 1.0 / (std::max)((std::max)(ui, uj), uk);
      if (!std::isinf(r)) {
        ui *= r;
        uj *= r;
        uk *= r;
      }
      V3 x;
      for (int d = 0; d < 3; ++d)
        x[d] = fd.g[0][d] * ui + fd.g[1][d] * uj + fd.g[2][d] * uk;
      const double m = norm(x);
      if (!(m > 0.0) || !std::isfinite(m))
        continue; // no gradient (heat underflow far from the source): no contribution
      x = scale(x, 1.0 / m);
      for (int c = 0; c < 3; ++c)
        div[fd.v[c]] += dot(x, fd.w[c]);
    }
    const Eigen::VectorXd phi = m_poisson.solve(div);
    geodesics_value_at_sources(phi, sources, out);
  }

  std::size_t number_of_factorisations() const { return 1; }

private:
  // Intrinsic Delaunay mode: CGAL builds the triangulation and its face-local coordinates.
  void collect(const Mesh& mesh, std::vector<std::array<int, 3>>& corners,
               std::vector<std::array<V3, 3>>& coords, double& edge_sum, std::size_t& edges,
               CGAL::Heat_method_3::Intrinsic_Delaunay) const
  {
    typedef CGAL::Heat_method_3::Intrinsic_Delaunay_triangulation_3<Mesh, Traits> Idt;
    const Idt idt(mesh);
    const Mesh& itm = idt.triangle_mesh();
    for (typename Mesh::Face_index f : itm.faces()) {
      std::array<int, 3> c;
      std::array<V3, 3> p;
      typename Mesh::Halfedge_index h = itm.halfedge(f);
      for (int k = 0; k < 3; ++k, h = itm.next(h)) {
        c[k] = static_cast<int>(idt.v2v.at(itm.target(h)).idx());
        const std::pair<double, double>& q = get(idt.hcmap(), h);
        p[k] = V3{q.first, q.second, 0.0};
      }
      // Edge lengths as CGAL's summation_of_edges(): half of each face edge, full on borders.
      typename Mesh::Halfedge_index hd = itm.halfedge(f);
      for (int k = 0; k < 3; ++k, hd = itm.next(hd)) {
        const V3& a = p[k];
        const V3& b = p[(k + 1) % 3];
        edge_sum += (itm.is_border(itm.opposite(itm.next(hd))) ? 1.0 : 0.5) * norm(sub(b, a));
      }
      corners.push_back(c);
      coords.push_back(p);
    }
    edges = static_cast<std::size_t>(itm.number_of_edges());
  }

  // Direct mode: the mesh as it is.
  void collect(const Mesh& mesh, std::vector<std::array<int, 3>>& corners,
               std::vector<std::array<V3, 3>>& coords, double& edge_sum, std::size_t& edges,
               CGAL::Heat_method_3::Direct) const
  {
    for (typename Mesh::Face_index f : mesh.faces()) {
      std::array<int, 3> c;
      std::array<V3, 3> p;
      typename Mesh::Halfedge_index h = mesh.halfedge(f);
      for (int k = 0; k < 3; ++k, h = mesh.next(h)) {
        const Vertex v = mesh.target(h);
        c[k] = static_cast<int>(v.idx());
        const Point_3& q = mesh.point(v);
        p[k] = V3{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
      }
      typename Mesh::Halfedge_index hd = mesh.halfedge(f);
      for (int k = 0; k < 3; ++k, hd = mesh.next(hd))
        edge_sum += (mesh.is_border(mesh.opposite(mesh.next(hd))) ? 1.0 : 0.5) *
                    norm(sub(p[(k + 1) % 3], p[k]));
      corners.push_back(c);
      coords.push_back(p);
    }
    edges = static_cast<std::size_t>(mesh.number_of_edges());
  }

  std::size_t m_n = 0;
  std::vector<Face_data> m_faces;
  Factor m_heat, m_poisson;
};

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_HEAT_ENGINES_H
