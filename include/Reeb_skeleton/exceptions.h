// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The exception the package throws when its input does not satisfy the
// preconditions of a public entry point.  Internals use CGAL_assertion.

#ifndef REEB_SKELETON_EXCEPTIONS_H
#define REEB_SKELETON_EXCEPTIONS_H

#include <sstream>
#include <stdexcept>
#include <string>

namespace Reeb_skeleton {

/// What is wrong with an input mesh (or its file).
enum class Input_problem {
  unreadable_file,       ///< the file cannot be opened or parsed
  empty_mesh,            ///< no face
  non_triangle_face,     ///< a face with other than three vertices
  non_manifold_edge,     ///< an edge shared by more than two faces
  non_manifold_vertex,   ///< a vertex whose faces form more than one fan
  non_finite_coordinate, ///< NaN or infinite coordinate
  degenerate_face,       ///< a face of zero area (repeated or collinear vertices)
  isolated_vertex,       ///< a vertex that belongs to no face
  non_orientable,        ///< faces that no choice of orientations makes consistent (Moebius strip)
  invalid_parameter,     ///< a parameter out of its domain (e.g. epsilon <= 0)
  non_finite_value,      ///< NaN or infinite value in a user's vertex function or a policy's output
  too_large,             ///< more vertices or halfedges than the package's 32-bit indices hold
  different_connectivity ///< a frame of a mesh sequence whose faces differ from the first frame's
};

/// Short stable name of a problem, used in messages and in the CLI's output.
inline const char* to_string(Input_problem p)
{
  switch(p) {
    case Input_problem::unreadable_file:       return "unreadable file";
    case Input_problem::empty_mesh:            return "empty mesh";
    case Input_problem::non_triangle_face:     return "non-triangle face";
    case Input_problem::non_manifold_edge:     return "non-manifold edge";
    case Input_problem::non_manifold_vertex:   return "non-manifold vertex";
    case Input_problem::non_finite_coordinate: return "non-finite coordinate";
    case Input_problem::degenerate_face:       return "degenerate face";
    case Input_problem::isolated_vertex:       return "isolated vertex";
    case Input_problem::non_orientable:        return "non-orientable surface";
    case Input_problem::invalid_parameter:     return "invalid parameter";
    case Input_problem::non_finite_value:      return "non-finite value";
    case Input_problem::too_large:             return "mesh too large";
    case Input_problem::different_connectivity: return "different connectivity";
  }
  return "unknown problem";
}

namespace internal {

/// A number as messages print it: `%g`-like, 6 significant digits, so that
/// 1e-200 is not "0.000000".
inline std::string format_value(double x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

} // namespace internal

/// Thrown by the public entry points on input they cannot process.
/// `what()` is one line: "<problem>: <detail>", e.g.
/// "non-manifold vertex: vertex 17 has 2 fans of faces".
class Bad_input : public std::invalid_argument
{
public:
  Bad_input(Input_problem p, const std::string& detail)
    : std::invalid_argument(std::string(to_string(p)) + ": " + detail), problem_(p)
  {}
  Input_problem problem() const { return problem_; }

private:
  Input_problem problem_;
};

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_EXCEPTIONS_H
