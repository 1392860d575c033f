// The benchmark pairs of ../shared/baselines (pairs.tsv and the original BIM program's figures in
// its README table) and the benchmark protocol's ground truth, shared by the accuracy suites.
#ifndef SYMAXIS_TEST_BASELINE_PAIRS_H
#define SYMAXIS_TEST_BASELINE_PAIRS_H

#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>
#include <CGAL/Symmetry_axis_correspondence/evaluate_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace symaxis_test {

/// Fractions of ground-truth points within 0.05 and within 0.25 (geodesic / sqrt(area)).
struct Pair_figures
{
  double below_005 = 0, below_025 = 0;
};

/// One line of pairs.tsv with the figures of its row in the README tables: the original BIM
/// program's (pairs.tsv), or BCICP's (pairs_nonisometric.tsv).
struct Baseline_pair
{
  std::string name, source, target, kind, file_1, file_2;
  Pair_figures original;
};

/// The pairs of `pairs_file`, each with its figures (within 0.05, within 0.25: the first two
/// numbers of its row) from the tables of README.md beside it. A row is found by the pair's name
/// or, with `row_by_meshes`, by "SOURCE → TARGET" (the file stems, the BCICP table).
/// \throws std::runtime_error when a pair has no row in the tables
inline std::vector<Baseline_pair> read_baseline_pairs(const std::filesystem::path& pairs_file,
                                                      bool row_by_meshes = false)
{
  std::map<std::string, Pair_figures> table;
  {
    std::ifstream in(pairs_file.parent_path() / "README.md");
    std::string line;
    while (std::getline(in, line)) {
      if (line.size() < 2 || line[0] != '|')
        continue;
      std::vector<std::string> cells;
      std::stringstream ls(line.substr(1));
      std::string cell;
      while (std::getline(ls, cell, '|')) {
        const auto b = cell.find_first_not_of(" `"), e = cell.find_last_not_of(" `");
        cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
      }
      if (cells.size() < 3)
        continue;
      try {
        table[cells[0]] = {std::stod(cells[1]), std::stod(cells[2])};
      } catch (const std::exception&) { // the header and separator rows
      }
    }
  }
  std::vector<Baseline_pair> out;
  std::ifstream in(pairs_file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream ls(line);
    Baseline_pair p;
    ls >> p.name >> p.source >> p.target >> p.kind >> p.file_1 >> p.file_2;
    const std::string key = row_by_meshes ? std::filesystem::path(p.source).stem().string() + " \u2192 " +
                                              std::filesystem::path(p.target).stem().string()
                                          : p.name;
    const auto row = table.find(key);
    if (row == table.end())
      throw std::runtime_error(p.name + " has no figures (row " + key + ") in " +
                               (pairs_file.parent_path() / "README.md").string());
    p.original = row->second;
    out.push_back(p);
  }
  return out;
}

/// The protocol's 400 evenly chosen ground-truth pairs of `p`, on the vertices of the meshes that
/// `read_input()` made (reports `ra` and `rb`).
inline CGAL::Symmetry_axis_correspondence::Ground_truth
protocol_ground_truth(const Baseline_pair& p, const std::filesystem::path& data,
                      const CGAL::Symmetry_axis_correspondence::Input_report& ra,
                      const CGAL::Symmetry_axis_correspondence::Input_report& rb)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  SAC::Ground_truth gt;
  if (p.kind == "identity")
    gt = SAC::identity_ground_truth(ra.input_points.size());
  else if (p.kind == "rows")
    gt = SAC::read_row_ground_truth((data / p.file_1).string(), (data / p.file_2).string(), ra.input_points.size(),
                                    rb.input_points.size());
  else
    gt = SAC::read_vertex_map_ground_truth((data / p.file_1).string(), ra.input_points.size(), rb.input_points.size());
  return SAC::to_mesh_vertices(SAC::evenly_chosen_pairs(gt), ra.input_vertex_to_mesh_vertex,
                               rb.input_vertex_to_mesh_vertex);
}

/// The benchmark's feature points of `p` with their mirror images (`.sym.info`), on the meshes of
/// `read_input()`, where the dataset has them: SCAPE (`Corrs/1.pid`), TOSCA (`Corrs/<class>.pid`,
/// one file for every mesh of a class) and SHREC'07 (the pair's rows, `Corrs/1.sym.info`); none
/// for the others.
/// \throws std::runtime_error when one of those files is missing
inline std::optional<CGAL::Symmetry_axis_correspondence::Ground_truth>
mirrored_feature_ground_truth(const Baseline_pair& p, const std::filesystem::path& data,
                              const CGAL::Symmetry_axis_correspondence::Input_report& ra,
                              const CGAL::Symmetry_axis_correspondence::Input_report& rb)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const std::filesystem::path source(p.source), target(p.target);
  const std::filesystem::path corrs = data / source.parent_path().parent_path() / "Corrs";
  const std::string dataset = source.parent_path().parent_path().filename().string();
  std::filesystem::path rows_1, rows_2, mirrors = corrs / "1.sym.info";
  if (dataset == "SCAPE")
    rows_1 = rows_2 = corrs / "1.pid";
  else if (dataset == "TOSCA") {
    auto class_of = [](const std::filesystem::path& mesh) {
      std::string stem = mesh.stem().string();
      while (!stem.empty() && std::isdigit(static_cast<unsigned char>(stem.back())))
        stem.pop_back();
      return stem;
    };
    rows_1 = corrs / (class_of(source) + ".pid");
    rows_2 = corrs / (class_of(target) + ".pid");
    mirrors = corrs / (class_of(target) + ".sym.info");
  } else if (dataset == "SHREC07" && p.kind == "rows") {
    rows_1 = data / p.file_1;
    rows_2 = data / p.file_2;
  } else
    return std::nullopt;
  for (const std::filesystem::path& f : {rows_1, rows_2, mirrors}) // the dataset has them: a missing one is an error
    if (!std::filesystem::exists(f))
      throw std::runtime_error(p.name + ": no " + f.string());
  SAC::Ground_truth gt = SAC::read_row_ground_truth(rows_1.string(), rows_2.string(), ra.input_points.size(),
                                                    rb.input_points.size());
  SAC::read_symmetry_ground_truth(mirrors.string(), gt);
  return SAC::to_mesh_vertices(gt, ra.input_vertex_to_mesh_vertex, rb.input_vertex_to_mesh_vertex);
}

/// Asserts that `map` does not swap left and right on the mirrored feature points of `p` (when
/// the dataset has them): a swapped map has its plain errors far above the flip-tolerant ones,
/// the smaller of the errors to the true point and to its mirror (about 0.3 against 0.05 on a
/// swapped SHREC'07 3 to 12); a right one within a factor of 2 (`symaxis eval --gt-pid ...
/// --sym-info ...` on the baseline pairs' maps: 1.07 to 1.47).
template <class Map>
void expect_no_left_right_flip(const Baseline_pair& p, const std::filesystem::path& data,
                               const CGAL::Symmetry_axis_correspondence::Input_report& ra,
                               const CGAL::Symmetry_axis_correspondence::Input_report& rb, const Map& map)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const std::optional<SAC::Ground_truth> gt = mirrored_feature_ground_truth(p, data, ra, rb);
  if (!gt)
    return;
  ASSERT_TRUE(gt->has_symmetry()) << p.name << ": no mirror read"; // else the check could not fail
  const SAC::Correspondence_errors e = SAC::correspondence_errors(map, *gt, SAC::Edge_graph_dijkstra());
  const double plain = SAC::summarize_errors(e.errors).mean;
  const double tolerant = SAC::summarize_errors(e.flip_tolerant_errors).mean;
  std::cout << "    " << p.name << ": mirrored features " << gt->size() << ", mean error " << plain
            << ", flip-tolerant " << tolerant << "\n";
  EXPECT_LT(plain, 2.0 * tolerant) << p.name << ": left and right swapped";
}

/// Prints the pair's figures beside the original program's and asserts them: no lower than the
/// original (within 0.01), or, for a pair listed in `below` (measured figures of a method that
/// is below the original there), no lower than 0.02 under the measured figures.
inline void expect_baseline_figures(const Baseline_pair& p, const CGAL::Symmetry_axis_correspondence::Error_summary& s,
                                    const std::map<std::string, Pair_figures>& below, const std::string& remark)
{
  std::cout << "  " << p.name << ": <=0.05 " << s.fraction_below(0.05) << " (BIM " << p.original.below_005
            << ")  <=0.25 " << s.fraction_below(0.25) << " (" << p.original.below_025 << ")  mean " << s.mean << "  "
            << remark;
  const auto known = below.find(p.name);
  if (known == below.end()) {
    std::cout << "\n";
    EXPECT_GE(s.fraction_below(0.05), p.original.below_005 - 0.01) << p.name;
    EXPECT_GE(s.fraction_below(0.25), p.original.below_025 - 0.01) << p.name;
  } else {
    std::cout << "  below the original program: regression floor only\n";
    EXPECT_GE(s.fraction_below(0.05), known->second.below_005 - 0.02) << p.name;
    EXPECT_GE(s.fraction_below(0.25), known->second.below_025 - 0.02) << p.name;
  }
}

} // namespace symaxis_test

#endif // SYMAXIS_TEST_BASELINE_PAIRS_H
