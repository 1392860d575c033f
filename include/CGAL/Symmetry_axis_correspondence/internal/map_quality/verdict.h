// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_VERDICT_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_VERDICT_H

// The verdict of a map from its measures: each measure beyond its doubtful or failed bound of
// the settings calls for that level, with a reason in words; the verdict is the worst level.
// The bounds were chosen on the Quality benchmark (benchmark/.../Quality/calibrate_quality.py).

#include <cmath>
#include <cstdio>
#include <string>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

inline std::string quality_format(const char* format, double x)
{
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), format, x);
  return buffer;
}

// A measure `x` against its bounds: `larger_is_worse` says which side is bad.
template <class Quality>
void judge_measure(Quality& q, double x, double doubtful, double failed, bool larger_is_worse,
                   const std::string& reason)
{
  using Verdict = decltype(q.verdict);
  const bool beyond_failed = larger_is_worse ? x > failed : x < failed;
  const bool beyond_doubtful = larger_is_worse ? x > doubtful : x < doubtful;
  if (beyond_failed)
    q.report(Verdict::failed, reason);
  else if (beyond_doubtful)
    q.report(Verdict::doubtful, reason);
}

// `Settings` is `Map_quality_settings`, `Quality` `Map_quality` (templates: this header comes
// before their definitions).
template <class Settings, class Quality>
void judge_map_quality(const Settings& s, Quality& q)
{
  judge_measure(q, q.coverage, s.doubtful_coverage, s.failed_coverage, false,
                quality_format("%.0f%% of the target is not reached", 100.0 * (1.0 - q.coverage)));
  judge_measure(q, q.flipped_fraction, s.doubtful_flipped_fraction, s.failed_flipped_fraction, true,
                quality_format("%.0f%% of the source is turned over (mirrored) by the map", 100.0 * q.flipped_fraction));
  judge_measure(q, q.distortion, s.doubtful_distortion, s.failed_distortion, true,
                quality_format("geodesic distances change by %.3f sqrt(area) on average", q.distortion));
  if (q.reverse_distance)
    judge_measure(q, *q.reverse_distance, s.doubtful_reverse_distance, s.failed_reverse_distance, true,
                  quality_format("the reverse map sends points back %.3f sqrt(area) away from where they started",
                                 *q.reverse_distance));
  if (q.landmark_distance)
    judge_measure(q, *q.landmark_distance, s.doubtful_landmark_distance, s.failed_landmark_distance, true,
                  quality_format("the map sends the landmarks %.3f sqrt(area) away from their partners",
                                 *q.landmark_distance));
  judge_measure(q, q.score, s.good_score, s.failed_score, false,
                quality_format("the combined quality score is %.2f", q.score));
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_QUALITY_VERDICT_H
