// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature filter, morphology, regions and classification on index arrays
// (Lai et al. 2007, sections III and IV-B; SPEC 4.3 - 4.6).  The public
// entry point is `classify_features()` (<Reeb_skeleton/classify_features.h>).

#ifndef REEB_SKELETON_FEATURES_INTERNAL_CLASSIFY_REGIONS_H
#define REEB_SKELETON_FEATURES_INTERNAL_CLASSIFY_REGIONS_H

#include <Reeb_skeleton/Curvature/Integral_invariants.h>
#include <Reeb_skeleton/Features/internal/boundary_smoothing.h>
#include <Reeb_skeleton/Features/internal/canonical_order.h>
#include <Reeb_skeleton/Features/internal/face_sets.h>
#include <Reeb_skeleton/Features/internal/region_shape.h>
#include <Reeb_skeleton/exceptions.h>
#include <Reeb_skeleton/internal/Graph_distances.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <string>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonFeatures
/// The class of a feature region (SPEC 4.6).
enum class Feature_kind {
  ridge,   ///< elongated, convex across (a sharp or blended convex edge)
  valley,  ///< elongated, concave across
  prong,   ///< a protrusion: one boundary loop, area above l_b^2 / (2 pi), a round top
  bridge,  ///< a handle: two boundary loops, tube longer than wide, convex around
  tunnel,  ///< a hole through the solid: two boundary loops, concave around
  unknown  ///< none of the above
};

inline const char* to_string(Feature_kind k)
{
  switch(k) {
    case Feature_kind::ridge: return "ridge";
    case Feature_kind::valley: return "valley";
    case Feature_kind::prong: return "prong";
    case Feature_kind::bridge: return "bridge";
    case Feature_kind::tunnel: return "tunnel";
    case Feature_kind::unknown: return "unknown";
  }
  return "unknown";
}

/// \ingroup PkgReebSkeletonFeatures
/// Which vertices the filter R1 lets seed and extend the ridges and valleys
/// (`Feature_classification_options::response_rule`; the prongs always use
/// `any_radius`: a limb is a blend, its tube responds like one).
enum class Feature_response_rule {
  /// Lai et al.'s filter: a vertex is strong when `d_min / r < strong_ratio`
  /// at some radius, weak when below `weak_ratio` at some radius.  Blends of
  /// a radius below about `w` respond like creases (fandisk's fillets).
  any_radius,
  /// Creases and the disks they cut.  A seed responds at the *smallest*
  /// radius, `d_min / r < crease_ratio` there: a sharp edge's response does
  /// not fade as r shrinks (the disk stops at the edge whatever r), while a
  /// blend of radius rho fades as r shrinks towards rho (on rocker_arm and
  /// fandisk the ratio of the fillets rises by 0.1 - 0.3 from the largest
  /// radius to the smallest; the creases' stays below 0.4 there).  A vertex
  /// is weak when `d_min / r < weak_ratio` at a radius r and a seed lies
  /// within r of it (edge-path distance): its disk is cut by that crease,
  /// not bent by a blend.  (Not "below at every radius": at radii above
  /// about w a disk crosses a crease and its ratio rises, as on `block`.)
  /// A crease vertex's normal is the mean of its sides', so its ratio is
  /// about e / (2 w sin(theta / 4)) for its neighbours at e across the edge:
  /// below 0.4 for a right angle only if e < 0.3 w (in units of the unit
  /// length).  On a coarser mesh the crease looks like a blend of radius
  /// about 1.3 e; `crease_edges` takes such unresolved blends as creases.
  crease_reach
};

/// \ingroup PkgReebSkeletonFeatures
/// Thresholds and sizes of the feature classification, each a named
/// parameter of `classify_features()` (same name) with a documented default.
struct Feature_classification_options
{
  /// R1, strong: `d_min / r` below this at some radius makes a vertex surely
  /// featured (`any_radius`, the prongs, and the prongs' tops with R3).
  double strong_ratio = 0.6;
  /// R1, weak (hysteresis): vertices below this may extend a strongly
  /// featured region (with `crease_reach`: a seed within the radius).
  /// Chosen on `rocker_arm` and `block` (0.75 against 0.8: concave sharp
  /// edges in valleys 74 % instead of 30 % on the rocker arm, the same
  /// coverage of the block's sharp edges).
  double weak_ratio = 0.75;
  /// How strong and weak vertices are chosen for the ridges and valleys
  /// (`Feature_response_rule`); `any_radius` is the former rule.
  Feature_response_rule response_rule = Feature_response_rule::crease_reach;
  /// `crease_reach`: a seed has `d_min / r` below this at the smallest
  /// radius; with d_min / r = 1 / sqrt(1 + w^2 / rho^2) on a blend of radius
  /// rho, it lies on a blend of radius below about 0.44 w (0.4 / sqrt(1 -
  /// 0.4^2)) at the finest scale.  At most `strong_ratio`.  Chosen on
  /// `rocker_arm` (its smooth area in regions 10.8 % against 32.6 % at 0.45)
  /// and `block` (doc/feature_classification.md, section 5).
  double crease_ratio = 0.4;
  /// `crease_reach`: a vertex whose response at the smallest radius is below
  /// `strong_ratio` is a seed too when the blend radius of that response,
  /// w d / sqrt(1 - d^2) for d = d_min / r, is below `crease_edges` times its
  /// shortest edge: a crease the mesh does not resolve (0: never).  Chosen
  /// on isotropic procedural filleted solids (right-angled creases look like
  /// blends of 1.3 - 1.5 shortest edges there: 1.25 found none of them, 2
  /// took fillets of 0.5 w) and `block` (sharp length in regions 97.9 % ->
  /// 99.0 %); a shallower crease looks wider (about 1 / (2 sin(theta / 4))
  /// edges: 2.6 at 45 degrees) and is found on such meshes only by
  /// `any_radius`.
  double crease_edges = 1.5;
  /// R3: `f_com > round_compactness / (4 pi)` (at the largest radius) marks a round top.
  double round_compactness = 0.9;
  /// Rings of the morphological closing of the weak set.
  unsigned closing_rings = 1;
  /// Regions smaller than this (relative to the unit length squared) are
  /// removed; holes smaller than it are filled.
  double min_region_area = 2e-4;
  /// Smallest skeleton ratio l_s / l_b of a ridge or valley (the paper: about 0.5).
  double ridge_skeleton_ratio = 0.2;
  /// A prong has area A > prong_area_factor * l_b^2 / (2 pi).
  double prong_area_factor = 1.;
  /// ... and A < prong_max_area_factor * l_b^2 / (2 pi): a prong is a limb at
  /// most about this many times longer than its radius (a tube of radius rho
  /// and length l has A * 2 pi / l_b^2 = l / rho + 1; the octopus's arms: 6 -
  /// 17).  A noisy scan, where nearly everything responds, otherwise grows a
  /// "prong" over its whole body from one small loop (dragon: 21,000).
  double prong_max_area_factor = 40.;
  /// ... and a prong covers less than this share of its connected component's
  /// area (a limb stands on a larger body; the shapes measured: fingers 5 -
  /// 12 %, octopus arms 4 - 8 %, legs of the armadillo and the cat 16 - 17 %).
  double prong_max_share = 0.25;
  /// Multi-scale prong detection: the weak ratio is scaled by these factors,
  /// from strict to loose; a prong is kept at the largest scale before it
  /// merges into a region that is not a prong.
  std::vector<double> prong_scales = {0.6, 0.8, 1.};
  /// Boundary smoothing in R^6 (SPEC 4.5): projected gradient steps on the
  /// tension-spline energy of every boundary loop of the regions that are
  /// not prongs (0: none), then snapping to mesh edges.
  unsigned boundary_smoothing_iterations = 10;
  /// Weight of the first differences (tension) against the second (bending).
  double boundary_tension = 0.5;
  /// Weight of the distance to the input loop (keeps the loop from shrinking).
  double boundary_fidelity = 0.1;
};

namespace internal {

inline void check_classification_options(const Feature_classification_options& o)
{
  auto bad = [](const std::string& what) { throw Bad_input(Input_problem::invalid_parameter, what); };
  if(!(o.strong_ratio > 0. && o.strong_ratio <= o.weak_ratio && o.weak_ratio <= 1.))
    bad("need 0 < strong_ratio <= weak_ratio <= 1");
  if(!(o.crease_ratio > 0. && o.crease_ratio <= o.strong_ratio)) bad("need 0 < crease_ratio <= strong_ratio");
  if(!(o.crease_edges >= 0.) || !std::isfinite(o.crease_edges)) bad("crease_edges must be >= 0");
  if(o.response_rule != Feature_response_rule::any_radius && o.response_rule != Feature_response_rule::crease_reach)
    bad("response_rule is not a Feature_response_rule");
  if(!(o.round_compactness > 0. && o.round_compactness <= 1.)) bad("round_compactness must lie in (0, 1]");
  if(!(o.min_region_area >= 0.) || !std::isfinite(o.min_region_area)) bad("min_region_area must be >= 0");
  if(!(o.ridge_skeleton_ratio >= 0.) || !std::isfinite(o.ridge_skeleton_ratio)) bad("ridge_skeleton_ratio must be >= 0");
  if(!(o.prong_area_factor > 0.) || !std::isfinite(o.prong_area_factor)) bad("prong_area_factor must be > 0");
  if(!(o.prong_max_area_factor > o.prong_area_factor)) bad("need prong_max_area_factor > prong_area_factor");
  if(!(o.prong_max_share > 0. && o.prong_max_share <= 1.)) bad("prong_max_share must lie in (0, 1]");
  for(double s : o.prong_scales)
    if(!(s > 0.) || !std::isfinite(s)) bad("prong_scales must be positive");
  if(!(o.boundary_tension >= 0.) || !std::isfinite(o.boundary_tension)) bad("boundary_tension must be >= 0");
  if(!(o.boundary_fidelity >= 0.) || !std::isfinite(o.boundary_fidelity)) bad("boundary_fidelity must be >= 0");
}

struct Index_feature_region
{
  typedef Mesh_arrays::index index;
  Feature_kind kind = Feature_kind::unknown;
  Region_shape shape;
  index top = -1;           ///< prong: its top point
  double convexity = 0.;    ///< area-weighted mean of H (1 / unit length)
  double skeleton_ratio = 0.;
};

struct Index_classification
{
  std::vector<Index_feature_region> regions;
  std::vector<Mesh_arrays::index> face_region; ///< per face of the triangle arrays, -1 for none
  std::vector<double> response;                ///< per vertex: min over radii of d_min / r
};

/// Everything the classification needs of the mesh and its invariants.
class Feature_classifier
{
public:
  typedef Mesh_arrays::index index;

  /// `relative_radii[k]`: the radius of `samples[k]`, relative to `e.unit`.
  Feature_classifier(const Mesh_arrays& a, const Triangle_arrays& t,
                     const std::vector<std::vector<Integral_invariant_sample> >& samples,
                     const std::vector<double>& relative_radii, const Fs_embedding& e,
                     const Feature_classification_options& o)
    : a_(a), t_(t), o_(o), rank_(a, t), e_(e), unit_(e.unit), samples_(samples),
      h_(a, t, e.normal, relative_radii[relative_radii.size() / 2] * e.unit, e.unit)
  {
    for(double r : relative_radii) radii_.push_back(r * e.unit);
    const double unit = e.unit;
    area_.resize(t.number_of_faces());
    for(index f = 0; f < t.number_of_faces(); ++f) area_[f] = rank_.area(a, f);
    const index n = t.number_of_vertices;
    ratio_.assign(n, 1.);
    round_.assign(n, 0);
    for(const auto& per_radius : samples)
      for(index v = 0; v < n; ++v) ratio_[v] = (std::min)(ratio_[v], per_radius[v].distance_ratio);
    const auto& largest = samples.back();
    for(index v = 0; v < n; ++v) round_[v] = largest[v].compactness * 4. * pi > o.round_compactness;
    min_area_ = o.min_region_area * unit * unit;
    const index nc = face_components(t, Face_set(t.number_of_faces(), 1), 1, component_);
    component_area_.assign(nc, 0.);
    for(index f = 0; f < t.number_of_faces(); ++f) component_area_[component_[f]] += area_[f];
  }

  Index_classification run() const
  {
    Index_classification out;
    out.response = ratio_;
    // Multi-scale prongs: the faces of the prongs fixed at some scale.
    std::vector<Face_set> fixed_prongs = multiscale_prongs();
    Face_set selected = feature_faces(o_.weak_ratio, o_.response_rule);
    Face_set taken(t_.number_of_faces(), 0);
    for(const Face_set& p : fixed_prongs) {
      std::vector<index> faces;
      for(index f = 0; f < t_.number_of_faces(); ++f)
        if(p[f] && !taken[f]) faces.push_back(f), taken[f] = 1;
      if(faces.empty()) continue;
      Index_feature_region r = describe(faces);
      r.kind = Feature_kind::prong;
      r.top = top_of(r.shape);
      out.regions.push_back(std::move(r));
    }
    for(index f = 0; f < t_.number_of_faces(); ++f) selected[f] = selected[f] && !taken[f];
    flip_small_components(t_, area_, selected, 1, min_area_);
    if(o_.boundary_smoothing_iterations > 0) {
      smooth_boundaries(selected, taken);
      flip_small_components(t_, area_, selected, 1, min_area_);
    }
    std::vector<index> comp;
    const index nc = face_components(t_, selected, 1, comp);
    std::vector<std::vector<index> > members(nc);
    for(index f = 0; f < t_.number_of_faces(); ++f)
      if(comp[f] >= 0) members[comp[f]].push_back(f);
    for(const auto& m : members) classify_patch(m, out.regions);
    out.face_region.assign(t_.number_of_faces(), -1);
    for(std::size_t i = 0; i < out.regions.size(); ++i)
      for(index f : out.regions[i].shape.faces) out.face_region[f] = index(i);
    return out;
  }

  /// Faces of the feature regions for a weak threshold: the paper's filter,
  /// closing, hysteresis, cleaning and hole filling.
  Face_set feature_faces(double weak_ratio, Feature_response_rule rule = Feature_response_rule::any_radius) const
  {
    const index n = t_.number_of_vertices;
    std::vector<char> strong(n), weak(n);
    if(rule == Feature_response_rule::crease_reach) {
      crease_responses(weak_ratio, strong, weak);
    } else {
      for(index v = 0; v < n; ++v) {
        strong[v] = ratio_[v] < (std::min)(o_.strong_ratio, weak_ratio);
        weak[v] = ratio_[v] < weak_ratio;
      }
    }
    const Face_set s = faces_from_vertices(t_, strong);
    Face_set w = faces_from_vertices(t_, weak);
    close(t_, w, o_.closing_rings);
    Face_set r = hysteresis(t_, s, w);
    flip_small_components(t_, area_, r, 1, min_area_);
    flip_small_components(t_, area_, r, 0, min_area_);
    return r;
  }

private:
  /// `Feature_response_rule::crease_reach`: seeds below `crease_ratio` at
  /// the smallest radius (or unresolved creases, `crease_edges`); weak
  /// vertices below `weak_ratio` at a radius within which a seed lies.
  /// Edge-path distances (they overestimate the surface's by a few percent:
  /// the band is a little narrower, never wider).
  void crease_responses(double weak_ratio, std::vector<char>& strong, std::vector<char>& weak) const
  {
    const index n = t_.number_of_vertices;
    std::vector<index> seeds;
    const std::size_t finest = std::size_t(std::min_element(radii_.begin(), radii_.end()) - radii_.begin());
    const double W = e_.normal_weight();
    for(index v = 0; v < n; ++v) {
      const double q = samples_[finest][v].distance_ratio;
      bool seed = q < o_.crease_ratio;
      if(!seed && o_.crease_edges > 0. && q < o_.strong_ratio) {
        // The radius of the blend with this response, against the mesh's
        // resolution at v (its shortest edge: independent of the numbering).
        double shortest = infinity();
        for(const index* h = a_.out_halfedges_begin(v); h != a_.out_halfedges_end(v); ++h)
          if(!a_.is_virtual(a_.target[*h])) shortest = (std::min)(shortest, a_.length[*h >> 1]);
        seed = W * q / std::sqrt(1. - q * q) < o_.crease_edges * shortest;
      }
      strong[v] = seed;
      if(seed) seeds.push_back(v);
    }
    std::vector<double> d;
    edge_dijkstra(a_, seeds, d, *std::max_element(radii_.begin(), radii_.end()));
    for(index v = 0; v < n; ++v) {
      bool w = false;
      for(std::size_t k = 0; k < samples_.size(); ++k)
        w = w || (samples_[k][v].distance_ratio < weak_ratio && d[v] < radii_[k]);
      weak[v] = w;
    }
  }

  /// Replaces every patch of `selected` by its boundary-smoothed version
  /// (`Boundary_smoother`); prong faces (`taken`) stay out.  Patches go in
  /// rank order of their first face, each blocking the faces of those before.
  void smooth_boundaries(Face_set& selected, const Face_set& taken) const
  {
    const index nf = t_.number_of_faces();
    std::vector<index> comp;
    const index nc = face_components(t_, selected, 1, comp);
    std::vector<std::vector<index> > members(nc);
    for(index f = 0; f < nf; ++f)
      if(comp[f] >= 0) members[comp[f]].push_back(f);
    for(auto& m : members)
      std::sort(m.begin(), m.end(), [&](index f, index g) { return rank_.face_less(f, g); });
    std::sort(members.begin(), members.end(), [&](const std::vector<index>& x, const std::vector<index>& y) {
      return rank_.face_less(x.front(), y.front());
    });
    Boundary_smoothing_weights w;
    w.iterations = o_.boundary_smoothing_iterations;
    w.tension = o_.boundary_tension;
    w.fidelity = o_.boundary_fidelity;
    const Boundary_smoother smooth(a_, t_, rank_, e_, w);
    Face_set blocked(taken), out(nf, 0);
    for(const auto& m : members) {
      Face_set others(blocked);
      for(index f : m) others[f] = 0;
      // The other patches are blocked too: a patch may not grow into them.
      for(index f = 0; f < nf; ++f) others[f] = others[f] || (selected[f] && comp[f] != comp[m.front()]);
      const Face_set s = smooth(m, others);
      for(index f = 0; f < nf; ++f)
        if(s[f] && !blocked[f]) out[f] = 1, blocked[f] = 1;
    }
    selected.swap(out);
  }

  Index_feature_region describe(const std::vector<index>& faces) const
  {
    Face_set in(t_.number_of_faces(), 0);
    for(index f : faces) in[f] = 1;
    Index_feature_region r;
    r.shape = region_shape(a_, t_, rank_, area_, faces, in);
    double hs = 0.;
    for(index f : faces)
      hs += area_[f] * rank_.corner_sum(f, h_) / 3.;
    r.convexity = r.shape.area > 0. ? hs / r.shape.area : 0.;
    r.skeleton_ratio = r.shape.boundary_length > 0. ? r.shape.skeleton_length / r.shape.boundary_length : 0.;
    return r;
  }

  /// The prong's top point: the deepest round, strongly featured vertex of
  /// the region (R1 and R3), or -1.
  index top_of(const Region_shape& s) const
  {
    index best = -1;
    double best_h = -infinity();
    for(index f : s.faces)
      for(index v : t_.vertex[f])
        if(round_[v] && ratio_[v] < o_.strong_ratio &&
           (h_[v] > best_h || (h_[v] == best_h && rank_.vertex_less(v, best))))
          best_h = h_[v], best = v;
    return best;
  }

  /// One loop, convex, longer than a hemisphere and not longer than a limb
  /// (`prong_max_area_factor`), less than `prong_max_share` of its
  /// connected component, and a top.
  bool is_prong(const Index_feature_region& r) const
  {
    const double lb = r.shape.boundary_length;
    const double hemisphere = lb * lb / (2. * pi);
    return r.shape.loops.size() == 1 && r.convexity > 0. && r.shape.area > o_.prong_area_factor * hemisphere &&
           r.shape.area < o_.prong_max_area_factor * hemisphere && !r.shape.faces.empty() &&
           r.shape.area < o_.prong_max_share * component_area_[component_[r.shape.faces.front()]] &&
           top_of(r.shape) >= 0;
  }

  /// Classifies one edge-connected patch; appends its region(s).
  void classify_patch(const std::vector<index>& faces, std::vector<Index_feature_region>& out) const
  {
    Index_feature_region whole = describe(faces);
    if(is_prong(whole)) {
      whole.kind = Feature_kind::prong;
      whole.top = top_of(whole.shape);
      out.push_back(std::move(whole));
      return;
    }
    // Ridges and valleys side by side: segment by the sign of H, merging
    // parts smaller than the cleaning area into their neighbours.
    Face_set convex = convexity_labels(faces);
    double convex_area = 0.;
    for(index f : faces) convex_area += convex[f] ? area_[f] : 0.;
    const double share = whole.shape.area > 0. ? convex_area / whole.shape.area : 0.;
    if(whole.shape.loops.size() == 2 && bridge_like(whole) && (share > 0.9 || share < 0.1)) {
      whole.kind = share > 0.5 ? Feature_kind::bridge : Feature_kind::tunnel;
      out.push_back(std::move(whole));
      return;
    }
    for(int pass = 0; pass < 2; ++pass) {
      for(char value : {char(1), char(0)}) {
        Face_set part(t_.number_of_faces(), 0);
        for(index f : faces) part[f] = convex[f] == value;
        std::vector<index> c;
        const index nc = face_components(t_, part, 1, c);
        std::vector<double> total(nc, 0.);
        for(index f : faces)
          if(c[f] >= 0) total[c[f]] += area_[f];
        for(index f : faces)
          if(c[f] >= 0 && total[c[f]] < min_area_) convex[f] = !value;
      }
    }
    for(char value : {char(1), char(0)}) {
      Face_set part(t_.number_of_faces(), 0);
      for(index f : faces) part[f] = convex[f] == value;
      std::vector<index> c;
      const index nc = face_components(t_, part, 1, c);
      std::vector<std::vector<index> > members(nc);
      for(index f : faces)
        if(c[f] >= 0) members[c[f]].push_back(f);
      for(auto& m : members) {
        Index_feature_region r = describe(m);
        if(value && is_prong(r)) {
          r.kind = Feature_kind::prong;
          r.top = top_of(r.shape);
        } else if(r.skeleton_ratio >= o_.ridge_skeleton_ratio || r.shape.loops.size() != 1 || !value) {
          r.kind = value ? Feature_kind::ridge : Feature_kind::valley;
        } else {
          r.kind = Feature_kind::unknown;
        }
        out.push_back(std::move(r));
      }
    }
  }

  /// Per face of the patch: 1 convex, 0 concave, by the sign of H; faces
  /// flatter than `flat_curvature` (|H| below it, 1 / unit length) take the
  /// label of the nearest decided face (distance between face centroids
  /// over the patch, ties by face rank), since beside a sharp edge their sign
  /// is noise.  A breadth-first order would follow the face numbering.
  Face_set convexity_labels(const std::vector<index>& faces) const
  {
    Face_set convex(t_.number_of_faces(), 0);
    std::vector<signed char> label(t_.number_of_faces(), -2); // -2 outside, -1 undecided
    std::vector<std::int64_t> dist(t_.number_of_faces(), INT64_MAX);
    const double q = quantum(unit_);
    typedef std::pair<std::int64_t, index> Entry; // (quantised distance, face rank)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > heap;
    std::vector<index> sorted(faces); // the area sum in rank order: the flat patch's sign must not follow the numbering
    std::sort(sorted.begin(), sorted.end(), [&](index f, index g) { return rank_.face_less(f, g); });
    double total = 0.;
    for(index f : sorted) {
      const double h = rank_.corner_sum(f, h_) / 3.;
      total += h * area_[f];
      label[f] = std::abs(h) < flat_curvature ? -1 : (h > 0. ? 1 : 0);
      if(label[f] >= 0) dist[f] = 0, heap.emplace(0, rank_.face_rank[f]);
    }
    if(heap.empty()) // a flat patch: one label for all
      for(index f : faces) label[f] = total > 0., dist[f] = 0;
    std::vector<char> done(t_.number_of_faces(), 0);
    while(!heap.empty()) {
      const Entry e = heap.top();
      heap.pop();
      const index f = rank_.face_by_rank[e.second];
      if(done[f]) continue;
      done[f] = 1;
      const Vec3 cf = rank_.centroid(a_, f);
      for(index g : t_.neighbour[f]) {
        if(g < 0 || label[g] == -2 || done[g]) continue;
        const std::int64_t d = e.first + quantised(norm(rank_.centroid(a_, g) - cf), q);
        if(d < dist[g]) dist[g] = d, label[g] = label[f], heap.emplace(d, rank_.face_rank[g]);
      }
    }
    for(index f : faces) convex[f] = label[f] == 1;
    return convex;
  }
  static constexpr double flat_curvature = 2.;

  /// Two loops far apart for their length: a tube (bridge or tunnel), not a ring-shaped ridge.
  bool bridge_like(const Index_feature_region& r) const
  {
    const double half = r.shape.boundary_length / 2.; // mean loop length
    const double width = half > 0. ? r.shape.area / half : 0.;
    return width > half / pi;
  }

  /// Prongs at several scales.  The scale is the distance from a top (a
  /// component of faces whose vertices are round and strongly featured, R1
  /// and R3): each top grows over the feature faces in order of distance,
  /// and its prong is the grown set of largest A / l_b^2 before the front
  /// widens to more than twice its median length so far (it reaches the
  /// body the prong stands on).  A grown set is kept if it passes the prong test (one loop,
  /// A > l_b^2 / 2 pi) and overlaps no larger prong; several tops on one
  /// limb (noise makes parts of a tube look round) give one prong.  The
  /// feature faces are those of the loosest scale of `prong_scales`.
  std::vector<Face_set> multiscale_prongs() const
  {
    const double loosest = *std::max_element(o_.prong_scales.begin(), o_.prong_scales.end());
    const Face_set sel = feature_faces(o_.weak_ratio * loosest);
    const index nf = t_.number_of_faces();
    Face_set top(nf, 0);
    for(index f = 0; f < nf; ++f) {
      bool all = sel[f];
      for(index v : t_.vertex[f]) all = all && round_[v] && ratio_[v] < o_.strong_ratio;
      top[f] = all;
    }
    std::vector<index> top_comp;
    const index nt = face_components(t_, top, 1, top_comp);
    std::vector<std::vector<index> > tops(nt);
    for(index f = 0; f < nf; ++f)
      if(top_comp[f] >= 0) tops[top_comp[f]].push_back(f);
    std::vector<Vec3> centroid(nf);
    for(index f = 0; f < nf; ++f)
      centroid[f] = rank_.centroid(a_, f);

    std::vector<std::vector<index> > candidates;
    // Distances on a grid (`quantised`): ties up to rounding go by face rank, not by numbering.
    const double q = quantum(unit_);
    std::vector<std::int64_t> dist(nf, INT64_MAX);
    Face_set grown(nf, 0);
    typedef std::pair<std::int64_t, index> Entry; // (quantised distance, face rank)
    for(index c = 0; c < nt; ++c) {
      std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > heap;
      std::vector<index> touched, order;
      // One seed, the top's most curved face: growing from all the top's
      // faces at once would add them in index order, not as a growing disk.
      index seed = tops[c].front();
      double seed_h = -infinity();
      for(index f : tops[c]) {
        const double h = rank_.corner_sum(f, h_);
        if(h > seed_h || (h == seed_h && rank_.face_less(f, seed))) seed_h = h, seed = f;
      }
      dist[seed] = 0, heap.emplace(0, rank_.face_rank[seed]), touched.push_back(seed);
      double boundary = 0., area = 0., best = 0.;
      const double body = component_area_[component_[seed]];
      std::vector<double> fronts;
      std::size_t stop = 0;
      bool widened = false;
      while(!heap.empty() && !widened) {
        const Entry e = heap.top();
        heap.pop();
        const index f = rank_.face_by_rank[e.second];
        if(e.first > dist[f] || grown[f]) continue;
        grown[f] = 1;
        order.push_back(f);
        const int k0 = t_.corner(f, rank_.corners[f][0]); // the sides in an order of the geometry
        for(int j = 0; j < 3; ++j) {
          const int k = (k0 + j) % 3;
          const index g = t_.neighbour[f][k];
          const double l = norm(a_.point[t_.vertex[f][k]] - a_.point[t_.vertex[f][(k + 1) % 3]]);
          boundary += (g >= 0 && grown[g]) ? -l : l;
          if(g < 0 || !sel[g] || grown[g]) continue;
          const std::int64_t d = e.first + quantised(norm(centroid[g] - centroid[f]), q);
          if(d < dist[g]) {
            if(dist[g] == INT64_MAX) touched.push_back(g);
            dist[g] = d, heap.emplace(d, rank_.face_rank[g]);
          }
        }
        area += area_[f];
        fronts.push_back(boundary);
        // The base test starts once some prefix is longer than a hemisphere:
        // before, the front is still widening over the top's cap, and a
        // young front is ragged (64 faces at least).
        if(fronts.size() >= 64 && best * 2. * pi > o_.prong_area_factor) {
          std::vector<double> sorted(fronts);
          std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
          if(boundary > 2. * sorted[sorted.size() / 2]) widened = true;
        }
        // The most prong-like prefix: largest A / l_b^2 (grows along a limb, drops at its base).
        // Only limb-like prefixes count (below `prong_max_area_factor`, less
        // than `prong_max_share` of the component): past them the growth covers a body.
        const double ratio = boundary > 0. ? area / (boundary * boundary) : 0.;
        if(!widened && ratio > best && ratio * 2. * pi < o_.prong_max_area_factor && area < o_.prong_max_share * body)
          best = ratio, stop = order.size();
        // Eight times past the best prefix: give up, this is a body, not a
        // limb; it bounds the cost of the tops on flat parts.
        if(order.size() >= 1024 && order.size() > 8 * stop) break;
      }
      for(index f : touched) dist[f] = INT64_MAX, grown[f] = 0;
      order.resize(stop);
      if(order.empty()) continue;
      // The area test first: it needs no region shape (most candidates fail it).
      if(!(best * 2. * pi > o_.prong_area_factor)) continue; // A / l_b^2 at `stop` is `best`
      if(!is_prong(describe(order))) continue;
      candidates.push_back(std::move(order));
    }
    // Largest first; a candidate overlapping an accepted prong is dropped.
    std::sort(candidates.begin(), candidates.end(), [&](const std::vector<index>& x, const std::vector<index>& y) {
      return x.size() != y.size() ? x.size() > y.size() : rank_.face_less(x.front(), y.front()); // distinct seeds
    });
    std::vector<Face_set> prongs;
    Face_set taken(nf, 0);
    for(const auto& cand : candidates) {
      bool overlaps = false;
      for(index f : cand) overlaps = overlaps || taken[f];
      if(overlaps) continue;
      Face_set p(nf, 0);
      for(index f : cand) p[f] = 1, taken[f] = 1;
      prongs.push_back(std::move(p));
    }
    return prongs;
  }

  const Mesh_arrays& a_;
  const Triangle_arrays& t_;
  Feature_classification_options o_;
  Canonical_order rank_;
  const Fs_embedding& e_;
  std::vector<double> area_;
  double unit_;
  double min_area_ = 0.;
  const std::vector<std::vector<Integral_invariant_sample> >& samples_;
  std::vector<double> radii_;         ///< of the samples, in the arrays' unit
  std::vector<double> ratio_;
  Ball_mean_curvature h_; ///< H at the middle radius, read on the feature faces only
  std::vector<index> component_;      ///< connected component of every face
  std::vector<double> component_area_;
  std::vector<char> round_;
};

} // namespace internal
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_FEATURES_INTERNAL_CLASSIFY_REGIONS_H
