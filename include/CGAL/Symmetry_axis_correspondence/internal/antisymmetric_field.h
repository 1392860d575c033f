// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANTISYMMETRIC_FIELD_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANTISYMMETRIC_FIELD_H

// The sides of a reflective self-map r from the lowest antisymmetric eigenfunction of the
// Laplacian: the smallest eigenpair of K g = lambda M g with
//   K = L + mu (I + P)^T M (I + P),   (P g)(v) = g(r(v)),
// L the cotangent stiffness matrix and M the lumped mass of the mesh scaled to unit area. For an
// exact reflection of a genus-zero surface the fixed set is one closed curve cutting it into two
// discs that r swaps; the antisymmetric functions are the odd extensions of functions vanishing
// on that curve, and the lowest one is the first Dirichlet mode of a half, of one sign on each
// half (Courant). Its sign gives the sides. Unlike a flood over d(v, r(v)), it averages the map
// over the whole surface: a patch where r is wrong or where d(v, r(v)) dips off the axis only
// pulls the function towards zero there, and does not reroute the boundary.

#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>

#include <CGAL/Weights/utils.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

struct Antisymmetric_field_settings
{
  double penalty = 1000.0;      // mu, for the mesh scaled to unit area
  std::size_t block = 3;        // vectors of the inverse subspace iteration (x, y, z to start)
  std::size_t iterations = 12;  // inverse iterations
};

struct Antisymmetric_field
{
  std::vector<double> values; // g, M-normalised (unit area)
  double antisymmetry = 0;    // |g + P g|_M^2, 0 for an exact reflection
};

// The lowest antisymmetric eigenfunctions of the self-maps of one mesh. What does not depend on
// the map is built once: the cotangent stiffness, the lumped mass (the solver's vertex areas
// over its total area) and the M-orthonormal start block (x, y, z). Each map adds its penalty
// and is factored on its own; field() is const and may run concurrently for several maps.
template <class TriangleMesh>
class Antisymmetric_field_solver
{
  using Matrix = Eigen::SparseMatrix<double>;

public:
  explicit Antisymmetric_field_solver(const Geodesic_distance_solver<TriangleMesh>& solver,
                                      const Antisymmetric_field_settings& settings = {})
    : m_settings(settings), m_n(solver.number_of_vertices())
  {
    const TriangleMesh& tm = solver.triangle_mesh();
    const auto vpm = solver.vertex_point_map();
    const Eigen::Index n = static_cast<Eigen::Index>(m_n);
    // stiffness: the cotangent of the angle at each corner weighs the opposite edge (scale-free)
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(num_faces(tm) * 12);
    for (auto f : faces(tm)) {
      std::array<std::size_t, 3> c;
      std::array<typename boost::property_traits<std::decay_t<decltype(vpm)>>::value_type, 3> q;
      int k = 0;
      for (auto v : vertices_around_face(halfedge(f, tm), tm)) {
        c[k] = solver.index(v);
        q[k++] = get(vpm, v);
      }
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, l = (i + 2) % 3;
        const double w = 0.5 * CGAL::to_double(CGAL::Weights::cotangent(q[j], q[i], q[l]));
        t.emplace_back(Eigen::Index(c[j]), Eigen::Index(c[l]), -w);
        t.emplace_back(Eigen::Index(c[l]), Eigen::Index(c[j]), -w);
        t.emplace_back(Eigen::Index(c[j]), Eigen::Index(c[j]), w);
        t.emplace_back(Eigen::Index(c[l]), Eigen::Index(c[l]), w);
      }
    }
    m_stiffness.resize(n, n);
    m_stiffness.setFromTriplets(t.begin(), t.end());
    // mass scaled to unit area, so that mu does not depend on the mesh's size
    m_mass.resize(n);
    for (Eigen::Index i = 0; i < n; ++i)
      m_mass[i] = solver.vertex_areas()[std::size_t(i)] / solver.total_area();
    m_start.resize(n, Eigen::Index(std::max<std::size_t>(1, m_settings.block)));
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto p = solver.point(std::size_t(i));
      const std::array<double, 3> x{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
      for (Eigen::Index b = 0; b < m_start.cols(); ++b)
        m_start(i, b) = b < 3 ? x[std::size_t(b)] : x[std::size_t(b % 3)] * x[std::size_t((b + 1) % 3)];
    }
    orthonormalise(m_start);
  }

  // The field of the self-map `map` (vertex indices of the solver). Deterministic: one sparse
  // factorisation and sequential solves.
  Antisymmetric_field field(const std::vector<std::size_t>& map) const
  {
    if (map.size() != m_n)
      throw std::invalid_argument("antisymmetric field: the map does not cover the vertices");
    // mu (I + P)^T M (I + P): for each v the term mu m_v (g_v + g_r(v))^2
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(4 * m_n);
    for (std::size_t v = 0; v < m_n; ++v) {
      const std::size_t w = map[v];
      if (w >= m_n)
        throw std::invalid_argument("antisymmetric field: an image is not a vertex");
      const double c = m_settings.penalty * m_mass[Eigen::Index(v)];
      t.emplace_back(Eigen::Index(v), Eigen::Index(v), c);
      t.emplace_back(Eigen::Index(w), Eigen::Index(w), c);
      t.emplace_back(Eigen::Index(v), Eigen::Index(w), c);
      t.emplace_back(Eigen::Index(w), Eigen::Index(v), c);
    }
    Matrix K(m_stiffness.rows(), m_stiffness.cols());
    K.setFromTriplets(t.begin(), t.end());
    K += m_stiffness;
    Eigen::SimplicialLDLT<Matrix> ldlt(K);
    if (ldlt.info() != Eigen::Success)
      throw std::runtime_error("antisymmetric field: factorisation failed");
    // inverse subspace iteration, then Rayleigh-Ritz in the block (X is M-orthonormal, so the
    // projected problem is a standard one)
    Eigen::MatrixXd X = m_start;
    for (std::size_t it = 0; it < m_settings.iterations; ++it) {
      const Eigen::MatrixXd MX = m_mass.asDiagonal() * X;
      X = ldlt.solve(MX);
      orthonormalise(X);
    }
    const Eigen::MatrixXd H = X.transpose() * (K * X);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (H + H.transpose()));
    const Eigen::VectorXd g = X * es.eigenvectors().col(0);
    Antisymmetric_field out;
    out.values.assign(g.data(), g.data() + g.size());
    for (std::size_t v = 0; v < m_n; ++v) {
      const double r = out.values[v] + out.values[map[v]];
      out.antisymmetry += m_mass[Eigen::Index(v)] * r * r;
    }
    return out;
  }

private:
  // modified Gram-Schmidt in the M inner product
  void orthonormalise(Eigen::MatrixXd& Y) const
  {
    for (Eigen::Index b = 0; b < Y.cols(); ++b) {
      for (Eigen::Index c = 0; c < b; ++c)
        Y.col(b) -= (Y.col(c).cwiseProduct(m_mass)).dot(Y.col(b)) * Y.col(c);
      const double nrm = std::sqrt((Y.col(b).cwiseProduct(m_mass)).dot(Y.col(b)));
      if (nrm > 0)
        Y.col(b) /= nrm;
    }
  }

  Antisymmetric_field_settings m_settings;
  std::size_t m_n;
  Matrix m_stiffness;
  Eigen::VectorXd m_mass;
  Eigen::MatrixXd m_start;
};

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_ANTISYMMETRIC_FIELD_H
