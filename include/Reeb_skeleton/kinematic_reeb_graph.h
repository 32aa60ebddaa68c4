// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The kinematic Reeb graph and segmentation of mesh sequences (paper 002,
// SPEC section 3), composed from the package's stages:
//   Laplace-Beltrami eigenpairs -> diffusion distance -> feature points by
//   crossed extrema -> mean eccentricity mu -> interval Reeb graph ->
//   boundary refinement at K_min minima.

#ifndef REEB_SKELETON_KINEMATIC_REEB_GRAPH_H
#define REEB_SKELETON_KINEMATIC_REEB_GRAPH_H

#include <Reeb_skeleton/Distance/Diffusion_distance.h>
#include <Reeb_skeleton/Feature_points/feature_point_policies.h>
#include <Reeb_skeleton/Mapping/Mean_diffusion_eccentricity.h>
#include <Reeb_skeleton/Refinement/Concave_boundary_refinement.h>
#include <Reeb_skeleton/Refinement/refinement_policies.h>
#include <Reeb_skeleton/Sequence/consistent_labels.h>
#include <Reeb_skeleton/Skeleton_result.h>
#include <Reeb_skeleton/Sweep/Interval_graph.h>
#include <Reeb_skeleton/compose_skeleton.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/compose_method.h>
#include <Reeb_skeleton/internal/Vertex_jet_fitting.h>
#include <Reeb_skeleton/parameters.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Reeb_skeleton {

namespace internal {

// The kinematic method keeps the paper's 1-ring extrema by default
// (`extrema_rule` chooses): its robustness was measured with them, and the
// persistent rule, the skeletons' default since issue 10, lowers the
// Spearman correlation of mu under a punched hole on the cat from 0.93 to
// 0.83 (test_kinematic).
template <class NamedParameters>
Extrema_rule kinematic_extrema_rule(const NamedParameters& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::extrema_rule), Extrema_rule::literal);
}

// The crossing of the extrema by default: within epsilon (SPEC 1.2), the
// rule this method's sequences and measurements were made with; the crossing
// by caps and through the sum (`extrema_crossing`; the sum is the other
// methods' default) were measured on geodesic distances only
// (doc/shape_quality.md).
template <class NamedParameters>
Extrema_crossing kinematic_extrema_crossing(const NamedParameters& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::extrema_crossing),
                                      Extrema_crossing::epsilon_ball);
}

template <class NamedParameters>
void reject_kinematic_conflicts()
{
  typedef NamedParameters NP;
  REEB_SKELETON_REJECT_IGNORED(NP, refinement_policy_t, refine_boundaries_t, "the refinement policy decides");
  REEB_SKELETON_REJECT_IGNORED(NP, refinement_policy_t, boundary_window_t, "give the options to the refinement policy");
  REEB_SKELETON_REJECT_IGNORED(NP, refinement_policy_t, boundary_levels_t, "give the options to the refinement policy");
  REEB_SKELETON_REJECT_IGNORED(NP, refinement_policy_t, boundary_smoothing_t,
                               "give the options to the refinement policy");
  REEB_SKELETON_REJECT_IGNORED(NP, graph_builder_t, number_of_intervals_t, "give it to the graph builder");
  REEB_SKELETON_REJECT_IGNORED(NP, feature_point_policy_t, epsilon_t, "give epsilon to the feature-point policy");
  REEB_SKELETON_REJECT_IGNORED(NP, feature_point_policy_t, diameter_iterations_t,
                               "give diameter_iterations to the feature-point policy");
  REEB_SKELETON_REJECT_IGNORED(NP, distance_policy_t, number_of_eigenpairs_t, "the distance policy has its own");
  REEB_SKELETON_REJECT_IGNORED(NP, distance_policy_t, spectral_shift_t, "the distance policy has its own");
  REEB_SKELETON_REJECT_IGNORED(NP, distance_policy_t, laplacian_triangulation_t, "the distance policy has its own");
  REEB_SKELETON_REJECT_IGNORED(NP, distance_policy_t, diffusion_time_index_t, "the distance policy has its own");
  REEB_SKELETON_REJECT_IGNORED(NP, distance_policy_t, diffusion_time_range_t, "the distance policy has its own");
  static_assert(!has_parameter<NP, internal_np::cutoff_frequency_t>() &&
                  !has_parameter<NP, internal_np::refine_constrictions_t>(),
                "cutoff_frequency and refine_constrictions belong to the constriction refinement; "
                "pass Constriction_refinement<>(options) as the refinement_policy");
}

/// `f(policy)` with the method's refinement.
template <class NamedParameters, class F>
decltype(auto) with_boundary_refinement(const NamedParameters& np, F&& f)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  if constexpr(has_parameter<NamedParameters, internal_np::refinement_policy_t>()) {
    return f(parameters::get_parameter_reference(np, internal_np::refinement_policy));
  } else {
    const bool refine = choose_parameter(get_parameter(np, internal_np::refine_boundaries), true);
    return f(Optional_refinement<Concave_boundary_refinement<> >{
      Concave_boundary_refinement<>(concave_boundary_options(np)), refine});
  }
}

/// Faces of a mesh as sorted triples of vertex indices, each rotated to its
/// smallest vertex: equal for two meshes of the same connectivity, whatever
/// the order in which their types store faces and halfedges.
template <class TriangleMesh>
std::vector<std::array<Index, 3> > canonical_faces(const Indexed_mesh<TriangleMesh>& mesh)
{
  std::vector<std::array<Index, 3> > out;
  const TriangleMesh& tm = mesh.mesh();
  out.reserve(num_faces(tm));
  for(auto f : faces(tm)) {
    std::array<Index, 3> t{{-1, -1, -1}};
    int k = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      if(k < 3) t[k++] = mesh.index(v);
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The skeleton, the vertex and face maps of a result from its region graph.
template <class TriangleMesh>
void finish_result(const Indexed_mesh<TriangleMesh>& mesh, const Region_graph& g, Skeleton_result<TriangleMesh>& r)
{
  r.vertex_index_map = CGAL::get_initialized_vertex_index_map(mesh.mesh());
  r.face_index_map = CGAL::get_initialized_face_index_map(mesh.mesh());
  region_graph_to_skeleton(mesh, g, r.skeleton);
  r.vertex_node.assign(g.owner.begin(), g.owner.end());
  assign_face_nodes(mesh, g, r);
}

/// Per face (by `face_index`), the label of the vertex that gives the face
/// its node in `g` (`last_swept_vertices()`).
template <class TriangleMesh, class FaceIndexMap>
std::vector<std::size_t> face_labels(const Indexed_mesh<TriangleMesh>& mesh, const Region_graph& g,
                                     const std::vector<std::size_t>& vertex_labels, FaceIndexMap face_index)
{
  const std::vector<Index> last = last_swept_vertices(mesh, g, face_index);
  std::vector<std::size_t> out(last.size());
  for(std::size_t f = 0; f < last.size(); ++f) out[f] = vertex_labels[std::size_t(last[f])];
  return out;
}

/// Per component, an estimate of the diameter under `distance`: the
/// largest distance from the vertex farthest from its smallest vertex (a
/// double sweep; exact on trees, within a factor 2 always).
template <class Distance>
std::vector<double> component_diameters(const std::vector<Index>& component, Index nc, Index n,
                                        const Distance& distance)
{
  std::vector<Index> first(std::size_t(nc), -1), far(std::size_t(nc), -1);
  for(Index v = 0; v < n; ++v)
    if(first[component[v]] == -1) first[component[v]] = v;
  std::vector<double> d;
  distance(first, d);
  for(Index v = 0; v < n; ++v)
    if(far[component[v]] == -1 || d[v] > d[far[component[v]]]) far[component[v]] = v;
  distance(far, d);
  std::vector<double> diameter(std::size_t(nc), 0.);
  for(Index v = 0; v < n; ++v) diameter[component[v]] = (std::max)(diameter[component[v]], d[v]);
  return diameter;
}

/// The feature points that persist through a sequence: a feature point of
/// any frame counts the frames that have one of their own feature points
/// within `epsilon` diameters of it (`near[f][v]`: the distance of `v` to
/// frame `f`'s feature points, in diameters); those counted by at least
/// half of the frames are accepted, most persistent first (ties: frame,
/// then the frame's own order), unless an accepted one lies within
/// `epsilon` diameters of it in `first` (the first frame's distance).
template <class Distance>
std::vector<Index> persistent_feature_points(const std::vector<std::vector<Index> >& own,
                                             const std::vector<std::vector<double> >& near, const Distance& first,
                                             const std::vector<Index>& component, Index nc, double epsilon)
{
  struct Candidate { Index v; std::size_t frame, order, count; };
  std::vector<Candidate> candidates;
  for(std::size_t f = 0; f < own.size(); ++f)
    for(std::size_t i = 0; i < own[f].size(); ++i) {
      std::size_t count = 0;
      for(std::size_t g = 0; g < own.size(); ++g) count += near[g][own[f][i]] < epsilon ? 1 : 0;
      candidates.push_back({own[f][i], f, i, count});
    }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.count > b.count; });
  const std::vector<double> diameter = component_diameters(component, nc, Index(near.front().size()), first);
  std::vector<Index> accepted;
  std::vector<double> d;
  for(const Candidate& c : candidates) {
    if(2 * c.count < own.size()) break;
    first(std::vector<Index>(1, c.v), d);
    bool close = false;
    for(Index q : accepted) close = close || d[q] < epsilon * diameter[component[c.v]];
    if(!close) accepted.push_back(c.v);
  }
  return accepted;
}

/// The interval boundaries of the sequence-wide mu carried to a frame, per
/// component: each boundary `L` of the sequence becomes the level `c` of the
/// frame's mu whose sublevel set `{mu_f < c}` differs from the sequence's
/// `{mean < L}` in the fewest vertices.  So the frame is cut where the
/// sequence is, vertex for vertex as far as one level of the frame's own mu
/// allows; the same quantile instead (the earlier rule) keeps the count
/// below the level but not which vertices are there.  Ties go to the lowest
/// such level; only values enter, so the choice does not depend on the
/// vertex numbering.
inline std::vector<std::vector<double> > transported_levels(const std::vector<std::vector<double> >& levels,
                                                            const std::vector<double>& mean,
                                                            const std::vector<double>& frame,
                                                            const std::vector<Index>& component, Index nc)
{
  std::vector<std::vector<std::size_t> > members(static_cast<std::size_t>(nc));
  for(std::size_t v = 0; v < mean.size(); ++v) members[component[v]].push_back(v);
  std::vector<std::vector<double> > out(static_cast<std::size_t>(nc));
  for(Index c = 0; c < nc && std::size_t(c) < levels.size(); ++c) {
    std::vector<std::size_t>& m = members[c];
    std::sort(m.begin(), m.end(), [&](std::size_t x, std::size_t y) { return frame[x] < frame[y]; });
    const std::vector<double>& l = levels[c];
    for(std::size_t k = 1; k + 1 < l.size(); ++k) {
      // Sweep the frame's values upwards: the difference from {mean < L}
      // drops by one at a vertex of that set and grows by one at another; a
      // level can only sit between two distinct values.
      long difference = 0;
      for(std::size_t v : m) difference += mean[v] < l[k] ? 1 : 0;
      long best = difference;
      std::size_t below = 0; // vertices below the best level
      for(std::size_t i = 0; i < m.size();) {
        std::size_t j = i;
        for(; j < m.size() && frame[m[j]] == frame[m[i]]; ++j) difference += mean[m[j]] < l[k] ? -1 : 1;
        if(difference < best && j < m.size()) best = difference, below = j;
        i = j;
      }
      if(below == 0) continue; // no level of the frame does better than none
      out[c].push_back(0.5 * (frame[m[below - 1]] + frame[m[below]]));
    }
  }
  return out;
}
} // namespace internal

/// \ingroup PkgReebSkeletonMethods
/// The kinematic Reeb graph of `tm` (paper 002, SPEC section 3): a
/// sequence of one frame.
///
/// Stages: the diffusion distance (`Diffusion_distance`: the smallest
/// `number_of_eigenpairs` Laplace-Beltrami eigenpairs per connected
/// component); feature points by crossed extrema of the diffusion distance
/// (`Crossed_extrema_features`); the mean eccentricity mu
/// (`Mean_diffusion_eccentricity`); the interval Reeb graph
/// (`Interval_graph`: regions = nodes, adjacent regions = arcs; on a closed
/// surface, cycles = genus); and the boundary refinement at K_min minima
/// (`Concave_boundary_refinement`).  Open meshes are accepted (natural
/// boundary conditions).  Returns the same `Skeleton_result` as the other
/// methods: `vertex_node` / `face_node` are the segmentation, `function` is mu.
///
/// Named parameters: the chain's policies (`distance_policy`,
/// `feature_point_policy`, `mapping_policy`, `graph_builder`,
/// `refinement_policy`), which replace the defaults above; the options of
/// the defaults: `number_of_eigenpairs` (100), `spectral_shift` (0.01),
/// `laplacian_triangulation` (`intrinsic_delaunay`), `diffusion_time_index`
/// (100), `diffusion_time_range`, `epsilon` (0.05), `diameter_iterations`
/// (8), `number_of_intervals` (16), `refine_boundaries` (true),
/// `boundary_window` (0.5), `boundary_levels` (8), `boundary_smoothing`
/// (0.05), `jet_fitting_rings` (2); and `vertex_point_map`, `geom_traits`,
/// `progress`, the output maps of `compose_skeleton()`.
/// A named parameter that a given policy would make useless is a compile error.
///
/// \throws Bad_input when `tm` is not a valid input (`check_input()`) or a
/// parameter is out of range.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Skeleton_result<TriangleMesh> kinematic_reeb_graph(const TriangleMesh& tm,
                                                   const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  internal::reject_kinematic_conflicts<NamedParameters>();
  auto crossed = [&] {
    return Crossed_extrema_features(choose_parameter(get_parameter(np, internal_np::epsilon), 0.05),
                                    choose_parameter(get_parameter(np, internal_np::diameter_iterations), 8),
                                    internal::kinematic_extrema_rule(np),
                                    choose_parameter(get_parameter(np, internal_np::extrema_persistence), -1.),
                                    internal::kinematic_extrema_crossing(np));
  };
  auto intervals = [&] {
    return Interval_graph(choose_parameter(get_parameter(np, internal_np::number_of_intervals), std::size_t(16)));
  };
  return internal::with_checked_mesh(tm, np, [&](const auto& mesh, auto& timer, auto& r) {
    internal::with_policy<internal_np::feature_point_policy_t>(np, crossed, [&](const auto& fp) {
      internal::with_policy<internal_np::mapping_policy_t>(np, [] { return Mean_diffusion_eccentricity(); },
                                                          [&](const auto& mp) {
        internal::with_policy<internal_np::graph_builder_t>(np, intervals, [&](const auto& gb) {
          internal::with_boundary_refinement(np, [&](const auto& rp) {
            if constexpr(internal::has_parameter<NamedParameters, internal_np::distance_policy_t>()) {
              internal::with_distance(mesh, np, [&](const auto& d) {
                internal::compose_on(mesh, fp, mp, gb, rp, d, np, timer, r, false);
                return 0;
              });
            } else {
              const Diffusion_distance<TriangleMesh> diffusion(tm, mesh.shared_arrays(), np);
              timer.done("eigenpairs");
              const internal::Checked_distance<Diffusion_distance<TriangleMesh> > d{
                diffusion, std::size_t(mesh.number_of_vertices())};
              // The merge of parts was measured on the other methods only, and the
              // sequence's frames do not run it: off unless merge_parts(true).
              internal::compose_on(mesh, fp, mp, gb, rp, d, np, timer, r, false);
            }
            return 0;
          });
          return 0;
        });
        return 0;
      });
      return 0;
    });
  });
}

/// \ingroup PkgReebSkeletonMethods
/// What `kinematic_reeb_graph_sequence()` returns.
template <class TriangleMesh>
struct Kinematic_sequence_result
{
  /// The sequence-wide segmentation, on the first frame's mesh: the interval
  /// graph of mu averaged over the frames, refined with K_min averaged over
  /// the frames; `function` is the mean mu, `feature_points` the kinematic
  /// feature points (see `frames`).  Its node ids are the region labels.
  Skeleton_result<TriangleMesh> sequence;
  /// Per frame, on its own mesh: its own graph and segmentation (node ids of
  /// its own graph), cut at the sequence-wide interval boundaries moved to the
  /// same quantiles of its mu; `function` is its mu, `feature_points` the
  /// kinematic ones (those that persist through the sequence, the same
  /// vertices in every frame).
  std::vector<Skeleton_result<TriangleMesh> > frames;
  /// Per frame: its own feature points (crossed extrema of its diffusion
  /// distance), before the persistence test.
  std::vector<std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> > frame_feature_points;
  /// Per frame, per node of its graph: its label in the sequence-wide
  /// numbering (`consistent_labels()`): the id of the sequence-wide region it
  /// overlaps most, matched one to one, or an extra label from
  /// `sequence.skeleton`'s node count up.
  std::vector<std::vector<std::size_t> > frame_labels;
  /// Per frame, the label of every vertex (by vertex index) and of every face
  /// (by face index): its node's label, except in a node that holds most of
  /// two or more sequence-wide regions (the frame's intervals joined them),
  /// whose vertices keep the label of those regions (`consistent_labels()`);
  /// a face takes the label of the vertex that gives it its node.
  std::vector<std::vector<std::size_t> > frame_vertex_labels, frame_face_labels;
  /// Labels in use: sequence-wide regions plus extra labels.
  std::size_t number_of_labels = 0;
  /// Seconds per stage of the sequence-wide part, and symbolic analyses of
  /// the eigen solver over the whole sequence (1 per component when the
  /// factorisation pattern never grew).
  std::vector<std::pair<std::string, double> > timings;
  std::size_t symbolic_analyses = 0;
  /// Component eigen solves over the sequence: cold (Lanczos) ones, and
  /// those answered by the warm start (`warm_start`: the previous frame's
  /// eigenpairs, kept or verified as converged).
  std::size_t cold_solves = 0, warm_solves = 0;

  /// The label of every vertex (by vertex index) in frame `f`.
  const std::vector<std::size_t>& vertex_labels(std::size_t f) const { return frame_vertex_labels[f]; }
  /// The label of every face (by face index) in frame `f`.
  const std::vector<std::size_t>& face_labels(std::size_t f) const { return frame_face_labels[f]; }
  /// The fraction of vertices whose label in frame `f` is their sequence-wide one.
  double label_agreement(std::size_t f) const
  {
    const std::vector<std::size_t>& l = vertex_labels(f);
    std::size_t same = 0;
    for(std::size_t v = 0; v < l.size(); ++v) same += l[v] == sequence.vertex_node[v] ? 1 : 0;
    return l.empty() ? 1. : double(same) / double(l.size());
  }
};

/// \ingroup PkgReebSkeletonMethods
/// The kinematic Reeb graph of a mesh sequence (SPEC 3.7): `frames` is a
/// range of meshes of type `TriangleMesh` with the same connectivity (the
/// same faces on the same vertex indices), e.g. the poses of an animation.
///
/// Every frame gets its own graph and segmentation (`kinematic_reeb_graph()`
/// on that frame; the eigen solver keeps its ordering and symbolic
/// factorisation from frame to frame); one sequence-wide segmentation is
/// built from mu averaged over the frames, and every frame's regions are
/// labelled in its numbering so that a vertex keeps its label wherever its
/// region persists (`Kinematic_sequence_result`).
///
/// Named parameters: those of `kinematic_reeb_graph()` that set the
/// defaults' options (`number_of_eigenpairs`, `epsilon`,
/// `number_of_intervals`, `refine_boundaries`, the boundary and diffusion
/// options, `geom_traits`), `warm_start` (default true: a frame starts from
/// the previous frame's eigenpairs, `Spectrum_options::warm_start`) and
/// `progress` (also called with stage `frames` and the fraction of frames
/// done).  The chain's policies and output maps,
/// which are bound to one mesh, are not accepted (compile error); nor is
/// `vertex_point_map`: every frame uses its own points.
///
/// \throws Bad_input on an empty sequence, a frame that is not a valid
/// input, or a frame whose connectivity differs from the first frame's
/// (`Input_problem::different_connectivity`, naming the frame).
template <class FrameRange, class NamedParameters = parameters::Default_named_parameters>
Kinematic_sequence_result<std::decay_t<decltype(*std::begin(std::declval<const FrameRange&>()))> >
kinematic_reeb_graph_sequence(const FrameRange& frames, const NamedParameters& np = parameters::default_values())
{
  typedef std::decay_t<decltype(*std::begin(frames))> TriangleMesh;
  typedef NamedParameters NP;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  internal::reject_kinematic_conflicts<NP>();
  static_assert(!internal::has_parameter<NP, internal_np::distance_policy_t>() &&
                  !internal::has_parameter<NP, internal_np::feature_point_policy_t>() &&
                  !internal::has_parameter<NP, internal_np::mapping_policy_t>() &&
                  !internal::has_parameter<NP, internal_np::graph_builder_t>() &&
                  !internal::has_parameter<NP, internal_np::refinement_policy_t>() &&
                  !internal::has_parameter<NP, internal_np::vertex_function_map_t>(),
                "a sequence runs the method's own policies on every frame (a policy is bound to one mesh)");
  static_assert(!internal::has_parameter<NP, internal_np::vertex_node_map_t>() &&
                  !internal::has_parameter<NP, internal_np::face_node_map_t>() &&
                  !internal::has_parameter<NP, internal_np::vertex_function_output_map_t>() &&
                  !internal::has_parameter<NP, internal_np::feature_points_output_iterator_t>(),
                "output maps are per mesh: read Kinematic_sequence_result instead");
  static_assert(!internal::has_parameter<NP, CGAL::internal_np::vertex_point_t>(),
                "every frame of a sequence uses its own points: vertex_point_map is not accepted");

  const Progress_callback progress = choose_parameter(get_parameter(np, internal_np::progress), Progress_callback());
  const std::size_t nf = std::size_t(std::distance(std::begin(frames), std::end(frames)));
  if(nf == 0) throw Bad_input(Input_problem::empty_mesh, "the sequence has no frame");

  Kinematic_sequence_result<TriangleMesh> out;
  const double epsilon = choose_parameter(get_parameter(np, internal_np::epsilon), 0.05);
  const Crossed_extrema_features features(epsilon,
                                          choose_parameter(get_parameter(np, internal_np::diameter_iterations), 8),
                                          internal::kinematic_extrema_rule(np),
                                          choose_parameter(get_parameter(np, internal_np::extrema_persistence), -1.),
                                          internal::kinematic_extrema_crossing(np));
  const Mean_diffusion_eccentricity mapping;
  const Interval_graph builder(choose_parameter(get_parameter(np, internal_np::number_of_intervals), std::size_t(16)));
  const bool refine = choose_parameter(get_parameter(np, internal_np::refine_boundaries), true);
  const Concave_boundary_refinement<> refinement(internal::concave_boundary_options(np));
  Spectrum_options spectrum_options = internal::spectrum_options(np);
  // Frames of a sequence start from the previous frame's eigenpairs unless told not to.
  spectrum_options.warm_start = choose_parameter(get_parameter(np, internal_np::warm_start), true);
  const Diffusion_options diffusion_options = internal::diffusion_options(np);
  const int rings = choose_parameter(get_parameter(np, internal_np::jet_fitting_rings), 2);
  std::vector<const TriangleMesh*> frame;
  for(const TriangleMesh& tm : frames) frame.push_back(&tm);
  out.frames.resize(nf);

  // Pass 0: check every frame and give its stiffness pattern to the eigen
  // solvers, so that all frames are factored with one ordering (one symbolic
  // analysis per component, and identical frames give identical results
  // wherever they are in the sequence).
  std::shared_ptr<Laplace_beltrami_spectrum> spectrum;
  std::vector<std::unique_ptr<const Indexed_mesh<TriangleMesh> > > mesh(nf);
  {
    internal::Stage_timer timer(out.timings, progress);
    std::vector<std::array<Index, 3> > faces0;
    for(std::size_t f = 0; f < nf; ++f) {
      check_input(*frame[f], np);
      mesh[f].reset(new Indexed_mesh<TriangleMesh>(*frame[f], np));
      if(f == 0) {
        faces0 = internal::canonical_faces(*mesh[f]);
        spectrum = std::make_shared<Laplace_beltrami_spectrum>(mesh[f]->components(), mesh[f]->number_of_components(),
                                                               mesh[f]->number_of_vertices(), spectrum_options);
      } else if(internal::canonical_faces(*mesh[f]) != faces0) {
        throw Bad_input(Input_problem::different_connectivity,
                        "frame " + std::to_string(f) + " does not have the faces of frame 0 (it has " +
                          std::to_string(mesh[f]->number_of_vertices()) + " vertices and " +
                          std::to_string(num_faces(*frame[f])) + " faces)");
      }
      spectrum->include_pattern(mesh[f]->arrays());
    }
    timer.done("check_and_patterns");
  }
  const Indexed_mesh<TriangleMesh>& mesh0 = *mesh[0];
  const std::vector<Index>& component = mesh0.components();
  const Index nc = mesh0.number_of_components();
  const std::size_t n = std::size_t(mesh0.number_of_vertices());

  // Pass 1, per frame: eigenpairs, diffusion distance, its own feature
  // points, and how far every vertex is from them (in units of the frame's
  // diameter).
  std::vector<std::unique_ptr<const Diffusion_distance<TriangleMesh> > > diffusion(nf);
  std::vector<std::vector<Index> > own_points(nf);
  std::vector<std::vector<double> > near_own(nf);
  for(std::size_t f = 0; f < nf; ++f) {
    Skeleton_result<TriangleMesh>& r = out.frames[f];
    internal::Stage_timer timer(r.timings, progress);
    spectrum->update(mesh[f]->arrays());
    diffusion[f].reset(new Diffusion_distance<TriangleMesh>(
      *frame[f], std::shared_ptr<const Laplace_beltrami_spectrum>(spectrum), diffusion_options));
    timer.done("eigenpairs");
    const internal::Checked_distance<Diffusion_distance<TriangleMesh> > d{*diffusion[f], n};
    own_points[f] = internal::checked_feature_points(features(*mesh[f], d), Index(n));
    out.frame_feature_points.emplace_back();
    for(Index v : own_points[f]) out.frame_feature_points.back().push_back(mesh[f]->vertex(v));
    std::vector<double> to_points;
    d(own_points[f], to_points);
    const std::vector<double> diameter = internal::component_diameters(component, nc, Index(n), d);
    near_own[f].resize(n);
    for(std::size_t v = 0; v < n; ++v)
      near_own[f][v] = diameter[component[v]] > 0. ? to_points[v] / diameter[component[v]] : 0.;
    timer.done("feature_points");
    if(progress) progress("frames", 0.5 * double(f + 1) / double(nf));
  }

  // The kinematic feature points: those of any frame that are within
  // epsilon (of the diameter) of a feature point in at least half of the
  // frames, most persistent first, one per epsilon-neighbourhood.
  const std::vector<Index> points =
    internal::persistent_feature_points(own_points, near_own, *diffusion[0], component, nc, epsilon);

  // Pass 2: mu of every frame on the kinematic feature points; their mean.
  std::vector<std::vector<double> > mu(nf);
  std::vector<double> mean_mu(n, 0.);
  for(std::size_t f = 0; f < nf; ++f) {
    const internal::Checked_distance<Diffusion_distance<TriangleMesh> > d{*diffusion[f], n};
    mu[f] = mapping(*mesh[f], d, points).function;
    for(std::size_t v = 0; v < n; ++v) mean_mu[v] += mu[f][v] / double(nf);
  }
  // The mean K_min over the frames (jet fitting), at the vertices the
  // boundary refinement asks for only.
  // Each frame keeps its fits, so the mean is only summed again.
  std::vector<internal::Minimum_curvature_on_demand> frame_kmin;
  frame_kmin.reserve(nf);
  for(std::size_t f = 0; f < nf; ++f) frame_kmin.emplace_back(mesh[f]->arrays(), rings);
  auto mean_kmin = [&](Index v) {
    double k = 0.;
    for(std::size_t f = 0; f < nf; ++f) k += frame_kmin[f](v) / double(nf);
    return k;
  };

  // The sequence-wide segmentation, on the first frame: its interval
  // boundaries are the ones every frame is cut at.
  internal::Interval_graph_statistics sequence_levels;
  Region_graph sequence_graph = builder.build(mesh0.arrays(), mean_mu, &sequence_levels);
  out.sequence.reeb_graph_nodes = sequence_graph.nodes.size();

  // Pass 3, per frame: its own graph, cut where the sequence-wide one is
  // (at the same quantiles of mu).
  std::vector<Region_graph> graphs(nf);
  for(std::size_t f = 0; f < nf; ++f) {
    internal::Stage_timer timer(out.frames[f].timings, progress);
    const std::vector<std::vector<double> > levels =
      internal::transported_levels(sequence_levels.levels, mean_mu, mu[f], component, nc);
    graphs[f] = builder.build(mesh[f]->arrays(), mu[f], nullptr, &levels);
    out.frames[f].reeb_graph_nodes = graphs[f].nodes.size();
    timer.done("sweep");
    if(progress) progress("frames", 0.5 + 0.5 * double(f + 1) / double(nf));
  }

  // The boundary refinement, consistent over the sequence: the sequence-wide
  // boundaries move to the deepest concavity of the mean K_min; each frame's
  // boundary between the regions that carry the same two labels moves to the
  // candidate level that best reproduces the sequence-wide move; the others
  // find their own concavity.
  auto label_frames = [&](std::vector<std::vector<std::size_t> >* vertex_labels) {
    std::vector<std::vector<std::size_t> > owners;
    std::vector<std::size_t> counts;
    for(std::size_t f = 0; f < nf; ++f)
      owners.emplace_back(graphs[f].owner.begin(), graphs[f].owner.end()), counts.push_back(graphs[f].nodes.size());
    return consistent_labels(std::vector<std::size_t>(sequence_graph.owner.begin(), sequence_graph.owner.end()),
                             sequence_graph.nodes.size(), owners, counts, out.number_of_labels, vertex_labels);
  };
  if(refine) {
    internal::Stage_timer timer(out.timings, progress);
    const std::vector<std::vector<std::size_t> > labels = label_frames(nullptr);
    const std::vector<internal::Boundary_move> moves =
      refinement.refine(mesh0.arrays(), mean_mu, mean_kmin, sequence_graph);
    timer.done("sequence_refinement");
    for(std::size_t f = 0; f < nf; ++f) {
      internal::Stage_timer frame_timer(out.frames[f].timings, progress);
      auto same_step = [&](Index lower, Index upper, int& step) {
        const std::size_t a = labels[f][std::size_t(lower)], b = labels[f][std::size_t(upper)];
        for(const internal::Boundary_move& m : moves)
          if(std::size_t(m.lower) == a && std::size_t(m.upper) == b) return step = m.step, true;
        return false;
      };
      // Such a boundary goes to the candidate level at which the frame
      // agrees best with the sequence-wide refined segmentation: a vertex
      // that changes node counts -1 if its sequence-wide region carries the
      // label it moves to, +1 otherwise.  The same step in level units (the
      // earlier rule) is not the same move once mu has changed.
      auto disagreement = [&](Index lower, Index upper, const std::vector<Index>& band, bool up) {
        const std::size_t to = labels[f][std::size_t(up ? lower : upper)];
        long c = 0;
        for(Index v : band) c += std::size_t(sequence_graph.owner[std::size_t(v)]) == to ? -1 : 1;
        return c;
      };
      refinement.refine(mesh[f]->arrays(), mu[f], mean_kmin, graphs[f], same_step, disagreement);
      frame_timer.done("refinement");
    }
  }
  {
    internal::Stage_timer timer(out.timings, progress);
    Skeleton_result<TriangleMesh>& r = out.sequence;
    r.function = mean_mu;
    for(Index v : points) r.feature_points.push_back(mesh0.vertex(v));
    internal::finish_result(mesh0, sequence_graph, r);
    for(std::size_t f = 0; f < nf; ++f) {
      Skeleton_result<TriangleMesh>& rf = out.frames[f];
      rf.function = mu[f];
      for(Index v : points) rf.feature_points.push_back(mesh[f]->vertex(v));
      internal::finish_result(*mesh[f], graphs[f], rf);
    }
    out.frame_labels = label_frames(&out.frame_vertex_labels);
    for(std::size_t f = 0; f < nf; ++f)
      out.frame_face_labels.push_back(
        internal::face_labels(*mesh[f], graphs[f], out.frame_vertex_labels[f], out.frames[f].face_index_map));
    timer.done("output_and_labels");
  }
  out.symbolic_analyses = spectrum->number_of_analyses();
  out.cold_solves = spectrum->number_of_cold_solves();
  out.warm_solves = spectrum->number_of_warm_solves() + spectrum->number_of_reused_solves();
  return out;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_KINEMATIC_REEB_GRAPH_H
