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

#ifdef __SSE2__
#include <emmintrin.h>
#endif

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

  // CGAL's class solves one field at a time.
  static constexpr std::size_t block_size = 1;

  void solve(const std::vector<std::size_t>& sources, double* out) const
  {
    Instance& in = local();
    in.heat.clear_sources();
    for (std::size_t s : sources)
      in.heat.add_source(Vertex(static_cast<typename Mesh::size_type>(s)));
    in.heat.estimate_geodesic_distances(Writer{out});
  }

  void solve_singles(const std::size_t* sources, std::size_t count, double* const* out) const
  {
    for (std::size_t k = 0; k < count; ++k)
      solve(std::vector<std::size_t>(1, sources[k]), out[k]);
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

// What a `Geodesics_factored_engine` is built from, kept with a saved analysis so that loading
// needs neither the intrinsic Delaunay flips nor the two factorisations: the corner indices and
// face-local coordinates of every face, and each factor P A P^T = L D L^T as L (compressed
// columns, as Eigen stores it), D and P's indices.
struct Factored_heat_state
{
  struct Factor
  {
    Eigen::SparseMatrix<double, Eigen::ColMajor, int> lower;
    std::vector<double> diagonal;
    std::vector<int> permutation;
  };
  std::vector<std::array<int, 3>> corners;
  std::vector<std::array<std::array<double, 3>, 3>> coords;
  Factor heat, poisson;

  // whether the state can be used on `n` vertices: every index in range, every column's rows in
  // range, every permutation one (a saved analysis may have been written to break the program)
  bool fits(std::size_t n) const
  {
    auto fits_factor = [n](const Factor& f) {
      const auto& l = f.lower;
      if (std::size_t(l.rows()) != n || std::size_t(l.cols()) != n || !l.isCompressed() || f.diagonal.size() != n ||
          f.permutation.size() != n || l.outerIndexPtr()[0] != 0 || l.outerIndexPtr()[n] != l.nonZeros())
        return false;
      for (std::size_t i = 0; i < n; ++i)
        if (l.outerIndexPtr()[i] > l.outerIndexPtr()[i + 1])
          return false;
      for (Eigen::Index p = 0; p < l.nonZeros(); ++p)
        if (l.innerIndexPtr()[p] < 0 || std::size_t(l.innerIndexPtr()[p]) >= n)
          return false;
      std::vector<char> seen(n, 0);
      for (int p : f.permutation) {
        if (p < 0 || std::size_t(p) >= n || seen[std::size_t(p)])
          return false;
        seen[std::size_t(p)] = 1;
      }
      return true;
    };
    if (n == 0 || n > std::size_t((std::numeric_limits<int>::max)()) || corners.size() != coords.size())
      return false;
    for (const auto& c : corners)
      for (int v : c)
        if (v < 0 || std::size_t(v) >= n)
          return false;
    for (const auto& c : coords)
      for (const auto& p : c)
        for (double x : p)
          if (!std::isfinite(x))
            return false;
    return fits_factor(heat) && fits_factor(poisson);
  }
};

// Eigen's SimplicialLDLT, which can also be set from a saved factor (`Factored_heat_state`).
class Restorable_ldlt : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>
{
  typedef Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> Base;

public:
  Factored_heat_state::Factor saved() const
  {
    Factored_heat_state::Factor f;
    f.lower = m_matrix;
    f.lower.makeCompressed();
    f.diagonal.assign(m_diag.data(), m_diag.data() + m_diag.size());
    f.permutation.assign(m_P.indices().data(), m_P.indices().data() + m_P.indices().size());
    return f;
  }

  // `f` must fit (`Factored_heat_state::fits()`); its matrix is taken, not copied
  void restore(Factored_heat_state::Factor& f)
  {
    const Eigen::Index n = static_cast<Eigen::Index>(f.diagonal.size());
    m_matrix.swap(f.lower);
    m_diag = Eigen::Map<const Eigen::VectorXd>(f.diagonal.data(), n);
    m_P.resize(n);
    std::copy(f.permutation.begin(), f.permutation.end(), m_P.indices().data());
    m_Pinv = m_P.inverse();
    m_info = Eigen::Success;
    m_analysisIsOk = m_factorizationIsOk = true;
    // private in SimplicialCholeskyBase by a using-declaration, protected in the class it names
    this->Eigen::SparseSolverBase<Base>::m_isInitialized = true;
  }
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
  typedef Restorable_ldlt Factor;
  typedef std::array<double, 3> V3;

  struct Face_data
  {
    std::array<int, 3> v;    // corner vertex indices i, j, k
    std::array<V3, 3> g;     // gradient of the hat function of each corner
    std::array<V3, 3> w;     // divergence weights of each corner
    std::array<int, 3> hv;   // positions of the corners in the heat factor's ordering
    std::array<int, 3> pv;   // positions of the corners in the Poisson factor's ordering
  };

  // Raw view of a SimplicialLDLT factor P A P^T = L D L^T: L in CSC with unit diagonal (the
  // entries of column i from first[i] to end[i], after the ones Eigen's triangular solvers skip),
  // 1/D, and the permutation: vertex i is at position perm[i] of the factor's ordering.
  // row and value point into the factor's own storage.
  struct Factor_view
  {
    std::vector<int> first, end, perm;
    const int* row = nullptr;
    const double* value = nullptr;
    std::vector<double> inv_d;
  };

  struct Workspace
  {
    std::vector<double> heat, poisson; // n x K, row-major, in each factor's ordering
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
  // not copyable: the views point into the factors
  Geodesics_factored_engine(const Geodesics_factored_engine&) = delete;
  Geodesics_factored_engine& operator=(const Geodesics_factored_engine&) = delete;

  explicit Geodesics_factored_engine(const Mesh& mesh)
  {
    m_n = static_cast<std::size_t>(mesh.number_of_vertices());
    // Corner indices and coordinates of every face: face-local 2D coordinates of CGAL's intrinsic
    // Delaunay triangulation, or the 3D points in Direct mode.
    double edge_sum = 0.0;
    std::size_t edges = 0;
    collect(mesh, m_corners, m_coords, edge_sum, edges, Mode());
    double t = edge_sum / double(edges);
    t = t * t;

    std::vector<Eigen::Triplet<double>> lt, mt;
    lt.reserve(m_corners.size() * 15);
    mt.reserve(m_corners.size() * 3);
    build_faces(&lt, &mt);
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
    make_views();
  }

  // The engine of `n` vertices from its saved state, which must fit (`Factored_heat_state::fits()`):
  // the same factors, hence the same fields bit for bit.
  Geodesics_factored_engine(std::size_t n, Factored_heat_state&& state)
    : m_n(n), m_corners(std::move(state.corners)), m_coords(std::move(state.coords))
  {
    build_faces(nullptr, nullptr);
    m_heat.restore(state.heat);
    m_poisson.restore(state.poisson);
    make_views();
  }

  // What the engine is built from (`Factored_heat_state`).
  Factored_heat_state state() const
  {
    Factored_heat_state s;
    s.corners = m_corners;
    s.coords = m_coords;
    s.heat = m_heat.saved();
    s.poisson = m_poisson.saved();
    return s;
  }

  // The largest number of fields solved together by solve_singles().
  static constexpr std::size_t block_size = 8;

  // The field from the vertex set `sources` (CGAL's multiple-source heat method).
  void solve(const std::vector<std::size_t>& sources, double* out) const
  {
    solve_block<1>(&sources, &out);
  }

  // The fields from count <= block_size single sources, out[k] from sources[k], solved as one
  // block: every column gets the same values as when it is solved alone.
  void solve_singles(const std::size_t* sources, std::size_t count, double* const* out) const
  {
    std::vector<std::size_t> sets[block_size];
    for (std::size_t k = 0; k < count; ++k)
      sets[k].assign(1, sources[k]);
    switch (count) {
    case 0: return;
    case 1: return solve_block<1>(sets, out);
    case 2: return solve_block<2>(sets, out);
    case 3: return solve_block<3>(sets, out);
    case 4: return solve_block<4>(sets, out);
    case 5: return solve_block<5>(sets, out);
    case 6: return solve_block<6>(sets, out);
    case 7: return solve_block<7>(sets, out);
    case 8: return solve_block<8>(sets, out);
    default: throw std::invalid_argument("Geodesics_factored_engine: block larger than block_size");
    }
  }

  // The field from the vertex set `sources` through Eigen's own SimplicialLDLT::solve(): the
  // one-field reference the blocked solves are tested against.
  void solve_reference(const std::vector<std::size_t>& sources, double* out) const
  {
    const Eigen::Index n = static_cast<Eigen::Index>(m_n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (std::size_t s : sources)
      rhs[static_cast<Eigen::Index>(s)] = 1.0;
    const Eigen::VectorXd u = m_heat.solve(rhs);
    Eigen::VectorXd div = Eigen::VectorXd::Zero(n);
    for (const Face_data& fd : m_faces)
      add_face_divergence(fd, u[fd.v[0]], u[fd.v[1]], u[fd.v[2]], &div[fd.v[0]], &div[fd.v[1]], &div[fd.v[2]]);
    const Eigen::VectorXd phi = m_poisson.solve(div);
    value_at_sources(m_n, sources, [&](std::size_t i) { return phi[static_cast<Eigen::Index>(i)]; }, out);
  }

  std::size_t number_of_factorisations() const { return 1; }

private:
  // The gradient and divergence coefficients of every face from its corners and coordinates,
  // and, when asked, the triplets of the cotangent Laplacian L (with its regularisation) and of
  // the lumped mass matrix M.
  void build_faces(std::vector<Eigen::Triplet<double>>* lt, std::vector<Eigen::Triplet<double>>* mt)
  {
    m_faces.resize(m_corners.size());
    for (std::size_t f = 0; f < m_corners.size(); ++f) {
      const int i = m_corners[f][0], j = m_corners[f][1], k = m_corners[f][2];
      const V3 &pi = m_coords[f][0], &pj = m_coords[f][1], &pk = m_coords[f][2];
      const double cot_i = cotangent(pk, pi, pj), cot_j = cotangent(pk, pj, pi),
                   cot_k = cotangent(pj, pk, pi);
      const V3 v_ij = sub(pj, pi), v_ik = sub(pk, pi), v_jk = sub(pk, pj);
      const V3 c = cross(v_ij, v_ik);
      const double n_cross = norm(c);
      if (lt) {
        auto add_cot = [&](int a, int b, double w) {
          lt->emplace_back(a, b, -0.5 * w);
          lt->emplace_back(b, a, -0.5 * w);
          lt->emplace_back(a, a, 0.5 * w);
          lt->emplace_back(b, b, 0.5 * w);
        };
        add_cot(j, k, cot_i);
        add_cot(i, k, cot_j);
        add_cot(i, j, cot_k);
        for (int a : {i, j, k}) {
          mt->emplace_back(a, a, n_cross / 6.0);
          lt->emplace_back(a, a, 1e-8);
        }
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
  }

  void make_views()
  {
    view(m_heat, m_heat_view);
    view(m_poisson, m_poisson_view);
    for (Face_data& fd : m_faces)
      for (int c = 0; c < 3; ++c) {
        fd.hv[c] = m_heat_view.perm[fd.v[c]];
        fd.pv[c] = m_poisson_view.perm[fd.v[c]];
      }
  }

  void view(const Factor& factor, Factor_view& f) const
  {
    const int n = static_cast<int>(m_n);
    // matrixL() is a unit-lower view of the factor; matrixU() its transpose, whose row i is the
    // column i of L, so both substitutions read the columns of L.
    const typename Factor::CholMatrixType& l = factor.matrixL().nestedExpression();
    const auto* outer = l.outerIndexPtr();
    const auto* inner = l.innerIndexPtr();
    const auto* nnz = l.innerNonZeroPtr();
    const double* values = l.valuePtr();
    f.first.resize(m_n);
    f.end.resize(m_n);
    for (int i = 0; i < n; ++i) {
      int p = static_cast<int>(outer[i]);
      const int e = nnz ? p + static_cast<int>(nnz[i]) : static_cast<int>(outer[i + 1]);
      // Eigen skips the leading entries above the diagonal, then the diagonal (unit) if stored.
      while (p < e && inner[p] < i)
        ++p;
      if (p < e && inner[p] == i)
        ++p;
      f.first[i] = p;
      f.end[i] = e;
    }
    f.row = inner;
    f.value = values;
    f.inv_d.resize(m_n);
    const Eigen::VectorXd d = factor.vectorD(); // a copy: once, not per entry
    for (std::size_t i = 0; i < m_n; ++i)
      f.inv_d[i] = 1.0 / d[static_cast<Eigen::Index>(i)]; // as D.inverse() * x
    // Eigen's dest = P * b puts b[i] at P.indices()[i], and x = Pinv * dest takes x[i] back from
    // there (Pinv is the inverse of P). An empty P is the identity.
    const bool permuted = factor.permutationP().size() > 0;
    f.perm.resize(m_n);
    for (int i = 0; i < n; ++i)
      f.perm[i] = permuted ? static_cast<int>(factor.permutationP().indices()[i]) : i;
  }

  // The three steps of SimplicialLDLT::_solve_impl on K right-hand sides stored row-major
  // (x[i * K + k]), already permuted, with the per-column operations of Eigen's solvers in the
  // same order, so that each column gets exactly the values of a single solve. One pass over L
  // serves the K columns (the solves are bound by memory traffic, not arithmetic).
  template <int K>
  static void ldlt_solve_in_place(const Factor_view& f, double* x)
  {
    const int n = static_cast<int>(f.first.size());
    const int* row = f.row;
    const double* value = f.value;
    // L y = b, column-oriented (Eigen's col-major forward substitution), which skips a column
    // whose value is zero: the product is replaced by +0, which leaves every y exactly as is.
    for (int i = 0; i < n; ++i) {
      double t[K];
      bool any = false;
      for (int k = 0; k < K; ++k) {
        t[k] = x[std::size_t(i) * K + k];
        any = any || t[k] != 0.0;
      }
      if (!any)
        continue;
      for (int p = f.first[i], e = f.end[i]; p < e; ++p) {
        double* y = x + std::size_t(row[p]) * K;
        const double v = value[p];
        for (int k = 0; k < K; ++k)
          y[k] -= t[k] != 0.0 ? t[k] * v : 0.0;
      }
    }
    // D z = y
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < K; ++k)
        x[std::size_t(i) * K + k] = f.inv_d[i] * x[std::size_t(i) * K + k];
    // L^T w = z, row-oriented (Eigen's row-major backward substitution on the transpose).
    for (int i = n - 1; i >= 0; --i) {
      double t[K];
      for (int k = 0; k < K; ++k)
        t[k] = x[std::size_t(i) * K + k];
      for (int p = f.first[i], e = f.end[i]; p < e; ++p) {
        const double* w = x + std::size_t(row[p]) * K;
        const double v = value[p];
        for (int k = 0; k < K; ++k)
          t[k] -= v * w[k];
      }
      for (int k = 0; k < K; ++k)
        x[std::size_t(i) * K + k] = t[k];
    }
  }

#ifdef __SSE2__
  // The face loop body of solve_block() on two columns. std::max(a, b) is a < b ? b : a; a
  // skipped contribution becomes + 0.0, which changes no sum (a sum that starts at +0 is never -0).
  static void face_pair(const Face_data& fd, const double* pu0, const double* pu1, const double* pu2,
                        double* d0, double* d1, double* d2)
  {
    const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL));
    const __m128d one = _mm_set1_pd(1.0), zero = _mm_setzero_pd(),
                  inf = _mm_set1_pd(std::numeric_limits<double>::infinity());
    auto select = [](__m128d mask, __m128d a, __m128d b) {
      return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
    };
    __m128d ui = _mm_and_pd(_mm_loadu_pd(pu0), abs_mask), uj = _mm_and_pd(_mm_loadu_pd(pu1), abs_mask),
            uk = _mm_and_pd(_mm_loadu_pd(pu2), abs_mask);
    const __m128d mij = select(_mm_cmplt_pd(ui, uj), uj, ui);
    const __m128d mx = select(_mm_cmplt_pd(mij, uk), uk, mij);
    const __m128d r = _mm_div_pd(one, mx);
    // r is in [0, inf] or NaN (mx is an absolute value): isinf(r) is r == inf.
    const __m128d finite = _mm_cmpneq_pd(r, inf);
    ui = select(finite, _mm_mul_pd(ui, r), ui);
    uj = select(finite, _mm_mul_pd(uj, r), uj);
    uk = select(finite, _mm_mul_pd(uk, r), uk);
    __m128d g[3];
    for (int c = 0; c < 3; ++c)
      g[c] = _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_set1_pd(fd.g[0][c]), ui),
                                   _mm_mul_pd(_mm_set1_pd(fd.g[1][c]), uj)),
                        _mm_mul_pd(_mm_set1_pd(fd.g[2][c]), uk));
    const __m128d m = _mm_sqrt_pd(
      _mm_add_pd(_mm_add_pd(_mm_mul_pd(g[0], g[0]), _mm_mul_pd(g[1], g[1])), _mm_mul_pd(g[2], g[2])));
    // m > 0 && isfinite(m), m being >= 0 or NaN.
    const __m128d ok = _mm_and_pd(_mm_cmpgt_pd(m, zero), _mm_cmplt_pd(m, inf));
    const __m128d s = _mm_div_pd(one, m);
    for (int c = 0; c < 3; ++c)
      g[c] = _mm_mul_pd(g[c], s);
    double* d[3] = {d0, d1, d2};
    for (int c = 0; c < 3; ++c) {
      const __m128d w = _mm_add_pd(_mm_add_pd(_mm_mul_pd(g[0], _mm_set1_pd(fd.w[c][0])),
                                              _mm_mul_pd(g[1], _mm_set1_pd(fd.w[c][1]))),
                                   _mm_mul_pd(g[2], _mm_set1_pd(fd.w[c][2])));
      _mm_storeu_pd(d[c], _mm_add_pd(_mm_loadu_pd(d[c]), _mm_and_pd(ok, w)));
    }
  }
#endif

  // K fields at once, column k from the vertex set sources[k], into out[k]: heat solve, the
  // normalised gradient's divergence face by face, Poisson solve, with the operations of the
  // one-field reference (Eigen's solve, then the same face loop) column by column.
  template <int K>
  void solve_block(const std::vector<std::size_t>* sources, double* const* out) const
  {
    Workspace& ws = m_workspaces.local();
    const std::size_t size = m_n * K;
    ws.heat.assign(size, 0.0);
    ws.poisson.assign(size, 0.0);
    double* u = ws.heat.data();
    double* div = ws.poisson.data();
    for (int k = 0; k < K; ++k)
      for (std::size_t s : sources[k])
        u[std::size_t(m_heat_view.perm[s]) * K + k] = 1.0;
    ldlt_solve_in_place<K>(m_heat_view, u);
    for (const Face_data& fd : m_faces) {
      const double* u0 = u + std::size_t(fd.hv[0]) * K;
      const double* u1 = u + std::size_t(fd.hv[1]) * K;
      const double* u2 = u + std::size_t(fd.hv[2]) * K;
      double* d[3] = {div + std::size_t(fd.pv[0]) * K, div + std::size_t(fd.pv[1]) * K,
                      div + std::size_t(fd.pv[2]) * K};
      int k = 0;
#ifdef __SSE2__
      // Two columns per instruction: the same IEEE operations in the same order as the scalar
      // loop below, hence the same values (the face pass costs as much as the solves otherwise).
      for (; k + 1 < K; k += 2)
        face_pair(fd, u0 + k, u1 + k, u2 + k, d[0] + k, d[1] + k, d[2] + k);
#endif
      for (; k < K; ++k)
        add_face_divergence(fd, u0[k], u1[k], u2[k], d[0] + k, d[1] + k, d[2] + k);
    }
    ldlt_solve_in_place<K>(m_poisson_view, div);
    // For every vertex: min over the sources of |phi_i - phi_s| (0 when equal), as CGAL's
    // value_at_source_set().
    const int* pos = m_poisson_view.perm.data();
    for (int k = 0; k < K; ++k)
      value_at_sources(m_n, sources[k], [&](std::size_t i) { return div[std::size_t(pos[i]) * K + k]; }, out[k]);
  }

  // The divergence of one face's normalised heat gradient added to its corners (the one-field
  // loop body; the SSE2 face_pair() does the same operations on two columns).
  static void add_face_divergence(const Face_data& fd, double u0, double u1, double u2, double* d0, double* d1,
                                  double* d2)
  {
    double ui = std::abs(u0), uj = std::abs(u1), uk = std::abs(u2);
    const double r = 1.0 / (std::max)((std::max)(ui, uj), uk);
    if (!std::isinf(r)) {
      ui *= r;
      uj *= r;
      uk *= r;
    }
    V3 g;
    for (int c = 0; c < 3; ++c)
      g[c] = fd.g[0][c] * ui + fd.g[1][c] * uj + fd.g[2][c] * uk;
    const double m = norm(g);
    if (!(m > 0.0) || !std::isfinite(m))
      return; // no gradient (heat underflow far from the source): no contribution
    g = scale(g, 1.0 / m);
    double* d[3] = {d0, d1, d2};
    for (int c = 0; c < 3; ++c)
      *d[c] += dot(g, fd.w[c]);
  }

  // For every vertex i: min over the sources s of |phi(i) - phi(s)| (0 when equal), as CGAL's
  // Surface_mesh_geodesic_distances_3::value_at_source_set().
  template <class Phi>
  static void value_at_sources(std::size_t n, const std::vector<std::size_t>& sources, const Phi& phi, double* out)
  {
    for (std::size_t i = 0; i < n; ++i) {
      const double phi_i = phi(i);
      double best = (std::numeric_limits<double>::max)();
      for (std::size_t s : sources) {
        const double phi_s = phi(s);
        const double dd = std::abs(phi_i - phi_s);
        if (phi_s == phi_i)
          best = 0.0;
        if (dd < best)
          best = dd;
      }
      out[i] = best;
    }
  }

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
  std::vector<std::array<int, 3>> m_corners;
  std::vector<std::array<V3, 3>> m_coords;
  std::vector<Face_data> m_faces;
  Factor m_heat, m_poisson;
  Factor_view m_heat_view, m_poisson_view;
  mutable tbb::enumerable_thread_specific<Workspace> m_workspaces;
};

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GEODESICS_HEAT_ENGINES_H
