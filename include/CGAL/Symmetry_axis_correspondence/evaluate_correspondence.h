// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_EVALUATE_CORRESPONDENCE_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_EVALUATE_CORRESPONDENCE_H

#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_map.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/internal/edge_graph_distances.h>

#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/iterator.h>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iomanip>
#include <istream>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief Geodesic metric tag of `correspondence_errors()`: heat-method distances
/// (`Geodesic_distance_solver`, intrinsic Delaunay), one solve per distinct ground-truth target
/// vertex, evaluated at the image by barycentric interpolation of the field over the image's face.
/// Close to exact geodesics (about 1% away from the source, more within a few edges of it).
struct Heat_method_geodesics
{};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief Geodesic metric tag of `correspondence_errors()`: shortest paths in the edge graph of
/// the target (Dijkstra, Euclidean edge lengths), as the benchmark's baseline figures were
/// measured. At an image `x` in face `(c0, c1, c2)` the distance is
/// \f$ \min_k d(c_k) + |c_k - x| \f$ (the graph extended by straight segments inside the face),
/// exact graph distance when `x` is a vertex. Never shorter than the exact geodesic; typically
/// a few percent longer.
struct Edge_graph_dijkstra
{};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The per-pair errors of a map against a ground truth.
struct Correspondence_errors
{
  /// for every ground-truth pair `(p, q)`, in order: the geodesic distance on the target between
  /// the image of `p` and `q`, divided by `sqrt_target_area` (infinite with `Edge_graph_dijkstra`
  /// when the image lies on another connected component than `q`)
  std::vector<double> errors;
  /// for every pair: the smaller of `errors` and the error to the mirror image of `q` (the
  /// same as `errors` where the mirror is unknown); empty when the ground truth has no symmetry
  std::vector<double> flip_tolerant_errors;
  /// the square root of the total area of the target
  double sqrt_target_area = 0;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief Summary statistics of a list of errors.
struct Error_summary
{
  std::size_t number_of_pairs = 0; ///< the number of errors
  double mean = 0;                 ///< their mean (0 when there are none)
  double median = 0;               ///< their median (mean of the two middle values for an even count)
  std::vector<double> sorted_errors; ///< the errors in increasing order

  /// the fraction of errors that are at most `threshold` (0 when there are none)
  /// \param threshold an error bound, as a fraction of sqrt(area)
  /// \returns the fraction, in [0, 1]
  double fraction_below(double threshold) const
  {
    if (sorted_errors.empty())
      return 0;
    const auto end = std::upper_bound(sorted_errors.begin(), sorted_errors.end(), threshold);
    return double(end - sorted_errors.begin()) / double(sorted_errors.size());
  }

  /// the error curve: `(t, fraction_below(t))` for `t = 0, step, 2 step, ...` up to `max_threshold`
  /// \pre `step > 0`
  /// \param max_threshold the last threshold
  /// \param step the spacing of the thresholds
  /// \returns the pairs `(threshold, fraction of errors at most threshold)`
  std::vector<std::pair<double, double>> curve(double max_threshold = 0.25, double step = 0.005) const
  {
    std::vector<std::pair<double, double>> out;
    // integer steps, so that 0.25 is reached exactly rather than missed by rounding
    const long n = long(std::floor(max_threshold / step + 1e-9));
    for (long i = 0; i <= n; ++i) {
      const double t = double(i) * step;
      out.emplace_back(t, fraction_below(t));
    }
    return out;
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief the mean, median and sorted list of `errors`.
/// \param errors the errors, in any order
/// \returns the summary
inline Error_summary summarize_errors(const std::vector<double>& errors)
{
  Error_summary s;
  s.number_of_pairs = errors.size();
  s.sorted_errors = errors;
  std::sort(s.sorted_errors.begin(), s.sorted_errors.end());
  if (errors.empty())
    return s;
  double sum = 0;
  for (double e : s.sorted_errors) // sorted: a deterministic summation order
    sum += e;
  s.mean = sum / double(errors.size());
  const std::size_t n = s.sorted_errors.size();
  s.median = n % 2 == 1 ? s.sorted_errors[n / 2]
                        : 0.5 * (s.sorted_errors[n / 2 - 1] + s.sorted_errors[n / 2]);
  return s;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief writes the error curve of `summary` as CSV: a header `threshold,fraction` and one
/// line per threshold of `Error_summary::curve(max_threshold, step)`.
/// \param out the stream written to
/// \param summary the errors
/// \param max_threshold the last threshold
/// \param step the spacing of the thresholds
inline void write_error_curve_csv(std::ostream& out, const Error_summary& summary,
                                  double max_threshold = 0.25, double step = 0.005)
{
  out << "threshold,fraction\n";
  for (const auto& p : summary.curve(max_threshold, step))
    out << std::setprecision(6) << p.first << ',' << std::setprecision(9) << p.second << '\n';
}


/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief reads a map file whose ids are the meshes' own vertex indices (`vertices()` order):
/// `read_surface_map()` with identity id vectors.
/// \throws Input_error when the file cannot be opened or a line is wrong (see above)
/// \param file the map file
/// \param source the source mesh
/// \param target the target mesh
/// \returns the map
template <class TriangleMesh>
Surface_map<TriangleMesh> read_surface_map(const std::string& file, const TriangleMesh& source,
                                           const TriangleMesh& target)
{
  std::ifstream in(file);
  if (!in)
    throw Input_error(file, Input_problem::missing_file, "cannot open the map file");
  return Surface_map<TriangleMesh>::read(in, source, target, file);
}

namespace internal {

// One distance to measure: from ground-truth target vertex `from` to the image of pair `pair`.
struct Evaluation_query
{
  std::size_t pair;
  bool mirror;
};

// The distinct target vertices the distances are measured from (targets and known mirrors), in
// increasing order, with the queries of each.
inline void group_queries(const Ground_truth& gt, std::size_t number_of_source_vertices,
                          std::size_t number_of_target_vertices, bool with_mirrors,
                          std::vector<std::size_t>& sources,
                          std::vector<std::vector<Evaluation_query>>& queries)
{
  std::vector<std::pair<std::size_t, Evaluation_query>> all;
  for (std::size_t k = 0; k < gt.size(); ++k) {
    const Ground_truth_pair& p = gt.pairs[k];
    if (p.source >= number_of_source_vertices || p.target >= number_of_target_vertices)
      throw std::out_of_range("correspondence_errors: ground-truth pair " + std::to_string(k) +
                              " refers to a vertex outside the meshes");
    all.push_back({p.target, {k, false}});
    if (with_mirrors && p.mirror != Ground_truth_pair::no_vertex && p.mirror != p.target) {
      if (p.mirror >= number_of_target_vertices)
        throw std::out_of_range("correspondence_errors: mirror of pair " + std::to_string(k) +
                                " is outside the target");
      all.push_back({p.mirror, {k, true}});
    }
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  sources.clear();
  queries.clear();
  for (const auto& a : all) {
    if (sources.empty() || sources.back() != a.first) {
      sources.push_back(a.first);
      queries.emplace_back();
    }
    queries.back().push_back(a.second);
  }
}

// Fills the per-pair errors from the distances of every query (`plain[k]`, `mirror[k]`).
inline Correspondence_errors finish_errors(const Ground_truth& gt, const std::vector<double>& plain,
                                           const std::vector<double>& mirror, double area)
{
  Correspondence_errors out;
  out.sqrt_target_area = std::sqrt(area);
  out.errors.resize(gt.size());
  for (std::size_t k = 0; k < gt.size(); ++k)
    out.errors[k] = plain[k] / out.sqrt_target_area;
  if (gt.has_symmetry()) {
    out.flip_tolerant_errors = out.errors;
    for (std::size_t k = 0; k < gt.size(); ++k)
      if (gt.pairs[k].mirror != Ground_truth_pair::no_vertex)
        out.flip_tolerant_errors[k] = (std::min)(out.errors[k], mirror[k] / out.sqrt_target_area);
  }
  return out;
}

template <class TriangleMesh>
std::array<std::size_t, 3> image_corners(const Surface_map<TriangleMesh>& map, std::size_t i)
{
  const TriangleMesh& tm = map.target_mesh();
  const auto h = halfedge(map.image(i).first, tm);
  return {{map.target_index(source(h, tm)), map.target_index(target(h, tm)),
           map.target_index(target(next(h, tm), tm))}};
}

template <class TriangleMesh>
double target_area(const Surface_map<TriangleMesh>& map)
{
  const TriangleMesh& tm = map.target_mesh();
  double area = 0;
  for (auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    area += std::sqrt(CGAL::to_double(CGAL::squared_area(get(CGAL::vertex_point, tm, source(h, tm)),
                                                         get(CGAL::vertex_point, tm, target(h, tm)),
                                                         get(CGAL::vertex_point, tm, target(next(h, tm), tm)))));
  }
  return area;
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief the errors of `map` on the pairs of `gt`, with heat-method distances from a solver
/// already built on the target (to evaluate several maps onto one target, factor once).
///
/// For every distinct target vertex `q` of the pairs (and every known mirror), one distance field
/// is solved (in parallel, in batches, so memory stays a few dozen fields) and interpolated
/// barycentrically at the images; the result does not depend on the number of threads.
/// \param map the map; its target is the mesh of `solver`
/// \param gt pairs of source and target vertex indices (indices of `vertices()` order, see
///        `to_mesh_vertices()` for files read by `read_input()`)
/// \param solver a heat-method solver on `map.target_mesh()`
/// \throws std::out_of_range when a pair refers to a vertex outside the meshes
/// \returns one error per pair of `gt`, as a fraction of sqrt(target area)
template <class TriangleMesh, class Mode, class VPM, class Implementation>
Correspondence_errors
correspondence_errors(const Surface_map<TriangleMesh>& map, const Ground_truth& gt,
                      const Geodesic_distance_solver<TriangleMesh, Mode, VPM, Implementation>& solver)
{
  if (&solver.triangle_mesh() != &map.target_mesh())
    throw std::invalid_argument("correspondence_errors: the solver is not built on the map's target");
  const std::size_t nt = solver.number_of_vertices();
  std::vector<std::size_t> sources;
  std::vector<std::vector<internal::Evaluation_query>> queries;
  internal::group_queries(gt, map.size(), nt, true, sources, queries);

  std::vector<double> plain(gt.size(), 0.0), mirror(gt.size(), 0.0);
  const std::size_t batch = 32;
  for (std::size_t b = 0; b < sources.size(); b += batch) {
    const std::size_t e = (std::min)(sources.size(), b + batch);
    std::vector<std::size_t> ids;
    for (std::size_t s = b; s < e; ++s)
      ids.push_back(solver.index(map.target_vertex(sources[s])));
    const auto fields = solver.distances_from_many_indices(ids);
    for (std::size_t s = b; s < e; ++s) {
      const auto& field = fields[s - b];
      for (const internal::Evaluation_query& q : queries[s]) {
        const std::size_t i = gt.pairs[q.pair].source;
        const auto c = internal::image_corners(map, i);
        const auto& w = map.image(i).second;
        double d = 0;
        for (int k = 0; k < 3; ++k)
          d += CGAL::to_double(w[k]) * field[solver.index(map.target_vertex(c[k]))];
        (q.mirror ? mirror : plain)[q.pair] = (std::max)(0.0, d);
      }
    }
  }
  return internal::finish_errors(gt, plain, mirror, solver.total_area());
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief the errors of `map` on the pairs of `gt` with heat-method geodesics: builds a
/// `Geodesic_distance_solver` on the target (one factorisation) and calls the overload above.
/// \param map the map
/// \param gt pairs of source and target vertex indices
/// \returns one error per pair of `gt`, as a fraction of sqrt(target area)
template <class TriangleMesh>
Correspondence_errors correspondence_errors(const Surface_map<TriangleMesh>& map, const Ground_truth& gt,
                                            Heat_method_geodesics)
{
  const Geodesic_distance_solver<TriangleMesh> solver(map.target_mesh());
  return correspondence_errors(map, gt, solver);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief the errors of `map` on the pairs of `gt` with the default metric, heat-method geodesics.
/// \param map the map
/// \param gt pairs of source and target vertex indices
/// \returns one error per pair of `gt`, as a fraction of sqrt(target area)
template <class TriangleMesh>
Correspondence_errors correspondence_errors(const Surface_map<TriangleMesh>& map, const Ground_truth& gt)
{
  return correspondence_errors(map, gt, Heat_method_geodesics());
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief the errors of `map` on the pairs of `gt` with edge-graph Dijkstra distances (the
/// metric of the benchmark's baseline figures, see `Edge_graph_dijkstra`).
///
/// One Dijkstra per distinct target vertex `q` (and known mirror), run in parallel, each stopped
/// once the corners of the images it serves are settled, so a good map costs little more than
/// reading it. The result does not depend on the number of threads.
/// \throws std::out_of_range when a pair refers to a vertex outside the meshes
/// \param map the map
/// \param gt pairs of source and target vertex indices
/// \returns one error per pair of `gt`, as a fraction of sqrt(target area)
template <class TriangleMesh>
Correspondence_errors correspondence_errors(const Surface_map<TriangleMesh>& map, const Ground_truth& gt,
                                            Edge_graph_dijkstra)
{
  const TriangleMesh& tm = map.target_mesh();
  const std::size_t nt = num_vertices(tm);
  std::vector<std::array<double, 3>> points(nt);
  for (std::size_t j = 0; j < nt; ++j) {
    const auto& p = get(CGAL::vertex_point, tm, map.target_vertex(j));
    points[j] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }
  std::vector<std::pair<std::size_t, std::size_t>> edge_list;
  for (auto e : edges(tm))
    edge_list.emplace_back(map.target_index(source(e, tm)), map.target_index(target(e, tm)));
  const internal::Edge_graph graph(nt, edge_list, points);

  std::vector<std::size_t> sources;
  std::vector<std::vector<internal::Evaluation_query>> queries;
  internal::group_queries(gt, map.size(), nt, true, sources, queries);

  std::vector<double> plain(gt.size(), 0.0), mirror(gt.size(), 0.0);
  tbb::enumerable_thread_specific<internal::Edge_graph::Workspace> workspaces;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sources.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
    internal::Edge_graph::Workspace& ws = workspaces.local();
    for (std::size_t s = r.begin(); s != r.end(); ++s) {
      std::vector<std::size_t> wanted;
      for (const internal::Evaluation_query& q : queries[s])
        for (std::size_t c : internal::image_corners(map, gt.pairs[q.pair].source))
          wanted.push_back(c);
      graph.run(sources[s], wanted, ws);
      // each query writes its own slot: no dependence on scheduling
      for (const internal::Evaluation_query& q : queries[s]) {
        const std::size_t i = gt.pairs[q.pair].source;
        const auto c = internal::image_corners(map, i);
        const auto x = map.image_point(i);
        double best = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 3; ++k) {
          const double e = std::sqrt(CGAL::to_double(CGAL::squared_distance(x, get(CGAL::vertex_point, tm, map.target_vertex(c[k])))));
          best = (std::min)(best, ws.distance[c[k]] + e);
        }
        (q.mirror ? mirror : plain)[q.pair] = best;
      }
    }
  });
  return internal::finish_errors(gt, plain, mirror, internal::target_area(map));
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The errors of a reflective self-map of a surface against a mirror ground truth
/// (`evaluate_symmetry()`). Distances are geodesic, on the work mesh, over sqrt(area).
struct Symmetry_evaluation
{
  /// for every row of the ground truth whose mirror is another point, in order (both rows of a
  /// mirror pair count): the distance between the image of its point and its mirror point
  std::vector<double> pair_errors;
  /// for every row on the axis (its mirror is itself), in order: the distance from its point to
  /// the axis loop (empty without a loop)
  std::vector<double> on_axis_distances;
  /// the number of `pair_errors` below the pair threshold
  std::size_t acceptable_pairs = 0;
  /// whether at least the mesh fraction of the `pair_errors` are below the pair threshold
  bool acceptable_mesh = false;
  /// the largest of `on_axis_distances` (0 when there are none)
  double largest_on_axis_distance = 0.0;
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief evaluates a reflective self-map of a surface against a mirror ground truth (the
/// benchmark's `.sym.info`, `read_symmetry_ground_truth()`).
///
/// For every row of `gt` with a known mirror other than itself, the error is the geodesic
/// distance on the work mesh between the image of its point and its mirror point, over
/// sqrt(area); for every row on the axis (mirror = itself), the geodesic distance from its point
/// to the axis loop. Points of the input are taken to the work mesh by `Work_mesh::work_vertex()`.
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \param work the work mesh of the surface
/// \param solver the geodesic solver of `work.mesh()` (e.g. `Conformal_surface::solver()`)
/// \param input_map the self-map on the vertices of `work.input_mesh()` (e.g.
///   `Symmetry_axis::input_map`)
/// \param loop the axis as work-mesh vertices (e.g. `Symmetry_axis::loop`); may be empty
/// \param gt the ground truth, in vertices of `work.input_mesh()` (`to_mesh_vertices()`), source
///   and target the same surface
/// \param pair_threshold the error below which a mirror row is acceptable
/// \param mesh_fraction the fraction of acceptable mirror rows for the surface to be acceptable
/// \throws std::invalid_argument when a row refers to a vertex outside `input_map`
/// \returns the errors
template <class TriangleMesh>
Symmetry_evaluation evaluate_symmetry(const Work_mesh<TriangleMesh>& work,
                                      const Geodesic_distance_solver<TriangleMesh>& solver,
                                      const std::vector<std::size_t>& input_map, const std::vector<std::size_t>& loop,
                                      const Ground_truth& gt, double pair_threshold = 0.15,
                                      double mesh_fraction = 0.75)
{
  auto work_vertex = [&](std::size_t i) { return work.work_vertex(i); };
  const double scale = 1.0 / std::sqrt(solver.total_area());
  std::vector<std::size_t> targets, images;
  std::vector<std::size_t> on_axis;
  for (const Ground_truth_pair& p : gt.pairs) {
    if (p.mirror == Ground_truth_pair::no_vertex)
      continue;
    if (p.mirror == p.target) {
      on_axis.push_back(work_vertex(p.target));
      continue;
    }
    if (p.target >= input_map.size() || p.mirror >= input_map.size())
      throw std::invalid_argument("evaluate_symmetry: a ground-truth vertex is outside the map");
    targets.push_back(work_vertex(p.mirror));
    images.push_back(work_vertex(input_map[p.target]));
  }
  Symmetry_evaluation out;
  if (!targets.empty()) {
    const std::vector<std::vector<double>> d = solver.distances_from_many_indices(targets);
    for (std::size_t k = 0; k < targets.size(); ++k) {
      out.pair_errors.push_back(d[k][images[k]] * scale);
      out.acceptable_pairs += out.pair_errors.back() < pair_threshold;
    }
    out.acceptable_mesh = double(out.acceptable_pairs) >= mesh_fraction * double(targets.size());
  }
  if (!loop.empty() && !on_axis.empty()) {
    std::vector<typename Geodesic_distance_solver<TriangleMesh>::vertex_descriptor> sources;
    for (std::size_t v : loop)
      sources.push_back(solver.vertex(v));
    const std::vector<double> d = solver.distances_from_vertices(sources);
    for (std::size_t v : on_axis) {
      out.on_axis_distances.push_back(d[v] * scale);
      out.largest_on_axis_distance = (std::max)(out.largest_on_axis_distance, d[v] * scale);
    }
  }
  return out;
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_EVALUATE_CORRESPONDENCE_H
