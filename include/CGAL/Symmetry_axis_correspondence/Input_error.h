// Copyright (c) 2026 The Symmetry_axis_correspondence authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INPUT_ERROR_H
#define CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INPUT_ERROR_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Symmetry_axis_correspondence {

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// What is wrong with an input that cannot be used.
enum class Input_problem {
  missing_file,        ///< the file does not exist
  unreadable_file,     ///< the file exists but cannot be opened or parsed
  unknown_format,      ///< the extension is none of .off, .obj, .ply, .stl
  no_faces,            ///< the file has no (usable) faces
  invalid_coordinate,  ///< a vertex coordinate is NaN or infinite
  index_out_of_range,  ///< a face refers to a vertex that does not exist
  invalid_face,        ///< a face has fewer than three vertices
  zero_area,           ///< the total surface area is zero
  unsupported_surface  ///< the surface cannot be used by the requested step
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// A short name of `p` (e.g. `"index_out_of_range"`), for reports and logs.
/// \param p the kind of problem
/// \returns the name, a string literal
inline const char* to_string(Input_problem p)
{
  switch (p) {
  case Input_problem::missing_file: return "missing_file";
  case Input_problem::unreadable_file: return "unreadable_file";
  case Input_problem::unknown_format: return "unknown_format";
  case Input_problem::no_faces: return "no_faces";
  case Input_problem::invalid_coordinate: return "invalid_coordinate";
  case Input_problem::index_out_of_range: return "index_out_of_range";
  case Input_problem::invalid_face: return "invalid_face";
  case Input_problem::zero_area: return "zero_area";
  case Input_problem::unsupported_surface: return "unsupported_surface";
  }
  return "unknown";
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The exception thrown for bad input: `what()` names the file and the problem, with the
/// offending element (line, vertex or face) when there is one.
class Input_error : public std::runtime_error
{
public:
  /// builds the error for `file` with kind `problem` and the full message `message`.
  /// \param file the input file (may be empty)
  /// \param problem the kind of problem
  /// \param message the explanation, naming the element at fault
  Input_error(const std::string& file, Input_problem problem, const std::string& message)
    : std::runtime_error(file.empty() ? message : file + ": " + message),
      m_file(file), m_problem(problem)
  {}
  /// the file the error is about (may be empty for in-memory input).
  /// \returns the file the error is about (may be empty for in-memory input)
  const std::string& file() const { return m_file; }
  /// the kind of problem.
  /// \returns the kind of problem
  Input_problem problem() const { return m_problem; }

private:
  std::string m_file;
  Input_problem m_problem;
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INPUT_ERROR_H
