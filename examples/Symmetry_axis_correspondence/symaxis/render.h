// Pictures without a display: a mesh file (vertex colours included) drawn to PNG by Debian's f3d,
// under xvfb-run when there is no X display. Used by `symaxis render` and by --png.
#ifndef SYMAXIS_RENDER_H
#define SYMAXIS_RENDER_H

#include "common.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace symaxis {

/// The renderer is missing or failed (exit code 5).
struct Render_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Picture size and camera. `view` is the side the camera looks from and `up` the picture's up
/// direction, each "+X", "-X", "+Y", "-Y", "+Z", "-Z", or "auto": the camera then looks along
/// the axis of least extent (the widest silhouette: the side of an animal, the front of a
/// person, both meshes of a side-by-side file), with +Y up, or +Z when looking along Y.
struct Render_options
{
  int width = 1200, height = 800;
  std::string view = "auto", up = "auto";
};

namespace render_detail {

// "+X" -> (0, +1), "-Z" -> (2, -1)
inline std::pair<int, int> parse_axis(const std::string& s, const char* what)
{
  if (s.size() == 2 && (s[0] == '+' || s[0] == '-')) {
    const char c = char(std::toupper(static_cast<unsigned char>(s[1])));
    if (c >= 'X' && c <= 'Z')
      return {c - 'X', s[0] == '+' ? 1 : -1};
  }
  throw Usage_error(std::string("--") + what + " expects +X, -X, +Y, -Y, +Z, -Z or auto, got '" + s + "'");
}

inline std::string quoted(const std::string& s)
{
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline bool have_program(const char* name)
{
  return std::system(("command -v " + std::string(name) + " >/dev/null 2>&1").c_str()) == 0;
}

} // namespace render_detail

/// Checks the options (throws Usage_error) before any long computation.
inline void check_render_options(const Render_options& o)
{
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
    throw Usage_error("--size expects WIDTHxHEIGHT between 16 and 8192");
  if (o.view != "auto")
    render_detail::parse_axis(o.view, "view");
  if (o.up != "auto")
    render_detail::parse_axis(o.up, "up");
  if (o.view != "auto" && o.up != "auto" &&
      render_detail::parse_axis(o.view, "view").first == render_detail::parse_axis(o.up, "up").first)
    throw Usage_error("--view and --up must be different axes");
}

/// --size, --view and --up (with --png first when `with_png` is set: the commands that draw
/// pictures of their outputs on request).
inline std::vector<Option> picture_options(bool with_png)
{
  const Render_options d;
  std::vector<Option> o;
  if (with_png)
    o.push_back({"png", "", "", "also draw each coloured mesh file written as a PNG beside it (needs f3d)"});
  o.push_back({"size", "WIDTHxHEIGHT", std::to_string(d.width) + "x" + std::to_string(d.height), "picture size"});
  o.push_back({"view", "+X|-X|+Y|-Y|+Z|-Z|auto", d.view,
               "the side the camera looks from; auto: along the least extent"});
  o.push_back({"up", "+X|-X|+Y|-Y|+Z|-Z|auto", d.up, "the picture's up direction"});
  return o;
}

/// Parses --size WIDTHxHEIGHT, --view and --up into `o`.
inline Render_options render_options(const Arguments& args)
{
  Render_options o;
  if (args.has("size")) {
    const std::string s = args.get("size", "");
    int w = 0, h = 0;
    char x = 0, extra = 0;
    std::istringstream in(s);
    if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra))
      throw Usage_error("--size expects WIDTHxHEIGHT, got '" + s + "'");
    o.width = w;
    o.height = h;
  }
  o.view = args.get("view", "auto");
  o.up = args.get("up", "auto");
  check_render_options(o);
  return o;
}

/// Draws `mesh_file` (PLY, OBJ or STL, which f3d reads; PLY vertex colours are shown as they
/// are) to `png_file`; `box` is the mesh's bounding box, for the camera.
/// \throws Render_error when f3d is not installed or fails
inline void render_png(const std::string& mesh_file, const CGAL::Bbox_3& box, const std::string& png_file,
                       const Render_options& o)
{
  using render_detail::quoted;
  if (!render_detail::have_program("f3d"))
    throw Render_error("no renderer: pictures need Debian's f3d (apt-get install f3d xvfb)");
  const bool display = std::getenv("DISPLAY") != nullptr && *std::getenv("DISPLAY") != '\0';
  if (!display && !render_detail::have_program("xvfb-run"))
    throw Render_error("no display and no xvfb-run: pictures need Debian's xvfb without a display");

  const std::array<double, 3> lo = {box.xmin(), box.ymin(), box.zmin()}, hi = {box.xmax(), box.ymax(), box.zmax()};
  std::array<double, 3> extent, centre;
  for (int i = 0; i < 3; ++i) {
    extent[i] = hi[i] - lo[i];
    centre[i] = 0.5 * (lo[i] + hi[i]);
  }
  std::pair<int, int> view{0, 1}, up{1, 1};
  if (o.up != "auto")
    up = render_detail::parse_axis(o.up, "up");
  if (o.view != "auto")
    view = render_detail::parse_axis(o.view, "view");
  else // the least extent, across the up direction when that is given
    for (int i = 0, best = -1; i < 3; ++i)
      if ((o.up == "auto" || i != up.first) && (best < 0 || extent[i] < extent[best]))
        view.first = best = i;
  if (o.up == "auto")
    up.first = view.first == 1 ? 2 : 1;
  const int across = 3 - view.first - up.first;
  // distance at which the box fits a 30-degree vertical field of view, with a margin
  const double t = std::tan(15.0 * 3.14159265358979 / 180.0);
  const double aspect = double(o.width) / double(o.height);
  const double fit = std::max(0.5 * extent[up.first] / t, 0.5 * extent[across] / (t * aspect));
  const double distance = 1.1 * fit + 0.5 * extent[view.first] + 1e-12;
  std::array<double, 3> eye = centre, vup = {0, 0, 0};
  eye[view.first] += view.second * distance;
  vup[up.first] = up.second;

  std::ostringstream cmd;
  cmd.precision(17);
  if (!display)
    cmd << "xvfb-run -a ";
  cmd << "f3d " << quoted(mesh_file) << " " << quoted("--output=" + png_file) << " --resolution=" << o.width << ","
      << o.height << " --scalars --comp=-2 --fxaa --camera-view-angle=30"
      << " --camera-position=" << eye[0] << "," << eye[1] << "," << eye[2] << " --camera-focal-point=" << centre[0]
      << "," << centre[1] << "," << centre[2] << " --camera-view-up=" << vup[0] << "," << vup[1] << "," << vup[2]
      << " >/dev/null 2>&1";
  std::error_code ec;
  std::filesystem::remove(png_file, ec);
  const int status = std::system(cmd.str().c_str());
  if (status != 0 || !std::filesystem::exists(png_file) || std::filesystem::file_size(png_file) == 0)
    throw Render_error("f3d could not draw " + mesh_file + " to " + png_file);
}

/// The pictures a subcommand draws with --png [--size WxH] [--view A] [--up A]: each coloured
/// mesh file it writes, drawn beside it with the extension .png once every other file is written.
class Pictures
{
public:
  explicit Pictures(const Arguments& args)
    : m_enabled(args.has("png"))
  {
    if (m_enabled)
      m_options = render_options(args);
  }
  bool enabled() const { return m_enabled; }
  void add(const std::filesystem::path& mesh_file, const Mesh& geometry)
  {
    if (m_enabled)
      m_files.emplace_back(mesh_file, CGAL::Polygon_mesh_processing::bbox(geometry));
  }
  /// Draws them all, then throws Render_error if any could not be drawn.
  void draw() const
  {
    std::string failed;
    for (const auto& [file, box] : m_files) {
      const std::filesystem::path png = std::filesystem::path(file).replace_extension(".png");
      try {
        render_png(file.string(), box, png.string(), m_options);
        console() << "  drew " << png.string() << "\n";
      } catch (const Render_error& e) {
        failed = e.what();
      }
    }
    if (!failed.empty())
      throw Render_error(failed);
  }

private:
  bool m_enabled;
  Render_options m_options;
  std::vector<std::pair<std::filesystem::path, CGAL::Bbox_3>> m_files;
};

} // namespace symaxis

#endif // SYMAXIS_RENDER_H
