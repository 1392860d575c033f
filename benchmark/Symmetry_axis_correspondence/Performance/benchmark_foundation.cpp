// Time and peak memory of the foundation stages: reading, work mesh, heat-method factorisation,
// distance solves, 256 sources on 1 and 2 threads, farthest-point sampling + AGD + features.
//
// usage: benchmark_foundation [--data DIR] [--runs N] [--samples K]
//   DIR defaults to $SYMAXIS_DATA_DIR, else the folder configured in CMake (../shared/data).
//
// Every run of a mesh happens in a fresh child process (fork), so that its peak resident memory
// (getrusage ru_maxrss, sampled after each step) is that of the stages so far only. The table
// gives the median over the runs of the time of each step and of the peak memory after it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Real_timer.h>

#include <CGAL/Symmetry_axis_correspondence/Geodesic_distance_solver.h>
#include <CGAL/Symmetry_axis_correspondence/Work_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/geodesic_features.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <tbb/task_arena.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace SAC = CGAL::Symmetry_axis_correspondence;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

namespace {

const char* const step_names[] = {
  "read input",
  "work mesh (Work_mesh, 10k vertices, tolerance 0: always remeshed)",
  "heat factorisation (solver construction)",
  "one distance solve (mean of 10, after a first one)",
  "256 sources, 1 thread",
  "256 sources, 2 threads (first call: includes the 2nd thread's factorisation)",
  "256 sources, 2 threads (warm)",
  "FPS + AGD + features (K samples)",
  "CGAL class (Per_thread_cgal_solvers): factorisation",
  "CGAL class: one distance solve (mean of 10, after a first one)",
  "CGAL class: 256 sources, 1 thread",
  "CGAL class: 256 sources, 2 threads (first call: includes the 2nd factorisation)",
  "CGAL class: 256 sources, 2 threads (warm)",
};
constexpr int number_of_steps = 13;

// Per step: seconds, peak RSS in MB after the step. Also: vertices read, work-mesh vertices.
struct Run
{
  double seconds[number_of_steps];
  double peak_mb[number_of_steps];
  double vertices = 0, work_vertices = 0, features = 0;
  int ok[number_of_steps];
};

double peak_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0; // ru_maxrss is in KB on Linux
}

Run run_once(const std::string& file, std::size_t samples)
{
  Run r;
  std::fill(std::begin(r.seconds), std::end(r.seconds), 0.0);
  std::fill(std::begin(r.peak_mb), std::end(r.peak_mb), 0.0);
  std::fill(std::begin(r.ok), std::end(r.ok), 0);
  CGAL::Real_timer t;
  auto done = [&](int step) {
    r.seconds[step] = t.time();
    r.peak_mb[step] = peak_mb();
    r.ok[step] = 1;
    t.reset();
  };
  Mesh mesh;
  t.start();
  SAC::read_input(file, mesh);
  done(0);
  r.vertices = double(num_vertices(mesh));
  try {
    t.reset();
    SAC::Work_mesh<Mesh> work(mesh, SAC::parameters::work_mesh_tolerance(0.0));
    done(1);
    r.work_vertices = double(num_vertices(work.mesh()));
  } catch (const std::exception& e) {
    std::cerr << "  work mesh of " << file << ": " << e.what() << "\n";
    t.reset();
  }
  // The geodesic stages run on the mesh as read, to show how they scale with its size.
  std::unique_ptr<SAC::Geodesic_distance_solver<Mesh>> solver;
  tbb::task_arena one(1), two(2);
  one.execute([&] {
    t.reset();
    solver.reset(new SAC::Geodesic_distance_solver<Mesh>(mesh));
    done(2);
    volatile double sink = solver->distances_from(Mesh::Vertex_index(0))[1];
    t.reset();
    for (int k = 0; k < 10; ++k)
      sink = sink + solver->distances_from(Mesh::Vertex_index(Mesh::size_type(k)))[1];
    (void)sink;
    done(3);
    r.seconds[3] /= 10.0;
  });
  std::vector<std::size_t> sources;
  const std::size_t n = solver->number_of_vertices();
  for (std::size_t k = 0; k < 256; ++k)
    sources.push_back((k * n) / 256);
  one.execute([&] {
    t.reset();
    solver->distances_from_many_indices(sources);
    done(4);
  });
  two.execute([&] {
    t.reset();
    solver->distances_from_many_indices(sources);
    done(5);
    solver->distances_from_many_indices(sources);
    done(6);
  });
  one.execute([&] {
    t.reset();
    const SAC::Geodesic_features f =
      SAC::compute_geodesic_features(*solver, SAC::parameters::number_of_samples(samples));
    done(7);
    r.features = double(f.features.size());
  });
  // The same with CGAL's Surface_mesh_geodesic_distances_3 instances, for comparison (last, so
  // that its memory does not count in the rows above).
  solver.reset();
  typedef SAC::Geodesic_distance_solver<Mesh, CGAL::Heat_method_3::Intrinsic_Delaunay, CGAL::Default,
                                        SAC::Per_thread_cgal_solvers>
    Cgal_solver;
  std::unique_ptr<Cgal_solver> cgal;
  one.execute([&] {
    t.reset();
    cgal.reset(new Cgal_solver(mesh));
    done(8);
    volatile double sink = cgal->distances_from(Mesh::Vertex_index(0))[1];
    t.reset();
    for (int k = 0; k < 10; ++k)
      sink = sink + cgal->distances_from(Mesh::Vertex_index(Mesh::size_type(k)))[1];
    (void)sink;
    done(9);
    r.seconds[9] /= 10.0;
    t.reset();
    cgal->distances_from_many_indices(sources);
    done(10);
  });
  two.execute([&] {
    t.reset();
    cgal->distances_from_many_indices(sources);
    done(11);
    cgal->distances_from_many_indices(sources);
    done(12);
  });
  return r;
}

// Runs `run_once` in a child process and reads its result back through a pipe.
bool run_in_child(const std::string& file, std::size_t samples, Run& out)
{
  int fd[2];
  if (pipe(fd) != 0)
    return false;
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0)
    return false;
  if (pid == 0) {
    close(fd[0]);
    int status = EXIT_SUCCESS;
    try {
      const Run r = run_once(file, samples);
      if (write(fd[1], &r, sizeof r) != ssize_t(sizeof r))
        status = EXIT_FAILURE;
    } catch (const std::exception& e) {
      std::cerr << "  " << file << ": " << e.what() << "\n";
      status = EXIT_FAILURE;
    }
    close(fd[1]);
    _exit(status);
  }
  close(fd[1]);
  std::size_t got = 0;
  char* p = reinterpret_cast<char*>(&out);
  while (got < sizeof out) {
    const ssize_t k = read(fd[0], p + got, sizeof out - got);
    if (k <= 0)
      break;
    got += std::size_t(k);
  }
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return got == sizeof out && WIFEXITED(status) && WEXITSTATUS(status) == EXIT_SUCCESS;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string cell(double seconds, double mb)
{
  std::ostringstream s;
  if (seconds < 0.1)
    s << std::fixed << std::setprecision(1) << 1000.0 * seconds << " ms";
  else
    s << std::fixed << std::setprecision(2) << seconds << " s";
  s << " (" << std::fixed << std::setprecision(0) << mb << " MB)";
  return s.str();
}

} // namespace

int main(int argc, char** argv)
{
  std::string data;
  if (const char* env = std::getenv("SYMAXIS_DATA_DIR"))
    data = env;
#ifdef SYMAXIS_DEFAULT_DATA_DIR
  if (data.empty())
    data = SYMAXIS_DEFAULT_DATA_DIR;
#endif
  int runs = 5;
  std::size_t samples = SAC::Geodesic_feature_settings<Mesh::Vertex_index>().number_of_samples;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc)
      data = argv[++i];
    else if (a == "--runs" && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--samples" && i + 1 < argc)
      samples = std::size_t(std::max(1, std::atoi(argv[++i])));
    else {
      std::cerr << "usage: " << argv[0] << " [--data DIR] [--runs N] [--samples K]\n";
      return a == "--help" ? EXIT_SUCCESS : EXIT_FAILURE;
    }
  }
  if (data.empty() || !std::filesystem::is_directory(data)) {
    std::cout << "benchmark_foundation: data folder '" << data
              << "' not found (set SYMAXIS_DATA_DIR or pass --data DIR): nothing measured, skipping.\n";
    return EXIT_SUCCESS;
  }
  const std::vector<std::string> files = {"cgal/elephant.off", "klf11/SCAPE/Meshes/mesh000.off",
                                          "klf11/TOSCA/Meshes/david0.off"};
  std::vector<std::string> headers;
  std::vector<std::vector<std::string>> columns;
  for (const std::string& f : files) {
    const std::filesystem::path path = std::filesystem::path(data) / f;
    if (!std::filesystem::exists(path)) {
      std::cout << "benchmark_foundation: missing " << path.string() << ", skipping it.\n";
      continue;
    }
    std::vector<Run> results;
    for (int k = 0; k < runs; ++k) {
      Run r;
      if (run_in_child(path.string(), samples, r))
        results.push_back(r);
      else
        std::cerr << "  run " << k << " of " << f << " failed\n";
    }
    if (results.empty())
      continue;
    std::ostringstream h;
    h << std::filesystem::path(f).filename().string() << " (" << std::size_t(results[0].vertices) << " v";
    if (results[0].work_vertices > 0)
      h << ", work " << std::size_t(results[0].work_vertices) << " v";
    h << ")";
    headers.push_back(h.str());
    std::vector<std::string> col;
    for (int s = 0; s < number_of_steps; ++s) {
      std::vector<double> sec, mb;
      for (const Run& r : results)
        if (r.ok[s]) {
          sec.push_back(r.seconds[s]);
          mb.push_back(r.peak_mb[s]);
        }
      col.push_back(sec.empty() ? std::string("n/a") : cell(median(sec), median(mb)));
    }
    columns.push_back(col);
    std::cerr << "  " << f << ": " << results.size() << " runs, " << results[0].features
              << " AGD features\n";
  }
  if (columns.empty()) {
    std::cout << "benchmark_foundation: no mesh found in " << data << ", skipping.\n";
    return EXIT_SUCCESS;
  }
  std::cout << "Median of " << runs << " runs; time (peak resident memory of the process after the step). "
            << "Geodesic steps run on the mesh as read; K = " << samples << ".\n\n";
  std::cout << "| step |";
  for (const std::string& h : headers)
    std::cout << ' ' << h << " |";
  std::cout << "\n|---|";
  for (std::size_t i = 0; i < headers.size(); ++i)
    std::cout << "---|";
  std::cout << '\n';
  for (int s = 0; s < number_of_steps; ++s) {
    std::cout << "| " << step_names[s] << " |";
    for (const auto& col : columns)
      std::cout << ' ' << col[s] << " |";
    std::cout << '\n';
  }
  return EXIT_SUCCESS;
}
