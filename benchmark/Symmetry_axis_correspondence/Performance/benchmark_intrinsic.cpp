// Time of each step of the intrinsic symmetry axes on 10k-vertex work meshes.
//
//   benchmark_intrinsic [--data DIR] [--runs N] [MESH ...]
//
// MESH are paths under the data folder (default: four benchmark meshes, below). For each mesh
// the work mesh is built once; then, `runs` times (default 5), the conformal analysis
// (`Conformal_surface`: geodesic solver, farthest-point samples, AGD features, flattening) and
// `extract_symmetry_axes` with `Symmetry_kind_selection::intrinsic` forced, reusing it. The
// table gives the median over the runs of each step's wall-clock seconds, of the intrinsic
// axes alone and of both together, as a Markdown table.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/Conformal_surface.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>
#include <CGAL/extract_symmetry_axes.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace SAC = CGAL::Symmetry_axis_correspondence;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

namespace {

double median(std::vector<double> x)
{
  if (x.empty())
    return 0.0;
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

} // namespace

int main(int argc, char** argv)
{
  std::filesystem::path data;
  if (const char* env = std::getenv("SYMAXIS_DATA_DIR"))
    data = env;
  else
    data = SYMAXIS_DEFAULT_DATA_DIR;
  int runs = 5;
  std::vector<std::string> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc)
      data = argv[++i];
    else if (a == "--runs" && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (a.rfind("--", 0) == 0) {
      std::cerr << "usage: benchmark_intrinsic [--data DIR] [--runs N] [MESH ...]\n";
      return 1;
    } else
      meshes.push_back(a);
  }
  if (meshes.empty())
    meshes = {"klf11/SCAPE/Meshes/mesh000.off", "klf11/TOSCA/Meshes/cat0.off", "klf11/TOSCA/Meshes/gorilla1.off",
              "klf11/SHREC07/Meshes/1.off"};
  std::error_code ec;
  if (!std::filesystem::is_directory(data, ec)) {
    std::cout << "data folder " << data.string() << " absent (set SYMAXIS_DATA_DIR or --data): nothing measured\n";
    return 0;
  }
  std::cout << "median of " << runs << " runs, seconds\n\n";
  bool header = false;
  std::vector<std::string> steps;
  for (const std::string& name : meshes) {
    const std::filesystem::path file = data / name;
    if (!std::filesystem::exists(file)) {
      std::cout << "| " << name << " | missing |\n";
      continue;
    }
    Mesh input;
    SAC::read_input(file.string(), input);
    const SAC::Work_mesh<Mesh> work(input);
    std::map<std::string, std::vector<double>> times;
    std::vector<double> intrinsic, total;
    std::size_t axes_found = 0;
    for (int r = 0; r < runs; ++r) {
      CGAL::Real_timer timer;
      timer.start();
      const SAC::Conformal_surface<Mesh> surface(work.mesh());
      const double conformal = timer.time();
      timer.reset();
      std::vector<SAC::Symmetry_axis<Point>> axes;
      std::vector<std::pair<std::string, double>> t;
      SAC::extract_symmetry_axes(work, surface, std::back_inserter(axes),
                                 SAC::parameters::symmetry_kind_selection(SAC::Symmetry_kind_selection::intrinsic,
                                   SAC::parameters::timings_output(std::back_inserter(t))));
      const double axes_seconds = timer.time();
      axes_found = axes.size();
      times["conformal surface"].push_back(conformal);
      for (const auto& s : t) {
        times[s.first].push_back(s.second);
        if (std::find(steps.begin(), steps.end(), s.first) == steps.end())
          steps.push_back(s.first);
      }
      intrinsic.push_back(axes_seconds);
      total.push_back(conformal + axes_seconds);
    }
    if (!header) {
      std::cout << "| mesh | work v | axes | conformal surface";
      for (const std::string& s : steps)
        std::cout << " | " << s;
      std::cout << " | intrinsic axes (after the conformal surface) | both |\n|---|---|---|---";
      for (std::size_t k = 0; k < steps.size(); ++k)
        std::cout << "|---";
      std::cout << "|---|---|\n";
      header = true;
    }
    std::cout << std::fixed << std::setprecision(3) << "| " << name << " | " << num_vertices(work.mesh()) << " | "
              << axes_found << " | " << median(times["conformal surface"]);
    for (const std::string& s : steps)
      std::cout << " | " << median(times[s]);
    std::cout << " | " << median(intrinsic) << " | " << median(total) << " |\n" << std::flush;
  }
  return 0;
}
