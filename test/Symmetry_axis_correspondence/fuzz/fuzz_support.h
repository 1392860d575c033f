// Shared by the fuzz targets: the mesh type, and the input bytes as a file (read_input() reads
// files only).
#ifndef SYMAXIS_FUZZ_SUPPORT_H
#define SYMAXIS_FUZZ_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <unistd.h>

namespace symaxis_fuzz {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace SAC = CGAL::Symmetry_axis_correspondence;

/// Writes `data` to this process's scratch file of extension `ext` (in /dev/shm when it exists,
/// so that the writes cost no disk) and returns its path.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& ext)
{
  static const std::string dir = std::filesystem::is_directory("/dev/shm")
                                   ? std::string("/dev/shm")
                                   : std::filesystem::temp_directory_path().string();
  const std::string file = dir + "/symaxis_fuzz_" + std::to_string(getpid()) + "." + ext;
  // removed when the process ends normally (left after a crash, with the crash input)
  struct Remove
  {
    std::string file;
    ~Remove() { std::remove(file.c_str()); }
  };
  static thread_local std::map<std::string, Remove> scratch;
  scratch.emplace(ext, Remove{file});
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", file.c_str());
    std::abort();
  }
  return file;
}

/// Aborts (a crash for libFuzzer) when `ok` is false: a broken promise of the reader.
inline void require(bool ok, const char* what)
{
  if (!ok) {
    std::fprintf(stderr, "broken invariant: %s\n", what);
    std::abort();
  }
}

/// Reads `data` as a file of extension `ext`; only Input_error may be thrown (any other
/// exception escapes and is a crash). Checks what the report promises on success.
inline bool read(const std::uint8_t* data, std::size_t size, const std::string& ext, Mesh& mesh,
                 SAC::Input_report* out = nullptr)
{
  const std::string file = write_input(data, size, ext);
  SAC::Input_report report;
  try {
    report = SAC::read_input(file, mesh);
  } catch (const SAC::Input_error&) {
    return false;
  }
  require(mesh.is_valid(false), "the mesh is valid");
  require(num_faces(mesh) > 0 && report.area > 0, "a mesh with faces and area");
  require(report.input_vertex_to_mesh_vertex.size() == report.number_of_input_points, "one id per file point");
  require(report.mesh_vertex_to_input_vertex.size() == num_vertices(mesh), "one file id per mesh vertex");
  for (std::size_t id : report.mesh_vertex_to_input_vertex)
    require(id < report.number_of_input_points, "file ids in range");
  for (std::size_t v : report.input_vertex_to_mesh_vertex)
    require(v == SAC::Input_report::no_vertex || v < num_vertices(mesh), "mesh ids in range");
  for (const Point& p : mesh.points())
    require(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()), "finite points");
  if (out != nullptr)
    *out = std::move(report);
  return true;
}

} // namespace symaxis_fuzz

#endif // SYMAXIS_FUZZ_SUPPORT_H
