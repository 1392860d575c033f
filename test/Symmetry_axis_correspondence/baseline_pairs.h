// The benchmark pairs of ../shared/baselines (pairs.tsv and the original BIM program's figures in
// its README table) and the benchmark protocol's ground truth, shared by the accuracy suites.
#ifndef SYMAXIS_TEST_BASELINE_PAIRS_H
#define SYMAXIS_TEST_BASELINE_PAIRS_H

#include "test_support.h"

#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>
#include <CGAL/Symmetry_axis_correspondence/evaluate_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <fstream>
#include <iostream>
#include <map>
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

/// One line of pairs.tsv with the original program's figures from the README table.
struct Baseline_pair
{
  std::string name, source, target, kind, file_1, file_2;
  Pair_figures original;
};

/// The pairs of `pairs_file`, each with its figures from the table of README.md beside it.
/// \throws std::runtime_error when a pair has no row in the table
inline std::vector<Baseline_pair> read_baseline_pairs(const std::filesystem::path& pairs_file)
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
    const auto row = table.find(p.name);
    if (row == table.end())
      throw std::runtime_error(p.name + " has no figures in " + (pairs_file.parent_path() / "README.md").string());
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

/// Prints the pair's figures beside the original program's and asserts them: no lower than the
/// original (within 0.01), or, for a pair listed in `below` (measured figures of a method that
/// does not reach the original there yet), no lower than 0.02 under the measured figures.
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
