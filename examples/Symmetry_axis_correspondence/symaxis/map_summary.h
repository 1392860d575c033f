// The summary.json of `symaxis map`: what was found and kept, in file vertex ids (its schema is
// doc/Symmetry_axis_correspondence/schemas/summary.schema.json).
#ifndef SYMAXIS_MAP_SUMMARY_H
#define SYMAXIS_MAP_SUMMARY_H

#include "common.h"
#include "file_vertices.h"
#include "output.h"

#include <CGAL/Symmetry_axis_correspondence/Blended_map.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_correspondence.h>

#include <filesystem>
#include <sstream>
#include <string>

namespace symaxis {

namespace SAC = CGAL::Symmetry_axis_correspondence;

// The two surfaces of one direction of a map, as read.
struct Mapped_pair
{
  std::string file_a, file_b;
  const Mesh& mesh_a;
  const SAC::Input_report& report_a;
  const Mesh& mesh_b;
  const SAC::Input_report& report_b;
  std::string stem_a() const { return std::filesystem::path(file_a).stem().string(); }
  std::string stem_b() const { return std::filesystem::path(file_b).stem().string(); }
  /// the coloured PLY files of A and B: NAME.colored.ply, or NAME.source.colored.ply and
  /// NAME.target.colored.ply when both files have one NAME
  std::string coloured_file_a() const { return stem_a() + (stem_a() == stem_b() ? ".source" : "") + ".colored.ply"; }
  std::string coloured_file_b() const { return stem_b() + (stem_a() == stem_b() ? ".target" : "") + ".colored.ply"; }
  Mapped_pair reversed() const { return {file_b, file_a, mesh_b, report_b, mesh_a, report_a}; }
};

// the first fields of summary.json: format, kept and requested method, meshes
inline void write_summary_head(std::ostream& js, const Mapped_pair& p, const std::string& kept,
                               const std::string& requested, std::size_t work_a, std::size_t work_b)
{
  js << "{\n  \"format_version\": " << json_format_version << ",\n  \"method\": " << json_string(kept)
     << ",\n  \"requested_method\": " << json_string(requested) << ",\n  \"source\": " << json_string(p.file_a)
     << ",\n  \"target\": " << json_string(p.file_b) << ",\n  \"source_vertices\": " << p.report_a.input_points.size()
     << ",\n  \"target_vertices\": " << p.report_b.input_points.size() << ",\n  \"work_vertices\": [" << work_a
     << ", " << work_b << "]";
}

// the last fields of summary.json: the quality object (`quality_json()`), the deprecated
// map_method, the timings
inline void write_summary_tail(std::ostream& js, const std::string& kept, const std::string& quality,
                               const Timings& timings)
{
  js << ",\n  \"quality\": " << quality << ",\n  \"map_method\": " << json_string(kept) << ",\n";
  write_timings_json(js, timings);
  js << "\n}\n";
}

/// The summary.json of a Blended Intrinsic Maps run.
inline std::string bim_summary_json(const Mapped_pair& p, const SAC::Blended_map<Mesh>& result,
                                    const std::string& quality, const Timings& timings)
{
  std::ostringstream js;
  const std::vector<std::size_t>& ids_a = file_ids(p.report_a, p.mesh_a);
  const std::vector<std::size_t>& ids_b = file_ids(p.report_b, p.mesh_b);
  // a triplet of input vertices in file vertex ids
  auto triplet_ids = [&](const std::array<std::size_t, 3>& t, const std::vector<std::size_t>& ids) {
  std::string s = "[";
  for (int k = 0; k < 3; ++k)
    s += (k ? ", " : "") + std::to_string(ids[t[k]]);
  return s + "]";
  };
  write_summary_head(js, p, "bim", "bim", result.number_of_work_vertices[0], result.number_of_work_vertices[1]);
  js << ",\n  \"number_of_candidate_triplets\": " << result.number_of_candidate_triplets
     << ",\n  \"number_of_candidate_maps\": " << result.number_of_evaluated_maps
     << ",\n  \"refitted_extremities\": " << result.number_of_refitted_extremities
     << ",\n  \"isometric_distortion\": " << json_number(result.isometric_distortion)
     << ",\n  \"mean_confidence\": " << json_number(result.mean_confidence)
     << ",\n  \"confidence\": " << json_number(result.mean_confidence) << ",\n  \"blended\": [";
  for (std::size_t k = 0; k < result.blended_triplets.size(); ++k)
    js << (k ? "," : "") << "\n    {\"source\": " << triplet_ids(result.blended_triplets[k].source, ids_a)
       << ", \"target\": " << triplet_ids(result.blended_triplets[k].target, ids_b)
       << ", \"confidence\": " << json_number(result.blended_confidences[k]) << "}";
  js << "\n  ]";
  write_summary_tail(js, "bim", quality, timings);
  return js.str();
}

/// The summary.json of a symmetry-axis run (the map kept may be the Blended Intrinsic Maps one).
inline std::string symaxis_summary_json(const Mapped_pair& p, const SAC::Surface_analysis<Mesh>& a,
                                        const SAC::Surface_analysis<Mesh>& b,
                                        const SAC::Surface_correspondence<Mesh>& result, std::size_t given_axis_pairs,
                                        std::size_t given_feature_pairs, const std::string& quality,
                                        const Timings& timings)
{
  std::ostringstream js;
  const std::vector<std::size_t>& ids_a = file_ids(p.report_a, p.mesh_a);
  const std::vector<std::size_t>& ids_b = file_ids(p.report_b, p.mesh_b);
  const SAC::Axis_alignment& al = result.alignment;
  const std::string kept =
    result.method == SAC::Correspondence_method::blended_intrinsic_maps ? "bim" : "symaxis";
  write_summary_head(js, p, kept, "symaxis", num_vertices(a.work_mesh().mesh()), num_vertices(b.work_mesh().mesh()));
  js << ",\n  \"axes\": [" << a.axes().size() << ", " << b.axes().size() << "],\n  \"axis_a\": " << al.axis_1
     << ",\n  \"axis_b\": " << al.axis_2 << ",\n  \"axis_kinds\": ["
     << json_string(a.axes()[al.axis_1].kind == SAC::Symmetry_kind::extrinsic ? "extrinsic" : "intrinsic") << ", "
     << json_string(b.axes()[al.axis_2].kind == SAC::Symmetry_kind::extrinsic ? "extrinsic" : "intrinsic")
     << "],\n  \"direction\": " << json_string(al.reversed ? "backwards" : "forwards")
     << ",\n  \"direction_turned_by_curvature\": " << (al.turned_by_curvature ? "true" : "false")
     << ",\n  \"alignment_cost\": " << json_number(al.cost) << ",\n  \"given_axis_pairs\": " << given_axis_pairs
     << ",\n  \"given_feature_pairs\": " << given_feature_pairs
     << ",\n  \"number_of_axis_correspondences\": " << al.vertex_pairs.size()
     << ",\n  \"number_of_features\": [" << result.features_1.size() << ", " << result.features_2.size()
     << "],\n  \"number_of_feature_correspondences\": " << result.feature_pairs.size()
     << ",\n  \"feature_correspondences\": [";
  for (std::size_t k = 0; k < result.feature_pairs.size(); ++k)
    js << (k ? ", " : "") << "{\"source\": " << ids_a[result.features_1[result.feature_pairs[k].first].vertex]
       << ", \"target\": " << ids_b[result.features_2[result.feature_pairs[k].second].vertex]
       << ", \"cost\": " << json_number(result.feature_pair_costs[k]) << "}";
  js << "],\n  \"axis_correspondences\": [";
  for (std::size_t k = 0; k < al.vertex_pairs.size(); ++k)
    js << (k ? ", " : "") << "[" << ids_a[al.vertex_pairs[k].first] << ", " << ids_b[al.vertex_pairs[k].second]
       << "]";
  js << "],\n  \"number_of_triplets\": " << result.number_of_triplets
     << ",\n  \"number_of_blended_maps\": " << result.blended_work_triplets.size()
     << ",\n  \"confidence\": " << json_number(result.confidence)
     << ",\n  \"symmetry_axis_confidence\": " << json_number(result.symmetry_axis_confidence)
     << ",\n  \"bim_confidence\": "
     << (result.blended_intrinsic_map_confidence < 0 ? std::string("null")
                                                     : json_number(result.blended_intrinsic_map_confidence))
     << ",\n  \"map_disagreement\": "
     << (result.map_disagreement < 0 ? std::string("null") : json_number(result.map_disagreement));
  write_summary_tail(js, kept, quality, timings);
  return js.str();
}

} // namespace symaxis

#endif // SYMAXIS_MAP_SUMMARY_H
