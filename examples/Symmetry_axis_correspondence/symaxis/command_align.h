// symaxis align A B [--out DIR]: the optimal alignment of the symmetry axes of two surfaces.
#ifndef SYMAXIS_COMMAND_ALIGN_H
#define SYMAXIS_COMMAND_ALIGN_H

#include "command_axes.h"
#include "command_info.h"
#include "common.h"
#include "output.h"
#include "render.h"

#include <CGAL/Symmetry_axis_correspondence/Axis_alignment.h>
#include <CGAL/Symmetry_axis_correspondence/Axis_descriptors.h>
#include <CGAL/Symmetry_axis_correspondence/Symmetry_axis.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/align_symmetry_axes.h>
#include <CGAL/extract_symmetry_axes.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Real_timer.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace symaxis {

namespace align_detail {

namespace SAC = CGAL::Symmetry_axis_correspondence;

// One input: mesh, report, work mesh, axes, and file vertex id of each mesh vertex.
struct Aligned_input
{
  std::string file;
  Mesh input;
  SAC::Input_report report;
  std::unique_ptr<SAC::Work_mesh<Mesh>> work;
  std::vector<SAC::Symmetry_axis<Point>> axes;
  std::vector<std::size_t> file_id; // mesh vertex -> first file vertex id using it
};

inline void load(Aligned_input& in, std::size_t target, double threshold,
                 std::vector<std::pair<std::string, double>>& timings, const std::string& tag, SAC::Wrap_mode wrap)
{
  CGAL::Real_timer timer;
  timer.start();
  in.report = SAC::read_input(in.file, in.input);
  timings.emplace_back("read " + tag, timer.time());
  timer.reset();
  // as `symaxis axes`: with no plane on a surface of higher genus, the search goes on on its
  // genus-zero wrap
  SAC::Surface_symmetry_axes<Mesh> found = naming_file(in.file, [&] {
    return SAC::extract_surface_symmetry_axes(
      in.input, SAC::parameters::number_of_work_vertices(target, SAC::parameters::wrap_mode(wrap,
                  SAC::parameters::symmetry_threshold(threshold))));
  });
  in.work = std::move(found.work_mesh);
  in.axes = std::move(found.axes);
  timings.emplace_back("work mesh and axes " + tag, timer.time());
  in.file_id = in.report.mesh_vertex_to_input_vertex;
}

} // namespace align_detail

/// The command line of `symaxis align`.
inline const Command_spec& align_spec()
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  static const Command_spec spec = [] {
    const SAC::Axis_alignment_settings d;
    Command_spec s{
      "align", "A B", "optimal alignment of the symmetry axes of two surfaces (cyclic dynamic time warping)",
      {out_option("A_to_B"), vertices_option(), wrap_option(), binary_option(), symmetry_threshold_option(),
       {"samples", "N", default_text(SAC::Axis_descriptor_settings().number_of_axis_samples),
        "samples along each axis (at least 3)"},
       {"gap", "G", default_text(d.gap_cost), "cost of a skipped sample in the alignment"},
       {"quality-exponent", "E", default_text(d.axis_quality_exponent),
        "exponent of the two axes' quality in the score (1: the paper's score)"},
       {"direction-margin", "M", default_text(d.curvature_direction_margin),
        "the other direction is taken when the curvature profiles alone align that way at a cost lower by "
        "more than this fraction (1: never)"}},
      2, 2, "writes alignment.json and alignment.ply in the output folder"};
    for (const Option& o : picture_options(true))
      s.options.push_back(o);
    return s;
  }();
  return spec;
}

inline int run_align(const std::vector<std::string>& argv)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  using align_detail::Aligned_input;
  const Arguments args(argv, align_spec());
  Pictures pictures(args);
  const std::size_t target = work_vertex_count(args);
  const SAC::Wrap_mode wrap = wrap_mode(args);
  const SAC::Axis_alignment_settings alignment_defaults;
  const long n_samples =
    args.get_integer("samples", long(SAC::Axis_descriptor_settings().number_of_axis_samples));
  if (n_samples < 3)
    throw Usage_error("--samples must be at least 3");
  const double threshold = positive_option(args, "threshold", SAC::Symmetry_axes_settings().symmetry_threshold);
  const double gap = positive_option(args, "gap", alignment_defaults.gap_cost);
  // the exponent of the two axes' quality in the score (1: the paper's score)
  const double quality_exponent =
    non_negative_option(args, "quality-exponent", alignment_defaults.axis_quality_exponent);
  const double direction_margin =
    non_negative_option(args, "direction-margin", alignment_defaults.curvature_direction_margin);
  Aligned_input a, b;
  a.file = args.positional()[0];
  b.file = args.positional()[1];
  const std::filesystem::path out_dir = output_directory(args, default_folder(a.file, b.file));

  std::vector<std::pair<std::string, double>> timings;
  align_detail::load(a, target, threshold, timings, "A", wrap);
  align_detail::load(b, target, threshold, timings, "B", wrap);
  for (const Aligned_input* in : {&a, &b})
    if (in->axes.empty()) {
      console() << "no reflective symmetry on " << in->file << " (threshold " << threshold << ")\n";
      return exit_no_symmetry;
    }

  const SAC::Axis_alignment al = SAC::align_symmetry_axes(
    *a.work, a.axes, *b.work, b.axes,
    SAC::parameters::number_of_axis_samples(
      std::size_t(n_samples),
      SAC::parameters::gap_cost(
        gap, SAC::parameters::axis_quality_exponent(
               quality_exponent, SAC::parameters::curvature_direction_margin(direction_margin)))));
  timings.insert(timings.end(), al.timings.begin(), al.timings.end());
  CGAL::Real_timer timer;
  timer.start();

  create_output_directory(out_dir);
  // both inputs side by side (B in A's pose), the aligned vertices (and their neighbours) in matching
  // colours running along the first axis, everything else grey
  {
    std::vector<std::array<int, 3>> ca(num_vertices(a.input), std::array<int, 3>{190, 190, 190});
    std::vector<std::array<int, 3>> cb(num_vertices(b.input), std::array<int, 3>{190, 190, 190});
    for (std::size_t k = 0; k < al.vertex_pairs.size(); ++k) {
      // the colour of the pair: its position along the first axis (pairs are in axis order)
      const auto c = ramp_colour(double(k) / double(std::max<std::size_t>(1, al.vertex_pairs.size())));
      paint_around(a.input, al.vertex_pairs[k].first, c, 1, ca);
      paint_around(b.input, al.vertex_pairs[k].second, c, 1, cb);
    }
    write_side_by_side_ply((out_dir / "alignment.ply").string(), a.input, b.input, ca, cb, al.vertex_pairs);
    if (pictures.enabled()) { // each axis as a tube in the colours of its pairs, from its symmetry plane
      std::vector<Axis_figure> figures(2);
      std::vector<std::size_t> pair_vertices[2];
      std::vector<Colour> pair_colours;
      for (std::size_t k = 0; k < al.vertex_pairs.size(); ++k) {
        pair_vertices[0].push_back(al.vertex_pairs[k].first);
        pair_vertices[1].push_back(al.vertex_pairs[k].second);
        pair_colours.push_back(ramp_colour(double(k) / double(std::max<std::size_t>(1, al.vertex_pairs.size()))));
      }
      const Aligned_input* inputs[2] = {&a, &b};
      const std::size_t axis[2] = {al.axis_1, al.axis_2};
      for (int i = 0; i < 2; ++i) {
        Axis_figure& f = figures[i];
        f.mesh = &inputs[i]->input;
        f.colours.assign(num_vertices(inputs[i]->input), Colour{190, 190, 190});
        if (axis[i] < inputs[i]->axes.size()) {
          f.axis = inputs[i]->axes[axis[i]].polyline;
          f.plane = inputs[i]->axes[axis[i]].plane;
        }
        f.axis_colours = nearest_colours(f.axis, inputs[i]->input, pair_vertices[i], pair_colours);
      }
      Axis_views views = axis_views(figures, al.vertex_pairs, pictures.aspect());
      pictures.add_scene(out_dir / "alignment.png", std::move(views.scene),
                         axis_views_caption({std::filesystem::path(a.file).filename().string(),
                                             std::filesystem::path(b.file).filename().string()},
                                            views.layout, "aligned symmetry axes, aligned points in one colour"));
    }
  }
  timings.emplace_back("write", timer.time());
  {
    Output_file js_file(out_dir / "alignment.json");
    std::ofstream& js = js_file.stream();
    js << "{\n  \"format_version\": " << json_format_version << ",\n  \"mesh_a\": " << json_string(a.file) << ",\n  \"mesh_b\": " << json_string(b.file)
       << ",\n  \"input_vertices\": [" << a.report.input_points.size() << ", " << b.report.input_points.size()
       << "],\n  \"work_vertices\": [" << num_vertices(a.work->mesh()) << ", " << num_vertices(b.work->mesh())
       << "],\n  \"axes\": [" << a.axes.size() << ", " << b.axes.size() << "],\n  \"axis_a\": " << al.axis_1
       << ",\n  \"axis_b\": " << al.axis_2 << ",\n  \"direction\": " << json_string(al.reversed ? "backwards" : "forwards")
       << ",\n  \"direction_turned_by_curvature\": " << (al.turned_by_curvature ? "true" : "false")
       << ",\n  \"start\": " << al.start << ",\n  \"number_of_axis_samples\": [" << al.number_of_samples_1 << ", "
       << al.number_of_samples_2 << "],\n  \"gap_cost\": " << json_number(gap) << ",\n  \"axis_quality_exponent\": "
       << json_number(quality_exponent) << ",\n  \"curvature_direction_margin\": " << json_number(direction_margin)
       << ",\n  \"cost\": "
       << json_number(al.cost) << ",\n  \"score\": " << json_number(al.score) << ",\n  \"candidates\": [";
    for (std::size_t k = 0; k < al.candidates.size(); ++k) {
      const auto& c = al.candidates[k];
      js << (k ? "," : "") << "\n    {\"axis_a\": " << c.axis_1 << ", \"axis_b\": " << c.axis_2
         << ", \"direction\": " << json_string(c.reversed ? "backwards" : "forwards") << ", \"start\": " << c.start
         << ", \"cost\": " << json_number(c.cost) << ", \"score\": " << json_number(c.score) << "}";
    }
    js << "\n  ],\n  \"sample_pairs\": [";
    for (std::size_t k = 0; k < al.sample_pairs.size(); ++k)
      js << (k ? ", " : "") << "[" << al.sample_pairs[k].first << ", " << al.sample_pairs[k].second << "]";
    js << "],\n  \"vertex_pairs\": [";
    for (std::size_t k = 0; k < al.vertex_pairs.size(); ++k)
      js << (k ? ", " : "") << "[" << a.file_id[al.vertex_pairs[k].first] << ", "
         << b.file_id[al.vertex_pairs[k].second] << "]";
    js << "],\n";
    write_timings_json(js, timings);
    js << "\n}\n";
    js_file.commit();
  }

  console() << a.file << ": " << a.axes.size() << (a.axes.size() == 1 ? " axis, " : " axes, ") << b.file << ": "
            << b.axes.size() << (b.axes.size() == 1 ? " axis" : " axes") << "\n";
  console() << "best alignment: axis " << al.axis_1 << " of A to axis " << al.axis_2 << " of B, "
            << (al.reversed ? "backwards" : "forwards") << ", start " << al.start << ", cost " << al.cost
            << ", " << al.vertex_pairs.size() << " vertex pairs\n";
  console() << "timings:\n";
  print_timings(console(), timings, "");
  console() << "wrote " << (out_dir / "alignment.json").string() << ", alignment.ply in " << out_dir.string()
            << "\n";
  pictures.draw();
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_ALIGN_H
