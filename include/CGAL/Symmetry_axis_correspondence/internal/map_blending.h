// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_BLENDING_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_BLENDING_H

// The machinery of Blended Intrinsic Maps shared by the BIM mode, intrinsic symmetry and
// extrapolation: candidate maps evaluated on samples, the consistency matrix and its consistent
// sets, and the dense confidence-weighted blend.

#include <CGAL/Symmetry_axis_correspondence/Conformal_map.h>
#include <CGAL/Symmetry_axis_correspondence/internal/nearest_vertex.h>

#include <CGAL/Polygon_mesh_processing/locate.h>

#include <Eigen/Dense>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <queue>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

using Point3 = std::array<double, 3>;

inline double squared_distance3(const Point3& a, const Point3& b)
{
  const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return x * x + y * y + z * z;
}

template <class TriangleMesh, class Location>
Point3 point_of(const Location& loc, const TriangleMesh& tm)
{
  const auto p = CGAL::Polygon_mesh_processing::construct_point(loc, tm);
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

// One candidate map evaluated at the source samples: image points on the target and the
// pointwise confidence.
struct Evaluated_map
{
  std::vector<Point3> images;
  std::vector<std::size_t> image_vertices; // the corner of largest weight of each image
  std::vector<double> confidence;
  double mean_confidence = 0.0; // weighted by the samples' areas
};

template <class Map>
Evaluated_map evaluate_map(const Map& map, const std::vector<std::size_t>& samples,
                           const std::vector<double>& sample_weights)
{
  Evaluated_map out;
  out.images.resize(samples.size());
  out.image_vertices.resize(samples.size());
  out.confidence.resize(samples.size());
  double sum = 0.0, wsum = 0.0;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const auto loc = map.image_and_confidence(samples[s], out.confidence[s]);
    out.images[s] = point_of(loc, map.target().mesh());
    out.image_vertices[s] = get(map.target().vertex_index_map(), nearest_corner(loc, map.target().mesh()));
    sum += sample_weights[s] * out.confidence[s];
    wsum += sample_weights[s];
  }
  out.mean_confidence = wsum > 0.0 ? sum / wsum : 0.0;
  return out;
}

// Seeds of consistent sets (KLF11): the similarity of two maps is the weighted mean over the
// samples of c_i c_j exp(-|m_i - m_j|^2 / 2 sigma^2); the map of largest entry in each of the
// top `number_of_eigenvectors` eigenvectors of that matrix is one seed (a dominant cluster of
// maps that agree). Returns indices into `maps`, one per eigenvector with a positive entry.
inline std::vector<std::size_t> consistency_seeds(const std::vector<Evaluated_map>& maps,
                                                  const std::vector<double>& sample_weights, double sigma,
                                                  std::size_t number_of_eigenvectors)
{
  std::vector<std::size_t> seeds;
  const std::size_t n = maps.size();
  if (n == 0)
    return seeds;
  const std::size_t ns = sample_weights.size();
  Eigen::MatrixXd S(n, n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    for (std::size_t j = i; j < n; ++j) {
      double s = 0.0;
      for (std::size_t k = 0; k < ns; ++k) {
        const double d2 = squared_distance3(maps[i].images[k], maps[j].images[k]);
        s += sample_weights[k] * maps[i].confidence[k] * maps[j].confidence[k] *
             std::exp(-d2 / (2.0 * sigma * sigma));
      }
      S(i, j) = s;
    }
  });
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j)
      S(i, j) = S(j, i);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  for (std::size_t e = 0; e < (std::min)(number_of_eigenvectors, n); ++e) {
    Eigen::VectorXd x = eig.eigenvectors().col(static_cast<Eigen::Index>(n - 1 - e));
    if (x.sum() < 0.0)
      x = -x;
    std::size_t top = 0; // the first index of the largest entry
    for (std::size_t i = 1; i < n; ++i)
      if (x[i] > x[top])
        top = i;
    if (x[top] > 0.0)
      seeds.push_back(top);
  }
  return seeds;
}

// Grows a set of maps from `seed` greedily by coverage (KLF11 blend where each map is trusted
// only where it is confident): each step adds the map that most raises the area-weighted sum
// over the samples of the best member confidence, among the maps that agree with the set (the
// image within geodesic `radius` of the most confident member's image) on at least
// 1 - `maximum_disagreement` of the confidence they share with it. Stops when no map adds
// more than `minimum_gain` (a fraction of the area) or the set is full.
template <class Samples>
std::vector<std::size_t> grow_covering_set(const std::vector<Evaluated_map>& maps,
                                           const std::vector<double>& sample_weights,
                                           const Samples& target_samples, std::size_t seed, double radius,
                                           double maximum_disagreement, double minimum_gain,
                                           std::size_t maximum_set_size, double* coverage = nullptr)
{
  // geodesic distance between two target vertices, from the field of the sample nearest to
  // the first (within the sampling radius): Euclidean distance cannot tell a left foot from
  // a right one
  auto far_apart = [&](std::size_t x, std::size_t y) {
    return target_samples.distances[target_samples.nearest_sample[x]][y] > radius;
  };
  const std::size_t ns = sample_weights.size();
  const double wsum = std::accumulate(sample_weights.begin(), sample_weights.end(), 0.0);
  std::vector<std::size_t> set{seed};
  std::vector<double> cover = maps[seed].confidence;
  std::vector<std::size_t> owner(ns, seed);
  std::vector<char> used(maps.size(), 0);
  used[seed] = 1;
  while (set.size() < maximum_set_size) {
    std::vector<double> gain(maps.size(), 0.0);
    tbb::parallel_for(std::size_t(0), maps.size(), [&](std::size_t j) {
      if (used[j])
        return;
      double g = 0.0, shared = 0.0, disagree = 0.0;
      for (std::size_t k = 0; k < ns; ++k) {
        const double cj = maps[j].confidence[k];
        const double both = sample_weights[k] * (std::min)(cj, cover[k]);
        shared += both;
        if (far_apart(maps[j].image_vertices[k], maps[owner[k]].image_vertices[k]))
          disagree += both;
        if (cj > cover[k])
          g += sample_weights[k] * (cj - cover[k]);
      }
      gain[j] = (shared > 0.0 && disagree <= maximum_disagreement * shared) ? g : 0.0;
    });
    std::size_t best = maps.size();
    for (std::size_t j = 0; j < maps.size(); ++j)
      if (gain[j] > 0.0 && (best == maps.size() || gain[j] > gain[best]))
        best = j;
    if (best == maps.size() || gain[best] < minimum_gain * wsum)
      break;
    set.push_back(best);
    used[best] = 1;
    for (std::size_t k = 0; k < ns; ++k)
      if (maps[best].confidence[k] > cover[k]) {
        cover[k] = maps[best].confidence[k];
        owner[k] = best;
      }
  }
  if (coverage != nullptr) {
    double c = 0.0;
    for (std::size_t k = 0; k < ns; ++k)
      c += sample_weights[k] * cover[k];
    *coverage = c / wsum;
  }
  return set;
}

// The isometric distortion of a map known at the source samples by the target vertices of their
// images: the weighted mean over pairs of samples of |d1(s, t) - d2(m(s), m(t))|, both
// distances over the square root of their surface's area. d2 between two target vertices is
// read from the target's farthest-point distance fields (the field of the sample nearest to
// either end, averaged both ways): within the target's sampling radius.
template <class Samples>
double isometric_distortion(const std::vector<std::size_t>& image_vertices, const Samples& source_samples,
                            const Samples& target_samples, const std::vector<double>& sample_weights)
{
  const std::size_t ns = image_vertices.size();
  const double r1 = 1.0 / std::sqrt(source_samples.total_area), r2 = 1.0 / std::sqrt(target_samples.total_area);
  double sum = 0.0, wsum = 0.0;
  for (std::size_t j = 0; j < ns; ++j) {
    const std::size_t x = image_vertices[j];
    const std::vector<double>& dx = target_samples.distances[target_samples.nearest_sample[x]];
    for (std::size_t k = j + 1; k < ns; ++k) {
      const std::size_t y = image_vertices[k];
      const double d2 = 0.5 * (dx[y] + target_samples.distances[target_samples.nearest_sample[y]][x]);
      const double d1 = source_samples.distances[j][source_samples.samples[k]];
      const double w = sample_weights[j] * sample_weights[k];
      sum += w * std::abs(d1 * r1 - d2 * r2);
      wsum += w;
    }
  }
  return wsum > 0.0 ? sum / wsum : 0.0;
}

// Per-vertex neighbours of a mesh, by vertex index.
template <class TriangleMesh>
std::vector<std::vector<std::size_t>> vertex_neighbours(const TriangleMesh& tm)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<std::vector<std::size_t>> adj(static_cast<std::size_t>(std::distance(vertices(tm).begin(), vertices(tm).end())));
  for (auto h : halfedges(tm))
    adj[get(vim, source(h, tm))].push_back(get(vim, target(h, tm)));
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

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

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_MAP_BLENDING_H
