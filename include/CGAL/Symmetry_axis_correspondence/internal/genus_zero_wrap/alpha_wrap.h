// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_ALPHA_WRAP_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_ALPHA_WRAP_H

// Part of wrap_genus_zero(): the alpha-wrap candidate (`alpha_wrap_genus_zero()`), CGAL's
// `alpha_wrap_3()` at the finest alpha of genus zero.

#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/samples.h>
#include <CGAL/Symmetry_axis_correspondence/internal/genus_zero_wrap/self_intersections.h>

#include <CGAL/alpha_wrap_3.h>
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
#include <CGAL/Real_timer.h>
#include <iostream>
#endif

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// CGAL's alpha wrap of `in` at alpha = diagonal / d (offset alpha / 30) for d = 5, 10, 20, 40:
// the finest of genus zero before the first that is not, in `out`, its alpha in `alpha`; false
// when none is of genus zero.
template <class K, class Mesh>
bool alpha_wrap_genus_zero(const Wrap_input<K>& in, Mesh& out, double& alpha)
{
  // coarse to fine: finer wraps cost more and open more handles; keep the finest of genus
  // zero before the first that is not
  bool found = false;
  for (double d : {5.0, 10.0, 20.0, 40.0}) {
    Mesh w;
    const double a = in.diagonal / d;
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    CGAL::Real_timer at;
    at.start();
#endif
    CGAL::alpha_wrap_3(in.points, in.faces, a, a / 30.0, w);
#ifdef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_VERBOSE
    std::cerr << "alpha wrap 1/" << d << ": " << num_vertices(w) << " vertices, genus zero "
              << valid_genus_zero(w) << ", " << at.time() << " s\n";
#endif
    if (valid_genus_zero(w)) {
      out = std::move(w);
      alpha = a;
      found = true;
    } else if (d > 5.0)
      break;
  }
  return found;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_GENUS_ZERO_WRAP_ALPHA_WRAP_H
