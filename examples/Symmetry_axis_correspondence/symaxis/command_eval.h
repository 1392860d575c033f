// symaxis eval SOURCE TARGET MAP [ground truth] [--out DIR]: the benchmark errors of a map.
#ifndef SYMAXIS_COMMAND_EVAL_H
#define SYMAXIS_COMMAND_EVAL_H

#include "common.h"
#include "file_vertices.h"
#include "output.h"

#include <CGAL/Symmetry_axis_correspondence/Ground_truth.h>
#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_map.h>
#include <CGAL/Symmetry_axis_correspondence/evaluate_correspondence.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <CGAL/Real_timer.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

namespace symaxis {

namespace eval_detail {

namespace SAC = CGAL::Symmetry_axis_correspondence;

inline void print_summary(std::ostream& out, const char* title, const SAC::Error_summary& s)
{
  out << title << "mean " << std::setprecision(4) << s.mean << "  median " << s.median
      << "  fraction <= 0.025: " << s.fraction_below(0.025) << "  0.05: " << s.fraction_below(0.05)
      << "  0.1: " << s.fraction_below(0.1) << "  0.25: " << s.fraction_below(0.25) << "\n";
}

inline std::string json_summary(const SAC::Error_summary& s, const std::string& indent)
{
  std::ostringstream js;
  js << indent << "\"mean\": " << json_number(s.mean) << ",\n"
     << indent << "\"median\": " << json_number(s.median) << ",\n"
     << indent << "\"fraction_below\": {\"0.025\": " << json_number(s.fraction_below(0.025))
     << ", \"0.05\": " << json_number(s.fraction_below(0.05))
     << ", \"0.1\": " << json_number(s.fraction_below(0.1))
     << ", \"0.25\": " << json_number(s.fraction_below(0.25)) << "}";
  return js.str();
}

} // namespace eval_detail

/// The command line of `symaxis eval`.
inline const Command_spec& eval_spec()
{
  static const Command_spec spec{
    "eval", "SOURCE TARGET MAP", "benchmark errors of a map against ground truth (geodesic / sqrt(area))",
    {{"gt-identity", "", "", "the ground truth is the identity on vertex ids (the default when the meshes\n"
                             "have the same vertex count)"},
     {"gt-rows", "FILE", "", "rows of corresponding vertex ids, one file per mesh (0-based ids, the first\n"
                             "number of each row)", 0, 2},
     {"gt-rows-1based", "FILE", "", "the same with 1-based vertex ids (tosca_nonisometric/corres/*.vts)", 0, 2},
     {"gt-map", "FILE", "", "one target vertex per source vertex"},
     {"gt-pid", "FILE", "", "points given by face and barycentric coordinates, one file per mesh", 0, 2},
     {"sym-info", "FILE", "", "mirror pairs among the ground-truth rows: also the flip-tolerant errors"},
     {"sym-map", "FILE", "", "the target's symmetry as a vertex map: also the flip-tolerant errors"},
     {"pairs", "all|400|400-truncated", "400", "all ground-truth pairs, or 400 evenly chosen ones"},
     {"geodesics", "heat|dijkstra", "heat", "how the geodesic errors are measured"},
     {"out", "DIR", "", "write eval.json, curve.csv, errors.csv (and curve_flip_tolerant.csv) in DIR;\n"
                        "without it nothing is written", 'o'}},
    3, 3, ""};
  return spec;
}

inline int run_eval(const std::vector<std::string>& argv)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  using namespace eval_detail;
  const Arguments args(argv, eval_spec());
  std::string gt_kind;
  std::vector<std::string> gt_files;
  for (const char* k : {"gt-identity", "gt-rows", "gt-rows-1based", "gt-map", "gt-pid"})
    if (args.has(k)) {
      if (!gt_kind.empty())
        throw Usage_error("give one ground truth option");
      gt_kind = std::string(k).substr(3);
      gt_files = args.get_all(k);
      if (gt_kind == "map")
        gt_kind = "vertex_map";
      if (gt_kind == "rows-1based")
        gt_kind = "rows_1based";
      if (gt_kind == "identity")
        gt_files.clear();
    }
  const std::string pairs_option = args.get("pairs", "400");
  if (pairs_option != "all" && pairs_option != "400" && pairs_option != "400-truncated")
    throw Usage_error("--pairs expects 'all', '400' or '400-truncated', got '" + pairs_option + "'");
  const std::string geodesics = args.get("geodesics", "heat");
  if (geodesics != "heat" && geodesics != "dijkstra")
    throw Usage_error("--geodesics expects 'heat' or 'dijkstra', got '" + geodesics + "'");
  if (args.has("sym-info") && args.has("sym-map"))
    throw Usage_error("give --sym-info or --sym-map, not both");
  const std::string source_file = args.positional()[0], target_file = args.positional()[1],
                    map_file = args.positional()[2];

  CGAL::Real_timer timer;
  timer.start();
  Mesh source, target;
  const auto reports = read_two_inputs(source_file, source, target_file, target);
  const SAC::Input_report& sr = reports.first;
  const SAC::Input_report& tr = reports.second;
  const std::size_t ns = sr.number_of_input_points, nt = tr.number_of_input_points;
  if (gt_kind.empty()) {
    if (ns != nt)
      throw Usage_error("the meshes have " + std::to_string(ns) + " and " + std::to_string(nt) +
                        " vertices, so the identity ground truth does not apply: give "
                        "--gt-rows F1 F2, --gt-map FILE or --gt-pid F1 F2");
    gt_kind = "identity";
  }
  if (args.has("sym-info") && gt_kind != "rows" && gt_kind != "rows_1based" && gt_kind != "pid")
    throw Usage_error("--sym-info names rows of the --gt-rows or --gt-pid files; with a dense "
                      "ground truth give the target's symmetry with --sym-map");

  SAC::Ground_truth gt;
  if (gt_kind == "identity") {
    if (ns != nt)
      throw Usage_error("--gt-identity needs meshes of the same vertex count (" +
                        std::to_string(ns) + " and " + std::to_string(nt) + ")");
    gt = SAC::identity_ground_truth(ns);
  } else if (gt_kind == "vertex_map")
    gt = SAC::read_vertex_map_ground_truth(gt_files[0], ns, nt);
  else
    gt = SAC::read_row_ground_truth(gt_files[0], gt_files[1], ns, nt, gt_kind == "rows_1based" ? 1 : 0);
  if (args.has("sym-info"))
    SAC::read_symmetry_ground_truth(args.get("sym-info", ""), gt);
  if (args.has("sym-map"))
    SAC::read_symmetry_map(args.get("sym-map", ""), gt, nt);
  const std::size_t number_of_ground_truth_pairs = gt.size();
  if (pairs_option == "400")
    gt = SAC::evenly_chosen_pairs(gt, 400);
  else if (pairs_option == "400-truncated")
    gt = SAC::evenly_chosen_pairs(gt, 400, SAC::Index_rounding::truncated);
  // the chosen pairs in file vertex ids, and which of them are evaluated, for errors.csv
  const SAC::Ground_truth chosen = gt;
  std::vector<std::size_t> kept;
  std::size_t dropped = 0;
  gt = SAC::to_mesh_vertices(chosen, sr.input_vertex_to_mesh_vertex, tr.input_vertex_to_mesh_vertex, &dropped,
                             &kept);

  const SAC::Surface_map<Mesh> map = read_map_file(map_file, source, target, sr, tr);
  const double read_seconds = timer.time();
  timer.reset();
  const SAC::Correspondence_errors errors =
    geodesics == "heat" ? SAC::correspondence_errors(map, gt, SAC::Heat_method_geodesics())
                        : SAC::correspondence_errors(map, gt, SAC::Edge_graph_dijkstra());
  const double eval_seconds = timer.time();
  const SAC::Error_summary summary = SAC::summarize_errors(errors.errors);
  const bool flip = !errors.flip_tolerant_errors.empty();
  const SAC::Error_summary flip_summary = SAC::summarize_errors(errors.flip_tolerant_errors);

  console() << source_file << " -> " << target_file << ", map " << map_file << "\n"
            << "ground truth: " << gt_kind << ", " << number_of_ground_truth_pairs << " pairs, "
            << summary.number_of_pairs << " evaluated ("
            << (summary.number_of_pairs + dropped < number_of_ground_truth_pairs
                  ? (pairs_option == "400-truncated" ? "400 evenly chosen, truncated indices" : "400 evenly chosen")
                  : "all")
            << ")";
  if (dropped > 0)
    console() << ", " << dropped << " dropped (points no face uses)";
  console() << "\ngeodesics: " << (geodesics == "heat" ? "heat method" : "edge-graph Dijkstra")
            << ", errors / sqrt(target area) = " << std::setprecision(6) << errors.sqrt_target_area
            << "\n";
  print_summary(console(), "", summary);
  if (flip)
    print_summary(console(), "flip-tolerant: ", flip_summary);
  console() << "time: read " << std::setprecision(3) << read_seconds << " s, evaluate "
            << eval_seconds << " s\n";

  if (args.has("out")) {
    const std::filesystem::path dir = args.get("out", "");
    create_output_directory(dir);
    {
      Output_file js_file(dir / "eval.json");
      std::ofstream& js = js_file.stream();
      js << "{\n  \"format_version\": " << json_format_version << ",\n  \"source\": " << json_string(source_file) << ",\n  \"target\": "
         << json_string(target_file) << ",\n  \"map\": " << json_string(map_file)
         << ",\n  \"ground_truth\": " << json_string(gt_kind) << ",\n  \"ground_truth_files\": [";
      for (std::size_t k = 0; k < gt_files.size(); ++k)
        js << (k ? ", " : "") << json_string(gt_files[k]);
      js << "],\n  \"symmetry\": "
         << (args.has("sym-info") ? json_string(args.get("sym-info", ""))
                                  : args.has("sym-map") ? json_string(args.get("sym-map", "")) : "null")
         << ",\n  \"pairs\": " << json_string(pairs_option)
         << ",\n  \"geodesics\": " << json_string(geodesics)
         << ",\n  \"number_of_ground_truth_pairs\": " << number_of_ground_truth_pairs
         << ",\n  \"number_of_pairs\": " << summary.number_of_pairs
         << ",\n  \"sqrt_target_area\": " << json_number(errors.sqrt_target_area) << ",\n"
         << json_summary(summary, "  ");
      if (flip)
        js << ",\n  \"flip_tolerant\": {\n" << json_summary(flip_summary, "    ") << "\n  }";
      js << ",\n";
      write_timings_json(js, {{"read", read_seconds}, {"evaluate", eval_seconds}});
      js << "\n}\n";
      js_file.commit();
    }
    {
      Output_file csv_file(dir / "curve.csv");
      std::ofstream& csv = csv_file.stream();
      SAC::write_error_curve_csv(csv, summary);
      csv_file.commit();
    }
    if (flip) {
      Output_file csv_file(dir / "curve_flip_tolerant.csv");
      std::ofstream& csv = csv_file.stream();
      SAC::write_error_curve_csv(csv, flip_summary);
      csv_file.commit();
    }
    {
      Output_file csv_file(dir / "errors.csv");
      std::ofstream& csv = csv_file.stream();
      csv << "source,target,error" << (flip ? ",flip_tolerant_error" : "") << "\n" << std::setprecision(9);
      for (std::size_t k = 0; k < kept.size(); ++k) {
        const SAC::Ground_truth_pair& p = chosen.pairs[kept[k]];
        csv << p.source << "," << p.target << "," << errors.errors[k];
        if (flip)
          csv << "," << errors.flip_tolerant_errors[k];
        csv << "\n";
      }
      csv_file.commit();
    }
    console() << "wrote " << (dir / "eval.json").string() << ", curve.csv"
              << (flip ? ", curve_flip_tolerant.csv" : "") << ", errors.csv\n";
  }
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_EVAL_H
