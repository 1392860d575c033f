// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MOBIUS_TRANSFORMATION_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MOBIUS_TRANSFORMATION_H

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
///
/// \brief A Möbius transformation `z -> (a z + b) / (c z + d)` of the extended complex plane,
/// stored as the 2x2 complex matrix `[[a, b], [c, d]]` normalised to determinant 1.
///
/// The matrix product is composition, so `compose()` and `inverse()` are exact up to rounding.
class Mobius_transformation
{
public:
  /// a complex number
  using Complex = std::complex<double>;

  /// the identity
  Mobius_transformation() : m_a(1.0), m_b(0.0), m_c(0.0), m_d(1.0) {}

  /// the transformation of matrix `[[a, b], [c, d]]`
  /// \throws std::invalid_argument when `a d - b c` is zero (not invertible)
  /// \param a the coefficient of `z` in the numerator
  /// \param b the constant of the numerator
  /// \param c the coefficient of `z` in the denominator
  /// \param d the constant of the denominator
  Mobius_transformation(Complex a, Complex b, Complex c, Complex d) : m_a(a), m_b(b), m_c(c), m_d(d)
  {
    normalise();
  }

  /// \brief the unique transformation sending `z[k]` to `w[k]` for `k = 0, 1, 2` (exact).
  /// \throws std::invalid_argument when two of the `z` or two of the `w` coincide
  /// \param z three distinct points
  /// \param w their three distinct images
  /// \returns the transformation
  static Mobius_transformation from_three_pairs(const std::array<Complex, 3>& z,
                                                const std::array<Complex, 3>& w)
  {
    return to_standard(w).inverse().compose(to_standard(z));
  }

  /// \brief the transformation that best sends `z[k]` to `w[k]` in the least-squares sense of
  /// the linearised residual `|a z + b - w (c z + d)|`, over unit-norm `(a, b, c, d)`.
  /// With three pairs it is the exact transformation.
  /// \pre `z.size() == w.size() >= 3`
  /// \param z the points
  /// \param w their images
  /// \returns the transformation, normalised to determinant 1
  static Mobius_transformation least_squares(const std::vector<Complex>& z, const std::vector<Complex>& w)
  {
    if (z.size() != w.size() || z.size() < 3)
      throw std::invalid_argument("Mobius_transformation: least squares needs at least 3 pairs");
    if (z.size() == 3)
      return from_three_pairs({{z[0], z[1], z[2]}}, {{w[0], w[1], w[2]}});
    Eigen::MatrixXcd A(static_cast<Eigen::Index>(z.size()), 4);
    for (std::size_t k = 0; k < z.size(); ++k) {
      const Eigen::Index r = static_cast<Eigen::Index>(k);
      A(r, 0) = z[k];
      A(r, 1) = 1.0;
      A(r, 2) = -w[k] * z[k];
      A(r, 3) = -w[k];
    }
    // the right singular vector of the smallest singular value minimises |A x| over |x| = 1
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(A, Eigen::ComputeFullV);
    const Eigen::Vector4cd x = svd.matrixV().col(3);
    return Mobius_transformation(x(0), x(1), x(2), x(3));
  }

  /// the image of `z` (infinity when `c z + d` vanishes)
  /// \param z a point of the plane
  /// \returns its image
  Complex operator()(const Complex& z) const
  {
    const Complex den = m_c * z + m_d;
    if (den == Complex(0.0))
      return Complex(std::numeric_limits<double>::infinity(), 0.0);
    return (m_a * z + m_b) / den;
  }

  /// the complex derivative at `z`: `1 / (c z + d)^2` for determinant 1; its squared modulus is
  /// the local area scaling of the transformation
  /// \param z a point of the plane
  /// \returns the derivative at `z`
  Complex derivative(const Complex& z) const
  {
    const Complex den = m_c * z + m_d;
    return 1.0 / (den * den);
  }

  /// `*this` after `first`: `z -> (*this)(first(z))`
  /// \param first the transformation applied first
  /// \returns the composition
  Mobius_transformation compose(const Mobius_transformation& first) const
  {
    return Mobius_transformation(m_a * first.m_a + m_b * first.m_c, m_a * first.m_b + m_b * first.m_d,
                                 m_c * first.m_a + m_d * first.m_c, m_c * first.m_b + m_d * first.m_d);
  }

  /// the inverse transformation
  /// \returns the inverse transformation
  Mobius_transformation inverse() const { return Mobius_transformation(m_d, -m_b, -m_c, m_a); }

  /// the coefficients `a, b, c, d` (determinant 1)
  /// \returns the coefficients `a, b, c, d` (determinant 1)
  std::array<Complex, 4> coefficients() const { return {{m_a, m_b, m_c, m_d}}; }

private:
  // the transformation sending z0, z1, z2 to 0, 1, infinity
  static Mobius_transformation to_standard(const std::array<Complex, 3>& z)
  {
    if (z[0] == z[1] || z[1] == z[2] || z[0] == z[2])
      throw std::invalid_argument("Mobius_transformation: the three points must be distinct");
    return Mobius_transformation(z[1] - z[2], -z[0] * (z[1] - z[2]), z[1] - z[0], -z[2] * (z[1] - z[0]));
  }

  void normalise()
  {
    const Complex det = m_a * m_d - m_b * m_c;
    if (!(std::abs(det) > 0.0) || !std::isfinite(std::abs(det)))
      throw std::invalid_argument("Mobius_transformation: the matrix is not invertible");
    const Complex s = std::sqrt(det);
    m_a /= s;
    m_b /= s;
    m_c /= s;
    m_d /= s;
  }

  Complex m_a, m_b, m_c, m_d;
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_MOBIUS_TRANSFORMATION_H
