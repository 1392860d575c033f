// symaxis analyze: the analysis of one mesh saved to a file (or to the cache of --cache), for the
// pairs that `symaxis map --cache` and `symaxis batch --cache` map later, in any process.

#ifndef SYMAXIS_COMMAND_ANALYZE_H
#define SYMAXIS_COMMAND_ANALYZE_H

#include "analysis_cache.h"
#include "common.h"
#include "output.h"

#include <CGAL/Symmetry_axis_correspondence/Surface_analysis.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_analysis_io.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <CGAL/Real_timer.h>

#include <filesystem>
#include <iomanip>
#include <memory>
#include <string>
#include <vector>

namespace symaxis {

/// The command line of `symaxis analyze`.
inline const Command_spec& analyze_spec()
{
  static const Command_spec spec{
    "analyze", "MESH", "the analysis of MESH (work mesh, geodesics, flattening, symmetry axes) saved to a file",
    {out_option("MESH"), cache_option(), vertices_option(), wrap_option()}, 1, 1,
    "writes DIR/MESH.analysis (MESH the file's name without extension), or with --cache DIR the\n"
    "cache's file of MESH and its settings, loaded instead when it is there and valid. The file is\n"
    "binary: see the manual (saved analyses)."};
  return spec;
}

inline int run_analyze(const std::vector<std::string>& argv)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const Arguments args(argv, analyze_spec());
  const std::size_t target = work_vertex_count(args);
  const auto np = SAC::parameters::number_of_work_vertices(target, SAC::parameters::wrap_mode(wrap_mode(args)));
  if (args.has("cache") && args.has("out"))
    throw Usage_error("--out and --cache exclude each other: the cache names its files");
  const std::string file = args.positional()[0];
  CGAL::Real_timer timer;
  timer.start();
  Mesh mesh;
  SAC::read_input(file, mesh);
  if (args.has("cache")) {
    Cache_use use;
    const auto a = cached_analysis(file, mesh, args.get("cache", ""), np, &use);
    console() << file << ": " << (use.loaded ? "analysis loaded from " : "analysed and saved to ")
              << use.file.string() << " in " << std::fixed << std::setprecision(3) << use.seconds << " s"
              << std::defaultfloat << " (" << a->axes().size() << " symmetry axes)\n";
    return exit_ok;
  }
  const std::uint64_t source = file_bytes_hash(file);
  const auto a = naming_file(file, [&] { return std::make_unique<SAC::Surface_analysis<Mesh>>(mesh, np); });
  const double seconds = timer.time();
  const std::filesystem::path dir = output_directory(args, default_folder(file));
  create_output_directory(dir);
  const std::filesystem::path path = dir / (std::filesystem::path(file).stem().string() + ".analysis");
  save_analysis_file(path, *a, source);
  console() << file << ": analysed in " << std::fixed << std::setprecision(2) << seconds << " s"
            << std::defaultfloat << ", " << num_vertices(a->work_mesh().mesh()) << " work vertices, "
            << a->axes().size() << " symmetry axes; saved to " << path.string() << " ("
            << std::filesystem::file_size(path) / 1024 << " KiB)\n";
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_ANALYZE_H
