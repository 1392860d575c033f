// Pictures without a display: a mesh file (vertex colours included), or a scene built for the
// picture (picture_scenes.h), drawn to PNG by Debian's f3d, under xvfb-run when there is no X
// display, with a label at the top (f3d's file-name text). Used by `symaxis render` and by --png.
#ifndef SYMAXIS_RENDER_H
#define SYMAXIS_RENDER_H

#include "common.h"
#include "picture_scenes.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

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
  double view_angle = 30; ///< the vertical field of view, in degrees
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
    o.push_back({"png", "", "", "also draw each coloured mesh file written as a PNG beside it (needs f3d); the\n"
                                "axis pictures show each mesh from above and below, along its symmetry plane"});
  o.push_back({"size", "WIDTHxHEIGHT", std::to_string(d.width) + "x" + std::to_string(d.height), "picture size"});
  o.push_back({"view", "+X|-X|+Y|-Y|+Z|-Z|auto", d.view,
               with_png ? "the side the camera looks from; auto: along the least extent (not for the\n"
                          "axis pictures, always seen along the symmetry plane)"
                        : "the side the camera looks from; auto: along the least extent"});
  o.push_back({"up", "+X|-X|+Y|-Y|+Z|-Z|auto", d.up,
               with_png ? "the picture's up direction (not for the axis pictures)" : "the picture's up direction"});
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

namespace render_detail {

// f3d's file-name text: a fixed font of about 14.6 pixels a character and 26 a line, below a
// margin of 8, its first line behind "(1/1) "
constexpr int label_character = 15, label_line = 26, label_margin = 8;

/// `label` (lines separated by '\n') word-wrapped to a picture `width` pixels wide, at most a
/// third of `height` high: whole lines are dropped from the end, the last one (the file's name)
/// is kept; none in a picture too small for one.
inline std::vector<std::string> wrap_label(const std::string& label, int width, int height)
{
  const std::size_t columns = std::size_t(std::max(12, (width - 16) / label_character));
  std::vector<std::vector<std::string>> wrapped; // each line of the label, wrapped
  std::istringstream in(label);
  for (std::string text; std::getline(in, text);) {
    const std::size_t room = columns - (wrapped.empty() ? 6 : 0); // behind the "(1/1) " of the first
    std::vector<std::string> lines;
    std::string line;
    std::istringstream words(text);
    for (std::string word; words >> word;) {
      if (!line.empty() && line.size() + 1 + word.size() > room) {
        lines.push_back(line);
        line.clear();
      }
      for (; word.size() > room; word = word.substr(room)) // a word longer than a line is cut
        lines.push_back(word.substr(0, room));
      line += (line.empty() ? "" : " ") + word;
    }
    if (!line.empty())
      lines.push_back(line);
    if (!lines.empty())
      wrapped.push_back(lines);
  }
  const int most = (height / 3 - label_margin) / label_line;
  if (wrapped.empty() || most < 1)
    return {};
  const std::vector<std::string>& last = wrapped.back();
  std::vector<std::string> out;
  for (std::size_t i = 0; i + 1 < wrapped.size() && out.size() + wrapped[i].size() + last.size() <= std::size_t(most);
       ++i)
    out.insert(out.end(), wrapped[i].begin(), wrapped[i].end());
  out.insert(out.end(), last.end() - std::ptrdiff_t(std::min(std::size_t(most), last.size())), last.end());
  return out;
}

/// The lines of a label as a file name (f3d shows the name of the file it draws), or a plain
/// name (a scene's) without lines. Commas split f3d's file arguments, which is why the file is
/// given through its folder.
inline std::string label_file_name(const std::vector<std::string>& lines)
{
  std::string name;
  for (const std::string& line : lines)
    name += (name.empty() ? "" : "\n") + line;
  if (name.empty())
    return "picture.ply";
  for (char& c : name)
    if (c == '/' || c == '\0')
      c = '-';
  if (name[0] == '.') // not a hidden file
    name[0] = '_';
  return name.size() > 250 ? name.substr(name.size() - 250) : name; // NAME_MAX
}

/// A new empty folder for the files of one picture, removed with everything in it.
class Temporary_folder
{
public:
  Temporary_folder()
  {
    static int count = 0;
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    for (int attempt = 0; attempt < 100 && m_path.empty(); ++attempt) {
      const std::filesystem::path p =
        base / ("symaxis-picture-" + std::to_string(::getpid()) + "-" + std::to_string(count++));
      if (std::filesystem::create_directory(p, ec))
        m_path = p;
    }
    if (m_path.empty())
      throw Render_error("cannot create a temporary folder for a picture in " + base.string());
  }
  Temporary_folder(const Temporary_folder&) = delete;
  Temporary_folder& operator=(const Temporary_folder&) = delete;
  ~Temporary_folder()
  {
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
  }
  const std::filesystem::path& path() const { return m_path; }

private:
  std::filesystem::path m_path;
};

/// Writes `scene` as a binary PLY with vertex colours (quicker for f3d to read than text). \throws Render_error
inline void write_scene_ply(const std::filesystem::path& file, const Scene& scene)
{
  const std::uint16_t one = 1;
  const bool little = *reinterpret_cast<const unsigned char*>(&one) == 1;
  std::ofstream out(file, std::ios::binary);
  out << "ply\nformat binary_" << (little ? "little" : "big") << "_endian 1.0\nelement vertex " << scene.points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
         "property uchar blue\nelement face "
      << scene.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&out](auto x) { // in the machine's byte order, which the header names
    out.write(reinterpret_cast<const char*>(&x), sizeof x);
  };
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    for (double x : scene.points[i])
      put(float(x));
    for (int c : scene.colours[i])
      put(static_cast<unsigned char>(std::clamp(c, 0, 255)));
  }
  for (const auto& t : scene.triangles) {
    put(static_cast<unsigned char>(3));
    for (std::size_t v : t)
      put(std::int32_t(v));
  }
  if (!out.flush())
    throw Render_error("cannot write a picture's scene to " + file.string());
}

/// Runs f3d on `input` (a mesh file, or a folder holding one), the camera fitting `box`, and
/// `text_lines` lines of the file's name shown at the top (0: none), the box kept below them.
/// \throws Render_error when f3d is not installed or fails
inline void run_f3d(const std::string& input, const CGAL::Bbox_3& box, const std::string& png_file,
                    const Render_options& o, int text_lines)
{
  if (!have_program("f3d"))
    throw Render_error("no renderer: pictures need Debian's f3d (apt-get install f3d xvfb)");
  const bool display = std::getenv("DISPLAY") != nullptr && *std::getenv("DISPLAY") != '\0';
  if (!display && !have_program("xvfb-run"))
    throw Render_error("no display and no xvfb-run: pictures need Debian's xvfb without a display");

  const std::array<double, 3> lo = {box.xmin(), box.ymin(), box.zmin()}, hi = {box.xmax(), box.ymax(), box.zmax()};
  std::array<double, 3> extent, centre;
  for (int i = 0; i < 3; ++i) {
    extent[i] = hi[i] - lo[i];
    centre[i] = 0.5 * (lo[i] + hi[i]);
  }
  std::pair<int, int> view{0, 1}, up{1, 1};
  if (o.up != "auto")
    up = parse_axis(o.up, "up");
  if (o.view != "auto")
    view = parse_axis(o.view, "view");
  else // the least extent, across the up direction when that is given
    for (int i = 0, best = -1; i < 3; ++i)
      if ((o.up == "auto" || i != up.first) && (best < 0 || extent[i] < extent[best]))
        view.first = best = i;
  if (o.up == "auto")
    up.first = view.first == 1 ? 2 : 1;
  const int across = 3 - view.first - up.first;
  // distance at which the box fits the vertical field of view, with a margin, in the height
  // left under the text
  const double t = std::tan(0.5 * o.view_angle * 3.14159265358979 / 180.0);
  const double aspect = double(o.width) / double(o.height);
  const double text = text_lines > 0 ? double(label_margin + text_lines * label_line + 6) : 0.0;
  const double free_height = std::max(0.5, 1.0 - text / double(o.height));
  const double fit = std::max(0.5 * extent[up.first] / (t * free_height), 0.5 * extent[across] / (t * aspect));
  const double distance = 1.1 * fit + 0.5 * extent[view.first] + 1e-12;
  // the focal point raised by half the text's height: the box sits in the middle of the rest
  const double raise = (text / double(o.height)) * (1.1 * fit) * t;
  std::array<double, 3> focus = centre, vup = {0, 0, 0};
  focus[up.first] += up.second * raise;
  std::array<double, 3> eye = focus;
  eye[view.first] += view.second * distance;
  vup[up.first] = up.second;

  // run from the input's folder: a comma in f3d's file argument would split it
  std::error_code ec;
  const std::filesystem::path in = std::filesystem::absolute(input, ec);
  const std::filesystem::path png = std::filesystem::absolute(png_file, ec);
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << "cd " << quoted(in.parent_path().string()) << " && ";
  if (!display)
    cmd << "xvfb-run -a ";
  cmd << "f3d " << quoted("./" + in.filename().string()) << " " << quoted("--output=" + png.string())
      << " --resolution=" << o.width << "," << o.height << " --scalars --comp=-2 --fxaa --camera-view-angle="
      << o.view_angle << (text_lines > 0 ? " --filename" : "") << " --camera-position=" << eye[0] << ","
      << eye[1] << "," << eye[2] << " --camera-focal-point=" << focus[0] << "," << focus[1] << "," << focus[2]
      << " --camera-view-up=" << vup[0] << "," << vup[1] << "," << vup[2]
      << " >/dev/null 2>&1";
  std::filesystem::remove(png_file, ec);
  const int status = std::system(cmd.str().c_str());
  if (status != 0 || !std::filesystem::exists(png_file) || std::filesystem::file_size(png_file) == 0)
    throw Render_error("f3d could not draw " + input + " to " + png_file);
}

} // namespace render_detail

/// Draws `mesh_file` (PLY, OBJ or STL, which f3d reads; PLY vertex colours are shown as they
/// are) to `png_file`; `box` is the mesh's bounding box, for the camera. A non-empty `label`
/// (lines separated by '\n'; its last line must end in the file's extension) is written at the
/// top of the picture: the file is drawn through a link of that name in a temporary folder.
/// \throws Render_error when f3d is not installed or fails
inline void render_png(const std::string& mesh_file, const CGAL::Bbox_3& box, const std::string& png_file,
                       const Render_options& o, const std::string& label = "")
{
  if (label.empty())
    return render_detail::run_f3d(mesh_file, box, png_file, o, 0);
  const std::vector<std::string> lines = render_detail::wrap_label(label, o.width, o.height);
  if (lines.empty()) // too small a picture for text
    return render_detail::run_f3d(mesh_file, box, png_file, o, 0);
  const render_detail::Temporary_folder folder;
  std::error_code ec;
  std::filesystem::create_symlink(std::filesystem::absolute(mesh_file, ec),
                                  folder.path() / render_detail::label_file_name(lines), ec);
  if (ec)
    throw Render_error("cannot link " + mesh_file + " for its picture: " + ec.message());
  render_detail::run_f3d(folder.path().string(), box, png_file, o, int(lines.size()));
}

/// The camera the scenes of `picture_scenes.h` are built for: on +Z, +Y up, at the size of `o`,
/// from afar (a 10-degree field of view): nearly parallel rays keep the parts of a mesh nearer
/// the camera (the legs of an animal seen from below) from spreading outwards.
inline Render_options scene_camera(const Render_options& o)
{
  Render_options c = o;
  c.view = "+Z";
  c.up = "+Y";
  c.view_angle = 10;
  return c;
}

/// The pictures a subcommand draws with --png [--size WxH] [--view A] [--up A], once every other
/// file is written: each coloured mesh file it writes, drawn beside it with the extension .png,
/// or a scene built for the picture (the axis pictures), each labelled at the top.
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
  /// The pictures' width over their height.
  double aspect() const { return double(m_options.width) / double(m_options.height); }
  /// True when --view and --up are auto: a side-by-side file (`write_side_by_side_ply()`) then
  /// shows its first mesh on the left.
  bool automatic_camera() const { return m_options.view == "auto" && m_options.up == "auto"; }
  /// `mesh_file` drawn beside it with the camera of --view and --up, labelled with `caption`
  /// (lines separated by '\n'; may be empty) over the file's name.
  void add(const std::filesystem::path& mesh_file, const Mesh& geometry, const std::string& caption = "")
  {
    if (m_enabled)
      m_jobs.push_back({mesh_file, std::filesystem::path(mesh_file).replace_extension(".png"),
                        CGAL::Polygon_mesh_processing::bbox(geometry), caption, std::nullopt});
  }
  /// `scene`, built for `scene_camera()`, drawn to `png_file` (--view and --up do not apply),
  /// labelled with `caption` over the name of the file it stands for: `png_file` with the
  /// extension .ply.
  void add_scene(const std::filesystem::path& png_file, Scene scene, const std::string& caption)
  {
    if (m_enabled) {
      const CGAL::Bbox_3 box = scene.bbox();
      m_jobs.push_back({std::filesystem::path(png_file).replace_extension(".ply"), png_file, box, caption,
                        std::move(scene)});
    }
  }
  /// Draws them all, then throws Render_error if any could not be drawn.
  void draw() const
  {
    std::string failed;
    for (const Job& job : m_jobs) {
      const std::string label = (job.caption.empty() ? "" : job.caption + "\n") + job.file.filename().string();
      try {
        if (job.scene) { // the scene's file, named as the label, alone in a temporary folder
          const Render_options camera = scene_camera(m_options);
          const std::vector<std::string> lines = render_detail::wrap_label(label, camera.width, camera.height);
          const render_detail::Temporary_folder folder;
          render_detail::write_scene_ply(folder.path() / render_detail::label_file_name(lines), *job.scene);
          render_detail::run_f3d(folder.path().string(), job.box, job.png.string(), camera, int(lines.size()));
        } else
          render_png(job.file.string(), job.box, job.png.string(), m_options, label);
        console() << "  drew " << job.png.string() << "\n";
      } catch (const Render_error& e) {
        failed = e.what();
      }
    }
    if (!failed.empty())
      throw Render_error(failed);
  }

private:
  struct Job
  {
    std::filesystem::path file, png; // the file drawn (or stood for by the scene), the picture
    CGAL::Bbox_3 box;
    std::string caption;
    std::optional<Scene> scene;
  };
  bool m_enabled;
  Render_options m_options;
  std::vector<Job> m_jobs;
};

} // namespace symaxis

#endif // SYMAXIS_RENDER_H
