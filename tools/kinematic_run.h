// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// `reeb_skeleton --method kinematic FRAME [FRAME ...]`: the kinematic Reeb
// graph of a mesh sequence (doc/kinematic_reeb_graph.md); one mesh is a
// sequence of one frame.  The program's usual outputs describe the
// sequence-wide result (on the first frame's mesh: --segmentation writes the
// sequence-wide face labels, --function the mean mu); the JSON adds
// `frames`, one object per file in order, with `file`, `feature_points`,
// `nodes`, `arcs`, `cycles` and `vertex_parts` (labels in the sequence-wide
// numbering) and the frame's `timings`.

#ifndef REEB_SKELETON_TOOLS_KINEMATIC_RUN_H
#define REEB_SKELETON_TOOLS_KINEMATIC_RUN_H

#include "cli_options.h"
#include "composition.h"
#include "input_numbering.h"
#include "mesh_summary.h"
#include "write_result_json.h"

#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/kinematic_reeb_graph.h>

#include <string>
#include <utility>
#include <vector>

namespace reeb_skeleton_cli {

/// Runs the kinematic Reeb graph on `first` (the mesh of `o.meshes[0]`, as
/// read and repaired by the program) and the other frames of `o.meshes`;
/// returns the sequence-wide result and fills `frames` (JSON, see above).
/// `warn` gets the readers' warnings.
template <class Mesh, class Warn>
Reeb_skeleton::Skeleton_result<Mesh> run_kinematic(const Options& o, const Composition& c, const Mesh& first,
                                                   const Input_numbering& input,
                                                   const Reeb_skeleton::Progress_callback& progress,
                                                   std::vector<std::pair<std::string, double> >& timings,
                                                   Json& frames, Warn&& warn)
{
  namespace RS = Reeb_skeleton;
  std::vector<Mesh> meshes(o.meshes.size());
  meshes[0] = first;
  for(std::size_t f = 1; f < meshes.size(); ++f)
    for(const std::string& w : RS::IO::read_mesh(o.meshes[f], meshes[f]).warnings) warn(o.meshes[f] + ": " + w);
  const auto np = RS::parameters::number_of_eigenpairs(o.eigenpairs)
                    .epsilon(o.epsilon)
                    .extrema_rule(c.extrema)
                    .extrema_crossing(c.crossing)
                    .refine_boundaries(c.refine == 1)
                    .progress(progress);
  RS::Kinematic_sequence_result<Mesh> s = RS::kinematic_reeb_graph_sequence(meshes, np);
  timings.insert(timings.end(), s.timings.begin(), s.timings.end());

  // Every frame's members as the program writes them for one mesh (the
  // extra frames were read without repair: their numbering is the file's).
  const Input_numbering plain;
  frames = Json::array();
  for(std::size_t f = 0; f < meshes.size(); ++f) {
    const Json one = result_json<Mesh>(summarize(meshes[f]), c, o, s.frames[f], f == 0 ? input : plain,
                                       s.frames[f].timings);
    Json frame;
    frame["file"] = o.meshes[f];
    for(const char* member : {"feature_points", "nodes", "arcs", "cycles"}) frame[member] = one[member];
    const std::vector<std::size_t> labels = s.vertex_labels(f);
    Json parts = Json::array();
    for(std::size_t p : f == 0 ? input.input_vertex_parts(labels) : labels)
      parts.push_back(p == RS::Soup_repair::none ? -1 : (long long)(p));
    frame["vertex_parts"] = parts;
    frame["label_agreement"] = s.label_agreement(f);
    frame["timings"] = one["timings"];
    frames.push_back(frame);
  }
  return std::move(s.sequence);
}

} // namespace reeb_skeleton_cli

#endif // REEB_SKELETON_TOOLS_KINEMATIC_RUN_H
