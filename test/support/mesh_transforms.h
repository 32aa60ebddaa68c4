// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Transformations for invariance tests: similarities and affine maps of
// meshes and soups, deterministic random rotations, random re-ordering of a
// soup's vertices and faces, and plain ASCII OFF output.
//
// Randomness comes only from `std::mt19937` (whose output sequence is fixed by
// the standard) turned into numbers by the code below, never by the standard
// library's distributions, so a seed gives the same result everywhere.

#ifndef REEB_SKELETON_TESTING_MESH_TRANSFORMS_H
#define REEB_SKELETON_TESTING_MESH_TRANSFORMS_H

#include "procedural_shapes.h"

#include <CGAL/boost/graph/properties.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace Reeb_skeleton {
namespace testing {

/// Row-major 3x3 matrix: m[row][column].
typedef std::array<std::array<double, 3>, 3> Matrix_3;

/// Deterministic random numbers from an explicitly seeded `std::mt19937`.
class Seeded_random
{
public:
  explicit Seeded_random(std::uint32_t seed) : gen_(seed) {}

  /// Uniform in [0, 1) with 53 random bits.
  double uniform()
  {
    const std::uint64_t a = gen_() >> 5, b = gen_() >> 6;
    return (double(a) * 67108864. + double(b)) / 9007199254740992.;
  }

  /// Uniform integer in [0, n), n >= 1, without modulo bias.
  std::uint64_t below(std::uint64_t n)
  {
    const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t limit = max - max % n; // accept [0, limit)
    while(true) {
      // two statements: the operands of | are unsequenced
      const std::uint64_t high = gen_(), low = gen_();
      const std::uint64_t x = (high << 32) | low;
      if(x < limit) return x % n;
    }
  }

private:
  std::mt19937 gen_;
};

inline Matrix_3 identity_matrix() { return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

inline Matrix_3 operator*(const Matrix_3& a, const Matrix_3& b)
{
  Matrix_3 c{};
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      for(int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

inline Matrix_3 operator*(double s, const Matrix_3& a)
{
  Matrix_3 c = a;
  for(auto& row : c)
    for(double& x : row) x *= s;
  return c;
}

inline double determinant(const Matrix_3& m)
{
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

/// Rotation by `angle` (radians, right-hand rule) about `axis` (any length > 0).
inline Matrix_3 rotation_matrix(const Vector_3& axis, double angle)
{
  const double n = std::sqrt(axis.squared_length());
  if(!(n > 0)) throw std::invalid_argument("rotation_matrix: zero axis");
  const double x = axis.x() / n, y = axis.y() / n, z = axis.z() / n;
  const double c = std::cos(angle), s = std::sin(angle), t = 1. - c;
  return {{{t * x * x + c, t * x * y - s * z, t * x * z + s * y},
           {t * x * y + s * z, t * y * y + c, t * y * z - s * x},
           {t * x * z - s * y, t * y * z + s * x, t * z * z + c}}};
}

/// A rotation drawn uniformly from SO(3) (Shoemake's unit quaternion method),
/// the same for the same seed on every platform.
inline Matrix_3 random_rotation(std::uint32_t seed)
{
  Seeded_random rnd(seed);
  const double u1 = rnd.uniform(), u2 = rnd.uniform(), u3 = rnd.uniform();
  const double two_pi = 2. * detail::pi;
  const double a = std::sqrt(1. - u1), b = std::sqrt(u1);
  const double w = a * std::sin(two_pi * u2), x = a * std::cos(two_pi * u2);
  const double y = b * std::sin(two_pi * u3), z = b * std::cos(two_pi * u3);
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
           {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
           {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

/// Shear: x' = x + xy y + xz z, y' = y + yz z, z' = z (determinant 1).
inline Matrix_3 shear_matrix(double xy, double xz = 0., double yz = 0.)
{
  return {{{1, xy, xz}, {0, 1, yz}, {0, 0, 1}}};
}

/// A p + t.
inline Point_3 transform_point(const Matrix_3& A, const Vector_3& t, const Point_3& p)
{
  const double x = p.x(), y = p.y(), z = p.z();
  return Point_3(A[0][0] * x + A[0][1] * y + A[0][2] * z + t.x(), A[1][0] * x + A[1][1] * y + A[1][2] * z + t.y(),
                 A[2][0] * x + A[2][1] * y + A[2][2] * z + t.z());
}

/// p -> A p + t on every vertex of a FaceGraph with an internal vertex point
/// map of a Cartesian 3D point type.  A matrix of negative determinant mirrors
/// the shape, which then has inward normals (faces are not re-oriented).
template <class Mesh>
void apply_affine(Mesh& mesh, const Matrix_3& A, const Vector_3& t)
{
  const auto vpm = get(CGAL::vertex_point, mesh);
  typedef typename boost::property_traits<std::remove_const_t<decltype(vpm)> >::value_type Mesh_point;
  for(auto v : vertices(mesh)) {
    const auto& p = get(vpm, v);
    const Point_3 q = transform_point(
        A, t, Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
    put(vpm, v, Mesh_point(q.x(), q.y(), q.z()));
  }
}

inline void apply_affine(Soup& soup, const Matrix_3& A, const Vector_3& t)
{
  for(Point_3& p : soup.points) p = transform_point(A, t, p);
}

/// Procedural shapes are exactly symmetric: distances tie between mirror
/// vertices, and the sweep breaks ties by vertex index, so which of two
/// mirror vertices becomes a feature point follows the numbering.  A jitter
/// of a thousandth of the shape's size (uniform in [-0.5, 0.5) 1e-3 per
/// coordinate) removes the ties (rounding after a rotation cannot undo it),
/// so that invariance can be checked vertex by vertex.
inline Soup jittered(Soup s, std::uint32_t seed = 5)
{
  Seeded_random rnd(seed);
  for(Point_3& p : s.points) {
    // drawn z first (GCC's former order of the arguments, which are unsequenced)
    const double dz = rnd.uniform() - 0.5, dy = rnd.uniform() - 0.5, dx = rnd.uniform() - 0.5;
    p = Point_3(p.x() + 1e-3 * dx, p.y() + 1e-3 * dy, p.z() + 1e-3 * dz);
  }
  return s;
}

/// Similarity p -> scale * R p + translation, R the rotation by `angle` about
/// `axis` through the origin.  Orientation is preserved for scale > 0.
template <class Mesh>
void apply_similarity(Mesh& mesh, const Vector_3& axis, double angle, const Vector_3& translation,
                      double scale = 1.)
{
  apply_affine(mesh, scale * rotation_matrix(axis, angle), translation);
}

/// Similarity p -> scale * random_rotation(seed) p + translation.
template <class Mesh>
void apply_similarity(Mesh& mesh, std::uint32_t seed, const Vector_3& translation, double scale = 1.)
{
  apply_affine(mesh, scale * random_rotation(seed), translation);
}

/// A soup re-ordered by `permute_soup`.
struct Permuted_soup
{
  Soup soup;
  std::vector<std::size_t> vertex_map; ///< old vertex index -> new vertex index
  std::vector<std::size_t> face_map;   ///< old face index -> new face index
  std::vector<int> rotation;           ///< old face f became (t[r], t[r+1], t[r+2]), r = rotation[f]
};

/// Random bijection of [0, n) (Fisher-Yates): result[old] = new.
inline std::vector<std::size_t> random_permutation(std::size_t n, Seeded_random& rnd)
{
  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i) order[i] = i;
  for(std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[std::size_t(rnd.below(i))]);
  std::vector<std::size_t> map(n);
  for(std::size_t i = 0; i < n; ++i) map[order[i]] = i;
  return map;
}

/// The same surface with vertices and faces in a random order and each
/// face's vertices rotated cyclically by a random amount (orientation kept):
/// new.points[vertex_map[i]] == old.points[i].
inline Permuted_soup permute_soup(const Soup& soup, std::uint32_t seed)
{
  Seeded_random rnd(seed);
  Permuted_soup out;
  out.vertex_map = random_permutation(soup.points.size(), rnd);
  out.face_map = random_permutation(soup.triangles.size(), rnd);
  out.soup.points.resize(soup.points.size());
  for(std::size_t i = 0; i < soup.points.size(); ++i) out.soup.points[out.vertex_map[i]] = soup.points[i];
  out.soup.triangles.resize(soup.triangles.size());
  out.rotation.resize(soup.triangles.size());
  for(std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const int r = int(rnd.below(3));
    const Triangle& t = soup.triangles[f];
    out.rotation[f] = r;
    out.soup.triangles[out.face_map[f]] = {out.vertex_map[t[r]], out.vertex_map[t[(r + 1) % 3]],
                                           out.vertex_map[t[(r + 2) % 3]]};
  }
  return out;
}

/// Writes an ASCII OFF file with round-trip precision (17 significant
/// digits); throws std::runtime_error when the file cannot be written.
inline void write_off(const Soup& soup, const std::string& path)
{
  std::ofstream out(path);
  if(!out) throw std::runtime_error("write_off: cannot open " + path);
  out << std::setprecision(17);
  out << "OFF\n" << soup.points.size() << ' ' << soup.triangles.size() << " 0\n";
  for(const Point_3& p : soup.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for(const Triangle& t : soup.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  out.close();
  if(!out) throw std::runtime_error("write_off: cannot write " + path);
}

/// Reads a triangle OFF file as written by `write_off` ('#' comments allowed);
/// throws std::runtime_error on anything else.
inline Soup read_off(const std::string& path)
{
  std::ifstream in(path);
  if(!in) throw std::runtime_error("read_off: cannot open " + path);
  std::stringstream text;
  for(std::string line; std::getline(in, line);) text << line.substr(0, line.find('#')) << '\n';
  std::string magic;
  std::size_t nv = 0, nf = 0, ne = 0;
  if(!(text >> magic >> nv >> nf >> ne) || magic != "OFF") throw std::runtime_error("read_off: bad header in " + path);
  Soup soup;
  soup.points.reserve(nv);
  soup.triangles.reserve(nf);
  for(std::size_t i = 0; i < nv; ++i) {
    double x, y, z;
    if(!(text >> x >> y >> z)) throw std::runtime_error("read_off: bad vertex in " + path);
    soup.points.emplace_back(x, y, z);
  }
  for(std::size_t i = 0; i < nf; ++i) {
    std::size_t n = 0;
    Triangle t;
    if(!(text >> n >> t[0] >> t[1] >> t[2]) || n != 3 || t[0] >= nv || t[1] >= nv || t[2] >= nv)
      throw std::runtime_error("read_off: bad or non-triangular face in " + path);
    soup.triangles.push_back(t);
  }
  return soup;
}

} // namespace testing
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_TESTING_MESH_TRANSFORMS_H
