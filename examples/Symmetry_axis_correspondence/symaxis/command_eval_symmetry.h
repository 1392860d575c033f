// symaxis eval-symmetry MESH SYM_INFO PID_OR_VTS [--map FILE] [--kind auto|extrinsic|intrinsic]:
// the errors of a reflective self-map against the benchmark's mirror ground truth.
#ifndef SYMAXIS_COMMAND_EVAL_SYMMETRY_H
#define SYMAXIS_COMMAND_EVAL_SYMMETRY_H

#include "command_axes.h"
#include "common.h"
#include "output.h"

#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>
#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/evaluate_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/extract_symmetry_axes.h>

#include <CGAL/Real_timer.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace symaxis {

/// The command line of `symaxis eval-symmetry`.
inline const Command_spec& eval_symmetry_spec()
{
  static const Command_spec spec{
    "eval-symmetry", "MESH SYM_INFO PID_OR_VTS",
    "errors of a reflective self-map against a benchmark's mirror ground truth",
    {{"map", "FILE", "", "evaluate this self-map (one target vertex per file vertex) instead of computing the axes"},
     symmetry_kind_option(), vertices_option()},
    3, 3,
    "SYM_INFO names the mirror pairs among the rows of PID_OR_VTS (the ground-truth points)"};
  return spec;
}

inline int run_eval_symmetry(const std::vector<std::string>& argv)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const Arguments args(argv, eval_symmetry_spec());
  const std::string file = args.positional()[0], sym_file = args.positional()[1], rows_file = args.positional()[2];
  const SAC::Symmetry_kind_selection kind = symmetry_kind(args);
  if (args.has("map") && args.has("kind"))
    throw Usage_error("give --map (evaluate a map file) or --kind (compute the axes), not both");
  const std::size_t target = work_vertex_count(args);

  CGAL::Real_timer timer;
  timer.start();
  Mesh input;
  const SAC::Input_report report = SAC::read_input(file, input);
  const std::size_t n_file = report.input_points.size();
  SAC::Ground_truth gt = SAC::read_row_ground_truth(rows_file, rows_file, n_file, n_file);
  SAC::read_symmetry_ground_truth(sym_file, gt);
  if (!gt.has_symmetry())
    throw SAC::Input_error(sym_file, SAC::Input_problem::unreadable_file, "names no mirror pair");
  gt = SAC::to_mesh_vertices(gt, report.input_vertex_to_mesh_vertex, report.input_vertex_to_mesh_vertex);
  const SAC::Work_mesh<Mesh> work(input, SAC::parameters::number_of_work_vertices(
                                           std::size_t(target), SAC::parameters::allow_higher_genus(true)));
  if (work.genus() != 0)
    throw SAC::Input_error(file, SAC::Input_problem::unsupported_surface,
                           "the work mesh has genus " + std::to_string(work.genus()) +
                             ": the geodesic evaluation needs a genus-zero surface");
  const SAC::Conformal_surface<Mesh> surface(work.mesh());

  std::vector<std::size_t> map;
  std::vector<std::size_t> loop;
  std::string what;
  if (args.has("map")) {
    // one file vertex id per line, the format of symaxis axes's symmetry_map.txt
    const std::string map_file = args.get("map", "");
    std::ifstream in(map_file);
    if (!in)
      throw SAC::Input_error(map_file, SAC::Input_problem::missing_file, "cannot open the map file");
    std::vector<std::size_t> file_map;
    std::string line;
    std::size_t number = 0;
    while (std::getline(in, line)) {
      ++number;
      std::istringstream ls(line);
      long long x;
      if (!(ls >> x))
        continue;
      if (x < 0 || std::size_t(x) >= n_file)
        throw SAC::Input_error(map_file, SAC::Input_problem::index_out_of_range,
                               "line " + std::to_string(number) + ": vertex " + std::to_string(x) +
                                 " is outside [0, " + std::to_string(n_file) + ")");
      file_map.push_back(std::size_t(x));
    }
    if (file_map.size() != n_file)
      throw SAC::Input_error(map_file, SAC::Input_problem::unreadable_file,
                             "has " + std::to_string(file_map.size()) + " lines, the mesh " +
                               std::to_string(n_file) + " vertices");
    map.assign(num_vertices(input), 0);
    for (std::size_t i = 0; i < n_file; ++i) {
      const std::size_t v = report.input_vertex_to_mesh_vertex[i];
      const std::size_t w = report.input_vertex_to_mesh_vertex[file_map[i]];
      if (v != SAC::Input_report::no_vertex && w != SAC::Input_report::no_vertex)
        map[v] = w;
    }
    what = "map " + map_file;
  } else {
    std::vector<SAC::Symmetry_axis<Point>> axes;
    SAC::extract_symmetry_axes(work, surface, std::back_inserter(axes),
                               SAC::parameters::symmetry_kind_selection(kind));
    if (axes.empty()) {
      console() << file << ": no reflective symmetry found (--kind " << args.get("kind", "auto") << ")\n";
      return exit_no_symmetry;
    }
    map = axes.front().input_map;
    loop = axes.front().loop;
    what = std::string("best ") + (axes.front().plane ? "extrinsic" : "intrinsic") + " axis of " +
           std::to_string(axes.size()) + " (quality " + std::to_string(axes.front().quality) + ")";
  }
  const SAC::Symmetry_evaluation e = SAC::evaluate_symmetry(work, surface.solver(), map, loop, gt);
  const double seconds = timer.time();

  console() << file << ": " << what << "\n";
  console() << "mirror rows (geodesic error of r(p_i) against p_j, over sqrt(area)):\n";
  std::size_t k = 0;
  for (std::size_t row = 0; row < gt.pairs.size(); ++row) {
    const auto& p = gt.pairs[row];
    if (p.mirror == SAC::Ground_truth_pair::no_vertex || p.mirror == p.target)
      continue;
    const double x = e.pair_errors[k++];
    console() << "  row " << row << ": " << std::setprecision(4) << x << (x < 0.15 ? "" : "  (not acceptable)") << "\n";
  }
  const double rate = e.pair_errors.empty() ? 0.0 : double(e.acceptable_pairs) / double(e.pair_errors.size());
  console() << "correspondence rate (error below 0.15): " << e.acceptable_pairs << "/" << e.pair_errors.size()
            << " = " << rate << "; mesh " << (e.acceptable_mesh ? "acceptable" : "not acceptable")
            << " (75% of the pairs)\n";
  if (!e.on_axis_distances.empty()) {
    console() << "on-axis rows (geodesic distance to the axis loop, over sqrt(area)):\n";
    std::size_t j = 0;
    for (std::size_t row = 0; row < gt.pairs.size(); ++row)
      if (gt.pairs[row].mirror == gt.pairs[row].target)
        console() << "  row " << row << ": " << std::setprecision(4) << e.on_axis_distances[j++] << "\n";
    console() << "on-axis features: largest geodesic distance to the axis " << e.largest_on_axis_distance
              << " sqrt(area) (" << e.on_axis_distances.size() << " features; within 0.05: "
              << (e.largest_on_axis_distance <= 0.05 ? "yes" : "no") << ")\n";
  }
  console() << "time " << seconds << " s\n";
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_EVAL_SYMMETRY_H
