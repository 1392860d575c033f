// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_RUN_BOTH_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_RUN_BOTH_H

/// \file run_both.h
/// Two independent jobs at once (`run_both()`), as the pipeline runs the two surfaces of a pair.

#include <tbb/parallel_invoke.h>

#include <exception>

namespace CGAL {
namespace Symmetry_axis_correspondence {
/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief runs two independent jobs at once (the two surfaces of a pair: each job's own parallel
/// loops fill the cores its sequential steps, sparse factorisations or file parsing, leave idle).
///
/// When both throw, the first job's exception is the one rethrown, whichever failed first, so
/// that the error reported does not depend on timing.
/// \tparam First a callable taking no argument
/// \tparam Second a callable taking no argument
/// \param first the first job
/// \param second the second job
template <class First, class Second>
void run_both(First&& first, Second&& second)
{
  std::exception_ptr error_first, error_second;
  tbb::parallel_invoke(
    [&] {
      try {
        first();
      } catch (...) {
        error_first = std::current_exception();
      }
    },
    [&] {
      try {
        second();
      } catch (...) {
        error_second = std::current_exception();
      }
    });
  if (error_first)
    std::rethrow_exception(error_first);
  if (error_second)
    std::rethrow_exception(error_second);
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_RUN_BOTH_H
