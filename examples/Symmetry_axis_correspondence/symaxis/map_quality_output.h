// The quality of a map as `symaxis map` and `symaxis quality` write it: the "quality" object of
// summary.json, vertex_quality.txt (one value per file vertex of the source), quality.ply (the
// source coloured by it, drawn as quality.png with --png) and the verdict line of the report.
#ifndef SYMAXIS_MAP_QUALITY_OUTPUT_H
#define SYMAXIS_MAP_QUALITY_OUTPUT_H

#include "common.h"
#include "file_vertices.h"
#include "output.h"
#include "render.h"

#include <CGAL/Symmetry_axis_correspondence/Map_quality.h>
#include <CGAL/Symmetry_axis_correspondence/Pair_plausibility.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_correspondence.h>

#include <CGAL/Real_timer.h>

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace symaxis {

namespace SAC = CGAL::Symmetry_axis_correspondence;

// The quality of one map, as written.
struct Map_quality_report
{
  SAC::Map_quality quality;                          // measured on the work meshes (or the inputs)
  std::optional<SAC::Pair_plausibility> plausibility; // the pair's checks, when measured
  std::vector<double> vertex_quality;                // per vertex of the source mesh (mesh order)
  std::string measured_on;                           // "work meshes" or "input meshes"
};

// --strict: a failed verdict exits with exit_failed_verdict
inline Option strict_option()
{
  return {"strict", "", "", "exit with code 7 when the map's verdict is 'failed' (the outputs are written)"};
}

// The "quality" object of summary.json.
inline std::string quality_json(const Map_quality_report& r, const std::string& indent = "  ")
{
  const SAC::Map_quality& q = r.quality;
  std::ostringstream js;
  const std::string in = indent + "  ";
  js << "{\n"
     << in << "\"verdict\": " << json_string(SAC::map_verdict_name(q.verdict)) << ",\n"
     << in << "\"reasons\": [";
  for (std::size_t k = 0; k < q.reasons.size(); ++k)
    js << (k ? ", " : "") << json_string(q.reasons[k]);
  js << "],\n"
     << in << "\"score\": " << json_number(q.score) << ",\n"
     << in << "\"distortion\": " << json_number(q.distortion) << ",\n"
     << in << "\"coverage\": " << json_number(q.coverage) << ",\n"
     << in << "\"maximum_area_ratio\": " << json_number(q.maximum_area_ratio) << ",\n"
     << in << "\"flipped_fraction\": " << json_number(q.flipped_fraction) << ",\n"
     << in << "\"reverse_distance\": " << (q.reverse_distance ? json_number(*q.reverse_distance) : "null") << ",\n"
     << in << "\"axis_alignment_distance\": "
     << (q.landmark_distance ? json_number(*q.landmark_distance) : "null") << ",\n";
  if (r.plausibility) {
    const SAC::Pair_plausibility& p = *r.plausibility;
    js << in << "\"shape_distance\": " << json_number(p.shape_distance) << ",\n"
       << in << "\"work_mesh_deviation\": [" << json_number(p.work_mesh_deviation[0]) << ", "
       << json_number(p.work_mesh_deviation[1]) << "],\n"
       << in << "\"feature_counts\": [" << p.feature_counts[0] << ", " << p.feature_counts[1] << "],\n"
       << in << "\"paired_feature_fraction\": "
       << (p.paired_feature_fraction ? json_number(*p.paired_feature_fraction) : "null") << ",\n";
  } else
    js << in << "\"shape_distance\": null,\n"
       << in << "\"work_mesh_deviation\": null,\n"
       << in << "\"feature_counts\": null,\n"
       << in << "\"paired_feature_fraction\": null,\n";
  js << in << "\"measured_on\": " << json_string(r.measured_on) << ",\n"
     << in << "\"number_of_samples\": " << q.number_of_samples << "\n"
     << indent << "}";
  return js.str();
}

// The verdict line first in the report of a map: "verdict: doubtful (reason; reason)".
inline void print_verdict(const SAC::Map_quality& q)
{
  console() << "verdict: " << SAC::map_verdict_name(q.verdict) << ", quality score " << format("%.2f", q.score);
  for (std::size_t k = 0; k < q.reasons.size(); ++k)
    console() << (k ? "; " : " (") << q.reasons[k];
  console() << (q.reasons.empty() ? "" : ")") << "\n";
}

// The colour of a vertex quality in [0, 1]: blue reliable (1) ... red unreliable (0).
inline std::array<int, 3> quality_colour(double quality) { return ramp_colour(1.0 - quality); }

// vertex_quality.txt (one value per file vertex of the source) and quality.ply (the source
// coloured by it, with the value as a vertex property), drawn as quality.png with --png.
inline void write_quality_files(const std::filesystem::path& out_dir, const Map_quality_report& r,
                                const SAC::Input_report& report_a, const Mesh& mesh_a, const std::string& source_name,
                                Pictures& pictures)
{
  write_output_file(out_dir / "vertex_quality.txt", [&](std::ostream& out) {
    out << std::setprecision(6);
    for (std::size_t i = 0; i < report_a.input_points.size(); ++i)
      out << r.vertex_quality[mesh_vertex_of_file_vertex(report_a, mesh_a, i)] << '\n';
  });
  std::vector<std::array<int, 3>> colours(r.vertex_quality.size());
  for (std::size_t v = 0; v < colours.size(); ++v)
    colours[v] = quality_colour(r.vertex_quality[v]);
  write_coloured_ply((out_dir / "quality.ply").string(), mesh_a, colours, &r.vertex_quality);
  pictures.add(out_dir / "quality.ply", mesh_a,
               source_name + ": quality of the map per vertex, " + SAC::map_verdict_name(r.quality.verdict) +
                 "\nblue reliable (1), cyan, yellow, red unreliable (0)");
}

// The reliability of each vertex of the source mesh from the per-vertex quality on its work mesh
// (`Work_mesh::carry_to_input()`), clamped to [0, 1].
template <class Work>
std::vector<double> quality_on_input(const Work& work, const std::vector<double>& on_work)
{
  std::vector<std::array<double, 1>> values(on_work.size());
  for (std::size_t v = 0; v < on_work.size(); ++v)
    values[v][0] = on_work[v];
  const std::vector<std::array<double, 1>> carried = work.carry_to_input(values);
  std::vector<double> out(carried.size());
  for (std::size_t i = 0; i < carried.size(); ++i)
    out[i] = std::min(1.0, std::max(0.0, carried[i][0]));
  return out;
}

// The quality of `work_map`, between the work meshes `wa` (analysed by `sa`) and `wb`
// (analysed by `sb`), with its consistency with `reverse` when given, its agreement with the axis
// correspondences `axis_pairs` (work vertices of A and B) of the symmetry-axis method when given,
// and the checks of the pair.
inline Map_quality_report work_map_quality(const SAC::Work_mesh<Mesh>& wa, const SAC::Conformal_surface<Mesh>& sa,
                                           const SAC::Work_mesh<Mesh>& wb, const SAC::Conformal_surface<Mesh>& sb,
                                           const SAC::Surface_map<Mesh>& work_map,
                                           const SAC::Surface_map<Mesh>* reverse,
                                           std::optional<double> paired_feature_fraction,
                                           const std::vector<std::pair<std::size_t, std::size_t>>& axis_pairs = {})
{
  CGAL::Real_timer timer;
  timer.start();
  const SAC::Map_quality_evaluator<Mesh> evaluator(sa.solver(), sa.features().samples, sb.solver());
  Map_quality_report r;
  r.quality = evaluator.evaluate(work_map, reverse, axis_pairs);
  // the landmarks here are the aligned axes: the reason says so
  for (std::string& reason : r.quality.reasons)
    if (reason.rfind("the map sends the landmarks", 0) == 0)
      reason = format("the map sends the symmetry axis %.3f sqrt(area) away from where the axis alignment puts it",
                      *r.quality.landmark_distance);
  r.plausibility = SAC::measure_pair_plausibility(wa, sa, wb, sb);
  r.plausibility->paired_feature_fraction = paired_feature_fraction;
  SAC::judge_pair_plausibility(*r.plausibility, r.quality);
  r.vertex_quality = quality_on_input(wa, r.quality.vertex_quality);
  r.measured_on = "work meshes";
  r.quality.evaluation_seconds = timer.time(); // everything above, preparation included
  r.quality.preparation_seconds = 0;
  return r;
}

// The feature pairs of a symmetry-axis map over the smaller number of features, or none when a
// surface has none.
inline std::optional<double> paired_feature_fraction(const SAC::Surface_correspondence<Mesh>& c)
{
  const std::size_t fewer = std::min(c.features_1.size(), c.features_2.size());
  if (std::max(c.features_1.size(), c.features_2.size()) == 0)
    return std::nullopt;
  return fewer == 0 ? 0.0 : std::min(1.0, double(c.feature_pairs.size()) / double(fewer));
}

} // namespace symaxis

#endif // SYMAXIS_MAP_QUALITY_OUTPUT_H
