// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Renders an ASCII PLY mesh with per-face or per-vertex colours to a PNG:
// orthographic view, flat Lambert shading, z-buffer, 2x supersampling.
// Used to make the pictures of the manual (scripts/render_figures.sh); it
// needs only zlib (Debian's zlib1g-dev) for the PNG's deflate stream.  A
// skeleton in CGAL's polylines format ("n x1 y1 z1 ... xn yn zn" per line,
// as `reeb_skeleton --polylines` writes it) is drawn over the surface, seen
// through it, dark on a white halo.
//
//   render_ply IN.ply OUT.png [yaw_degrees pitch_degrees [size [POLYLINES]]]
//   (build: c++ -O2 -std=c++17 render_ply.cpp -lz -o render_ply)

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <zlib.h>

namespace {

typedef std::array<double, 3> V3;

struct Mesh
{
  std::vector<V3> p;
  std::vector<std::array<int, 3> > f;
  std::vector<V3> vc, fc; // colours in [0, 1]
};

Mesh read_ply(const std::string& name)
{
  std::ifstream in(name);
  std::string line, word;
  std::size_t nv = 0, nf = 0;
  std::vector<std::string> vprops, fprops;
  std::vector<std::string>* current = nullptr;
  while(std::getline(in, line)) {
    std::istringstream s(line);
    s >> word;
    if(word == "element") {
      std::string what;
      std::size_t n;
      s >> what >> n;
      if(what == "vertex") nv = n, current = &vprops;
      else if(what == "face") nf = n, current = &fprops;
      else current = nullptr;
    } else if(word == "property" && current) {
      std::string type, a, b, c;
      s >> type;
      if(type == "list") s >> a >> b >> c, current->push_back(c);
      else s >> a, current->push_back(a);
    } else if(word == "end_header") break;
  }
  Mesh m;
  for(std::size_t i = 0; i < nv; ++i) {
    std::getline(in, line);
    std::istringstream s(line);
    V3 x{}, c{{0.8, 0.8, 0.8}};
    for(const std::string& prop : vprops) {
      double value;
      s >> value;
      if(prop == "x") x[0] = value;
      if(prop == "y") x[1] = value;
      if(prop == "z") x[2] = value;
      if(prop == "red") c[0] = value / 255.;
      if(prop == "green") c[1] = value / 255.;
      if(prop == "blue") c[2] = value / 255.;
    }
    m.p.push_back(x), m.vc.push_back(c);
  }
  for(std::size_t i = 0; i < nf; ++i) {
    std::getline(in, line);
    std::istringstream s(line);
    int k;
    std::array<int, 3> t{};
    V3 c{{-1., -1., -1.}};
    for(const std::string& prop : fprops) {
      if(prop == "vertex_indices" || prop == "vertex_index") {
        s >> k >> t[0] >> t[1] >> t[2];
        for(int j = 3; j < k; ++j) s >> t[2]; // polygons: keep a triangle, good enough for pictures
      } else {
        double value;
        s >> value;
        if(prop == "red") c[0] = value / 255.;
        if(prop == "green") c[1] = value / 255.;
        if(prop == "blue") c[2] = value / 255.;
      }
    }
    m.f.push_back(t), m.fc.push_back(c);
  }
  return m;
}

std::uint32_t crc(const unsigned char* b, std::size_t n, std::uint32_t c = 0xffffffffu)
{
  for(std::size_t i = 0; i < n; ++i) {
    c ^= b[i];
    for(int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c;
}

void put32(std::vector<unsigned char>& v, std::uint32_t x)
{
  for(int s = 24; s >= 0; s -= 8) v.push_back((unsigned char)(x >> s));
}

void chunk(std::ofstream& out, const char* type, const std::vector<unsigned char>& data)
{
  std::vector<unsigned char> b;
  put32(b, std::uint32_t(data.size()));
  b.insert(b.end(), type, type + 4);
  b.insert(b.end(), data.begin(), data.end());
  const std::uint32_t c = crc(b.data() + 4, b.size() - 4) ^ 0xffffffffu;
  put32(b, c);
  out.write((const char*)b.data(), std::streamsize(b.size()));
}

void write_png(const std::string& name, int w, int h, const std::vector<unsigned char>& rgb)
{
  std::vector<unsigned char> raw;
  for(int y = 0; y < h; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), rgb.begin() + std::ptrdiff_t(3 * w * y), rgb.begin() + std::ptrdiff_t(3 * w * (y + 1)));
  }
  uLongf size = compressBound(uLong(raw.size()));
  std::vector<unsigned char> z(size);
  compress2(z.data(), &size, raw.data(), uLong(raw.size()), 9);
  z.resize(size);
  std::ofstream out(name, std::ios::binary);
  const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  out.write((const char*)sig, 8);
  std::vector<unsigned char> ihdr;
  put32(ihdr, std::uint32_t(w)), put32(ihdr, std::uint32_t(h));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", {});
}

std::vector<std::vector<V3> > read_polylines(const std::string& name)
{
  std::ifstream in(name);
  std::vector<std::vector<V3> > lines;
  std::size_t n;
  while(in >> n) {
    lines.emplace_back(n);
    for(V3& x : lines.back()) in >> x[0] >> x[1] >> x[2];
  }
  return lines;
}

// A disc of radius r (pixels of the supersampled image) at (x, y).
void dot(std::vector<V3>& img, int S, double x, double y, double r, const V3& c)
{
  for(int j = int(std::floor(y - r)); j <= int(std::ceil(y + r)); ++j)
    for(int i = int(std::floor(x - r)); i <= int(std::ceil(x + r)); ++i)
      if(i >= 0 && j >= 0 && i < S && j < S && (i + 0.5 - x) * (i + 0.5 - x) + (j + 0.5 - y) * (j + 0.5 - y) <= r * r)
        img[std::size_t(j) * S + i] = c;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 3) {
    std::cerr << "usage: render_ply IN.ply OUT.png [yaw pitch [size [POLYLINES]]]\n";
    return 2;
  }
  const double yaw = (argc > 3 ? std::atof(argv[3]) : 30.) * M_PI / 180.;
  const double pitch = (argc > 4 ? std::atof(argv[4]) : 20.) * M_PI / 180.;
  const int size = argc > 5 ? std::atoi(argv[5]) : 480, S = 2 * size;
  Mesh m = read_ply(argv[1]);
  if(m.p.empty()) {
    std::cerr << "no vertices in " << argv[1] << "\n";
    return 1;
  }
  // Rotate: yaw about y, then pitch about x; centre and fit.
  auto rotate = [&](V3& x) {
    const double X = std::cos(yaw) * x[0] + std::sin(yaw) * x[2], Z = -std::sin(yaw) * x[0] + std::cos(yaw) * x[2];
    const double Y = std::cos(pitch) * x[1] - std::sin(pitch) * Z, Z2 = std::sin(pitch) * x[1] + std::cos(pitch) * Z;
    x = {{X, Y, Z2}};
  };
  V3 lo{{1e300, 1e300, 1e300}}, hi{{-1e300, -1e300, -1e300}};
  for(V3& x : m.p) {
    rotate(x);
    for(int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
  }
  const double scale = 0.92 * S / std::max(hi[0] - lo[0], hi[1] - lo[1]);
  std::vector<double> zbuf(std::size_t(S) * S, -std::numeric_limits<double>::infinity());
  std::vector<V3> img(std::size_t(S) * S, V3{{1., 1., 1.}});
  const V3 light{{0.35, 0.45, 0.82}};
  for(std::size_t i = 0; i < m.f.size(); ++i) {
    V3 q[3];
    for(int k = 0; k < 3; ++k) {
      const V3& x = m.p[m.f[i][k]];
      q[k] = {{(x[0] - (lo[0] + hi[0]) / 2.) * scale + S / 2., (-(x[1] - (lo[1] + hi[1]) / 2.)) * scale + S / 2., x[2]}};
    }
    const V3 e1{{m.p[m.f[i][1]][0] - m.p[m.f[i][0]][0], m.p[m.f[i][1]][1] - m.p[m.f[i][0]][1], m.p[m.f[i][1]][2] - m.p[m.f[i][0]][2]}};
    const V3 e2{{m.p[m.f[i][2]][0] - m.p[m.f[i][0]][0], m.p[m.f[i][2]][1] - m.p[m.f[i][0]][1], m.p[m.f[i][2]][2] - m.p[m.f[i][0]][2]}};
    V3 n{{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]}};
    const double ln = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if(!(ln > 0.)) continue;
    const double shade = 0.25 + 0.75 * std::abs(n[0] * light[0] + n[1] * light[1] + n[2] * light[2]) / ln;
    const double area = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[2][0] - q[0][0]) * (q[1][1] - q[0][1]);
    if(area == 0.) continue;
    const int x0 = std::max(0, int(std::floor(std::min({q[0][0], q[1][0], q[2][0]})))),
              x1 = std::min(S - 1, int(std::ceil(std::max({q[0][0], q[1][0], q[2][0]})))),
              y0 = std::max(0, int(std::floor(std::min({q[0][1], q[1][1], q[2][1]})))),
              y1 = std::min(S - 1, int(std::ceil(std::max({q[0][1], q[1][1], q[2][1]}))));
    for(int y = y0; y <= y1; ++y)
      for(int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        double b[3];
        for(int k = 0; k < 3; ++k) {
          const V3 &a = q[(k + 1) % 3], &c = q[(k + 2) % 3];
          b[k] = ((c[0] - a[0]) * (py - a[1]) - (px - a[0]) * (c[1] - a[1])) / area;
        }
        if(b[0] < 0. || b[1] < 0. || b[2] < 0.) continue;
        const double z = b[0] * q[0][2] + b[1] * q[1][2] + b[2] * q[2][2];
        const std::size_t at = std::size_t(y) * S + x;
        if(z <= zbuf[at]) continue;
        zbuf[at] = z;
        V3 c = m.fc[i];
        if(c[0] < 0.)
          for(int k = 0; k < 3; ++k)
            c[k] = b[0] * m.vc[m.f[i][0]][k] + b[1] * m.vc[m.f[i][1]][k] + b[2] * m.vc[m.f[i][2]][k];
        img[at] = {{shade * c[0], shade * c[1], shade * c[2]}};
      }
  }
  if(argc > 6) {
    // The skeleton over the surface: a white halo first, then the dark line
    // and its joints, so that crossings stay readable.
    std::vector<std::vector<V3> > lines = read_polylines(argv[6]);
    auto pixel = [&](V3 x) {
      rotate(x);
      return V3{{(x[0] - (lo[0] + hi[0]) / 2.) * scale + S / 2., (-(x[1] - (lo[1] + hi[1]) / 2.)) * scale + S / 2., 0.}};
    };
    const double r = S / 240.;
    for(int pass = 0; pass < 2; ++pass) {
      const V3 colour = pass == 0 ? V3{{1., 1., 1.}} : V3{{0.08, 0.08, 0.08}};
      const double radius = pass == 0 ? 2. * r : r;
      for(const auto& line : lines)
        for(std::size_t i = 0; i + 1 < line.size(); ++i) {
          const V3 a = pixel(line[i]), b = pixel(line[i + 1]);
          const int steps = 1 + int(std::hypot(b[0] - a[0], b[1] - a[1]) / (0.5 * r));
          for(int k = 0; k <= steps; ++k) {
            const double t = double(k) / steps;
            dot(img, S, a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), radius, colour);
          }
        }
      for(const auto& line : lines)
        for(const V3* end : {line.data(), line.data() + line.size() - 1}) {
          if(line.empty()) break;
          const V3 e = pixel(*end);
          dot(img, S, e[0], e[1], 2.2 * radius, colour);
        }
    }
  }
  std::vector<unsigned char> rgb(std::size_t(3) * size * size);
  for(int y = 0; y < size; ++y)
    for(int x = 0; x < size; ++x)
      for(int k = 0; k < 3; ++k) {
        double s = 0.;
        for(int dy = 0; dy < 2; ++dy)
          for(int dx = 0; dx < 2; ++dx) s += img[std::size_t(2 * y + dy) * S + 2 * x + dx][k];
        rgb[(std::size_t(y) * size + x) * 3 + k] = (unsigned char)std::lround(std::min(1., s / 4.) * 255.);
      }
  write_png(argv[2], size, size, rgb);
  return 0;
}
