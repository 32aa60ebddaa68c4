// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The JSON output of the `reeb_skeleton` program, built with nlohmann-json
// (`nlohmann::ordered_json`: members in the order written, numbers the
// shortest decimal that reads back to the same double).

#ifndef REEB_SKELETON_TOOLS_WRITE_RESULT_JSON_H
#define REEB_SKELETON_TOOLS_WRITE_RESULT_JSON_H

#include "cli_options.h"
#include "composition.h"
#include "input_numbering.h"
#include "mesh_summary.h"

#include <Reeb_skeleton/Curvature/Tailor_curvature.h>
#include <Reeb_skeleton/Skeleton.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <boost/range/iterator_range.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace reeb_skeleton_cli {

typedef nlohmann::ordered_json Json;

/// Writes `doc` (an object) with one member per line, and arrays of objects
/// or arrays with one element per line: readable, and diff-friendly, where
/// `dump(2)` would put every vertex id of a million-vertex mesh on its own line.
/// Invalid UTF-8 in strings (file names) becomes U+FFFD.
inline void write_json_document(std::ostream& os, const Json& doc)
{
  auto compact = [](const Json& v) { return v.dump(-1, ' ', false, Json::error_handler_t::replace); };
  os << "{\n";
  std::size_t i = 0;
  for(auto it = doc.begin(); it != doc.end(); ++it, ++i) {
    os << "  " << compact(Json(it.key())) << ": ";
    const Json& v = it.value();
    const bool rows = v.is_array() && !v.empty() && (v.front().is_object() || v.front().is_array());
    if(!rows) os << compact(v);
    else {
      os << "[\n";
      for(std::size_t k = 0; k < v.size(); ++k) os << "    " << compact(v[k]) << (k + 1 < v.size() ? ",\n" : "\n");
      os << "  ]";
    }
    os << (i + 1 < doc.size() ? ",\n" : "\n");
  }
  os << "}\n";
}

/// A finite number (JSON has no NaN; a NaN here is a bug upstream, not data).
inline Json finite(double x, const char* what)
{
  if(!std::isfinite(x)) throw std::logic_error(std::string("non-finite ") + what + " in the result");
  return Json(x);
}

template <class Point>
Json point_json(const Point& p)
{
  return Json::array({finite(double(p.x()), "coordinate"), finite(double(p.y()), "coordinate"),
                      finite(double(p.z()), "coordinate")});
}

/// Everything the program computed, vertex indices in the input's numbering
/// (`numbering`: the file's, also after a repair).
template <class Mesh, class Result>
Json result_json(const Mesh_summary& summary, const Composition& c, const Options& o, const Result& r,
                 const Input_numbering& numbering, const std::vector<std::pair<std::string, double> >& timings)
{
  namespace RS = Reeb_skeleton;
  auto vim = r.vertex_index_map;
  auto input_vertex = [&](auto v) { return numbering.input_vertex(std::size_t(get(vim, v))); };
  const auto& sk = r.skeleton;
  Json doc;

  doc["input"] = {{"file", o.mesh},
                  {"vertices", numbering.repair ? numbering.points.size() : summary.vertices},
                  {"faces", numbering.repair ? numbering.polygons.size() : summary.faces},
                  {"components", summary.components},
                  {"boundary_loops", summary.boundary_loops},
                  {"euler_characteristic", summary.euler_characteristic},
                  {"genus", summary.genus}};
  if(numbering.repair)
    doc["repair"] = {{"vertices", summary.vertices}, {"faces", summary.faces}, {"changes", numbering.repair->changes}};

  // The default radii are the region rule's (Curvature_region_features).
  const std::vector<double> radii =
    !c.radii.empty() ? c.radii
    : c.regions == RS::Feature_region_rule::scale_discs ? RS::Curvature_region_features<>::default_disc_radii()
                                                         : RS::Tailor_curvature<Mesh>::default_radii();
  doc["parameters"] = {
    {"method", c.method},
    {"features", c.features},
    {"distance", c.distance},
    {"fs_weight", c.fs_weight},
    {"eigenpairs", o.eigenpairs},
    {"graph", c.graph},
    {"epsilon", o.epsilon},
    {"radii", radii},
    {"threshold", c.threshold ? *c.threshold : RS::Tailor_curvature<Mesh>::default_threshold()},
    {"cutoff", o.cutoff},
    {"refine", c.refine == 1},
    {"extrema", rule_name(c.extrema)},
    {"extrema_crossing", rule_name(c.crossing)},
    {"constriction_rule", rule_name(c.constrictions)},
    {"region_rule", rule_name(c.regions)},
    {"tailor_measure", rule_name(RS::Curvature_region_features<>({}, std::nullopt, c.regions, c.measure).measure())},
    {"connected_parts", c.connected_parts},
    {"merge_parts", c.merge_parts},
    {"junction_boundaries", c.junction_boundaries},
    {"minimum_part_area", c.minimum_part_area},
    {"merge_rule", rule_name(c.merge_rule)}};

  Json features = Json::array();
  for(auto v : r.feature_points) features.push_back(input_vertex(v));
  doc["feature_points"] = features;
  doc["reeb_graph_nodes"] = r.reeb_graph_nodes;

  Json nodes = Json::array();
  for(auto n : boost::make_iterator_range(vertices(sk))) {
    const auto& d = sk[n];
    nodes.push_back({{"id", std::size_t(n)},
                     {"kind", RS::to_string(d.kind)},
                     {"component", d.component},
                     {"point", point_json(d.point)},
                     {"value", Json::array({finite(d.f_min, "node value"), finite(d.f_max, "node value")})},
                     {"vertex_count", d.vertices.size()}});
  }
  doc["nodes"] = nodes;

  Json arcs = Json::array();
  for(auto e : boost::make_iterator_range(edges(sk))) {
    Json line = Json::array();
    for(const auto& p : sk[e].polyline) line.push_back(point_json(p));
    arcs.push_back({{"source", std::size_t(source(e, sk))}, {"target", std::size_t(target(e, sk))}, {"polyline", line}});
  }
  doc["arcs"] = arcs;

  Json basis = Json::array();
  for(const auto& cycle : RS::fundamental_cycles(sk)) {
    Json ids = Json::array();
    for(auto n : cycle) ids.push_back(std::size_t(n));
    basis.push_back(ids);
  }
  doc["cycles"] = {{"count", basis.size()}, {"basis", basis}};

  Json constrictions = Json::array();
  for(const auto& k : r.constrictions) {
    Json loop = Json::array();
    for(auto v : k.loop) loop.push_back(input_vertex(v));
    constrictions.push_back({{"reeb_node", k.reeb_node},
                             {"node_before", k.node_before},
                             {"node_after", k.node_after},
                             {"vertex", input_vertex(k.vertex)},
                             {"centroid", point_json(k.centroid)},
                             {"value", finite(k.value, "constriction value")},
                             {"concavity", finite(k.concavity, "concavity")},
                             {"loop", loop}});
  }
  doc["constrictions"] = constrictions;
  if(numbering.repair) {
    // -1: a vertex the repair removed (isolated), which belongs to no part.
    Json parts = Json::array();
    for(std::size_t p : numbering.input_vertex_parts(r.vertex_node))
      parts.push_back(p == RS::Soup_repair::none ? -1 : (long long)(p));
    doc["vertex_parts"] = parts;
  } else {
    doc["vertex_parts"] = r.vertex_node;
  }

  Json t = Json::object();
  for(const auto& s : timings) t[s.first] = s.second;
  doc["timings"] = t;
  return doc;
}

} // namespace reeb_skeleton_cli

#endif // REEB_SKELETON_TOOLS_WRITE_RESULT_JSON_H
