// symaxis render IN OUT.png: a mesh file (coloured PLY included) drawn to PNG without a display.
#ifndef SYMAXIS_COMMAND_RENDER_H
#define SYMAXIS_COMMAND_RENDER_H

#include "common.h"
#include "output.h"
#include "render.h"

#include <CGAL/Symmetry_axis_correspondence/read_input.h>

#include <cctype>
#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace symaxis {

/// The command line of `symaxis render`.
inline const Command_spec& render_spec()
{
  static const Command_spec spec{"render", "IN OUT.png",
                                 "draw a mesh file (a coloured PLY included) to a PNG picture, no display needed",
                                 picture_options(false), 2, 2,
                                 "OUT must end in .png: the renderer (f3d) writes PNG only"};
  return spec;
}

inline int run_render(const std::vector<std::string>& argv)
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const Arguments args(argv, render_spec());
  const std::string in_file = args.positional()[0], png_file = args.positional()[1];
  {
    std::string out_ext = std::filesystem::path(png_file).extension().string();
    for (char& c : out_ext)
      c = char(std::tolower(static_cast<unsigned char>(c)));
    if (out_ext != ".png")
      throw Usage_error("the picture " + png_file + " must end in .png (the only format the renderer writes)");
  }
  const Render_options options = render_options(args);
  std::string ext = std::filesystem::path(in_file).extension().string();
  for (char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));

  Mesh mesh;
  SAC::read_input(in_file, mesh); // named errors for files that are not usable meshes
  // f3d reads PLY (with its vertex colours), OBJ and STL; anything else goes through a PLY copy,
  // removed on the way out
  struct Temporary_file
  {
    std::filesystem::path path;
    ~Temporary_file()
    {
      std::error_code ec;
      if (!path.empty())
        std::filesystem::remove(path, ec);
    }
  } copy;
  if (ext != ".ply" && ext != ".obj" && ext != ".stl") {
    copy.path = std::filesystem::temp_directory_path() / ("symaxis_render_" + std::to_string(::getpid()) + ".ply");
    write_coloured_ply(copy.path.string(), mesh, std::vector<std::array<int, 3>>(num_vertices(mesh), {200, 200, 200}));
  }
  render_png(copy.path.empty() ? in_file : copy.path.string(), CGAL::Polygon_mesh_processing::bbox(mesh), png_file,
             options);
  console() << "wrote " << png_file << " (" << options.width << "x" << options.height << ")\n";
  return exit_ok;
}

} // namespace symaxis

#endif // SYMAXIS_COMMAND_RENDER_H
