// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_INPUT_DIAGNOSIS_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_INPUT_DIAGNOSIS_H

// When CGAL's reader rejects a text file it does not say why. This scanner reads OFF, OBJ and
// ASCII PLY files token by token to name the first offending line: a NaN or infinite coordinate,
// a face index out of range, a face with fewer than three vertices, a truncated file.

#include <CGAL/Symmetry_axis_correspondence/Input_error.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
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
                                                         ": cannot parse coordinate '" + t[k] + "'"};
    if (!std::isfinite(x))
      return Diagnosis{Input_problem::invalid_coordinate,
                       at_line(line) + "vertex " + std::to_string(vertex) +
                         " has a non-finite coordinate (" + t[k] + ")"};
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
  return std::nullopt;
}

} // namespace internal
} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INTERNAL_INPUT_DIAGNOSIS_H
