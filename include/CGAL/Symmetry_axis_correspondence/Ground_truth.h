// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_GROUND_TRUTH_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_GROUND_TRUTH_H

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief One ground-truth correspondence: source vertex `source` corresponds to target vertex
/// `target`; `mirror` is the target vertex that corresponds to it under the reflective symmetry
/// of the target (equal to `target` for a point on the symmetry axis), or `no_vertex` when the
/// symmetry of that point is unknown.
struct Ground_truth_pair
{
  /// the value of `mirror` when the symmetry of the pair is not known
  static constexpr std::size_t no_vertex = std::numeric_limits<std::size_t>::max();
  std::size_t source = 0;        ///< source vertex index
  std::size_t target = 0;        ///< target vertex index
  std::size_t mirror = no_vertex; ///< mirror image of `target` on the target, or `no_vertex`
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief A list of ground-truth correspondences between two meshes, in the order of the
/// ground-truth files (the order the benchmark protocol selects pairs by).
///
/// Vertex indices are those of the files (0-based, in file order) until the list is carried to
/// the meshes built by `read_input()` with `to_mesh_vertices()`.
struct Ground_truth
{
  std::vector<Ground_truth_pair> pairs; ///< the correspondences, in ground-truth order
  std::string description;              ///< where they come from, for reports

  /// the number of pairs
  /// \returns the number of pairs
  std::size_t size() const { return pairs.size(); }
  /// true when at least one pair has a known mirror image (`mirror != no_vertex`)
  /// \returns `true` when at least one pair has a known mirror image (`mirror != no_vertex`)
  bool has_symmetry() const
  {
    return std::any_of(pairs.begin(), pairs.end(),
                       [](const Ground_truth_pair& p) { return p.mirror != Ground_truth_pair::no_vertex; });
  }
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief throws the `Input_error` of a wrong line of a ground-truth file, e.g. of a
/// correspondence file the user gives.
/// \param file the file
/// \param p the kind of problem
/// \param line the 1-based line number
/// \param what what is wrong with the line
/// \throws Input_error of kind `p` naming `file`, with the message "line `line`: `what`"
[[noreturn]] inline void ground_truth_fail(const std::string& file, Input_problem p, std::size_t line,
                                           const std::string& what)
{
  throw Input_error(file, p, "line " + std::to_string(line) + ": " + what);
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief a vertex (or row) index read as a number from a line of a ground-truth file, checked.
/// \param value the number read
/// \param bound the number of vertices (or rows): the index must be below it
/// \param file the file, for the error
/// \param line the 1-based line number, for the error
/// \param what what the index designates (e.g. "vertex"), for the error
/// \throws Input_error of kind `Input_problem::unreadable_file` when `value` is not a
///   non-negative integer, of kind `Input_problem::index_out_of_range` when it is not below `bound`
/// \returns the index
inline std::size_t ground_truth_index(double value, std::size_t bound, const std::string& file,
                                      std::size_t line, const char* what)
{
  if (!(value >= 0.0) || value != std::floor(value))
    ground_truth_fail(file, Input_problem::unreadable_file, line,
                      std::string(what) + " " + std::to_string(value) + " is not a non-negative integer");
  if (value >= static_cast<double>(bound)) {
    // a cast of a value beyond long long is undefined: such values are printed as doubles
    std::ostringstream v;
    if (value < 9e18)
      v << static_cast<long long>(value);
    else
      v << value;
    ground_truth_fail(file, Input_problem::index_out_of_range, line,
                      std::string(what) + " " + v.str() + " is outside [0, " + std::to_string(bound) + ")");
  }
  return static_cast<std::size_t>(value);
}

namespace internal {

// The numbers of each non-blank line of `file`, with its line number.
struct Numbered_row
{
  std::size_t line;
  std::vector<double> values;
};

inline std::vector<Numbered_row> read_number_rows(const std::string& file)
{
  std::ifstream in(file);
  if (!in)
    throw Input_error(file, Input_problem::missing_file, "cannot open the file for reading");
  std::vector<Numbered_row> rows;
  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream ls(text);
    Numbered_row row{line, {}};
    double x;
    while (ls >> x)
      row.values.push_back(x);
    if (!ls.eof())
      ground_truth_fail(file, Input_problem::unreadable_file, line, "is not a list of numbers");
    for (double v : row.values)
      if (!std::isfinite(v))
        ground_truth_fail(file, Input_problem::invalid_coordinate, line, "has a non-finite number");
    if (!row.values.empty())
      rows.push_back(std::move(row));
  }
  return rows;
}

// First column of every row: .pid (`id 0 0 0`), .vts (`id x y z`) files, whose vertex ids
// start at `first_index` (0 or 1).
inline std::vector<std::pair<std::size_t, std::size_t>> read_first_column(const std::string& file,
                                                                          std::size_t bound,
                                                                          std::size_t first_index = 0)
{
  std::vector<std::pair<std::size_t, std::size_t>> ids; // (vertex, line)
  for (const Numbered_row& r : read_number_rows(file)) {
    if (first_index == 1 && r.values[0] == 0.0)
      ground_truth_fail(file, Input_problem::index_out_of_range, r.line,
                        "vertex 0 in a file of 1-based vertex ids");
    ids.emplace_back(ground_truth_index(r.values[0] - double(first_index), bound, file, r.line, "vertex"), r.line);
  }
  return ids;
}

} // namespace internal

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief the dense identity ground truth: vertex `i` of the source corresponds to vertex `i`
/// of the target, for `i` in `[0, number_of_vertices)` (SCAPE, TOSCA within a class, FAUST).
/// \param number_of_vertices the number of vertices of either mesh
/// \returns the ground truth
inline Ground_truth identity_ground_truth(std::size_t number_of_vertices)
{
  Ground_truth gt;
  gt.description = "identity";
  gt.pairs.resize(number_of_vertices);
  for (std::size_t i = 0; i < number_of_vertices; ++i) {
    gt.pairs[i].source = i;
    gt.pairs[i].target = i;
  }
  return gt;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief reads a row ground truth: row `k` of `source_file` corresponds to row `k` of
/// `target_file`, the first number of each row being a vertex index (0-based unless
/// `first_index` says 1) and the rest ignored. This reads SHREC'07 `.vts` landmark files (`vertex_id x y z`) and the benchmark's
/// `.pid` feature files (`vertex_id 0 0 0`) alike; blank lines are skipped.
/// \param source_file the rows of source vertices
/// \param target_file the rows of target vertices
/// \param number_of_source_vertices the bound of source indices
/// \param number_of_target_vertices the bound of target indices
/// \param first_index the id of the first vertex in the files: 0, or 1 for files of 1-based ids
///        (the `.vts` files of the BCICP dataset, `tosca_nonisometric/corres/`)
/// \throws Input_error naming the file and line of a malformed row or an index out of range,
/// or when the two files have different numbers of rows
/// \throws std::invalid_argument when `first_index` is neither 0 nor 1
/// \returns the pairs, without mirror
inline Ground_truth read_row_ground_truth(const std::string& source_file, const std::string& target_file,
                                          std::size_t number_of_source_vertices,
                                          std::size_t number_of_target_vertices, std::size_t first_index = 0)
{
  if (first_index > 1)
    throw std::invalid_argument("read_row_ground_truth: the first vertex id is 0 or 1");
  const auto s = internal::read_first_column(source_file, number_of_source_vertices, first_index);
  const auto t = internal::read_first_column(target_file, number_of_target_vertices, first_index);
  if (s.size() != t.size())
    throw Input_error(target_file, Input_problem::unreadable_file,
                      "has " + std::to_string(t.size()) + " rows but " + source_file + " has " +
                        std::to_string(s.size()));
  if (s.empty())
    throw Input_error(source_file, Input_problem::unreadable_file, "has no rows");
  Ground_truth gt;
  gt.description = (first_index == 1 ? "rows_1based " : "rows ") + source_file + " " + target_file;
  gt.pairs.resize(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    gt.pairs[k].source = s[k].first;
    gt.pairs[k].target = t[k].first;
  }
  return gt;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief reads a vertex-map ground truth: line `i` of `file` is the target vertex of source
/// vertex `i` (e.g. `sumner/lion2cat`); blank lines are skipped, so the `i`-th non-blank line
/// belongs to source vertex `i`.
/// \throws Input_error naming the line of a malformed row or an index out of range, or when
/// there are more rows than source vertices
/// \param file the file, one target vertex index per line
/// \param number_of_source_vertices the bound of source indices
/// \param number_of_target_vertices the bound of target indices
/// \returns the pairs, without mirror
inline Ground_truth read_vertex_map_ground_truth(const std::string& file,
                                                 std::size_t number_of_source_vertices,
                                                 std::size_t number_of_target_vertices)
{
  const std::vector<internal::Numbered_row> rows = internal::read_number_rows(file);
  if (rows.empty())
    throw Input_error(file, Input_problem::unreadable_file, "has no rows");
  Ground_truth gt;
  gt.description = "vertex_map " + file;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].values.size() != 1)
      ground_truth_fail(file, Input_problem::unreadable_file, rows[i].line,
                                  "has " + std::to_string(rows[i].values.size()) +
                                    " numbers, expected one target vertex");
    if (i >= number_of_source_vertices)
      ground_truth_fail(file, Input_problem::index_out_of_range, rows[i].line,
                                  "is one more than the " + std::to_string(number_of_source_vertices) +
                                    " source vertices");
    Ground_truth_pair p;
    p.source = i;
    p.target = ground_truth_index(rows[i].values[0], number_of_target_vertices, file,
                                            rows[i].line, "vertex");
    gt.pairs.push_back(p);
  }
  return gt;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief reads a reflective-symmetry ground truth (the benchmark's `.sym.info`) over the rows
/// of a row ground truth and sets the `mirror` of every pair it names.
///
/// A line `i j` says that rows `i` and `j` are mirror images: the mirror of pair `i` becomes
/// the target of pair `j` and conversely. A line `i` says that row `i` lies on the symmetry
/// axis: its mirror is its own target. Rows the file does not name keep `no_vertex`.
/// \param file the `.sym.info` file
/// \param gt a ground truth read in row order (`read_row_ground_truth()`), before any selection
/// \throws Input_error naming the line of a malformed line or a row index out of range
inline void read_symmetry_ground_truth(const std::string& file, Ground_truth& gt)
{
  for (const internal::Numbered_row& r : internal::read_number_rows(file)) {
    if (r.values.size() > 2)
      ground_truth_fail(file, Input_problem::unreadable_file, r.line,
                                  "has " + std::to_string(r.values.size()) +
                                    " numbers, expected one (on the axis) or two (mirror rows)");
    const std::size_t i = ground_truth_index(r.values[0], gt.size(), file, r.line, "row");
    const std::size_t j = r.values.size() == 2
                            ? ground_truth_index(r.values[1], gt.size(), file, r.line, "row")
                            : i;
    gt.pairs[i].mirror = gt.pairs[j].target;
    gt.pairs[j].mirror = gt.pairs[i].target;
  }
  gt.description += " + symmetry " + file;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief reads a dense reflective symmetry of the target (line `i` is the vertex that the
/// symmetry sends target vertex `i` to, the format of `symaxis axes`'s `symmetry_map.txt`) and
/// sets the `mirror` of every pair of `gt` to the image of its target.
/// \throws Input_error naming the line of a malformed line or an index out of range, or when
/// the file does not have one line per target vertex
/// \param file the file, one target vertex index per line
/// \param gt the ground truth whose pairs get their mirror
/// \param number_of_target_vertices the bound of the indices
inline void read_symmetry_map(const std::string& file, Ground_truth& gt,
                              std::size_t number_of_target_vertices)
{
  const std::vector<internal::Numbered_row> rows = internal::read_number_rows(file);
  if (rows.size() != number_of_target_vertices)
    throw Input_error(file, Input_problem::unreadable_file,
                      "has " + std::to_string(rows.size()) + " lines for " +
                        std::to_string(number_of_target_vertices) + " target vertices");
  std::vector<std::size_t> mirror(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].values.size() != 1)
      ground_truth_fail(file, Input_problem::unreadable_file, rows[i].line,
                                  "has " + std::to_string(rows[i].values.size()) +
                                    " numbers, expected one vertex");
    mirror[i] = ground_truth_index(rows[i].values[0], number_of_target_vertices, file,
                                             rows[i].line, "vertex");
  }
  for (Ground_truth_pair& p : gt.pairs)
    if (p.target < mirror.size())
      p.mirror = mirror[p.target];
  gt.description += " + symmetry map " + file;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// How `evenly_chosen_indices()` turns the positions `k (n-1) / (m-1)` into indices.
enum class Index_rounding
{
  /// to the nearest integer, half to even (NumPy's `round(linspace(0, n-1, m))`): the rule that
  /// `../shared/baselines/README.md` states
  nearest,
  /// toward zero (NumPy's `linspace(0, n-1, m).astype(int)`): the rule the figures of that table
  /// follow. The map the benchmark ships for SCAPE mesh000 -> mesh001 gives its published 0.963
  /// within 0.05 and mean 0.0168 with these indices, and 0.950 and 0.0175 with the nearest ones.
  truncated
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief the indices of the benchmark protocol's evenly chosen pairs among `n`: the positions
/// `linspace(0, n-1, m)` rounded by `rounding`, duplicates removed, so that all `n` are kept when
/// `n <= m`.
/// \param n the number of pairs
/// \param m the number of pairs wanted
/// \param rounding how the positions become indices (see `Index_rounding`)
/// \returns increasing indices in `[0, n)`
inline std::vector<std::size_t> evenly_chosen_indices(std::size_t n, std::size_t m = 400,
                                                      Index_rounding rounding = Index_rounding::nearest)
{
  std::vector<std::size_t> out;
  if (n == 0 || m == 0)
    return out;
  if (m == 1)
    return {0};
  // exact rational arithmetic: k (n-1) / (m-1)
  const unsigned long long den = m - 1;
  for (unsigned long long k = 0; k < m; ++k) {
    const unsigned long long num = k * (n - 1);
    unsigned long long q = num / den;
    const unsigned long long r2 = 2 * (num % den);
    if (rounding == Index_rounding::nearest && (r2 > den || (r2 == den && q % 2 == 1)))
      ++q;
    if (out.empty() || out.back() != q)
      out.push_back(static_cast<std::size_t>(q));
  }
  return out;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief the benchmark protocol's subset of `gt`: the pairs of
/// `evenly_chosen_indices(gt.size(), m, rounding)`, in order (all pairs when there are at most `m`).
/// \param gt the ground truth
/// \param m the number of pairs wanted
/// \param rounding how the evenly spaced positions become indices (see `Index_rounding`)
/// \returns the chosen pairs
inline Ground_truth evenly_chosen_pairs(const Ground_truth& gt, std::size_t m = 400,
                                        Index_rounding rounding = Index_rounding::nearest)
{
  Ground_truth out;
  out.description = gt.description;
  for (std::size_t k : evenly_chosen_indices(gt.size(), m, rounding))
    out.pairs.push_back(gt.pairs[k]);
  return out;
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief carries a ground truth in file vertex indices to the meshes built by `read_input()`.
///
/// \param gt pairs of file vertex indices
/// \param source_input_to_mesh,target_input_to_mesh `Input_report::input_vertex_to_mesh_vertex`
///        of the source and target files
/// \param dropped if not null, receives the number of pairs dropped because their source or
///        target point is used by no face (`Input_report::no_vertex`); an unused mirror point
///        makes the mirror unknown
/// \param kept if not null, receives for each pair of the result its index in `gt`
/// \pre every index of `gt` is below the size of the corresponding vector
/// \returns the pairs on the mesh vertices
inline Ground_truth to_mesh_vertices(const Ground_truth& gt,
                                     const std::vector<std::size_t>& source_input_to_mesh,
                                     const std::vector<std::size_t>& target_input_to_mesh,
                                     std::size_t* dropped = nullptr, std::vector<std::size_t>* kept = nullptr)
{
  if (kept != nullptr)
    kept->clear();
  const std::size_t none = std::numeric_limits<std::size_t>::max(); // == Input_report::no_vertex
  Ground_truth out;
  out.description = gt.description;
  std::size_t lost = 0;
  for (std::size_t k = 0; k < gt.pairs.size(); ++k) {
    const Ground_truth_pair& p = gt.pairs[k];
    Ground_truth_pair q;
    q.source = source_input_to_mesh.at(p.source);
    q.target = target_input_to_mesh.at(p.target);
    if (q.source == none || q.target == none) {
      ++lost;
      continue;
    }
    q.mirror = p.mirror == Ground_truth_pair::no_vertex ? Ground_truth_pair::no_vertex
                                                       : target_input_to_mesh.at(p.mirror);
    out.pairs.push_back(q);
    if (kept != nullptr)
      kept->push_back(k);
  }
  if (dropped != nullptr)
    *dropped = lost;
  return out;
}

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_GROUND_TRUTH_H
