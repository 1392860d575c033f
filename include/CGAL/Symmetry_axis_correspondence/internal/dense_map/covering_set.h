// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_COVERING_SET_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_COVERING_SET_H

// Candidate conformal maps evaluated at the source's samples, and the choice of the set of maps
// to blend (Kim, Lipman and Funkhouser 2011): seeds from the consistency matrix, covering sets
// grown from them, the set of best coverage less isometric distortion. Shared by every method
// (Blended Intrinsic Maps, intrinsic symmetry, the extrapolation of axis correspondences).

#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/internal/nearest_vertex.h>

#include <CGAL/Polygon_mesh_processing/locate.h>

#include <Eigen/Dense>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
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

// Evaluates the candidate maps on the source samples, in parallel.
template <class TriangleMesh>
std::vector<Evaluated_map> evaluate_maps(const std::vector<Conformal_map<TriangleMesh>>& maps,
                                         const Conformal_surface<TriangleMesh>& sa)
{
  const Geodesic_samples& samples = sa.features().samples;
  std::vector<Evaluated_map> out(maps.size());
  tbb::parallel_for(std::size_t(0), maps.size(), [&](std::size_t m) {
    out[m] = evaluate_map(maps[m], samples.samples, samples.voronoi_areas);
  });
  return out;
}

// indices of `values` by decreasing value, ties by index
inline std::vector<std::size_t> decreasing_order(const std::vector<double>& values)
{
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return values[x] > values[y]; });
  return order;
}

// The set of maps to blend, chosen among `evaluated` (maps from `sa`'s surface to `sb`'s): seeds
// are the first member of the consistent set of each of the top three eigenvectors of the
// consistency matrix of the 200 most confident maps, and the ten most confident maps; each seed
// grows into a covering set (`grow_covering_set()`), and the set of best coverage less
// isometric distortion wins. The sets are told apart by their coverage less the isometric
// distortion of their blend on the samples (each sample taken by its most confident member): a
// set with a limb on the wrong limb stretches geodesic distances, which area distortion alone
// does not see, while distortion alone cannot tell a person from its front-back turned copy.
template <class TriangleMesh>
std::vector<std::size_t> best_covering_set(const std::vector<Evaluated_map>& evaluated,
                                           const Conformal_surface<TriangleMesh>& sa,
                                           const Conformal_surface<TriangleMesh>& sb, const Dense_map_settings& settings,
                                           double* distortion_out)
{
  const std::size_t max_blended = settings.maximum_number_of_blended_maps;
  const double radius = settings.consistency_radius;
  std::vector<double> mean(evaluated.size());
  for (std::size_t m = 0; m < evaluated.size(); ++m)
    mean[m] = evaluated[m].mean_confidence;
  std::vector<std::size_t> order = decreasing_order(mean);
  order.resize((std::min)(order.size(), std::size_t(200)));
  std::vector<Evaluated_map> top;
  for (std::size_t m : order)
    top.push_back(evaluated[m]);
  const std::vector<double>& sample_weights = sa.features().samples.voronoi_areas;
  const double agreement_radius = settings.agreement_radius * std::sqrt(sb.area());
  const double max_disagreement = settings.maximum_disagreement;
  std::vector<std::size_t> seeds;
  for (std::size_t first : consistency_seeds(top, sample_weights, radius * std::sqrt(sb.area()), 3))
    seeds.push_back(order[first]);
  for (std::size_t k = 0; k < order.size() && k < 10; ++k)
    seeds.push_back(order[k]);
  std::vector<char> tried(evaluated.size(), 0);
  std::vector<std::size_t> best_set;
  double best_distortion = std::numeric_limits<double>::infinity();
  double best_score = -std::numeric_limits<double>::infinity();
  const std::size_t ns = sample_weights.size();
  for (std::size_t seed : seeds) {
    if (tried[seed])
      continue;
    tried[seed] = 1;
    double coverage = 0.0;
    std::vector<std::size_t> set = grow_covering_set(evaluated, sample_weights, sb.features().samples, seed,
                                                     agreement_radius, max_disagreement, 0.005, max_blended, &coverage);
    std::vector<std::size_t> image_vertices(ns);
    for (std::size_t k = 0; k < ns; ++k) {
      std::size_t owner = set.front();
      for (std::size_t m : set)
        if (evaluated[m].confidence[k] > evaluated[owner].confidence[k])
          owner = m;
      image_vertices[k] = evaluated[owner].image_vertices[k];
    }
    const double distortion =
      isometric_distortion(image_vertices, sa.features().samples, sb.features().samples, sample_weights);
    const double score = coverage - distortion;
    if (score > best_score) {
      best_score = score;
      best_distortion = distortion;
      best_set = set;
    }
  }
  if (distortion_out)
    *distortion_out = best_distortion;
  return best_set;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_DENSE_MAP_COVERING_SET_H
