// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_RUN_BOTH_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_RUN_BOTH_H

// Two independent jobs at once (the two surfaces of a pair): each job's own parallel loops fill
// the cores its sequential steps (sparse factorisations, file parsing) leave idle. When both
// throw, the first job's exception is the one reported, whichever failed first, so that the
// error does not depend on timing.

#include <tbb/parallel_invoke.h>

#include <exception>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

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

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_RUN_BOTH_H
