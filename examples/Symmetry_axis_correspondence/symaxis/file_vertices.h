// Vertex ids of the input files: the package's readers may merge duplicate points, drop points no
// face uses and split non-manifold vertices, and every file the CLI reads or writes names the
// file's vertices, not the repaired mesh's.
#ifndef SYMAXIS_FILE_VERTICES_H
#define SYMAXIS_FILE_VERTICES_H

#include "common.h"

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>
#include <CGAL/Symmetry_axis_correspondence/Surface_map.h>
#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace symaxis {

namespace SAC = CGAL::Symmetry_axis_correspondence;

/// The file vertex id of every mesh vertex (for a split copy of a non-manifold vertex, its original's)
inline const std::vector<std::size_t>& file_ids(const SAC::Input_report& report, const Mesh&)
{
  return report.mesh_vertex_to_input_vertex;
}

/// The mesh vertex of file vertex i (the nearest one for a point no face uses)
inline std::size_t mesh_vertex_of_file_vertex(const SAC::Input_report& report, const Mesh& mesh, std::size_t i)
{
  const std::size_t v = report.input_vertex_to_mesh_vertex[i];
  if (v != SAC::Input_report::no_vertex)
    return v;
  const Point p(report.input_points[i][0], report.input_points[i][1], report.input_points[i][2]);
  std::size_t best = 0;
  double bd = std::numeric_limits<double>::infinity();
  for (auto u : mesh.vertices()) {
    const double d = CGAL::squared_distance(mesh.point(u), p);
    if (d < bd) {
      bd = d;
      best = u.idx();
    }
  }
  return best;
}

/// Reads a map file (map.txt, or one target vertex per line). Its ids are those of the files (BIM
/// writes file ids); read_input() may have merged or dropped points, so they are carried to the
/// meshes.
inline SAC::Surface_map<Mesh> read_map_file(const std::string& file, const Mesh& source,
                                            const Mesh& target, const SAC::Input_report& sr,
                                            const SAC::Input_report& tr)
{
  std::ifstream in(file);
  if (!in)
    throw SAC::Input_error(file, SAC::Input_problem::missing_file, "cannot open the map file");
  return SAC::read_surface_map(in, source, target, sr.input_vertex_to_mesh_vertex,
                               tr.input_vertex_to_mesh_vertex, file);
}

} // namespace symaxis

#endif // SYMAXIS_FILE_VERTICES_H
