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

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief What is wrong with a saved analysis that `read_surface_analysis()` refuses.
enum class Analysis_file_problem {
  not_an_analysis,  ///< the file does not start as a saved analysis
  other_version,    ///< written in another format version
  truncated,        ///< shorter than its header says
  corrupted,        ///< its bytes do not match their hash, or do not parse
  other_parameters, ///< made with other settings than those asked for
  other_input       ///< made from another input (mesh or file)
};

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief The words of an `Analysis_file_problem`.
/// \param p the problem
/// \returns its name
inline const char* to_string(Analysis_file_problem p)
{
  switch (p) {
  case Analysis_file_problem::not_an_analysis: return "not_an_analysis";
  case Analysis_file_problem::other_version: return "other_version";
  case Analysis_file_problem::truncated: return "truncated";
  case Analysis_file_problem::corrupted: return "corrupted";
  case Analysis_file_problem::other_parameters: return "other_parameters";
  case Analysis_file_problem::other_input: return "other_input";
  }
  return "unknown";
}

/// \ingroup PkgSymmetryAxisCorrespondenceRef
/// \brief A saved analysis that cannot be used: `problem()` says why, `what()` in words.
class Analysis_file_error : public std::runtime_error
{
public:
  /// \brief the error of problem `p`, described by `what`.
  /// \param p the problem
  /// \param what the description
  Analysis_file_error(Analysis_file_problem p, const std::string& what)
    : std::runtime_error(what), m_problem(p)
  {}
  /// the problem
  /// \returns the problem
  Analysis_file_problem problem() const { return m_problem; }

private:
  Analysis_file_problem m_problem;
};

} // namespace Symmetry_axis_correspondence
} // namespace CGAL

#endif // CGAL_SYMMETRY_AXIS_CORRESPONDENCE_INPUT_ERROR_H
