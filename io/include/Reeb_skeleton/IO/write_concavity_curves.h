// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the concavity curves of the constriction analysis as CSV and as an
// SVG picture in the manner of Tierny et al. 2006, Figure 11 (raw and
// filtered curve of every node, sweep order along x).

#ifndef REEB_SKELETON_IO_WRITE_CONCAVITY_CURVES_H
#define REEB_SKELETON_IO_WRITE_CONCAVITY_CURVES_H

#include <Reeb_skeleton/IO/internal/file_utilities.h>
#include <Reeb_skeleton/IO/internal/format_number.h>
#include <Reeb_skeleton/Refinement/Constriction.h>
#include <Reeb_skeleton/exceptions.h>

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace Reeb_skeleton {
namespace IO {

/// CSV with header `reeb_node,sample,value,raw,filtered,constriction`: one
/// row per closed contour of every curve; `constriction` is 1 on the
/// contours where a node was subdivided.  `constriction_vertices` lists, per
/// curve, the swept vertices of its constrictions (may be empty).
template <class VertexDescriptor>
void write_concavity_csv(std::ostream& os, const std::vector<Concavity_curve<VertexDescriptor> >& curves,
                         const std::vector<std::vector<VertexDescriptor> >& constriction_vertices = {})
{
  os << "reeb_node,sample,value,raw,filtered,constriction\n";
  for(std::size_t c = 0; c < curves.size(); ++c) {
    const auto& curve = curves[c];
    for(std::size_t i = 0; i < curve.raw.size(); ++i) {
      bool cut = false;
      if(c < constriction_vertices.size())
        cut = std::find(constriction_vertices[c].begin(), constriction_vertices[c].end(), curve.vertices[i]) !=
              constriction_vertices[c].end();
      os << curve.reeb_node << ',' << i << ',' << internal::format_double(curve.value[i]) << ','
         << internal::format_double(curve.raw[i]) << ',' << internal::format_double(curve.filtered[i]) << ','
         << (cut ? 1 : 0) << '\n';
    }
  }
}

/// SVG: one panel per curve (nodes with at least `min_samples` contours),
/// the raw curve in grey, the filtered one in blue, constrictions as red
/// marks, like the paper's Figure 11.
template <class VertexDescriptor>
void write_concavity_svg(std::ostream& os, const std::vector<Concavity_curve<VertexDescriptor> >& curves,
                         const std::vector<std::vector<VertexDescriptor> >& constriction_vertices = {},
                         std::size_t min_samples = 16)
{
  std::vector<std::size_t> shown;
  for(std::size_t c = 0; c < curves.size(); ++c)
    if(curves[c].raw.size() >= min_samples) shown.push_back(c);
  const double w = 640, h = 180, margin = 40;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\""
     << h * double(std::max<std::size_t>(shown.size(), 1)) << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  for(std::size_t row = 0; row < shown.size(); ++row) {
    const auto& curve = curves[shown[row]];
    const double top = h * double(row);
    double lo = 0., hi = 0.;
    for(double x : curve.raw) lo = std::min(lo, x), hi = std::max(hi, x);
    for(double x : curve.filtered) lo = std::min(lo, x), hi = std::max(hi, x);
    if(!(hi > lo)) hi = lo + 1.;
    const std::size_t n = curve.raw.size();
    auto px = [&](std::size_t i) { return margin + (w - 2 * margin) * double(i) / double(std::max<std::size_t>(n - 1, 1)); };
    auto py = [&](double y) { return top + 15 + (h - 35) * (hi - y) / (hi - lo); };
    os << "<text x=\"" << margin << "\" y=\"" << top + 12 << "\">node " << curve.reeb_node << " (" << n
       << " closed contours)</text>\n";
    os << "<line x1=\"" << margin << "\" y1=\"" << py(0.) << "\" x2=\"" << w - margin << "\" y2=\"" << py(0.)
       << "\" stroke=\"#ccc\"/>\n";
    const std::vector<double>* series[2] = {&curve.raw, &curve.filtered};
    const char* colour[2] = {"#999", "#1f5fbf"};
    for(int s = 0; s < 2; ++s) {
      os << "<polyline fill=\"none\" stroke=\"" << colour[s] << "\" stroke-width=\"" << (s ? 1.5 : 0.7) << "\" points=\"";
      for(std::size_t i = 0; i < n; ++i) os << px(i) << ',' << py((*series[s])[i]) << ' ';
      os << "\"/>\n";
    }
    if(shown[row] < constriction_vertices.size())
      for(std::size_t i = 0; i < n; ++i)
        if(std::find(constriction_vertices[shown[row]].begin(), constriction_vertices[shown[row]].end(),
                     curve.vertices[i]) != constriction_vertices[shown[row]].end())
          os << "<circle cx=\"" << px(i) << "\" cy=\"" << py(curve.filtered[i]) << "\" r=\"4\" fill=\"#d62728\"/>\n";
    os << "<text x=\"4\" y=\"" << py(lo) << "\">" << internal::format_double(lo) << "</text>\n";
  }
  os << "</svg>\n";
}

/// Writes `path` as CSV, or as SVG when its extension is `.svg`; throws
/// `Write_error` if it cannot (no partial file is left).
template <class VertexDescriptor>
void write_concavity_curves(const std::string& path, const std::vector<Concavity_curve<VertexDescriptor> >& curves,
                            const std::vector<std::vector<VertexDescriptor> >& constriction_vertices = {})
{
  const bool svg = path.size() >= 4 && path.compare(path.size() - 4, 4, ".svg") == 0;
  internal::write_file(path, [&](std::ostream& os) {
    if(svg) write_concavity_svg(os, curves, constriction_vertices);
    else write_concavity_csv(os, curves, constriction_vertices);
  });
}

} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_WRITE_CONCAVITY_CURVES_H
