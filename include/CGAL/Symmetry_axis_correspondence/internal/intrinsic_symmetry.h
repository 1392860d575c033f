// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_INTRINSIC_SYMMETRY_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_INTRINSIC_SYMMETRY_H

// Intrinsic reflective symmetries of a closed genus-zero work mesh (Liu, Kim, Funkhouser,
// Kim 2012, section 4.1): orientation-reversing conformal self-maps from
// self-triplets of feature points (a -> a, b -> c, c -> b), their consistency matrix, one
// blended candidate map per top eigenvector (weights: the eigenvector entries times the maps'
// area-distortion confidences, at the farthest-point samples), made dense and refined by
// keeping geodesic distances to landmarks, and for each candidate the axis curve on
// f(p) = d(p, r(p)) and QAxis = Length / sqrt(area) * (avg c - 0.5) / (1 - 0.5).

#include <CGAL/Symmetry_axis_correspondence/Conformal_map.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/blend.h>
#include <CGAL/Symmetry_axis_correspondence/internal/dense_map/covering_set.h>
#include <CGAL/Symmetry_axis_correspondence/internal/antisymmetric_field.h>
#include <CGAL/Symmetry_axis_correspondence/internal/axis_extraction.h>
#include <CGAL/Symmetry_axis_correspondence/internal/nearest_vertex.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polyhedron_3_fwd.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Real_timer.h>

#include <Eigen/Dense>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

// The settings of the intrinsic symmetries: the named parameters' values (`Symmetry_axes_settings`)
// and the method's constants.
struct Intrinsic_symmetry_settings
{
  std::size_t maximum_candidate_maps;       // self-triplet maps evaluated
  std::size_t axis_points_per_pair = 8;     // hypotheses a for each mirror pair (b, c)
  std::size_t number_of_eigenvectors;       // candidate symmetry maps
  std::size_t maximum_blended_maps;         // members of one candidate
  double consistency_radius;                // over sqrt(area): sigma of the consistency matrix
  double axis_tolerance = 0.1;              // |d(a,b) - d(a,c)| / sqrt(area) for a on the axis
  double agd_tolerance = 0.15;              // relative AGD difference of b and c
  double profile_tolerance = 0.05;          // distance-profile difference of b and c / sqrt(area)
  // radius over sqrt(area) that a feature point must dominate in AGD to be a, b or c of a
  // self-triplet: stricter than the 0.1 of the conformal analysis' features (see
  // symmetry_features())
  double feature_radius = 0.13;
  double confidence_threshold = 0.5;        // c_t of Eq. 1
  std::size_t number_of_landmarks = 64;     // landmarks of the isometric refinement
  std::size_t refinement_rounds = 2;        // rounds of the isometric refinement
  // largest |g + g o r|^2 over |g|^2 (area-weighted) of the map's lowest antisymmetric
  // eigenfunction g (internal/antisymmetric_field.h): at most 0.015 on the right maps of the
  // 50 benchmark meshes (90 candidates with 75% of the mirror pairs right), 0.02 to 0.65 on
  // 21 of their 97 wrong candidates
  double maximum_antisymmetry = 0.02;

  explicit Intrinsic_symmetry_settings(const Symmetry_axes_settings& s = Symmetry_axes_settings())
    : maximum_candidate_maps(s.maximum_number_of_symmetry_maps),
      number_of_eigenvectors(s.number_of_symmetry_eigenvectors),
      maximum_blended_maps(s.maximum_number_of_blended_maps), consistency_radius(s.consistency_radius)
  {}
};

// A self-triplet hypothesis: a on the axis, b and c mirror images (work-vertex indices).
struct Self_triplet
{
  std::size_t a, b, c;
  double cost;
};

// The intrinsic candidate maps before axis extraction, for diagnostics and tests.
struct Intrinsic_symmetry_candidate
{
  std::vector<std::size_t> sample_images; // work vertex of the blended image of each sample
  std::vector<std::size_t> work_map;      // work vertex -> work vertex
  std::vector<Point3> blended;            // image point of each work vertex
  double mean_confidence = 0.0;      // area-weighted mean of the blended confidence (samples)
  std::vector<std::size_t> members;  // indices of the blended triplet maps
  double eigenvalue = 0.0;
};

// The sorted geodesic distances from a vertex to the farthest-point samples, over sqrt(area):
// an isometry-invariant profile that mirror images share.
inline std::vector<double> distance_profile(const std::vector<double>& field,
                                            const std::vector<std::size_t>& samples, double scale)
{
  std::vector<double> p(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k)
    p[k] = field[samples[k]] * scale;
  std::sort(p.begin(), p.end());
  return p;
}

inline double profile_difference(const std::vector<double>& x, const std::vector<double>& y)
{
  double s = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k)
    s += std::abs(x[k] - y[k]);
  return x.empty() ? 0.0 : s / double(x.size());
}

// The positions, in cs.feature_points(), of the features that are also AGD maxima over
// `radius` * sqrt(area) (geodesic; the test of compute_agd_feature_points(),
// geodesics_dominates(), with a larger radius, on the features' own distance fields). A smaller bump of AGD pairs with a wrong
// partner or none, and its triplet maps dilute the consistency matrix: over the 50 meshes of
// IntrinsicSymmetryRealData, radius 0.1 gives 0.900 of the mirror pairs right, 0.13 gives 0.912.
template <class TriangleMesh>
std::vector<std::size_t> symmetry_features(const Conformal_surface<TriangleMesh>& cs, double radius)
{
  const std::vector<std::size_t>& features = cs.feature_points();
  const std::vector<std::vector<double>>& fd = cs.feature_distances();
  const double r = radius * std::sqrt(cs.area());
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < features.size(); ++i)
    if (geodesics_dominates(cs.features().agd, fd[i], features[i], r))
      out.push_back(i);
  return out;
}

// Self-triplets of the feature points: pairs (b, c) of features (symmetry_features()) alike
// in AGD and in their distance profile, each with the points a (those features and the first
// farthest-point samples) nearly equidistant from b and c, the best `axis_points_per_pair` per
// pair; by increasing cost.
template <class TriangleMesh>
std::vector<Self_triplet> self_triplets(const Conformal_surface<TriangleMesh>& cs,
                                        const Intrinsic_symmetry_settings& s)
{
  const std::vector<std::size_t>& features = cs.feature_points();
  const std::vector<std::vector<double>>& fd = cs.feature_distances();
  const Geodesic_samples& samples = cs.features().samples;
  const std::vector<double>& agd = cs.features().agd;
  const double scale = 1.0 / std::sqrt(cs.area());
  const std::vector<std::size_t> mirror_candidates = symmetry_features(cs, s.feature_radius);
  std::vector<std::vector<double>> profiles(features.size()); // of the mirror candidates only
  for (std::size_t i : mirror_candidates)
    profiles[i] = distance_profile(fd[i], samples.samples, scale);
  // axis hypotheses: those feature points and the first 64 farthest-point samples
  std::vector<std::size_t> axis_points;
  for (std::size_t i : mirror_candidates)
    axis_points.push_back(features[i]);
  for (std::size_t k = 0; k < samples.samples.size() && k < 64; ++k)
    if (std::find(axis_points.begin(), axis_points.end(), samples.samples[k]) == axis_points.end())
      axis_points.push_back(samples.samples[k]);
  std::vector<Self_triplet> out;
  for (std::size_t ii = 0; ii < mirror_candidates.size(); ++ii)
    for (std::size_t jj = ii + 1; jj < mirror_candidates.size(); ++jj) {
      const std::size_t i = mirror_candidates[ii], j = mirror_candidates[jj];
      const std::size_t b = features[i], c = features[j];
      const double dbc = fd[i][c] * scale;
      if (dbc < 0.05)
        continue; // too close to be told apart
      const double dagd = std::abs(agd[b] - agd[c]) / (0.5 * (agd[b] + agd[c]));
      const double dprof = profile_difference(profiles[i], profiles[j]);
      if (dagd > s.agd_tolerance || dprof > s.profile_tolerance)
        continue;
      std::vector<Self_triplet> pair;
      for (std::size_t a : axis_points) {
        if (a == b || a == c)
          continue;
        const double dab = fd[i][a] * scale, dac = fd[j][a] * scale;
        if ((std::min)(dab, dac) < 0.1)
          continue; // a triplet of nearby points is ill-conditioned
        const double asym = std::abs(dab - dac);
        if (asym > s.axis_tolerance)
          continue;
        pair.push_back({a, b, c, asym / s.axis_tolerance + dagd / s.agd_tolerance + dprof / s.profile_tolerance});
      }
      std::stable_sort(pair.begin(), pair.end(),
                       [](const Self_triplet& x, const Self_triplet& y) { return x.cost < y.cost; });
      if (pair.size() > s.axis_points_per_pair)
        pair.resize(s.axis_points_per_pair);
      out.insert(out.end(), pair.begin(), pair.end());
    }
  std::stable_sort(out.begin(), out.end(), [](const Self_triplet& x, const Self_triplet& y) { return x.cost < y.cost; });
  if (out.size() > s.maximum_candidate_maps)
    out.resize(s.maximum_candidate_maps);
  return out;
}

// The consistency matrix of the evaluated maps (KLF11): the sample-weighted sum of
// c_i c_j exp(-|m_i - m_j|^2 / 2 sigma^2); its eigenvalues and eigenvectors, largest first.
inline void consistency_eigenvectors(const std::vector<Evaluated_map>& maps, const std::vector<double>& w,
                                     double sigma, Eigen::VectorXd& values, Eigen::MatrixXd& vectors)
{
  const std::size_t n = maps.size(), ns = w.size();
  Eigen::MatrixXd S(n, n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    for (std::size_t j = i; j < n; ++j) {
      double x = 0.0;
      for (std::size_t k = 0; k < ns; ++k)
        x += w[k] * maps[i].confidence[k] * maps[j].confidence[k] *
             std::exp(-squared_distance3(maps[i].images[k], maps[j].images[k]) / (2.0 * sigma * sigma));
      S(i, j) = x;
    }
  });
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j)
      S(i, j) = S(j, i);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  values = eig.eigenvalues().reverse();
  vectors = eig.eigenvectors().rowwise().reverse();
}

// The blend at the farthest-point samples of evaluated maps with per-map weights: at each
// sample, weights weight_m * c_m, the ones below 5% of the largest dropped, the images within
// `mode_radius` of the weighted mode averaged. Returns the blended points and sets the blended
// confidence (the weighted mean of the members' confidences) of each sample.
inline std::vector<Point3> blend_at_samples(const std::vector<const Evaluated_map*>& maps,
                                            const std::vector<double>& weight, double mode_radius,
                                            std::vector<double>& confidence)
{
  const std::size_t nm = maps.size(), ns = maps.front()->images.size();
  std::vector<Point3> blended(ns, Point3{{0.0, 0.0, 0.0}});
  confidence.assign(ns, 0.0);
  const double r2 = mode_radius * mode_radius;
  std::vector<double> w(nm);
  for (std::size_t k = 0; k < ns; ++k) {
    double top = 0.0;
    for (std::size_t m = 0; m < nm; ++m) {
      w[m] = weight[m] * maps[m]->confidence[k];
      top = (std::max)(top, w[m]);
    }
    auto used = [&](std::size_t m) { return w[m] > 0.0 && w[m] >= 0.05 * top; };
    std::size_t anchor = 0;
    double anchor_weight = -1.0;
    for (std::size_t m = 0; m < nm; ++m) {
      if (!used(m))
        continue;
      double x = 0.0;
      for (std::size_t l = 0; l < nm; ++l)
        if (used(l) && squared_distance3(maps[m]->images[k], maps[l]->images[k]) <= r2)
          x += w[l];
      if (x > anchor_weight) {
        anchor_weight = x;
        anchor = m;
      }
    }
    double wsum = 0.0, csum = 0.0;
    Point3 p{{0.0, 0.0, 0.0}};
    for (std::size_t m = 0; m < nm; ++m) {
      if (!used(m) || squared_distance3(maps[m]->images[k], maps[anchor]->images[k]) > r2)
        continue;
      for (int d = 0; d < 3; ++d)
        p[d] += w[m] * maps[m]->images[k][d];
      wsum += w[m];
      csum += w[m] * maps[m]->confidence[k];
    }
    if (wsum > 0.0) {
      for (int d = 0; d < 3; ++d)
        p[d] /= wsum;
      confidence[k] = csum / wsum;
    } else {
      p = maps[anchor]->images[k]; // no member is confident here
    }
    blended[k] = p;
  }
  return blended;
}

// Isometric refinement of a self-map r given by vertex indices: with landmarks s_k (the first
// farthest-point samples) and their images t_k = r(s_k), each vertex v moves from r(v), by
// steepest descent over mesh neighbours, to a vertex w minimising
// sum_k (d(s_k, v) - d(t_k, w))^2: the image that best keeps the geodesic distances to the
// landmarks. `rounds` rounds, each with the images of the landmarks of the previous one.
template <class TriangleMesh>
void refine_self_map(const Conformal_surface<TriangleMesh>& cs, const std::vector<std::vector<std::size_t>>& adj,
                     std::size_t number_of_landmarks, std::size_t rounds, std::vector<std::size_t>& map)
{
  const Geodesic_samples& samples = cs.features().samples;
  const std::size_t nk = (std::min)(number_of_landmarks, samples.samples.size());
  const std::size_t nv = map.size();
  if (nk == 0)
    return;
  // A[v][k] = d(s_k, v), vertex-major for the descent
  std::vector<double> A(nv * nk);
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t v = 0; v < nv; ++v)
      A[v * nk + k] = samples.distances[k][v];
  for (std::size_t round = 0; round < rounds; ++round) {
    std::vector<std::size_t> images(nk);
    for (std::size_t k = 0; k < nk; ++k)
      images[k] = map[samples.samples[k]];
    const std::vector<std::vector<double>> fields = cs.solver().distances_from_many_indices(images);
    std::vector<double> B(nv * nk);
    for (std::size_t k = 0; k < nk; ++k)
      for (std::size_t v = 0; v < nv; ++v)
        B[v * nk + k] = fields[k][v];
    std::vector<std::size_t> next(nv);
    tbb::parallel_for(std::size_t(0), nv, [&](std::size_t v) {
      auto cost = [&](std::size_t w) {
        double c = 0.0;
        for (std::size_t k = 0; k < nk; ++k) {
          const double d = A[v * nk + k] - B[w * nk + k];
          c += d * d;
        }
        return c;
      };
      std::size_t w = map[v];
      double cw = cost(w);
      for (std::size_t step = 0; step < 200; ++step) {
        std::size_t best = w;
        double cb = cw;
        for (std::size_t u : adj[w]) {
          const double cu = cost(u);
          if (cu < cb || (cu == cb && u < best)) {
            cb = cu;
            best = u;
          }
        }
        if (best == w || !(cb < cw))
          break;
        w = best;
        cw = cb;
      }
      next[v] = w;
    });
    map.swap(next);
  }
}

// f(v) = d(v, r(v)) estimated from below through the landmarks s_k and their images r(s_k):
// for an isometric reflection d(r(s_k), v) = d(s_k, r(v)), so by the triangle inequality
// |d(s_k, v) - d(r(s_k), v)| <= d(v, r(v)). The largest of these bounds over the landmarks is
// 0 on the axis and grows across it; it depends on the map only through the landmark images,
// so it is smooth where the per-vertex map is noisy.
template <class TriangleMesh>
std::vector<double> landmark_image_distance(const Conformal_surface<TriangleMesh>& cs,
                                            const std::vector<std::size_t>& map, std::size_t number_of_landmarks)
{
  const Geodesic_samples& samples = cs.features().samples;
  const std::size_t nk = (std::min)(number_of_landmarks, samples.samples.size());
  std::vector<std::size_t> images(nk);
  for (std::size_t k = 0; k < nk; ++k)
    images[k] = map[samples.samples[k]];
  const std::vector<std::vector<double>> fields = cs.solver().distances_from_many_indices(images);
  std::vector<double> f(map.size(), 0.0);
  tbb::parallel_for(std::size_t(0), map.size(), [&](std::size_t v) {
    double x = 0.0;
    for (std::size_t k = 0; k < nk; ++k)
      x = (std::max)(x, std::abs(samples.distances[k][v] - fields[k][v]));
    f[v] = x;
  });
  return f;
}

// The candidate intrinsic symmetry maps of the work mesh, by decreasing mean confidence,
// duplicates (maps agreeing on 90% of the samples' area) removed. `timings` receives the steps.
template <class TriangleMesh, class Point>
std::vector<Intrinsic_symmetry_candidate>
intrinsic_symmetry_candidates(const Conformal_surface<TriangleMesh>& cs, const std::vector<Point>& positions,
                              const Intrinsic_symmetry_settings& s,
                              std::vector<std::pair<std::string, double>>& timings,
                              std::size_t* number_of_triplets = nullptr)
{
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  CGAL::Real_timer timer;
  timer.start();
  auto lap = [&](const char* step) {
    timings.emplace_back(step, timer.time());
    timer.reset();
  };
  std::vector<Intrinsic_symmetry_candidate> out;
  const double sqrt_area = std::sqrt(cs.area());
  const std::vector<Self_triplet> triplets = self_triplets(cs, s);
  if (number_of_triplets != nullptr)
    *number_of_triplets = triplets.size();
  std::vector<Conformal_map<TriangleMesh>> maps;
  for (const Self_triplet& t : triplets) {
    std::optional<Conformal_map<TriangleMesh>> m = Conformal_map<TriangleMesh>::from_triplet(
      cs.flattening(), cs.flattening(), {{t.a, t.b, t.c}}, {{t.a, t.c, t.b}}, true);
    if (m)
      maps.push_back(*m);
  }
  lap("self-triplets");
  if (maps.empty())
    return out;
  const Geodesic_samples& samples = cs.features().samples;
  const std::vector<double>& weights = samples.voronoi_areas;
  std::vector<Evaluated_map> evaluated(maps.size());
  tbb::parallel_for(std::size_t(0), maps.size(),
                    [&](std::size_t m) { evaluated[m] = evaluate_map(maps[m], samples.samples, weights); });
  lap("self-map confidence");

  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  consistency_eigenvectors(evaluated, weights, s.consistency_radius * sqrt_area, values, vectors);
  // members of each top eigenvector: the maps of entry at least half the largest
  const std::size_t n = maps.size();
  std::vector<std::vector<std::size_t>> members;
  std::vector<std::vector<double>> member_weights;
  std::vector<double> member_values;
  for (std::size_t e = 0; e < (std::min)(s.number_of_eigenvectors, n); ++e) {
    Eigen::VectorXd x = vectors.col(Eigen::Index(e));
    if (x.sum() < 0.0)
      x = -x;
    const double top = x.maxCoeff();
    if (!(top > 0.0) || !(values[Eigen::Index(e)] > 0.0))
      continue;
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < n; ++i)
      if (x[Eigen::Index(i)] >= 0.5 * top)
        idx.push_back(i);
    std::stable_sort(idx.begin(), idx.end(),
                     [&](std::size_t i, std::size_t j) { return x[Eigen::Index(i)] > x[Eigen::Index(j)]; });
    if (idx.size() > s.maximum_blended_maps)
      idx.resize(s.maximum_blended_maps);
    std::vector<double> w;
    for (std::size_t i : idx)
      w.push_back(x[Eigen::Index(i)]);
    members.push_back(idx);
    member_weights.push_back(w);
    member_values.push_back(values[Eigen::Index(e)]);
  }
  lap("consistency matrix");

  // each candidate: the blend at the samples, each sample sent to the work vertex nearest to its
  // blended image; the other vertices start from the image of their nearest sample and are
  // placed by the isometric refinement
  const std::vector<std::vector<std::size_t>> adj = vertex_neighbours(cs.mesh());
  const internal::Nearest_point_index<K> index(positions);
  const std::size_t ns = samples.samples.size();
  for (std::size_t e = 0; e < members.size(); ++e) {
    std::vector<const Evaluated_map*> em;
    for (std::size_t i : members[e])
      em.push_back(&evaluated[i]);
    std::vector<double> conf;
    const std::vector<Point3> blended =
      blend_at_samples(em, member_weights[e], 2.0 * s.consistency_radius * sqrt_area, conf);
    Intrinsic_symmetry_candidate c;
    c.sample_images.resize(ns);
    for (std::size_t k = 0; k < ns; ++k)
      c.sample_images[k] = index.nearest(Point(blended[k][0], blended[k][1], blended[k][2]));
    double csum = 0.0, asum = 0.0;
    for (std::size_t k = 0; k < ns; ++k) {
      csum += weights[k] * conf[k];
      asum += weights[k];
    }
    c.mean_confidence = asum > 0.0 ? csum / asum : 0.0;
    c.members = members[e];
    c.eigenvalue = member_values[e];
    out.push_back(std::move(c));
  }
  std::stable_sort(out.begin(), out.end(), [](const Intrinsic_symmetry_candidate& x, const Intrinsic_symmetry_candidate& y) {
    return x.mean_confidence > y.mean_confidence;
  });
  // duplicates: a candidate whose images are within the consistency radius (geodesic, through
  // the sample fields) of a better one's on 90% of the samples' area
  std::vector<Intrinsic_symmetry_candidate> kept;
  for (Intrinsic_symmetry_candidate& c : out) {
    bool duplicate = false;
    for (const Intrinsic_symmetry_candidate& k : kept) {
      double same = 0.0, total = 0.0;
      for (std::size_t j = 0; j < samples.samples.size(); ++j) {
        const std::size_t x = c.sample_images[j], y = k.sample_images[j];
        const double d = samples.distances[samples.nearest_sample[x]][y];
        total += weights[j];
        if (d <= 2.0 * s.consistency_radius * sqrt_area)
          same += weights[j];
      }
      if (same >= 0.9 * total)
        duplicate = true;
    }
    // a map of mean confidence below c_t has a negative QAxis: dropped before the refinement
    if (!duplicate && c.mean_confidence >= s.confidence_threshold)
      kept.push_back(std::move(c));
  }
  lap("blend at samples");
  for (Intrinsic_symmetry_candidate& c : kept) {
    c.work_map.resize(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v)
      c.work_map[v] = c.sample_images[samples.nearest_sample[v]];
    refine_self_map(cs, adj, s.number_of_landmarks, s.refinement_rounds, c.work_map);
    c.blended.resize(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) {
      const Point& q = positions[c.work_map[v]];
      c.blended[v] = {{CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}};
    }
  }
  lap("isometric refinement");
  return kept;
}

// The input-vertex map of a work-mesh self-map given by blended points: the blend carried to
// the input vertices (`Work_mesh::carry_to_input()`), each taken to the nearest work vertex
// (the kd-tree's answer, or the image of the work corner of largest weight when no farther),
// and from there to its input vertex (`Work_mesh::input_vertex()`).
template <class TriangleMesh>
std::vector<std::size_t> input_self_map(const Work_mesh<TriangleMesh>& work, const std::vector<Point3>& blended,
                                        const std::vector<std::size_t>& work_map)
{
  using Point = typename Work_mesh<TriangleMesh>::Point;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  const TriangleMesh& wm = work.mesh();
  std::vector<Point> positions;
  for (auto v : vertices(wm))
    positions.push_back(get(CGAL::vertex_point, wm, v));
  const internal::Nearest_point_index<K> index(positions);
  const std::vector<Point3> carried = work.carry_to_input(blended);
  std::vector<std::size_t> out(carried.size());
  tbb::parallel_for(std::size_t(0), carried.size(), [&](std::size_t i) {
    const Point q(carried[i][0], carried[i][1], carried[i][2]);
    std::size_t w = index.nearest(q);
    const std::size_t wc = work_map[work.work_vertex(i)];
    if (CGAL::squared_distance(positions[wc], q) <= CGAL::squared_distance(positions[w], q))
      w = wc;
    out[i] = work.input_vertex(w);
  });
  return out;
}

// The intrinsic axes of the work mesh analysed by `cs` (see extract_symmetry_axes()), best first;
// the seconds of each step go to `timings_out`.
template <class TriangleMesh, class OutputIterator, class TimingOutputIterator>
OutputIterator intrinsic_symmetry_axes(const Work_mesh<TriangleMesh>& work, const Conformal_surface<TriangleMesh>& cs,
                                       OutputIterator out, const Symmetry_axes_settings& s,
                                       TimingOutputIterator& timings_out)
{
  using Point = typename Work_mesh<TriangleMesh>::Point;
  using VPM = typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type;
  const Intrinsic_symmetry_settings settings(s);

  const TriangleMesh& tm = work.mesh();
  if (&cs.mesh() != &tm)
    throw std::invalid_argument("extract_symmetry_axes: the Conformal_surface is not that of work.mesh()");
  VPM vpm = get(CGAL::vertex_point, tm);
  std::vector<Point> positions;
  for (auto v : vertices(tm))
    positions.push_back(get(vpm, v));
  std::vector<std::pair<std::string, double>> steps;
  std::vector<Intrinsic_symmetry_candidate> candidates =
    intrinsic_symmetry_candidates(cs, positions, settings, steps);

  CGAL::Real_timer timer;
  timer.start();
  Face_tree<TriangleMesh, VPM> tree;
  build_face_tree(tm, vpm, tree);
  const double sqrt_area = std::sqrt(cs.area());
  // the candidates come by decreasing mean confidence; the axes are ordered by QAxis (Eq. 1),
  // which also weighs the length of the loop: on the 50 benchmark meshes it puts a right map
  // first where the most confident one is wrong (SHREC'07 4 and 14) and a wrong one first on
  // none
  std::vector<Symmetry_axis<Point>> axes;
  // the antisymmetric eigenfunctions of the candidates are independent: in parallel (each is
  // sequential, so the output does not depend on the number of threads)
  const Antisymmetric_field_solver<TriangleMesh> field_solver(cs.solver());
  std::vector<Antisymmetric_field> fields(candidates.size());
  tbb::parallel_for(std::size_t(0), candidates.size(),
                    [&](std::size_t k) { fields[k] = field_solver.field(candidates[k].work_map); });
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const Intrinsic_symmetry_candidate& c = candidates[k];
    // a map that admits no antisymmetric function is no reflection
    if (fields[k].antisymmetry > settings.maximum_antisymmetry)
      continue;
    Symmetry_axis<Point> axis;
    axis.kind = Symmetry_kind::intrinsic;
    axis.work_map = c.work_map;
    axis.image_distance = landmark_image_distance(cs, axis.work_map, settings.number_of_landmarks);
    if (!extract_axis_curve(tm, positions, tree, axis, std::move(fields[k].values)))
      continue;
    axis.quality = axis.length / sqrt_area * (c.mean_confidence - settings.confidence_threshold) /
                   (1.0 - settings.confidence_threshold);
    if (axis.quality < 0.0)
      continue;
    axis.input_map = input_self_map(work, c.blended, axis.work_map);
    axes.push_back(std::move(axis));
  }
  std::stable_sort(axes.begin(), axes.end(), [](const Symmetry_axis<Point>& x, const Symmetry_axis<Point>& y) {
    return x.quality > y.quality;
  });
  steps.emplace_back("intrinsic axis curves", timer.time());
  for (const auto& st : steps)
    *timings_out++ = st;
  for (Symmetry_axis<Point>& a : axes)
    *out++ = std::move(a);
  return out;
}

// Whether the conformal analysis (Mid_edge_flattening, which reads edge indices) is available
// for a mesh type: not for a Polyhedron_3 whose items carry no ids.
template <class TriangleMesh>
struct Supports_intrinsic_symmetry : std::true_type
{};
template <class Gt, class Items, template <class T, class I, class A> class HDS, class Alloc>
struct Supports_intrinsic_symmetry<CGAL::Polyhedron_3<Gt, Items, HDS, Alloc>>
  : std::is_same<Items, CGAL::Polyhedron_items_with_id_3>
{};

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_INTRINSIC_SYMMETRY_H
