// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_BLEND_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_BLEND_H

// The dense confidence-weighted blend of conformal maps at every source vertex, around the
// weighted mode of their images.

#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/covering_set.h>
#include <CGAL/Symmetry_axis_correspondence/internal/vertex_neighbours.h>

#include <CGAL/Real_timer.h>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <queue>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The dense blend of `maps` at every source vertex: the confidence of each map at each vertex
// smoothed by `smoothing_iterations` rounds of neighbour averaging, weights normalised, weights
// below `minimum_weight` of the largest dropped, and the image points within `mode_radius` of
// the weighted mode averaged (on the target, not yet projected onto it). Also returns the
// blended confidence per vertex. A vertex where no map has 1% of the largest confidence found
// on the source takes, after its more confident neighbours, the mode of the image nearest to
// theirs. `masks`, when given, multiplies the confidence of map m at vertex v by masks[m][v]
// before smoothing (an empty mask leaves that map as it is).
template <class Map>
void blend_maps_at_vertices(const std::vector<Map>& maps, std::size_t smoothing_iterations,
                            double minimum_weight, double mode_radius, std::vector<Point3>& blended,
                            std::vector<double>& blended_confidence,
                            const std::vector<std::vector<float>>* masks = nullptr)
{
  const auto& source = maps.front().source().mesh();
  const auto& target = maps.front().target().mesh();
  const std::size_t nv = maps.front().source().number_of_vertices();
  const std::size_t nm = maps.size();
  std::vector<std::vector<Point3>> images(nm, std::vector<Point3>(nv));
  std::vector<std::vector<double>> conf(nm, std::vector<double>(nv));
  tbb::parallel_for(std::size_t(0), nm * nv, [&](std::size_t k) {
    const std::size_t m = k / nv, v = k % nv;
    const auto loc = maps[m].image_and_confidence(v, conf[m][v]);
    if (masks && !(*masks)[m].empty())
      conf[m][v] *= (*masks)[m][v];
    images[m][v] = point_of(loc, target);
  });
  const std::vector<std::vector<std::size_t>> adj = vertex_neighbours(source);
  tbb::parallel_for(std::size_t(0), nm, [&](std::size_t m) {
    std::vector<double> next(nv);
    for (std::size_t it = 0; it < smoothing_iterations; ++it) {
      for (std::size_t v = 0; v < nv; ++v) {
        double s = conf[m][v];
        for (std::size_t u : adj[v])
          s += conf[m][u];
        next[v] = s / static_cast<double>(adj[v].size() + 1);
      }
      conf[m].swap(next);
    }
  });
  blended.assign(nv, Point3{{0.0, 0.0, 0.0}});
  blended_confidence.assign(nv, 0.0);
  const double r2 = mode_radius * mode_radius;
  std::vector<double> top(nv, 0.0);
  for (std::size_t m = 0; m < nm; ++m)
    for (std::size_t v = 0; v < nv; ++v)
      top[v] = (std::max)(top[v], conf[m][v]);
  // averages the images within mode_radius of map `anchor`'s, by confidence
  auto blend_around = [&](std::size_t v, std::size_t anchor) {
    double wsum = 0.0, csum = 0.0;
    Point3 p{{0.0, 0.0, 0.0}};
    for (std::size_t m = 0; m < nm; ++m) {
      const double w = conf[m][v];
      if (!(w > 0.0) || w < minimum_weight * top[v] || squared_distance3(images[m][v], images[anchor][v]) > r2)
        continue;
      for (int d = 0; d < 3; ++d)
        p[d] += w * images[m][v][d];
      wsum += w;
      csum += w * w;
    }
    if (wsum > 0.0) {
      for (int d = 0; d < 3; ++d)
        p[d] /= wsum;
      blended_confidence[v] = csum / wsum;
    } else {
      p = images[anchor][v]; // no map is confident here
    }
    blended[v] = p;
  };
  // Where some map is confident, the image is the weighted mode of the images. Where none is
  // (a thin protrusion that every conformal map shrinks to almost nothing: a tail's tuft), the
  // modes are noise; such a vertex takes, after its more confident neighbours, the image
  // nearest to theirs, so that the protrusion stays attached to where its base went.
  double global_top = 0.0;
  for (std::size_t v = 0; v < nv; ++v)
    global_top = (std::max)(global_top, top[v]);
  const double confident = 0.01 * global_top; // 0.003 to 0.1 give the same maps on the benchmark
  std::vector<char> done(nv, 0);
  tbb::parallel_for(std::size_t(0), nv, [&](std::size_t v) {
    if (!(top[v] >= confident))
      return;
    // the weighted mode: the image with the most weight within mode_radius; maps that send the
    // point elsewhere (another limb) must not be averaged in
    std::size_t anchor = 0;
    double anchor_weight = -1.0;
    for (std::size_t m = 0; m < nm; ++m) {
      if (!(conf[m][v] > 0.0) || conf[m][v] < minimum_weight * top[v])
        continue;
      double w = 0.0;
      for (std::size_t l = 0; l < nm; ++l)
        if (conf[l][v] >= minimum_weight * top[v] && squared_distance3(images[m][v], images[l][v]) <= r2)
          w += conf[l][v];
      if (w > anchor_weight) {
        anchor_weight = w;
        anchor = m;
      }
    }
    blend_around(v, anchor);
    done[v] = 1;
  });
  // the others, most confident first among those next to a blended vertex (ties by index)
  std::priority_queue<std::pair<double, std::size_t>> queue; // (top, -index)
  auto push_neighbours = [&](std::size_t v) {
    for (std::size_t u : adj[v])
      if (!done[u])
        queue.emplace(top[u], nv - 1 - u);
  };
  for (std::size_t v = 0; v < nv; ++v)
    if (done[v])
      push_neighbours(v);
  while (!queue.empty()) {
    const std::size_t v = nv - 1 - queue.top().second;
    queue.pop();
    if (done[v])
      continue;
    Point3 ref{{0.0, 0.0, 0.0}};
    std::size_t n = 0;
    for (std::size_t u : adj[v])
      if (done[u]) {
        for (int d = 0; d < 3; ++d)
          ref[d] += blended[u][d];
        ++n;
      }
    for (int d = 0; d < 3; ++d)
      ref[d] /= static_cast<double>(n);
    std::size_t anchor = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < nm; ++m) {
      const double d = squared_distance3(images[m][v], ref);
      if (d < best) {
        best = d;
        anchor = m;
      }
    }
    blend_around(v, anchor);
    done[v] = 1;
    push_neighbours(v);
  }
  // a component of the source with no confident vertex (none on a connected work mesh): a blend
  // around the first map's image rather than no image at all
  for (std::size_t v = 0; v < nv; ++v)
    if (!done[v])
      blend_around(v, 0);
}

// The blend of conformal maps between the work meshes at the source's work vertices (`masks`:
// see `blend_maps_at_vertices()`), not yet refined: sets `out.mean_confidence` (the refinement
// does not change it, so two blends can be compared before either is refined).
template <class TriangleMesh>
std::vector<Point3> blend_on_work_meshes(const std::vector<Conformal_map<TriangleMesh>>& maps,
                                         const Conformal_surface<TriangleMesh>& sa,
                                         const Conformal_surface<TriangleMesh>& sb, const Dense_map_settings& settings,
                                         Blended_map<TriangleMesh>& out,
                                         const std::vector<std::vector<float>>* masks = nullptr)
{
  const std::size_t smoothing = settings.confidence_smoothing_iterations;
  CGAL::Real_timer timer;
  timer.start();
  std::vector<Point3> blended;
  std::vector<double> confidence;
  const double mode_radius = 2.0 * settings.consistency_radius * std::sqrt(sb.area());
  blend_maps_at_vertices(maps, smoothing, 0.05, mode_radius, blended, confidence, masks);
  const std::vector<double>& vertex_area = sa.solver().vertex_areas();
  double csum = 0.0, asum = 0.0;
  for (std::size_t v = 0; v < confidence.size(); ++v) {
    csum += vertex_area[v] * confidence[v];
    asum += vertex_area[v];
  }
  out.mean_confidence = asum > 0.0 ? csum / asum : 0.0;
  out.timings.emplace_back("blend", timer.time());
  return blended;
}

// The mean Euclidean distance between the images x[i] and y[i] of the same vertices under two maps
// (sequential: the same sum for any thread count).
inline double mean_image_distance(const std::vector<Point3>& x, const std::vector<Point3>& y)
{
  if (x.empty() || x.size() != y.size())
    return std::numeric_limits<double>::infinity();
  double sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sum += std::sqrt(squared_distance3(x[i], y[i]));
  return sum / double(x.size());
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_BLEND_H
