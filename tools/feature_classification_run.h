// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// `reeb_skeleton MESH --method lai`: Lai et al.'s feature classification
// (doc/feature_classification.md) instead of a skeleton.  JSON members
// `feature_regions` (id, kind, faces, area, boundary_loops, skeleton as
// polylines, top) and `face_regions` (a region id per face, -1 for none);
// `--segmentation` writes face_regions + 1 (0: no region); `--ply` the mesh
// coloured by kind; `--remesh FILE` the fs-isotropic mesh (OFF).

#ifndef REEB_SKELETON_TOOLS_FEATURE_CLASSIFICATION_RUN_H
#define REEB_SKELETON_TOOLS_FEATURE_CLASSIFICATION_RUN_H

#include "cli_options.h"
#include "write_result_json.h"

#include <Reeb_skeleton/Features/write_classification_ply.h>
#include <Reeb_skeleton/IO/write_segmentation.h>
#include <Reeb_skeleton/Remeshing/fs_isotropic_remeshing.h>
#include <Reeb_skeleton/classify_features.h>

#include <CGAL/boost/graph/IO/OFF.h>

#include <iostream>
#include <string>
#include <vector>

namespace reeb_skeleton_cli {

template <class Mesh, class Summary, class Numbering>
int run_feature_classification(const Options& o, const Mesh& mesh, const Summary& summary, const Numbering& input,
                               std::vector<std::pair<std::string, double> >& timings)
{
  namespace RS = Reeb_skeleton;
  RS::Feature_classification_options options;
  options.response_rule =
    o.feature_rule == "any_radius" ? RS::Feature_response_rule::any_radius : RS::Feature_response_rule::crease_reach;
  auto np = RS::parameters::fs_weight(o.fs_weight);
  const auto c = o.radii.empty() ? RS::classify_features(mesh, np.feature_options(options))
                                 : RS::classify_features(mesh, np.feature_options(options).invariant_radii(o.radii));
  timings.insert(timings.end(), c.timings.begin(), c.timings.end());
  auto vim = CGAL::get_initialized_vertex_index_map(mesh);
  auto fim = CGAL::get_initialized_face_index_map(mesh);
  auto input_vertex = [&](auto v) { return input.input_vertex(std::size_t(get(vim, v))); };
  if(!o.segmentation.empty()) {
    std::vector<std::size_t> parts;
    for(int r : c.face_region) parts.push_back(std::size_t(r + 1));
    RS::IO::write_segmentation(o.segmentation, parts);
  }
  if(!o.ply.empty()) RS::write_classification_ply(o.ply, mesh, c);
  if(!o.remesh.empty()) {
    Mesh out;
    double mean_edge = 0.;
    auto vpm = get(CGAL::vertex_point, mesh);
    for(auto e : edges(mesh))
      mean_edge += std::sqrt(CGAL::squared_distance(get(vpm, source(halfedge(e, mesh), mesh)),
                                                    get(vpm, target(halfedge(e, mesh), mesh))));
    mean_edge /= double(num_edges(mesh));
    RS::fs_isotropic_remeshing(mesh, mean_edge / c.unit_length, out, np);
    if(!CGAL::IO::write_OFF(o.remesh, out, CGAL::parameters::stream_precision(17)))
      throw RS::Bad_input(RS::Input_problem::unreadable_file, "cannot write " + o.remesh);
  }
  if(!o.json.empty()) {
    Json doc;
    doc["mesh"] = o.mesh;
    doc["vertices"] = summary.vertices;
    doc["faces"] = summary.faces;
    doc["parameters"] = {{"method", "lai"}, {"fs_weight", o.fs_weight}, {"feature_rule", o.feature_rule}, {"radii", c.radii},
                         {"unit_length", c.unit_length}};
    Json regions = Json::array();
    for(const auto& r : c.regions) {
      Json faces = Json::array(), loops = Json::array(), skeleton = Json::array();
      for(auto f : r.faces) faces.push_back(std::size_t(get(fim, f)));
      for(const auto& l : r.boundary_loops) {
        Json loop = Json::array();
        for(auto v : l) loop.push_back(input_vertex(v));
        loops.push_back(loop);
      }
      for(const auto& p : r.skeleton) {
        Json line = Json::array();
        for(const auto& x : p) line.push_back({x.x(), x.y(), x.z()});
        skeleton.push_back(line);
      }
      Json region = {{"id", r.id}, {"kind", RS::to_string(r.kind)}, {"faces", faces}, {"area", r.area},
                     {"boundary_loops", loops}, {"skeleton", skeleton}};
      if(r.top) region["top"] = input_vertex(*r.top);
      regions.push_back(region);
    }
    doc["feature_regions"] = regions;
    doc["face_regions"] = c.face_region;
    Json t = Json::object();
    for(const auto& x : timings) t[x.first] = x.second;
    doc["timings"] = t;
    RS::IO::internal::write_file(o.json, [&](std::ostream& os) { write_json_document(os, doc); });
  }
  if(!o.quiet) {
    std::cout << "reeb_skeleton: " << o.mesh << "\n  mesh: " << summary.vertices << " vertices, " << summary.faces
              << " faces\n  method lai: fs weight " << o.fs_weight << "\n  feature regions: " << c.regions.size()
              << " (" << c.count(RS::Feature_kind::ridge) << " ridges, " << c.count(RS::Feature_kind::valley)
              << " valleys, " << c.count(RS::Feature_kind::prong) << " prongs, " << c.count(RS::Feature_kind::bridge)
              << " bridges, " << c.count(RS::Feature_kind::tunnel) << " tunnels)\n  time:";
    for(const auto& x : timings) std::printf(" %s %.3f s,", x.first.c_str(), x.second);
    std::printf("\n");
  }
  return 0;
}

} // namespace reeb_skeleton_cli

#endif // REEB_SKELETON_TOOLS_FEATURE_CLASSIFICATION_RUN_H
