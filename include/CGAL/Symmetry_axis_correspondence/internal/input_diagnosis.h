// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_INPUT_DIAGNOSIS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_INPUT_DIAGNOSIS_H

// When CGAL's reader rejects a text file it does not say why. This scanner reads OFF, OBJ and
// ASCII PLY files token by token to name the first offending line: a NaN or infinite coordinate,
// a face index out of range, a face with fewer than three vertices, a truncated file. The checks
// at the end run before CGAL reads a file, on what CGAL's readers would trust blindly.

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>

#include <CGAL/IO/OFF/File_scanner_OFF.h>
#include <CGAL/IO/io.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Symmetry_axis_correspondence {
namespace internal {

struct Diagnosis
{
  Input_problem problem;
  std::string message;
};

inline bool parse_double(const std::string& token, double& value)
{
  const char* s = token.c_str();
  char* end = nullptr;
  value = std::strtod(s, &end);
  return end != s && *end == '\0';
}

inline bool parse_long(const std::string& token, long& value)
{
  const char* s = token.c_str();
  char* end = nullptr;
  value = std::strtol(s, &end, 10);
  return end != s && (*end == '\0' || *end == '/');
}

// Splits the file into lines of tokens, comments (#) removed; keeps 1-based line numbers.
struct Token_lines
{
  std::vector<std::vector<std::string>> tokens;
  std::vector<std::size_t> line_numbers;

  explicit Token_lines(std::istream& in)
  {
    std::string line;
    std::size_t n = 0;
    while (std::getline(in, line)) {
      ++n;
      const std::size_t hash = line.find('#');
      if (hash != std::string::npos)
        line.erase(hash);
      std::istringstream ss(line);
      std::vector<std::string> t;
      std::string tok;
      while (ss >> tok)
        t.push_back(tok);
      if (!t.empty()) {
        tokens.push_back(std::move(t));
        line_numbers.push_back(n);
      }
    }
  }
};

inline std::string at_line(std::size_t line) { return "line " + std::to_string(line) + ": "; }

// Up to 40 bytes of `token` for a message, bytes outside printable ASCII as \xNN (a message
// must stay valid UTF-8 for the JSON reports).
inline std::string printable(const std::string& token)
{
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < token.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f)
      s += char(c);
    else
      s += std::string("\\x") + hex[c >> 4] + hex[c & 15];
  }
  return token.size() > 40 ? s + "..." : s;
}

inline std::optional<Diagnosis> check_coordinates(const std::vector<std::string>& t,
                                                  std::size_t first, std::size_t line,
                                                  std::size_t vertex)
{
  if (t.size() < first + 3)
    return Diagnosis{Input_problem::unreadable_file,
                     at_line(line) + "vertex " + std::to_string(vertex) +
                       " has fewer than 3 coordinates"};
  for (std::size_t k = first; k < first + 3; ++k) {
    double x;
    if (!parse_double(t[k], x))
      return Diagnosis{Input_problem::unreadable_file, at_line(line) + "vertex " +
                                                         std::to_string(vertex) +
                                                         ": cannot parse coordinate '" + printable(t[k]) + "'"};
    if (!std::isfinite(x))
      return Diagnosis{Input_problem::invalid_coordinate,
                       at_line(line) + "vertex " + std::to_string(vertex) +
                         " has a non-finite coordinate (" + printable(t[k]) + ")"};
  }
  return std::nullopt;
}

inline std::optional<Diagnosis> check_face(const std::vector<long>& ids, long n_vertices,
                                           std::size_t line, std::size_t face)
{
  if (ids.size() < 3)
    return Diagnosis{Input_problem::invalid_face, at_line(line) + "face " + std::to_string(face) +
                                                    " has " + std::to_string(ids.size()) +
                                                    " vertices (at least 3 needed)"};
  for (long id : ids)
    if (id < 0 || id >= n_vertices)
      return Diagnosis{Input_problem::index_out_of_range,
                       at_line(line) + "face " + std::to_string(face) + " refers to vertex " +
                         std::to_string(id) + " but the file has " + std::to_string(n_vertices) +
                         " vertices"};
  return std::nullopt;
}

inline std::optional<Diagnosis> diagnose_off(const Token_lines& L)
{
  const auto& T = L.tokens;
  if (T.empty())
    return Diagnosis{Input_problem::unreadable_file, "the file is empty"};
  std::size_t row = 0;
  std::vector<std::string> counts;
  const std::string& head = T[0][0];
  if (head.size() < 3 || head.compare(head.size() - 3, 3, "OFF") != 0)
    return Diagnosis{Input_problem::unreadable_file, "no OFF header"};
  counts.assign(T[0].begin() + 1, T[0].end());
  row = 1;
  if (counts.empty()) {
    if (T.size() < 2)
      return Diagnosis{Input_problem::unreadable_file, "truncated OFF header"};
    counts = T[1];
    row = 2;
  }
  long nv = 0, nf = 0;
  if (counts.size() < 2 || !parse_long(counts[0], nv) || !parse_long(counts[1], nf) || nv < 0 ||
      nf < 0)
    return Diagnosis{Input_problem::unreadable_file,
                     at_line(L.line_numbers[row - 1]) + "invalid vertex/face counts"};
  for (long i = 0; i < nv; ++i, ++row) {
    if (row >= T.size())
      return Diagnosis{Input_problem::unreadable_file,
                       "truncated file: " + std::to_string(nv) + " vertices announced, " +
                         std::to_string(i) + " found"};
    if (auto d = check_coordinates(T[row], 0, L.line_numbers[row], std::size_t(i)))
      return d;
  }
  for (long f = 0; f < nf; ++f, ++row) {
    if (row >= T.size())
      return Diagnosis{Input_problem::unreadable_file,
                       "truncated file: " + std::to_string(nf) + " faces announced, " +
                         std::to_string(f) + " found"};
    long n;
    if (!parse_long(T[row][0], n) || n < 0 || std::size_t(n) + 1 > T[row].size())
      return Diagnosis{Input_problem::unreadable_file,
                       at_line(L.line_numbers[row]) + "face " + std::to_string(f) +
                         ": malformed vertex list"};
    std::vector<long> ids;
    for (long k = 1; k <= n; ++k) {
      long id;
      if (!parse_long(T[row][std::size_t(k)], id))
        return Diagnosis{Input_problem::unreadable_file, at_line(L.line_numbers[row]) + "face " +
                                                           std::to_string(f) +
                                                           ": cannot parse index"};
      ids.push_back(id);
    }
    if (auto d = check_face(ids, nv, L.line_numbers[row], std::size_t(f)))
      return d;
  }
  return std::nullopt;
}

inline std::optional<Diagnosis> diagnose_obj(const Token_lines& L)
{
  long nv = 0;
  std::size_t nf = 0;
  for (std::size_t r = 0; r < L.tokens.size(); ++r) {
    const auto& t = L.tokens[r];
    if (t[0] == "v") {
      if (auto d = check_coordinates(t, 1, L.line_numbers[r], std::size_t(nv)))
        return d;
      ++nv;
    } else if (t[0] == "f") {
      std::vector<long> ids;
      for (std::size_t k = 1; k < t.size(); ++k) {
        long id;
        if (!parse_long(t[k], id))
          return Diagnosis{Input_problem::unreadable_file, at_line(L.line_numbers[r]) + "face " +
                                                             std::to_string(nf) +
                                                             ": cannot parse index"};
        ids.push_back(id < 0 ? nv + id : id - 1); // OBJ: 1-based, negative = relative
      }
      if (auto d = check_face(ids, nv, L.line_numbers[r], nf))
        return d;
      ++nf;
    }
  }
  return std::nullopt;
}

inline std::optional<Diagnosis> diagnose_ascii_ply(const Token_lines& L)
{
  const auto& T = L.tokens;
  std::size_t row = 0;
  long nv = -1, nf = 0;
  std::vector<std::string> vertex_props;
  std::string current;
  bool ascii = false;
  for (; row < T.size(); ++row) {
    const auto& t = T[row];
    if (t[0] == "format")
      ascii = t.size() > 1 && t[1] == "ascii";
    else if (t[0] == "element" && t.size() >= 3) {
      current = t[1];
      long n = 0;
      parse_long(t[2], n);
      if (current == "vertex")
        nv = n;
      else if (current == "face")
        nf = n;
    } else if (t[0] == "property" && current == "vertex" && t.size() >= 3)
      vertex_props.push_back(t.back());
    else if (t[0] == "end_header") {
      ++row;
      break;
    }
  }
  if (!ascii || nv < 0)
    return std::nullopt; // binary PLY: nothing to scan as text
  std::size_t ix = 0;
  for (std::size_t k = 0; k < vertex_props.size(); ++k)
    if (vertex_props[k] == "x")
      ix = k;
  for (long i = 0; i < nv; ++i, ++row) {
    if (row >= T.size())
      return Diagnosis{Input_problem::unreadable_file, "truncated file: " + std::to_string(nv) +
                                                         " vertices announced, " +
                                                         std::to_string(i) + " found"};
    if (auto d = check_coordinates(T[row], ix, L.line_numbers[row], std::size_t(i)))
      return d;
  }
  for (long f = 0; f < nf && row < T.size(); ++f, ++row) {
    long n;
    if (!parse_long(T[row][0], n) || std::size_t(n) + 1 > T[row].size())
      return Diagnosis{Input_problem::unreadable_file, at_line(L.line_numbers[row]) + "face " +
                                                         std::to_string(f) +
                                                         ": malformed vertex list"};
    std::vector<long> ids;
    for (long k = 1; k <= n; ++k) {
      long id = 0;
      parse_long(T[row][std::size_t(k)], id);
      ids.push_back(id);
    }
    if (auto d = check_face(ids, nv, L.line_numbers[row], std::size_t(f)))
      return d;
  }
  return std::nullopt;
}

// ASCII STL: CGAL cannot read "nan" or an overflowing number; name the vertex.
inline std::optional<Diagnosis> diagnose_ascii_stl(const Token_lines& L)
{
  if (L.tokens.empty() || L.tokens[0][0] != "solid")
    return std::nullopt;
  std::size_t vertex = 0;
  for (std::size_t r = 0; r < L.tokens.size(); ++r)
    if (L.tokens[r][0] == "vertex") {
      if (auto d = check_coordinates(L.tokens[r], 1, L.line_numbers[r], vertex))
        return d;
      ++vertex;
    }
  return std::nullopt;
}

// Explains why `file` (in format `ext`: "off", "obj", "ply", "stl") could not be read.
inline std::optional<Diagnosis> diagnose_text_file(const std::string& file, const std::string& ext)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
    return Diagnosis{Input_problem::unreadable_file, "cannot open the file"};
  if (in.peek() == std::ifstream::traits_type::eof())
    return Diagnosis{Input_problem::unreadable_file, "the file is empty"};
  Token_lines lines(in);
  if (ext == "off")
    return diagnose_off(lines);
  if (ext == "obj")
    return diagnose_obj(lines);
  if (ext == "ply")
    return diagnose_ascii_ply(lines);
  if (ext == "stl")
    return diagnose_ascii_stl(lines);
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Checks made before CGAL reads a file. CGAL's readers trust the file: they allocate or loop on
// the counts it announces before reading the data, cast its numbers to indices without checking
// them (undefined behaviour for a negative or NaN value) and dereference missing properties. A
// corrupt or hostile file then crashes the program, exhausts the memory or hangs instead of
// being rejected. Each check below is cheap next to CGAL's reading and rejects only files that
// CGAL could not read correctly anyway.

inline std::string announce(unsigned long long count, const std::string& what, std::uintmax_t bytes)
{
  return "the header announces " + std::to_string(count) + " " + what + ", more than the " +
         std::to_string(bytes) + " bytes of the file can hold";
}

inline bool parse_count(const std::string& token, long long& value)
{
  const char* s = token.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(s, &end, 10);
  return end != s && errno == 0;
}

inline std::optional<Diagnosis> check_off(const std::string& file, std::uintmax_t size)
{
  long long counts[4] = {0, 0, 0, 0}; // vertices, faces, dimension, edges
  bool binary = false;
  {
    // the header parsed as File_header_OFF parses it (so that both see the same counts), the
    // counts read as long long instead of int
    std::ifstream in(file, std::ios::binary);
    char c = 0;
    while ((in >> c) && c == '#')
      in >> CGAL::skip_until_EOL;
    if (!in)
      return std::nullopt;
    std::string keyword(1, c);
    while (keyword.size() < 41 && in.get(c) && std::isalnum(static_cast<unsigned char>(c)))
      keyword += c;
    const bool off = keyword.size() >= 3 && keyword.compare(keyword.size() - 3, 3, "OFF") == 0;
    const bool skel = keyword.size() >= 4 && keyword.compare(keyword.size() - 4, 4, "SKEL") == 0;
    if (!off && !skel)
      return std::nullopt; // not an OFF header: CGAL fails and the diagnosis says why
    const bool dimensional = keyword.find('n') != std::string::npos;
    in >> CGAL::skip_comment_OFF >> c;
    if (!in)
      return std::nullopt;
    long long v[4] = {0, 0, 0, 0}; // (dimension,) vertices, faces, edges (OFF only)
    const int n = (dimensional ? 3 : 2) + (off ? 1 : 0);
    if (std::isdigit(static_cast<unsigned char>(c))) {
      in.putback(c);
      for (int k = 0; k < n; ++k)
        if (!(in >> v[k]))
          return std::nullopt;
    } else {
      std::string word(1, c);
      while (word.size() < 41 && in.get(c) && std::isalnum(static_cast<unsigned char>(c)))
        word += c;
      if (word != "BINARY")
        return std::nullopt;
      binary = true;
      if (c != '\n')
        in >> CGAL::skip_until_EOL;
      for (int k = 0; k < n; ++k) { // big-endian int32
        unsigned char b[4];
        if (!in.read(reinterpret_cast<char*>(b), 4))
          return std::nullopt;
        v[k] = std::int32_t(std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 |
                            std::uint32_t(b[2]) << 8 | std::uint32_t(b[3]));
      }
    }
    counts[0] = dimensional ? v[1] : v[0];
    counts[1] = dimensional ? v[2] : v[1];
    counts[2] = dimensional ? v[0] : 3;
    counts[3] = dimensional ? v[3] : v[2];
  }
  if (counts[0] < 0 || counts[1] < 0)
    return Diagnosis{Input_problem::unreadable_file, "the header announces a negative count (" +
                                                       std::to_string(counts[0]) + " vertices, " +
                                                       std::to_string(counts[1]) + " faces)"};
  // CGAL doubles the edge count in an int
  if (counts[3] < -(1 << 29) || counts[3] > (1 << 29))
    return Diagnosis{Input_problem::unreadable_file,
                     "the header announces " + std::to_string(counts[3]) + " edges"};
  if (counts[2] < 1 || counts[2] > 64)
    return Diagnosis{Input_problem::unreadable_file,
                     "the header announces an unsupported dimension " + std::to_string(counts[2])};
  // a vertex and a face take at least 2 bytes each in ASCII (a digit and a separator), 12 and 4
  // in binary (3 floats; a corner count)
  const unsigned long long nv = static_cast<unsigned long long>(counts[0]);
  const unsigned long long nf = static_cast<unsigned long long>(counts[1]);
  const unsigned long long vb = binary ? 12 : 2, fb = binary ? 4 : 2;
  if (nv > size / vb || nf > size / fb || nv * vb + nf * fb > size + 2)
    return Diagnosis{Input_problem::unreadable_file,
                     announce(nv, "vertices and " + std::to_string(nf) + " faces", size)};

  // ASCII: CGAL reads one vertex and one face per line and indexes and casts their numbers
  // unchecked (corner indices, the colour values of COFF variants, normals and texture
  // coordinates at fixed places); scan the lines as CGAL's scanner does and check them.
  std::ifstream in(file, std::ios::binary);
  CGAL::File_scanner_OFF scanner(in);
  if (in.fail() || scanner.size_of_vertices() != nv || scanner.size_of_facets() != nf)
    return std::nullopt;
  // binary: the corner counts of faces are bounded by Capped_allocator; CGAL casts colours
  // read as floats to bytes unchecked
  if (scanner.binary())
    return scanner.has_colors() ? std::optional<Diagnosis>(Diagnosis{
                                    Input_problem::unreadable_file, "binary OFF with colours is not supported"})
                                : std::nullopt;
  std::string line;
  std::vector<double> entries;
  auto next_line = [&] {
    entries.clear();
    line.clear();
    in >> CGAL::skip_comment_OFF;
    if (!std::getline(in, line))
      return false;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    std::istringstream ls(line);
    entries.clear();
    double d;
    while (ls >> CGAL::IO::iformat(d))
      entries.push_back(d);
    return true;
  };
  // CGAL reads colours once a line has some and from then on on every line: 1 number (an index
  // in its colour map of 149 entries) or 3 or more (integers in [0, 255] or reals in [0, 1])
  bool coloured = false;
  auto colour = [&](std::size_t first, std::size_t c, const std::string& what) -> std::optional<Diagnosis> {
    coloured = coloured || c > 0;
    if (!coloured)
      return std::nullopt;
    auto bad = [&] {
      return Diagnosis{Input_problem::unreadable_file, what + ": malformed colour (" + printable(line) + ")"};
    };
    if (c == 1)
      return entries[first] >= 0 && entries[first] < 149 ? std::nullopt : std::optional<Diagnosis>(bad());
    if (c < 3)
      return bad();
    const bool integral = std::floor(entries[first]) == entries[first] &&
                          std::floor(entries[first + 1]) == entries[first + 1] &&
                          std::floor(entries[first + 2]) == entries[first + 2];
    for (std::size_t k = first; k < first + 3; ++k)
      if (!(entries[k] >= 0 && entries[k] <= (integral ? 255.0 : 1.0)))
        return bad();
    return std::nullopt;
  };
  const std::size_t h = scanner.is_homogeneous() ? 1 : 0;
  const std::size_t before_colour = 3 + h + (scanner.has_normals() ? 3 + h : 0);
  const std::size_t needed = before_colour + (scanner.has_textures() ? 2 + h : 0);
  const bool check_vertices = scanner.has_colors() || scanner.has_normals() || scanner.has_textures() || h > 0;
  // CGAL reads the colour, normal and texture of a vertex even when its line is missing
  for (unsigned long long i = 0; i < nv; ++i) {
    if (!next_line() && !check_vertices)
      return std::nullopt;
    if (!check_vertices)
      continue;
    const std::string what = "vertex " + std::to_string(i);
    if (entries.size() < needed)
      return Diagnosis{Input_problem::unreadable_file,
                       what + ": " + std::to_string(entries.size()) + " numbers where the header's OFF variant needs " +
                         std::to_string(needed)};
    if (h > 0 && entries[3] == 0)
      return Diagnosis{Input_problem::invalid_coordinate, what + " has the homogeneous coordinate 0"};
    if (scanner.has_colors())
      if (auto d = colour(before_colour, entries.size() - needed, what))
        return d;
  }
  coloured = false;
  const double offset = double(scanner.index_offset());
  for (unsigned long long f = 0; f < nf; ++f) {
    if (!next_line() || entries.empty()) {
      if (coloured) // CGAL reads the colour of a missing face too
        return Diagnosis{Input_problem::unreadable_file,
                         "truncated file: " + std::to_string(nf) + " faces announced, " + std::to_string(f) + " found"};
      return std::nullopt;
    }
    const double n = entries[0];
    if (!(n >= 0) || n != std::floor(n) || n >= double(entries.size()))
      return Diagnosis{Input_problem::unreadable_file,
                       "face " + std::to_string(f) + ": malformed vertex list (" +
                         printable(line) + ")"};
    for (std::size_t k = 1; k <= std::size_t(n); ++k) {
      const double id = entries[k] - offset;
      if (!(id >= 0) || id >= double(nv) || id != std::floor(id))
        return Diagnosis{Input_problem::index_out_of_range,
                         "face " + std::to_string(f) + " refers to vertex " +
                           (std::isfinite(id) && std::abs(id) < 1e18 ? std::to_string(static_cast<long long>(id))
                                                                     : printable(std::to_string(id))) +
                           " but the file has " + std::to_string(nv) + " vertices"};
    }
    if (scanner.has_colors())
      if (auto d = colour(std::size_t(n) + 1, entries.size() - std::size_t(n) - 1, "face " + std::to_string(f)))
        return d;
  }
  return std::nullopt;
}

// A PLY property: its value size in bytes, or for a list the size of its count.
struct Ply_property
{
  std::string name, type, count_type;
  int size = 0, count_size = 0;
  bool list = false;
};

struct Ply_element
{
  std::string name;
  unsigned long long count = 0;
  std::vector<Ply_property> properties;
};

inline int ply_type_size(const std::string& t)
{
  if (t == "char" || t == "int8" || t == "uchar" || t == "uint8")
    return 1;
  if (t == "short" || t == "int16" || t == "ushort" || t == "uint16")
    return 2;
  if (t == "int" || t == "int32" || t == "uint" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64")
    return 8;
  return 0;
}

inline bool ply_is_float(const std::string& t)
{
  return t == "float" || t == "float32" || t == "double" || t == "float64";
}

// a binary PLY number of type `t` (size `n`) as a double
inline double ply_binary_value(const unsigned char* b, const std::string& t, int n, bool big_endian)
{
  unsigned char v[8];
  for (int k = 0; k < n; ++k)
    v[k] = big_endian ? b[n - 1 - k] : b[k];
  auto get = [&](auto x) {
    std::memcpy(&x, v, sizeof x);
    return double(x);
  };
  if (t == "char" || t == "int8") return get(std::int8_t());
  if (t == "uchar" || t == "uint8") return get(std::uint8_t());
  if (t == "short" || t == "int16") return get(std::int16_t());
  if (t == "ushort" || t == "uint16") return get(std::uint16_t());
  if (t == "int" || t == "int32") return get(std::int32_t());
  if (t == "uint" || t == "uint32") return get(std::uint32_t());
  if (t == "float" || t == "float32") return get(float());
  return get(double());
}

inline std::optional<Diagnosis> check_ply(const std::string& file, std::uintmax_t size)
{
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::vector<Ply_element> elements;
  std::string format;
  bool ended = false;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    std::istringstream ls(line);
    std::string key;
    if (n == 1) {
      if (!(ls >> key) || key != "ply")
        return std::nullopt; // CGAL fails: not a PLY file
      continue;
    }
    if (n == 2) { // CGAL takes the second line for the format line, whatever its first word
      std::string version;
      if (!(ls >> key >> format >> version))
        return std::nullopt;
      continue;
    }
    if (!(ls >> key))
      return std::nullopt;
    if (key == "end_header") {
      ended = true;
      break;
    }
    if (key == "element") {
      Ply_element e;
      std::string count;
      if (!(ls >> e.name >> count))
        return std::nullopt;
      long long c = 0;
      if (!parse_count(count, c) || c < 0)
        return Diagnosis{Input_problem::unreadable_file,
                         at_line(n) + "invalid count '" + printable(count) + "' of element " + printable(e.name)};
      e.count = static_cast<unsigned long long>(c);
      elements.push_back(e);
    } else if (key == "property") {
      Ply_property p;
      if (!(ls >> p.type))
        return std::nullopt;
      if (p.type == "list") {
        p.list = true;
        if (!(ls >> p.count_type >> p.type))
          return std::nullopt;
        p.count_size = ply_type_size(p.count_type);
      }
      if (!(ls >> p.name))
        return std::nullopt;
      p.size = ply_type_size(p.type);
      // CGAL adds a property to the last element: none before it is undefined behaviour, and
      // a property of unknown type is skipped, which shifts every later value.
      if (elements.empty())
        return Diagnosis{Input_problem::unreadable_file,
                         at_line(n) + "property " + printable(p.name) + " before any element"};
      if (p.size == 0 || (p.list && p.count_size == 0))
        return Diagnosis{Input_problem::unreadable_file,
                         at_line(n) + "property " + printable(p.name) + " has an unknown type"};
      elements.back().properties.push_back(p);
    }
  }
  const bool ascii = format == "ascii";
  const bool big_endian = format == "binary_big_endian";
  if (!ascii && !big_endian && format != "binary_little_endian")
    return std::nullopt;
  // without an end_header line CGAL takes the whole file for the header: no data follows
  const std::streamoff body_start = ended ? std::streamoff(in.tellg()) : std::streamoff(size);
  if (body_start < 0 || std::uintmax_t(body_start) > size)
    return std::nullopt;
  const std::uintmax_t body = size - std::uintmax_t(body_start);
  std::uintmax_t left = body;
  bool walk = false; // a list whose count may ask for gigabytes: walk the data to check them
  for (const Ply_element& e : elements) {
    std::uintmax_t item = 0;
    for (const Ply_property& p : e.properties) {
      item += ascii ? 2 : std::uintmax_t(p.list ? p.count_size : p.size);
      walk = walk || (p.list && (p.count_size == 4 || p.count_size == 8));
      // CGAL reads vertex coordinates as float or double and a halfedge's ends as uint, and
      // dereferences a null pointer when the file declares another type
      const bool vertex = e.name == "vertex" || e.name == "vertices";
      if (vertex && (p.name == "x" || p.name == "y" || p.name == "z") && (p.list || !ply_is_float(p.type)))
        return Diagnosis{Input_problem::unreadable_file, "vertex coordinate " + p.name + " is of type " +
                                                           printable(p.type) + " (float or double expected)"};
      if (e.name == "halfedge" && (p.name == "source" || p.name == "target") &&
          (p.list || (p.type != "uint" && p.type != "uint32")))
        return Diagnosis{Input_problem::unreadable_file,
                         "halfedge property " + p.name + " is not of type uint"};
    }
    item = std::max<std::uintmax_t>(item, 1);
    if (e.count > (left + 1) / item)
      return Diagnosis{Input_problem::unreadable_file,
                       announce(e.count, printable(e.name) + " elements of at least " + std::to_string(item) +
                                           " bytes", body)};
    left -= std::min<std::uintmax_t>(left, e.count * item);
  }
  if (!walk)
    return std::nullopt;
  // every list count must be a non-negative integer that the rest of the file can hold
  std::uintmax_t position = std::uintmax_t(body_start);
  std::string token;
  unsigned char b[8];
  auto value = [&](const std::string& type, int n, double& v) {
    if (ascii) {
      if (!(in >> token) || !parse_double(token, v))
        return false;
      position = std::uintmax_t(in.tellg() < 0 ? std::streamoff(size) : std::streamoff(in.tellg()));
      return true;
    }
    if (!in.read(reinterpret_cast<char*>(b), n))
      return false;
    position += std::uintmax_t(n);
    v = ply_binary_value(b, type, n, big_endian);
    return true;
  };
  // CGAL resizes a list to its count before checking that the count was read: a count cut by
  // the end of the file is garbage
  for (const Ply_element& e : elements)
    for (unsigned long long i = 0; i < e.count; ++i)
      for (const Ply_property& p : e.properties) {
        const auto truncated = [&] {
          return Diagnosis{Input_problem::unreadable_file, "truncated file: the data of " + printable(e.name) +
                                                             " " + std::to_string(i) + " ends early"};
        };
        double v = 0;
        if (!p.list) {
          if (!value(p.type, p.size, v))
            return truncated();
          continue;
        }
        if (!value(p.count_type, p.count_size, v))
          return truncated();
        const std::uintmax_t rest = size - std::min(size, position);
        if (!(v >= 0) || v != std::floor(v) || v > double(rest) / (ascii ? 2.0 : double(p.size)) + 1)
          return Diagnosis{Input_problem::unreadable_file,
                           printable(e.name) + " " + std::to_string(i) + ": a list of " +
                             (std::isfinite(v) && std::abs(v) < 1e18 ? std::to_string(static_cast<long long>(v))
                                                                     : std::to_string(v)) +
                             " values, more than the rest of the file can hold"};
        double index = 0;
        for (std::size_t k = 0, n = std::size_t(v); k < n; ++k)
          if (!value(p.type, p.size, index))
            return truncated();
      }
  return std::nullopt;
}

// Why a binary STL could not be read: its triangle count against its size.
inline std::optional<Diagnosis> diagnose_binary_stl(const std::string& file, std::uintmax_t size)
{
  std::ifstream in(file, std::ios::binary);
  char header[84];
  if (!in.read(header, 84) || std::string(header, 5) == "solid")
    return std::nullopt;
  std::uint32_t n;
  std::memcpy(&n, header + 80, 4);
  const std::uintmax_t expected = 84 + 50 * std::uintmax_t(n);
  if (expected <= size)
    return std::nullopt;
  return Diagnosis{Input_problem::unreadable_file,
                   "the binary STL header announces " + std::to_string(n) + " triangles (" +
                     std::to_string(expected) + " bytes) but the file has " + std::to_string(size) + " bytes"};
}

// Rejects before reading a file whose counts or declarations CGAL's reader would trust wrongly.
inline std::optional<Diagnosis> check_before_reading(const std::string& file, const std::string& ext,
                                                     std::uintmax_t size)
{
  if (ext == "off")
    return check_off(file, size);
  if (ext == "ply")
    return check_ply(file, size);
  return std::nullopt;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_INPUT_DIAGNOSIS_H
