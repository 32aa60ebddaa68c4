// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Blends against creases (issue 12): stepped solids of revolution of random
// proportions, each corner sharp or a quarter-circle fillet of random radius
// rho (`filleted_lathe`, test/support/feature_scores.h: the creases and the
// fillets are known exactly), classified with both `Feature_response_rule`s.
// Per shape and rule one JSON line: the share of the sharp corners' length
// in regions (recall of the creases), convex ones in ridges and concave ones
// in valleys, and per fillet rho / w and the share of its area (farther than
// 2 r from a sharp corner) in regions (false positives); then one summary
// line per rule, mesh kind and rho / w bin.
//
//   fillet_benchmark [shapes (30)] [rho_min / w (0.3)] [rho_max / w (1.6)]
// Two meshings: `graded` (rings at h / 8, h / 4, h / 2 beside every sharp
// corner, as CAD tessellations resolve creases) and `isotropic` (edge h
// everywhere), h = 0.04 (about 0.4 w).

#include "benchmark_support.h"

#include <Reeb_skeleton/classify_features.h>

#include <CGAL/Surface_mesh.h>

#include <feature_scores.h>
#include <mesh_transforms.h>

#include <array>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
typedef CGAL::Surface_mesh<T::Point_3> Mesh;

int main(int argc, char** argv)
{
  const int shapes = argc > 1 ? std::atoi(argv[1]) : 30;
  const double lo = argc > 2 ? std::atof(argv[2]) : 0.3, hi = argc > 3 ? std::atof(argv[3]) : 1.6;
  const double h = 0.04;
  const int bins = 7;
  Reeb_skeleton::benchmark::print_build_line();
  const RS::Feature_response_rule rules[2] = {RS::Feature_response_rule::crease_reach,
                                              RS::Feature_response_rule::any_radius};
  const char* rule_name[2] = {"crease_reach", "any_radius"};
  for(bool graded : {true, false}) {
    const char* meshing = graded ? "graded" : "isotropic";
    // [rule]: sums of crease recall, convex / concave scores; per bin fillet area, featured area
    double recall[2] = {0., 0.}, worst[2] = {1., 1.}, convex[2] = {0., 0.}, concave[2] = {0., 0.};
    std::vector<std::array<double, 2> > bin_area(2 * bins, {0., 0.});
    T::Seeded_random rnd(1234u);
    for(int i = 0; i < shapes; ++i) {
      const double r1 = 0.8 + 0.3 * rnd.uniform(), r2 = r1 * (0.45 + 0.2 * rnd.uniform());
      const double h1 = 0.5 + 0.3 * rnd.uniform(), height = h1 + 0.5 + 0.3 * rnd.uniform();
      const double w = 0.05 * std::sqrt(4. * r1 * r1 + height * height); // about w times the unit
      std::array<double, 4> fillet{};
      int filleted = 0;
      for(int c = 0; c < 4; ++c) {
        fillet[c] = rnd.uniform() < 0.5 ? w * (lo + (hi - lo) * rnd.uniform()) : 0.;
        filleted += fillet[c] > 0.;
      }
      if(filleted == 0) fillet[i % 4] = w * (lo + (hi - lo) * rnd.uniform()); // at least one fillet
      if(filleted == 4) fillet[(i + 1) % 4] = 0.;                              // and one crease
      const T::Lathe l = T::filleted_lathe(r1, r2, h1, height, fillet, h, graded);
      const Mesh m = T::soup_to_mesh<Mesh>(l.soup);
      for(int k = 0; k < 2; ++k) {
        RS::Feature_classification_options o;
        o.response_rule = rules[k];
        const auto c = RS::classify_features(m, RS::parameters::feature_options(o));
        const double unit_w = 0.05 * c.unit_length, margin = 2. * c.radii.back();
        const T::Lathe_scores s = T::lathe_scores(l, c, margin);
        recall[k] += s.crease_covered, worst[k] = (std::min)(worst[k], s.crease_covered);
        convex[k] += s.convex_in_ridges, concave[k] += s.concave_in_valleys;
        std::cout << "{\"bench\":\"fillet\",\"meshing\":\"" << meshing << "\",\"shape\":" << i << ",\"rule\":\""
                  << rule_name[k] << "\",\"faces\":" << num_faces(m) << ",\"h_over_w\":" << h / unit_w
                  << ",\"creases_in_regions\":" << s.crease_covered << ",\"convex_in_ridges\":" << s.convex_in_ridges
                  << ",\"concave_in_valleys\":" << s.concave_in_valleys << ",\"fillets\":[";
        bool first = true;
        for(int corner = 0; corner < 4; ++corner) {
          if(fillet[corner] == 0.) continue;
          const T::Lathe_scores f = T::lathe_scores(l, c, margin, corner);
          const double rho = fillet[corner] / unit_w;
          std::cout << (first ? "" : ",") << "{\"corner\":" << corner << ",\"rho_over_w\":" << rho
                    << ",\"area\":" << f.fillet_area << ",\"in_regions\":" << f.fillet_featured << "}";
          first = false;
          const int b = (std::max)(0, (std::min)(bins - 1, int((rho - lo) / (hi - lo) * bins)));
          bin_area[std::size_t(k * bins + b)][0] += f.fillet_area;
          bin_area[std::size_t(k * bins + b)][1] += f.fillet_area * f.fillet_featured;
        }
        std::cout << "]}" << std::endl;
      }
    }
    for(int k = 0; k < 2; ++k) {
      std::cout << "{\"bench\":\"fillet_summary\",\"meshing\":\"" << meshing << "\",\"rule\":\"" << rule_name[k]
                << "\",\"shapes\":" << shapes << ",\"mean_creases_in_regions\":" << recall[k] / shapes
                << ",\"min_creases_in_regions\":" << worst[k] << ",\"mean_convex_in_ridges\":" << convex[k] / shapes
                << ",\"mean_concave_in_valleys\":" << concave[k] / shapes << ",\"fillet_area_in_regions_by_rho_over_w\":[";
      for(int b = 0; b < bins; ++b) {
        const auto& a = bin_area[std::size_t(k * bins + b)];
        std::cout << (b ? "," : "") << "{\"from\":" << lo + (hi - lo) * b / bins << ",\"to\":" << lo + (hi - lo) * (b + 1) / bins
                  << ",\"area\":" << a[0] << ",\"in_regions\":" << (a[0] > 0. ? a[1] / a[0] : -1.) << "}";
      }
      std::cout << "]}" << std::endl;
    }
  }
}
