// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Trustworthy answers on shapes nobody tuned for (issue 10): procedural
// articulated shapes with known tips, necks and parts
// (support/articulated_shapes.h), clean, noisy and re-meshed.  The seeds
// here (9000 on) are neither the tuning split (1000 on) nor the reported
// split (5000 on) of benchmark/shape_quality_benchmark.  Scores are
// computed by support/shape_scores.h, which does not use the code under
// test (parts are counted by their own face components).

#include "articulated_shapes.h"
#include "mesh_transforms.h"
#include "shape_scores.h"

// The Hamming distance of the Princeton measures (benchmark code).
#include "../benchmark/segmentation_metrics.h"

#include <Reeb_skeleton/affine_invariant_skeleton.h>
#include <Reeb_skeleton/enhanced_topological_skeleton.h>
#include <Reeb_skeleton/Feature_points/crossed_extrema_feature_points.h>
#include <Reeb_skeleton/internal/Graph_distances.h>
#include <Reeb_skeleton/skeleton_topology.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <string>
#include <tuple>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_quality {

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
typedef T::Kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;

constexpr double test_faces = 8000.;

/// Meshed models, generated once per process.
const T::Meshed_model& model(const std::string& family, std::uint32_t seed, std::size_t arms = 0)
{
  static std::map<std::string, T::Meshed_model> cache;
  const std::string key = family + "/" + std::to_string(seed) + "/" + std::to_string(arms);
  auto it = cache.find(key);
  if(it == cache.end()) {
    T::articulated::Shape_model m =
      arms ? T::articulated::star(seed, arms) : T::articulated::make_model(family, seed);
    it = cache.emplace(key, T::mesh_model(std::move(m), test_faces)).first;
  }
  return it->second;
}

/// Variants, made once per process.
const T::Shape_instance& instance(const std::string& family, std::uint32_t seed, T::Shape_variant v)
{
  static std::map<std::string, T::Shape_instance> cache;
  const std::string key = family + "/" + std::to_string(seed) + "/";
  auto it = cache.find(key + T::to_string(v));
  if(it != cache.end()) return it->second;
  const T::Meshed_model& mm = model(family, seed);
  auto clean = cache.find(key + "clean");
  if(clean == cache.end()) clean = cache.emplace(key + "clean", T::make_clean_instance(mm)).first;
  if(v == T::Shape_variant::clean) return clean->second;
  return cache.emplace(key + T::to_string(v), T::make_variant(mm, clean->second, v)).first->second;
}

std::vector<K::Point_3> positions(const Mesh& m, const std::vector<Mesh::Vertex_index>& vs)
{
  std::vector<K::Point_3> p;
  for(auto v : vs) p.push_back(m.point(v));
  return p;
}

std::vector<K::Point_3> centroids(const RS::Skeleton_result<Mesh>& r)
{
  std::vector<K::Point_3> p;
  for(const auto& c : r.constrictions) p.push_back(c.centroid);
  return p;
}

} // namespace

TEST_CASE("Noise of 0.2 % of the diagonal: feature points = tips, unrefined nodes within 20 %", "[quality][noise]")
{
  for(const char* family : {"star", "quadruped", "hand"})
    for(std::uint32_t seed : {9000u, 9001u}) {
      const T::Shape_instance& clean = instance(family, seed, T::Shape_variant::clean);
      const T::Shape_instance& noisy = instance(family, seed, T::Shape_variant::noise_0_2);
      const Mesh mc = T::soup_to_mesh<Mesh>(clean.soup), mn = T::soup_to_mesh<Mesh>(noisy.soup);
      const auto rc = RS::enhanced_topological_skeleton(mc, RS::parameters::refine_constrictions(false));
      const auto rn = RS::enhanced_topological_skeleton(mn, RS::parameters::refine_constrictions(false));
      INFO(family << " seed " << seed);
      const T::Tip_score tc = T::score_tips(clean, positions(mc, rc.feature_points));
      const T::Tip_score tn = T::score_tips(noisy, positions(mn, rn.feature_points));
      CHECK(tc.points == clean.truth.tips.size());
      CHECK(tc.matched == clean.truth.tips.size());
      CHECK(tn.points == noisy.truth.tips.size());
      CHECK(tn.matched == noisy.truth.tips.size());
      const double ratio = double(rn.reeb_graph_nodes) / double(rc.reeb_graph_nodes);
      CHECK(ratio >= 0.8);
      CHECK(ratio <= 1.2);

      // The paper's 1-ring extrema stay available, and noise multiplies them.
      const auto literal = RS::enhanced_topological_skeleton(
        mn, RS::parameters::refine_constrictions(false).extrema_rule(RS::Extrema_rule::literal));
      CHECK(literal.feature_points.size() >= rn.feature_points.size());
    }
}

TEST_CASE("Persistent extrema: the floods from each extremum and the union-find over all vertices agree",
          "[quality][persistence]")
{
  // Distance functions of random shapes, clean and noisy, as they are and
  // rounded (plateaus, ties broken by index), at thresholds that keep from
  // most to few extrema; a budget of 0 makes every call take the
  // union-find, one of 40 vertices makes it give up the floods midway.
  std::size_t filtered = 0;
  for(const char* family : {"star", "hand", "torus"})
    for(T::Shape_variant variant : {T::Shape_variant::clean, T::Shape_variant::noise_0_2}) {
      const Mesh m = T::soup_to_mesh<Mesh>(instance(family, 9000u, variant).soup);
      const RS::Mesh_arrays a = RS::make_mesh_arrays(m);
      const std::size_t n = std::size_t(a.number_of_real_vertices);
      for(std::size_t source : {std::size_t(0), n / 3}) {
        std::vector<double> f;
        RS::internal::edge_dijkstra(a, {RS::Index(source)}, f);
        f.resize(n);
        const double top = *std::max_element(f.begin(), f.end());
        for(double& x : f) x /= top;
        for(double steps : {0., 64., 512.}) {
          std::vector<double> g = f;
          if(steps > 0.)
            for(double& x : g) x = std::floor(x * steps) / steps;
          const std::vector<RS::Index> all = RS::internal::local_extrema(a, g);
          for(double threshold : {0.002, 0.01, 0.05}) {
            INFO(family << " " << T::to_string(variant) << " source " << source << " steps " << steps
                        << " threshold " << threshold);
            const std::vector<RS::Index> floods = RS::internal::persistent_extrema(a, g, threshold);
            CHECK(floods == RS::internal::persistent_extrema_by_union_find(a, g, threshold));
            CHECK(floods == RS::internal::persistent_extrema(a, g, threshold, 0));
            CHECK(floods == RS::internal::persistent_extrema(a, g, threshold, 40));
            CHECK(std::includes(all.begin(), all.end(), floods.begin(), floods.end()));
            filtered += all.size() - floods.size();
            // Restricted to the maxima with a member of even index (as
            // crossed_by_sum restricts the sum's to those near an unpaired
            // extremum): the same answer for them, by floods and by the
            // union-find the budget of 40 falls back to.
            auto even_maximum = [](const RS::internal::Extremal_plateau& p) {
              return p.maximum && std::any_of(p.members.begin(), p.members.end(), [](RS::Index v) { return v % 2 == 0; });
            };
            std::vector<RS::Index> kept;
            for(const RS::internal::Extremal_plateau& p : RS::internal::extremal_plateaus(a, g))
              if(even_maximum(p))
                for(RS::Index v : p.members)
                  if(std::binary_search(floods.begin(), floods.end(), v)) kept.push_back(v);
            std::sort(kept.begin(), kept.end());
            CHECK(RS::internal::persistent_extrema_if(a, g, threshold, even_maximum) == kept);
            CHECK(RS::internal::persistent_extrema_if(a, g, threshold, even_maximum, 40) == kept);
          }
        }
      }
    }
  CHECK(filtered > 0); // the thresholds dropped extrema: the comparison saw both answers
}

TEST_CASE("Crossed extrema: a blunt end wider than epsilon (an octopus' mantle) gets its feature point",
          "[quality][crossing]")
{
  // The mantle is a dome of radius about 0.08 of the diameter; the two ends
  // of the diameter (tentacle tips on opposite sides) reach it from opposite
  // sides, and its extrema of fg1 and fg2 lie farther apart than epsilon.
  // Each lies in the other's cap, which the default crossing accepts.
  for(std::uint32_t seed : {9000u, 9001u, 9002u})
    for(T::Shape_variant variant : {T::Shape_variant::clean, T::Shape_variant::noise_0_2}) {
      const T::Shape_instance& s = instance("octopus", seed, variant);
      const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
      const auto r = RS::enhanced_topological_skeleton(m, RS::parameters::refine_constrictions(false));
      const T::Tip_score t = T::score_tips(s, positions(m, r.feature_points));
      INFO("octopus seed " << seed << " " << T::to_string(variant));
      CHECK(t.points == s.truth.tips.size());
      CHECK(t.matched == s.truth.tips.size());
      // Within epsilon only (SPEC 1.2 as resolved), the mantle is lost.
      std::vector<Mesh::Vertex_index> ball;
      RS::crossed_extrema_feature_points(m, std::back_inserter(ball),
                                         RS::parameters::extrema_crossing(RS::Extrema_crossing::epsilon_ball));
      CHECK(T::score_tips(s, positions(m, ball)).matched < s.truth.tips.size());
    }
}

TEST_CASE("Crossed extrema: stubby ends (a plush toy's paws and ears) get their points through the sum",
          "[quality][crossing]")
{
  // Limbs and ears no longer than 1.6 times their radius: the two ends'
  // extrema on a stub lie farther apart than epsilon, with caps too small to
  // hold each other, and a stub pointing at one end is no extremum of its
  // distance; the maximum of fg1 + fg2 near the unpaired extremum is the
  // point (doc/shape_quality.md, "Stubby protrusions").  The level reached
  // at this resolution: every point on its own tip, at most one tip missed
  // per mesh, one of the 48 in all; the crossing by caps alone finds two to
  // four per mesh.
  std::size_t matched = 0, matched_by_caps = 0;
  for(std::uint32_t seed : {9000u, 9001u, 9002u, 9003u})
    for(T::Shape_variant variant : {T::Shape_variant::clean, T::Shape_variant::noise_0_2}) {
      const T::Shape_instance& s = instance("plush", seed, variant);
      REQUIRE(s.truth.tips.size() == 6);
      const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
      std::vector<Mesh::Vertex_index> sum, cap;
      RS::crossed_extrema_feature_points(m, std::back_inserter(sum));
      RS::crossed_extrema_feature_points(
        m, std::back_inserter(cap), RS::parameters::extrema_crossing(RS::Extrema_crossing::epsilon_ball_or_cap));
      const T::Tip_score t = T::score_tips(s, positions(m, sum)), c = T::score_tips(s, positions(m, cap));
      INFO("plush seed " << seed << " " << T::to_string(variant));
      CHECK(t.matched == t.points);
      CHECK(t.matched >= 5);
      CHECK(c.matched <= 4);
      matched += t.matched, matched_by_caps += c.matched;
    }
  CHECK(matched >= 47);
  CHECK(4 * matched_by_caps <= 3 * matched);
}

TEST_CASE("Crossed extrema: a round body's far side is a ridge of the sum, not a stub's end", "[quality][crossing]")
{
  // On a sphere d(a, x) + d(b, x) is the same all along the arc between the
  // far-side extrema of the two distances: the sum's maxima there are bumps
  // on a ridge, and their hill (down to extrema_persistence below the top)
  // runs along it, past 2 epsilon.  Four-armed stars on a coarse and a
  // finer lattice, with the persistence lowered so that the bumps pass the
  // sum's persistence (without the hill test the four-armed ones get 5 to
  // 7 points at 0.004-0.008 on the coarse lattice).
  for(std::size_t k : {3, 4, 5, 6})
    for(std::size_t resolution : {32, 48})
      for(double persistence : {0.004, 0.006, 0.008, 0.01}) {
        const Mesh m = T::soup_to_mesh<Mesh>(T::star(k, resolution));
        std::vector<Mesh::Vertex_index> points;
        RS::crossed_extrema_feature_points(m, std::back_inserter(points),
                                           RS::parameters::extrema_persistence(persistence));
        INFO(k << " arms, resolution " << resolution << ", persistence " << persistence);
        CHECK(points.size() == k);
      }
}

TEST_CASE("Crossed extrema: the cap of an extremum is its component above the saddle of the union-find",
          "[quality][crossing]")
{
  // Independent of the floods: the persistence p of each extremum v by the
  // union-find over all vertices gives its saddle's value g(v) - p; the cap
  // is then the component of {g > g(v) - p} that holds v, by a plain search
  // (the whole mesh for the highest maximum).  Unrounded distances: no ties.
  std::size_t compared = 0, partial = 0;
  for(const char* family : {"star", "torus"})
    for(T::Shape_variant variant : {T::Shape_variant::clean, T::Shape_variant::noise_0_2}) {
      const Mesh m = T::soup_to_mesh<Mesh>(instance(family, 9000u, variant).soup);
      const RS::Mesh_arrays a = RS::make_mesh_arrays(m);
      const RS::Index n = a.number_of_real_vertices;
      std::vector<double> f;
      RS::internal::edge_dijkstra(a, {RS::Index(n / 3)}, f);
      f.resize(std::size_t(n));
      const std::vector<RS::Index> order = RS::internal::decreasing_order(a, f);
      const RS::internal::Renumbered_graph graph(a, order);
      std::vector<RS::Index> up_order(order.size()), down_order = RS::internal::reversed_order(f, order);
      std::vector<double> g(order.size());
      for(RS::Index i = 0; i < n; ++i) up_order[std::size_t(i)] = i, g[std::size_t(i)] = f[std::size_t(order[std::size_t(i)])];
      const std::vector<double> up = RS::internal::maximum_persistence(graph, g, up_order);
      for(RS::Index& v : down_order) v = graph.rank[std::size_t(v)];
      for(double& x : g) x = -x;
      const std::vector<double> down = RS::internal::maximum_persistence(graph, g, down_order);
      RS::internal::Extremum_caps caps(a, f);
      for(const RS::internal::Extremal_plateau& p : RS::internal::extremal_plateaus(a, f)) {
        REQUIRE(p.members.size() == 1);
        const RS::Index v = p.members[0];
        const double sign = p.maximum ? 1. : -1.;
        const double persistence = (p.maximum ? up : down)[std::size_t(graph.rank[std::size_t(v)])];
        const double level = sign * f[std::size_t(v)] - persistence;
        std::vector<char> seen(std::size_t(n), 0);
        std::vector<RS::Index> expected(1, v);
        seen[std::size_t(v)] = 1;
        for(std::size_t i = 0; i < expected.size(); ++i)
          for(const RS::Index* h = a.out_halfedges_begin(expected[i]); h != a.out_halfedges_end(expected[i]); ++h) {
            const RS::Index u = a.target[*h];
            if(a.is_virtual(u) || seen[std::size_t(u)] || !(sign * f[std::size_t(u)] > level)) continue;
            seen[std::size_t(u)] = 1;
            expected.push_back(u);
          }
        std::vector<RS::Index> cap = caps.cap(v);
        std::sort(cap.begin(), cap.end());
        std::sort(expected.begin(), expected.end());
        INFO(family << " " << T::to_string(variant) << " extremum " << v << " persistence " << persistence);
        CHECK(cap == expected);
        ++compared;
        partial += std::isfinite(persistence) && expected.size() > 1;
      }
    }
  CHECK(partial > 4); // caps that end at a saddle, not only single vertices and whole meshes
  CHECK(compared > partial);
}

TEST_CASE("Resampling: two resolutions give the same feature points and constrictions", "[quality][resampling]")
{
  for(const char* family : {"hand", "quadruped", "necked_tube"})
    for(std::uint32_t seed : {9000u, 9001u}) {
      // Re-meshed at 0.6 times the edge length of the clean mesh.
      const T::Shape_instance& coarse = instance(family, seed, T::Shape_variant::clean);
      const T::Shape_instance& fine = instance(family, seed, T::Shape_variant::fine);
      const Mesh mc = T::soup_to_mesh<Mesh>(coarse.soup), mf = T::soup_to_mesh<Mesh>(fine.soup);
      REQUIRE(num_faces(mf) > 2 * num_faces(mc));
      const auto rc = RS::enhanced_topological_skeleton(mc);
      const auto rf = RS::enhanced_topological_skeleton(mf);
      INFO(family << " seed " << seed << ": " << num_faces(mc) << " and " << num_faces(mf) << " faces");
      CHECK(rc.feature_points.size() == rf.feature_points.size());
      CHECK(rc.constrictions.size() == rf.constrictions.size());
    }
}

TEST_CASE("Necks: a constriction at every neck, none on the tubes elsewhere", "[quality][necks]")
{
  for(std::uint32_t seed : {9000u, 9001u, 9002u}) {
    // Necked tubes: each neck found, nothing else (a tube has no junction).
    const T::Shape_instance& s = instance("necked_tube", seed, T::Shape_variant::clean);
    const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
    const auto r = RS::enhanced_topological_skeleton(m);
    const T::Neck_score k = T::score_necks(s, centroids(r));
    INFO("necked tube seed " << seed << ": " << s.truth.necks.size() << " necks, " << k.detections << " detections");
    REQUIRE(s.truth.necks.size() >= 1);
    CHECK(k.false_positives == 0);
    CHECK(k.neutral == 0);
    CHECK(k.true_positives == s.truth.necks.size());

    // Smooth tapering tubes: no constriction at all.
    const T::Shape_instance& t = instance("tapered_tube", seed, T::Shape_variant::clean);
    REQUIRE(t.truth.necks.empty());
    const auto rt = RS::enhanced_topological_skeleton(T::soup_to_mesh<Mesh>(t.soup));
    INFO("tapered tube seed " << seed);
    CHECK(rt.constrictions.empty());

    // The concavity rule alone (before the narrowing test) stays available;
    // on noise it takes bumps for necks, the narrowing test does not.
    const T::Shape_instance& noisy = instance("necked_tube", seed, T::Shape_variant::noise_0_2);
    const Mesh mn = T::soup_to_mesh<Mesh>(noisy.soup);
    const T::Neck_score narrowing = T::score_necks(noisy, centroids(RS::enhanced_topological_skeleton(mn)));
    const T::Neck_score concavity = T::score_necks(
      noisy, centroids(RS::enhanced_topological_skeleton(
               mn, RS::parameters::constriction_rule(RS::Constriction_rule::concavity))));
    CHECK(narrowing.false_positives == 0);
    CHECK(concavity.false_positives >= narrowing.false_positives);
  }
}

TEST_CASE("Parts: every part is one edge-connected set of faces, for every graph builder", "[quality][parts]")
{
  for(const char* family : {"hand", "quadruped", "torus", "cup"})
    for(T::Shape_variant v : {T::Shape_variant::clean, T::Shape_variant::noise_0_5}) {
      const T::Shape_instance& s = instance(family, 9000u, v);
      const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
      INFO(family << " " << s.variant);
      const auto tierny = RS::enhanced_topological_skeleton(m);
      const T::Part_connectivity pt = T::part_connectivity(s.soup, tierny.face_node);
      CHECK(pt.split_labels == 0);
      CHECK(pt.labels == num_vertices(tierny.skeleton));
      const auto mortara = RS::affine_invariant_skeleton(m);
      CHECK(T::part_connectivity(s.soup, mortara.face_node).split_labels == 0);
      // Vertices too: every node's vertices are joined by edges inside it.
      CHECK(T::vertex_part_connectivity(s.soup, tierny.vertex_node).split_labels == 0);
      CHECK(T::vertex_part_connectivity(s.soup, mortara.vertex_node).split_labels == 0);
      // The graph keeps the genus: parts were handed over, no arc was made.
      CHECK(long(RS::number_of_independent_cycles(tierny.skeleton)) == s.truth.genus);

      // The sweep's regions as they are stay available; on noise they are not connected.
      if(v == T::Shape_variant::noise_0_5) {
        const auto raw =
          RS::enhanced_topological_skeleton(m, RS::parameters::connected_parts(false).merge_parts(false));
        CHECK(T::part_connectivity(s.soup, raw.face_node).split_labels > 0);
      }
    }
}

TEST_CASE("Tailor regions at the shape's scale: a star with k arms gives k regions and k leaves", "[quality][tailor]")
{
  for(std::size_t k = 3; k <= 8; ++k) {
    const T::Meshed_model& mm = model("star", 9000u + std::uint32_t(k), k);
    const T::Shape_instance s = T::make_clean_instance(mm);
    REQUIRE(s.truth.tips.size() == k);
    const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
    const auto r = RS::affine_invariant_skeleton(m);
    INFO(k << " arms");
    const T::Tip_score tips = T::score_tips(s, positions(m, r.feature_points));
    CHECK(r.feature_points.size() == k);
    CHECK(tips.matched == k);
    CHECK(RS::leaves(r.skeleton).size() == k);
  }
}

TEST_CASE("Tailor regions at the shape's scale: a plush toy's stubby ends give one region and one leaf each",
          "[quality][tailor]")
{
  // Limbs and ears no longer than 1.6 times their radius: the scale-disc
  // caps find them, under noise too, because the angle is read from the
  // centroid of the sphere's curves; from their length (the paper's
  // measure) noise lengthens the curves and flattens the angles, and caps
  // are lost at 0.5 % (doc/curvature_policies.md).  The level reached at
  // this resolution: every point on its own tip, at most one tip missed per
  // toy; with the length measure at 0.5 %, two or more fewer in all.
  std::size_t matched = 0, noisy_matched = 0, noisy_by_length = 0;
  for(std::uint32_t seed : {9000u, 9001u, 9002u, 9003u})
    for(T::Shape_variant variant :
        {T::Shape_variant::clean, T::Shape_variant::noise_0_2, T::Shape_variant::noise_0_5}) {
      const T::Shape_instance& s = instance("plush", seed, variant);
      REQUIRE(s.truth.tips.size() == 6);
      const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
      const auto r = RS::affine_invariant_skeleton(m);
      INFO("plush " << seed << " " << T::to_string(variant));
      const T::Tip_score tips = T::score_tips(s, positions(m, r.feature_points));
      CHECK(tips.matched == r.feature_points.size());
      CHECK(tips.matched >= 5);
      CHECK(RS::leaves(r.skeleton).size() == r.feature_points.size());
      if(variant == T::Shape_variant::clean) matched += tips.matched;
      if(variant == T::Shape_variant::noise_0_5) {
        noisy_matched += tips.matched;
        const auto l = RS::affine_invariant_skeleton(m, RS::parameters::tailor_measure(RS::Tailor_measure::length));
        noisy_by_length += T::score_tips(s, positions(m, l.feature_points)).matched;
      }
    }
  CHECK(matched >= 23);
  CHECK(noisy_matched >= 22);
  CHECK(noisy_by_length + 2 <= noisy_matched);
}

TEST_CASE("Invariance: similarity and mesh type leave the answers unchanged", "[quality][invariance]")
{
  for(const char* family : {"hand", "quadruped"}) {
    const T::Shape_instance& clean = instance(family, 9001u, T::Shape_variant::clean);
    const T::Shape_instance& moved = instance(family, 9001u, T::Shape_variant::rigid);
    const Mesh mc = T::soup_to_mesh<Mesh>(clean.soup), mm = T::soup_to_mesh<Mesh>(moved.soup);
    const auto rc = RS::enhanced_topological_skeleton(mc);
    const auto rm = RS::enhanced_topological_skeleton(mm);
    INFO(family);
    CHECK(rc.feature_points == rm.feature_points);
    CHECK(rc.constrictions.size() == rm.constrictions.size());
    CHECK(rc.face_node == rm.face_node);
    const auto ac = RS::affine_invariant_skeleton(mc);
    const auto am = RS::affine_invariant_skeleton(mm);
    CHECK(ac.feature_points == am.feature_points);
    CHECK(ac.face_node == am.face_node);

    // Polyhedron_3 gives the very same parts.
    const Polyhedron p = T::soup_to_mesh<Polyhedron>(clean.soup);
    const auto rp = RS::enhanced_topological_skeleton(p);
    CHECK(rp.face_node == rc.face_node);
    CHECK(rp.vertex_node == rc.vertex_node);
    const auto ap = RS::affine_invariant_skeleton(p);
    CHECK(ap.face_node == ac.face_node);

    // And so do the junction boundaries (the jet fitting and the levels are
    // computed on the normalised arrays).
    const auto jc = RS::enhanced_topological_skeleton(mc, RS::parameters::junction_boundaries(true));
    const auto jm = RS::enhanced_topological_skeleton(mm, RS::parameters::junction_boundaries(true));
    CHECK(jc.face_node == jm.face_node);
    CHECK(RS::enhanced_topological_skeleton(p, RS::parameters::junction_boundaries(true)).face_node == jc.face_node);
    CHECK(jc.face_node != rc.face_node);
  }
}

TEST_CASE("Components are independent: feature points of a union are those of each part", "[quality][components]")
{
  // The acceptance runs in rounds over all components at once; it must
  // give each component what it gets alone.
  const T::Shape_instance& a = instance("hand", 9000u, T::Shape_variant::clean);
  const T::Shape_instance& b = instance("star", 9000u, T::Shape_variant::clean);
  T::Soup both = a.soup;
  const std::size_t offset = both.points.size();
  for(const K::Point_3& p : b.soup.points) both.points.push_back(p + K::Vector_3(50., 0., 0.));
  for(T::Triangle t : b.soup.triangles) both.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const Mesh ma = T::soup_to_mesh<Mesh>(a.soup), mb = T::soup_to_mesh<Mesh>(b.soup), mu = T::soup_to_mesh<Mesh>(both);
  std::vector<Mesh::Vertex_index> fa, fb, fu;
  RS::crossed_extrema_feature_points(ma, std::back_inserter(fa));
  RS::crossed_extrema_feature_points(mb, std::back_inserter(fb));
  RS::crossed_extrema_feature_points(mu, std::back_inserter(fu));
  std::vector<std::size_t> expected, got;
  for(auto v : fa) expected.push_back(std::size_t(v));
  for(auto v : fb) expected.push_back(std::size_t(v) + offset);
  for(auto v : fu) got.push_back(std::size_t(v));
  std::sort(expected.begin(), expected.end());
  std::sort(got.begin(), got.end());
  CHECK(got == expected);
  CHECK(fa.size() == a.truth.tips.size());
}

TEST_CASE("Scale: the new rules and the paper's give the same answers at any scale a double holds",
          "[quality][invariance][scale]")
{
  namespace P = RS::parameters;
  const T::Shape_instance& s = instance("hand", 9001u, T::Shape_variant::clean);
  auto scaled = [&](double f) {
    T::Soup c = s.soup;
    for(auto& p : c.points) p = K::Point_3(f * p.x(), f * p.y(), f * p.z());
    return T::soup_to_mesh<Mesh>(c);
  };
  // What a user reads first: the counts, and the parts themselves.
  auto run = [](const Mesh& m, bool literal) {
    const auto t = literal ? RS::enhanced_topological_skeleton(m, P::extrema_rule(RS::Extrema_rule::literal)
                                                                    .extrema_crossing(RS::Extrema_crossing::epsilon_ball)
                                                                    .constriction_rule(RS::Constriction_rule::concavity)
                                                                    .connected_parts(false))
                           : RS::enhanced_topological_skeleton(m);
    const auto a = literal ? RS::affine_invariant_skeleton(
                               m, P::feature_region_rule(RS::Feature_region_rule::components).connected_parts(false))
                           : RS::affine_invariant_skeleton(m);
    return std::make_tuple(t.feature_points.size(), t.constrictions.size(), num_vertices(t.skeleton), t.face_node,
                           a.feature_points.size(), num_vertices(a.skeleton), a.face_node);
  };
  const Mesh reference = T::soup_to_mesh<Mesh>(s.soup);
  for(const bool literal : {false, true}) {
    const auto expected = run(reference, literal);
    CHECK(std::get<1>(expected) > 0); // the hand has necks: the refinement is exercised
    for(const double f : {std::ldexp(1., -530), 3.7e-160, 1e300}) {
      INFO((literal ? "literal" : "defaults") << " rules, scale " << f);
      const auto got = run(scaled(f), literal);
      CHECK(std::get<0>(got) == std::get<0>(expected));
      CHECK(std::get<1>(got) == std::get<1>(expected));
      CHECK(std::get<2>(got) == std::get<2>(expected));
      CHECK(std::get<4>(got) == std::get<4>(expected));
      CHECK(std::get<5>(got) == std::get<5>(expected));
      if(std::ldexp(1., std::ilogb(f)) == f) { // a power of two: bit for bit the same parts
        CHECK(std::get<3>(got) == std::get<3>(expected));
        CHECK(std::get<6>(got) == std::get<6>(expected));
      }
    }
  }
}

namespace {

/// Whether two face labellings are the same partition (labels may differ).
template <class A, class B>
bool same_partition(const std::vector<A>& a, const std::vector<B>& b)
{
  if(a.size() != b.size()) return false;
  std::map<A, B> ab;
  std::map<B, A> ba;
  for(std::size_t i = 0; i < a.size(); ++i) {
    if(ab.emplace(a[i], b[i]).first->second != b[i]) return false;
    if(ba.emplace(b[i], a[i]).first->second != a[i]) return false;
  }
  return true;
}

} // namespace

TEST_CASE("Merge of parts: a star's body is one part, not one per split of its contour", "[quality][merge]")
{
  // A star has k arms, a body and one more part per neck.  The sweep splits
  // the body's contour once per arm, so without the merge the body comes in
  // several nodes; at each split the body's side has the clearly longer
  // boundary and continues the node (Merge_rule::branches).  Where the body's
  // last piece runs on into an arm (a terminal branch) it stays apart: the
  // count is exact on some stars only.
  std::size_t excess_merged = 0, excess_unmerged = 0;
  for(std::size_t k = 3; k <= 8; ++k) {
    const T::Meshed_model& mm = model("star", 9000u + std::uint32_t(k), k);
    const T::Shape_instance s = T::make_clean_instance(mm);
    const std::size_t parts = s.truth.number_of_parts;
    REQUIRE(parts == k + 1 + s.truth.necks.size());
    const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
    INFO(k << " arms, " << s.truth.necks.size() << " necks");
    const auto merged = RS::enhanced_topological_skeleton(m);
    const auto unmerged = RS::enhanced_topological_skeleton(m, RS::parameters::merge_parts(false));
    const std::size_t nm = num_vertices(merged.skeleton), nu = num_vertices(unmerged.skeleton);
    // Never fewer parts than the model has, never more than without the merge.
    CHECK(nm >= parts);
    CHECK(nm <= nu);
    excess_merged += nm - std::min(nm, parts), excess_unmerged += nu - std::min(nu, parts);
    // Each merge removes one node and at most one face label (a node without
    // faces, a one-vertex saddle, has none).
    const std::size_t lm = T::part_connectivity(s.soup, merged.face_node).labels;
    const std::size_t lu = T::part_connectivity(s.soup, unmerged.face_node).labels;
    CHECK(lm <= nm);
    CHECK(lu >= lm);
    CHECK(lu - lm <= nu - nm);
    // Every arm stays a leaf of its own.
    CHECK(RS::leaves(merged.skeleton).size() == RS::leaves(unmerged.skeleton).size());
    // The rule as written merges nothing here: every arc of the dual
    // Reeb graph is a split or merge of contours, every arc of the refinement a cut.
    const auto events = RS::enhanced_topological_skeleton(
      m, RS::parameters::merge_rule(RS::Merge_rule::events).minimum_part_area(0.));
    CHECK(num_vertices(events.skeleton) == nu);
    if(k == 4) { // the body in 3 nodes without the merge, 1 with it
      CHECK(nu > parts);
      CHECK(nm == parts);
    }
  }
  // Measured: 21 extra parts over the six stars without the merge, 11 with it.
  CHECK(2 * excess_merged <= excess_unmerged + 2);
}

TEST_CASE("Merge of parts: cycles = genus and connected parts on random shapes", "[quality][merge][parts]")
{
  std::size_t merged_nodes = 0, unmerged_nodes = 0;
  for(const char* family : {"torus", "cup", "humanoid", "octopus", "quadruped"})
    for(T::Shape_variant v : {T::Shape_variant::clean, T::Shape_variant::noise_0_5}) {
      const T::Shape_instance& s = instance(family, 9002u, v);
      const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
      INFO(family << " " << s.variant);
      for(const double area : {0., 0.2}) {
        const auto r = RS::enhanced_topological_skeleton(m, RS::parameters::minimum_part_area(area));
        CHECK(long(RS::number_of_independent_cycles(r.skeleton)) == s.truth.genus);
        const T::Part_connectivity faces = T::part_connectivity(s.soup, r.face_node);
        CHECK(faces.split_labels == 0);
        CHECK(faces.labels == num_vertices(r.skeleton));
        CHECK(T::vertex_part_connectivity(s.soup, r.vertex_node).split_labels == 0);
        // Every constriction still separates two adjacent parts.
        for(const auto& c : r.constrictions) CHECK(edge(c.node_before, c.node_after, r.skeleton).second);
        if(area == 0.) merged_nodes += num_vertices(r.skeleton);
      }
      const auto a = RS::affine_invariant_skeleton(m);
      CHECK(long(RS::number_of_independent_cycles(a.skeleton)) ==
            long(RS::number_of_independent_cycles(
              RS::affine_invariant_skeleton(m, RS::parameters::merge_parts(false)).skeleton)));
      CHECK(T::part_connectivity(s.soup, a.face_node).split_labels == 0);
      unmerged_nodes += num_vertices(RS::enhanced_topological_skeleton(m, RS::parameters::merge_parts(false)).skeleton);
    }
  CHECK(merged_nodes < unmerged_nodes);
}

TEST_CASE("Junction boundaries: a star's arms end at their crease, the graph unchanged", "[quality][junctions]")
{
  // The sweep joins an arm to the body where the arm's contour meets the
  // body's, a circle about the tip that reaches into the body; the model's
  // parts end at the crease.  The move keeps the graph and the part count,
  // the parts connected, the constrictions between adjacent parts, and it
  // brings the parts closer to the model's (Hamming distance, summed).
  double before = 0., after = 0.;
  for(std::size_t k = 3; k <= 8; ++k) {
    const T::Meshed_model& mm = model("star", 9000u + std::uint32_t(k), k);
    const T::Shape_instance s = T::make_clean_instance(mm);
    const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
    INFO(k << " arms");
    const auto plain = RS::enhanced_topological_skeleton(m);
    const auto moved = RS::enhanced_topological_skeleton(m, RS::parameters::junction_boundaries(true));
    CHECK(num_vertices(moved.skeleton) == num_vertices(plain.skeleton));
    CHECK(num_edges(moved.skeleton) == num_edges(plain.skeleton));
    CHECK(long(RS::number_of_independent_cycles(moved.skeleton)) == s.truth.genus);
    CHECK(RS::leaves(moved.skeleton).size() == RS::leaves(plain.skeleton).size());
    const T::Part_connectivity faces = T::part_connectivity(s.soup, moved.face_node);
    CHECK(faces.split_labels == 0);
    CHECK(faces.labels == num_vertices(moved.skeleton));
    CHECK(T::vertex_part_connectivity(s.soup, moved.vertex_node).split_labels == 0);
    CHECK(moved.constrictions.size() == plain.constrictions.size());
    for(const auto& c : moved.constrictions) CHECK(edge(c.node_before, c.node_after, moved.skeleton).second);
    // Some vertices change part, and only between a leaf and its neighbour.
    std::size_t changed = 0;
    for(std::size_t v = 0; v < plain.vertex_node.size(); ++v) {
      if(plain.vertex_node[v] == moved.vertex_node[v]) continue;
      ++changed;
      const bool leaf_a = degree(plain.vertex_node[v], plain.skeleton) == 1;
      const bool leaf_b = degree(moved.vertex_node[v], moved.skeleton) == 1;
      CHECK(leaf_a != leaf_b);
    }
    CHECK(changed > 0);
    const double hp = RS::hamming_distance(m, plain.face_node, s.face_part).distance;
    const double hm = RS::hamming_distance(m, moved.face_node, s.face_part).distance;
    INFO("Hamming distance " << hp << " -> " << hm);
    CHECK(hm < hp + 0.02);
    before += hp, after += hm;
  }
  INFO("summed Hamming distance " << before << " -> " << after);
  CHECK(after < 0.75 * before);
}

TEST_CASE("Merge of parts: invariant under re-ordering of vertices and faces", "[quality][merge][invariance]")
{
  // On the sweep's regions (connected_parts(false)), which do not depend on
  // the storage order: the merge must not either.  (With the clean-up the
  // parts of quadruped 9003 already differ after a re-ordering without the
  // merge: see doc/shape_quality.md.)
  namespace P = RS::parameters;
  const bool clean_up = false;
  std::size_t merged = 0;
  for(const char* family : {"quadruped", "star", "cup"}) {
    const T::Shape_instance& s = instance(family, 9003u, T::Shape_variant::clean);
    const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
    const auto r = RS::enhanced_topological_skeleton(m, P::connected_parts(clean_up));
    const auto u = RS::enhanced_topological_skeleton(m, P::connected_parts(clean_up).merge_parts(false));
    merged += num_vertices(u.skeleton) - num_vertices(r.skeleton);
    for(std::uint32_t seed : {1u, 2u}) {
      const T::Permuted_soup p = T::permute_soup(s.soup, seed);
      const Mesh pm = T::soup_to_mesh<Mesh>(p.soup);
      const auto q = RS::enhanced_topological_skeleton(pm, P::connected_parts(clean_up));
      const auto qu = RS::enhanced_topological_skeleton(pm, P::connected_parts(clean_up).merge_parts(false));
      std::vector<std::size_t> back(r.face_node.size()), back_u(r.face_node.size());
      for(std::size_t f = 0; f < back.size(); ++f)
        back[f] = q.face_node[p.face_map[f]], back_u[f] = qu.face_node[p.face_map[f]];
      INFO(family << " re-ordering " << seed << (clean_up ? " with" : " without") << " the clean-up");
      REQUIRE(same_partition(u.face_node, back_u)); // what the merge starts from
      CHECK(num_vertices(q.skeleton) == num_vertices(r.skeleton));
      CHECK(same_partition(r.face_node, back));
      CHECK(q.constrictions.size() == r.constrictions.size());
    }
  }
  CHECK(merged > 0); // the merge was exercised
}

TEST_CASE("Merge of parts: bad options are named", "[quality][merge][errors]")
{
  const T::Shape_instance& s = instance("star", 9000u, T::Shape_variant::clean);
  const Mesh m = T::soup_to_mesh<Mesh>(s.soup);
  namespace P = RS::parameters;
  CHECK_THROWS_AS(RS::enhanced_topological_skeleton(m, P::minimum_part_area(1.)), RS::Bad_input);
  CHECK_THROWS_AS(RS::enhanced_topological_skeleton(m, P::merge_continuation_ratio(0.5)), RS::Bad_input);
  CHECK_THROWS_AS(RS::enhanced_topological_skeleton(m, P::merge_parts(false).minimum_part_area(0.1)), RS::Bad_input);
}

} // namespace test_quality
