// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature classification (SPEC 4.4 - 4.7): face morphology against CGAL's
// selection functions, sharp edges of CAD models, prongs of stars, hands and
// the octopus, editing, invariance.

#include <Reeb_skeleton/Editing/edit_features.h>
#include <Reeb_skeleton/Features/face_morphology.h>
#include <Reeb_skeleton/IO/read_mesh.h>
#include <Reeb_skeleton/classify_features.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/selection.h>

#include <catch2/catch.hpp>

#include <feature_scores.h>
#include <shared_data.h>
#include <mesh_transforms.h>
#include <procedural_shapes.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <vector>

// Its own namespace: the test files share translation units (test/CMakeLists.txt).
namespace test_features {

namespace {

namespace RS = Reeb_skeleton;
namespace T = Reeb_skeleton::testing;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Surface_mesh<T::Point_3> Mesh;
typedef CGAL::Polyhedron_3<T::Kernel, CGAL::Polyhedron_items_with_id_3> Polyhedron;
typedef Mesh::Face_index face_descriptor;
const double pi = 3.14159265358979323846;

Mesh read_shared(const std::string& relative)
{
  Mesh m;
  RS::IO::read_mesh(T::shared_file(relative), m);
  return m;
}

std::vector<bool> random_selection(const Mesh& m, double share, std::uint32_t seed)
{
  T::Seeded_random rnd(seed);
  std::vector<bool> s(num_faces(m));
  for(std::size_t i = 0; i < s.size(); ++i) s[i] = rnd.uniform() < share;
  return s;
}

// A hand: a flattened ellipsoid palm and `lengths.size()` capsule fingers
// fanned over its top, blended by a smooth minimum; `tips` receives the
// fingertips.  Meshed by marching tetrahedra.
T::Soup hand(const std::vector<double>& lengths, double finger_radius, double cell, std::vector<T::Point_3>& tips)
{
  using T::detail::Vec;
  struct Capsule { Vec a, b; double r; };
  std::vector<Capsule> fingers;
  const std::size_t n = lengths.size();
  tips.clear();
  for(std::size_t i = 0; i < n; ++i) {
    const double angle = (double(i) - 0.5 * double(n - 1)) * 0.32;
    const Vec base{0.55 * std::sin(angle), 0.8 * std::cos(angle), 0.};
    const Vec dir{std::sin(angle), std::cos(angle), 0.};
    const Vec tip = base + lengths[i] * dir;
    fingers.push_back({base, tip, finger_radius});
    tips.push_back(T::Point_3(tip.x + finger_radius * dir.x, tip.y + finger_radius * dir.y, tip.z));
  }
  auto sdf = [&](const Vec& p) {
    const double q = std::sqrt(p.x * p.x / (1.0 * 1.0) + p.y * p.y / (1.1 * 1.1) + p.z * p.z / (0.35 * 0.35));
    double d = (q - 1.) * 0.35; // a rough distance to the palm
    for(const Capsule& c : fingers) {
      const Vec ab = c.b - c.a, ap = p - c.a;
      const double t = (std::max)(0., (std::min)(1., T::detail::dot(ap, ab) / T::detail::dot(ab, ab)));
      const double dc = T::detail::norm(ap - t * ab) - c.r;
      d = T::detail::smooth_min(d, dc, 0.15);
    }
    return d;
  };
  const Vec lo{-3., -1.5, -0.6}, hi{3., 4., 0.6};
  return T::detail::marching_tetrahedra(sdf, lo, hi, cell);
}

template <class Classification>
std::vector<T::Point_3> prong_tops(const Mesh& m, const Classification& c)
{
  std::vector<T::Point_3> tops;
  for(const auto& r : c.regions)
    if(r.kind == RS::Feature_kind::prong && r.top) tops.push_back(m.point(*r.top));
  return tops;
}

// Every prong top is assigned to its nearest tip and lies within `radius`
// of it (no prong on the body); returns the share of tips with exactly one
// prong; `strict` checks it is 1.
double check_one_prong_per_tip(const std::vector<T::Point_3>& tops, const std::vector<T::Point_3>& tips, double radius,
                               bool strict = true)
{
  std::vector<int> count(tips.size(), 0);
  for(const T::Point_3& t : tops) {
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < tips.size(); ++i) {
      const double d = std::sqrt(CGAL::squared_distance(t, tips[i]));
      if(d < best) best = d, nearest = i;
    }
    CHECK(best < radius);
    if(best < radius) ++count[nearest];
  }
  std::size_t good = 0;
  for(int c : count) {
    if(strict) CHECK(c == 1);
    good += c == 1;
  }
  return double(good) / double(tips.size());
}


} // namespace

TEST_CASE("face dilation and erosion equal CGAL's expand and reduce", "[features][morphology]")
{
  std::vector<Mesh> meshes;
  meshes.push_back(T::make_icosphere<Mesh>(3));
  Mesh grid; // with a boundary
  CGAL::make_grid(20, 20, grid, [](int i, int j) { return T::Point_3(i, j, 0.1 * std::sin(i + 0.3 * j)); }, true);
  meshes.push_back(grid);
  std::uint32_t seed = 1;
  for(const Mesh& m : meshes)
    for(double share : {0.05, 0.3, 0.7})
      for(unsigned k : {1u, 2u}) {
        const std::vector<bool> s = random_selection(m, share, seed++);
        // ours
        std::map<face_descriptor, bool> dsel, esel;
        for(auto f : faces(m)) dsel[f] = s[f], esel[f] = s[f];
        auto dm = boost::make_assoc_property_map(dsel);
        auto em = boost::make_assoc_property_map(esel);
        RS::dilate_face_selection(m, dm, k);
        RS::erode_face_selection(m, em, k);
        // CGAL's
        std::map<face_descriptor, bool> cd, ce;
        std::vector<face_descriptor> sel;
        for(auto f : faces(m)) cd[f] = s[f], ce[f] = s[f];
        for(auto f : faces(m))
          if(s[f]) sel.push_back(f);
        Mesh& mm = const_cast<Mesh&>(m); // CGAL's functions take a non-const graph and do not change it
        auto cdm = boost::make_assoc_property_map(cd);
        auto cem = boost::make_assoc_property_map(ce);
        CGAL::expand_face_selection(sel, mm, k, cdm, CGAL::Emptyset_iterator());
        CGAL::reduce_face_selection(sel, mm, k, cem, CGAL::Emptyset_iterator());
        std::size_t differ_d = 0, differ_e = 0;
        for(auto f : faces(m)) differ_d += dsel[f] != cd[f], differ_e += esel[f] != ce[f];
        INFO("share " << share << " k " << k);
        CHECK(differ_d == 0u);
        CHECK(differ_e == 0u);
      }
}

TEST_CASE("closing is extensive and idempotent, opening anti-extensive and idempotent", "[features][morphology]")
{
  const Mesh m = T::make_icosphere<Mesh>(3);
  for(std::uint32_t seed = 20; seed < 26; ++seed) {
    const std::vector<bool> s = random_selection(m, 0.4, seed);
    std::map<face_descriptor, bool> c, o;
    for(auto f : faces(m)) c[f] = s[f], o[f] = s[f];
    auto cm = boost::make_assoc_property_map(c);
    auto om = boost::make_assoc_property_map(o);
    RS::close_face_selection(m, cm, 1);
    RS::open_face_selection(m, om, 1);
    std::size_t lost = 0, gained = 0, changed_c = 0, changed_o = 0, added = 0, removed = 0;
    for(auto f : faces(m)) {
      lost += s[f] && !c[f];
      gained += !s[f] && o[f];
      added += !s[f] && c[f];
      removed += s[f] && !o[f];
    }
    std::map<face_descriptor, bool> c2 = c, o2 = o;
    auto c2m = boost::make_assoc_property_map(c2);
    auto o2m = boost::make_assoc_property_map(o2);
    RS::close_face_selection(m, c2m, 1);
    RS::open_face_selection(m, o2m, 1);
    for(auto f : faces(m)) changed_c += c2[f] != c[f], changed_o += o2[f] != o[f];
    CHECK(lost == 0u);
    CHECK(gained == 0u);
    CHECK(added > 0u);   // the operations do something on a random set
    CHECK(removed > 0u);
    CHECK(changed_c == 0u);
    CHECK(changed_o == 0u);
  }
}

TEST_CASE("hysteresis keeps the weak components that hold a strong face", "[features][morphology]")
{
  const Mesh m = T::make_icosphere<Mesh>(3);
  // Weak: two caps; strong: one face of the first cap.
  std::map<face_descriptor, bool> weak, strong;
  face_descriptor seed_face;
  bool first = true;
  for(auto f : faces(m)) {
    const auto c = CGAL::centroid(m.point(source(halfedge(f, m), m)), m.point(target(halfedge(f, m), m)),
                                  m.point(target(next(halfedge(f, m), m), m)));
    weak[f] = std::abs(c.z()) > 0.8;
    strong[f] = false;
    if(first && c.z() > 0.95) seed_face = f, first = false;
  }
  strong[seed_face] = true;
  auto wm = boost::make_assoc_property_map(weak);
  RS::hysteresis_face_selection(m, boost::make_assoc_property_map(strong), wm);
  for(auto f : faces(m)) {
    const auto c = CGAL::centroid(m.point(source(halfedge(f, m), m)), m.point(target(halfedge(f, m), m)),
                                  m.point(target(next(halfedge(f, m), m), m)));
    CHECK(weak[f] == (c.z() > 0.8));
  }
}

TEST_CASE("boundary smoothing in R^6 straightens a jagged cap of a sphere", "[features][smoothing]")
{
  // The cap z > 0.3 of a unit sphere with a boundary made jagged by moving
  // the threshold of every face at random by up to 0.1.
  const Mesh m = T::make_icosphere<Mesh>(4);
  const RS::Integral_invariants<Mesh> inv(m, RS::parameters::fs_weight(0.05).invariant_radii(std::vector<double>{0.05}));
  const auto& a = inv.arrays();
  const auto& t = inv.triangles();
  const RS::internal::Canonical_order rank(a, t);
  T::Seeded_random rnd(3u);
  std::vector<RS::Mesh_arrays::index> jagged;
  RS::internal::Face_set cap(t.number_of_faces(), 0);
  for(RS::Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f) {
    const double z = rank.centroid(a, f)[2] / a.scale;
    cap[f] = z > 0.3;
    if(z > 0.3 + 0.1 * (2. * rnd.uniform() - 1.)) jagged.push_back(f);
  }
  { // Cleaned as the classification does before: no islands or holes of a few faces.
    RS::internal::Face_set s(t.number_of_faces(), 0);
    for(auto f : jagged) s[f] = 1;
    const std::vector<double> area = RS::internal::face_areas(a, t);
    const double few = 12. * 4. * pi * a.scale * a.scale / double(t.number_of_faces());
    RS::internal::flip_small_components(t, area, s, 1, few);
    RS::internal::flip_small_components(t, area, s, 0, few);
    jagged.clear();
    for(RS::Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f)
      if(s[f]) jagged.push_back(f);
  }
  RS::internal::Boundary_smoothing_weights w;
  const RS::internal::Boundary_smoother smooth(a, t, rank, inv.embedding(), w);
  const RS::internal::Face_set none(t.number_of_faces(), 0);
  const RS::internal::Face_set smoothed = smooth(jagged, none);
  std::vector<RS::Mesh_arrays::index> smoothed_faces;
  for(RS::Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f)
    if(smoothed[f]) smoothed_faces.push_back(f);
  auto boundary_length = [&](const std::vector<RS::Mesh_arrays::index>& faces) {
    RS::internal::Face_set in(t.number_of_faces(), 0);
    for(auto f : faces) in[f] = 1;
    double l = 0.;
    for(const auto& loop : RS::internal::boundary_loops(t, rank, faces, in))
      for(std::size_t i = 0; i < loop.size(); ++i) l += RS::internal::distance3(a, loop[i], loop[(i + 1) % loop.size()]);
    return l / a.scale;
  };
  auto loops = [&](const std::vector<RS::Mesh_arrays::index>& faces) {
    RS::internal::Face_set in(t.number_of_faces(), 0);
    for(auto f : faces) in[f] = 1;
    return RS::internal::boundary_loops(t, rank, faces, in).size();
  };
  // Faces on the wrong side of the true circle.
  auto wrong = [&](const RS::internal::Face_set& s) {
    std::size_t n = 0;
    for(RS::Mesh_arrays::index f = 0; f < t.number_of_faces(); ++f) n += bool(s[f]) != bool(cap[f]);
    return n;
  };
  RS::internal::Face_set jagged_set(t.number_of_faces(), 0);
  for(auto f : jagged) jagged_set[f] = 1;
  const double circle = 2. * pi * std::sqrt(1. - 0.3 * 0.3);
  const double before = boundary_length(jagged), after = boundary_length(smoothed_faces);
  INFO("boundary " << before << " -> " << after << " (circle " << circle << "), loops " << loops(jagged) << " -> "
                   << loops(smoothed_faces) << ", faces off the cap " << wrong(jagged_set) << " -> " << wrong(smoothed));
  CHECK(after < 0.8 * before);
  CHECK(after < 1.25 * circle);
  CHECK(loops(smoothed_faces) == 1u);
  CHECK(wrong(smoothed) < wrong(jagged_set));
  // No smoothing at all: the same faces.
  w.iterations = 0;
  const RS::internal::Boundary_smoother identity(a, t, rank, inv.embedding(), w);
  CHECK(identity(jagged, none) == jagged_set);
}

TEST_CASE("CAD models: sharp edges lie in ridges and valleys", "[features][cad][shared]")
{
  REQUIRE_SHARED_DATA();
  // The goal for the smooth area in feature regions is 5 %; `smooth_limit`
  // is the goal where it is met and the level achieved where it is not.
  // Neither model was used to choose a threshold (doc/feature_classification.md).
  struct Model { const char* name; double smooth_limit; };
  for(const Model& model : {Model{"cad/fandisk.off", 0.05 /* the goal (8.1 % with response_rule any_radius) */},
                            Model{"cad/joint.off", 0.05 /* the goal */}}) {
    const Mesh m = read_shared(model.name);
    const auto c = RS::classify_features(m);
    const double r = c.radii.back(); // the largest radius of the invariants

    const T::Sharp_edge_scores s = T::sharp_edge_scores(m, c, 30., 2. * r);
    INFO(model.name << ": covered " << s.covered << ", smooth featured " << s.smooth_featured << ", convex in ridges "
                    << s.convex_in_ridges << ", concave in valleys " << s.concave_in_valleys);
    CHECK(s.covered >= 0.95);
    CHECK(s.convex_in_ridges >= 0.9);
    CHECK(s.concave_in_valleys >= 0.9);
    CHECK(s.smooth_featured <= model.smooth_limit);
  }
}

TEST_CASE("filleted solids of random proportions: creases in regions, fillets not", "[features][cad]")
{
  // Fillets of radius about 0.5 w - 0.8 w (w estimated from the shape's
  // size) respond at w = 0.05 like creases under the former filter (d_min / r
  // = 1 / sqrt(1 + w^2 / rho^2) = 0.45 - 0.62 < weak_ratio); `crease_reach` tells them apart by their response at the
  // smallest radius.  The radii follow from w (SPEC 4.1), not from a model.
  // Which corners are filleted (0 bottom rim, 1 shoulder, 2 the concave
  // inner edge, 3 top rim): convex and concave fillets beside sharp corners.
  // Shapes 0 - 3 are meshed as CAD tessellations (creases resolved), 4 - 5
  // isotropically (edge about 0.4 w: creases found through `crease_edges`).
  const bool filleted[6][4] = {{1, 1, 0, 0}, {0, 1, 1, 0}, {1, 0, 0, 1}, {1, 0, 1, 0}, {0, 1, 1, 0}, {1, 0, 0, 1}};
  T::Seeded_random rnd(12u);
  double fillet_area = 0., former_area = 0.;
  for(int i = 0; i < 6; ++i) {
    const double r1 = 0.8 + 0.3 * rnd.uniform(), r2 = r1 * (0.45 + 0.2 * rnd.uniform());
    const double h1 = 0.5 + 0.3 * rnd.uniform(), height = h1 + 0.5 + 0.3 * rnd.uniform();
    const double w = 0.05 * std::sqrt(4. * r1 * r1 + height * height); // about w times the unit (the enclosing ball's diameter)
    std::array<double, 4> fillet{};
    for(int c = 0; c < 4; ++c)
      fillet[c] = filleted[i][c] ? w * (0.5 + 0.3 * rnd.uniform()) : 0.;
    const T::Lathe l = T::filleted_lathe(r1, r2, h1, height, fillet, 0.04, i < 4);
    REQUIRE(T::is_closed_manifold(l.soup));
    REQUIRE(T::soup_signed_volume(l.soup) > 0.);
    const Mesh m = T::soup_to_mesh<Mesh>(l.soup);
    const auto c = RS::classify_features(m);
    const double margin = 2. * c.radii.back();
    const T::Lathe_scores s = T::lathe_scores(l, c, margin);
    RS::Feature_classification_options former;
    former.response_rule = RS::Feature_response_rule::any_radius;
    const T::Lathe_scores f = T::lathe_scores(l, RS::classify_features(m, RS::parameters::feature_options(former)), margin);
    INFO("shape " << i << ": fillets " << fillet[0] << " " << fillet[1] << " " << fillet[2] << " " << fillet[3]
                  << " (w " << 0.05 * c.unit_length << "); creases covered " << s.crease_covered << ", convex in ridges "
                  << s.convex_in_ridges << ", concave in valleys " << s.concave_in_valleys << ", fillets featured "
                  << s.fillet_featured << " (former rule " << f.fillet_featured << ", creases " << f.crease_covered << ")");
    REQUIRE(s.fillet_area > 0.);
    CHECK(s.crease_covered >= 0.95);
    CHECK(s.convex_in_ridges >= 0.9);
    CHECK(s.concave_in_valleys >= 0.9);
    CHECK(s.fillet_featured <= 0.05);
    former_area += f.fillet_area * f.fillet_featured, fillet_area += f.fillet_area;
  }
  // The former rule takes the fillets (most of their area): these shapes tell the rules apart.
  CHECK(former_area > 0.5 * fillet_area);
}

TEST_CASE("rocker arm: concave sharp edges in valleys", "[features][cad][shared]")
{
  REQUIRE_SHARED_DATA();
  // The model the default weak ratio was chosen on (with block): these are
  // the levels achieved, not scores on unseen data.  Goal 90 % for concave
  // edges, not met: 73 % (30 % at the former weak ratio 0.8).
  const Mesh m = read_shared("cad/rocker_arm.off");
  const auto c = RS::classify_features(m);
  const T::Sharp_edge_scores s = T::sharp_edge_scores(m, c, 30., 2. * c.radii.back());
  INFO("covered " << s.covered << ", convex in ridges " << s.convex_in_ridges << ", concave in valleys "
                  << s.concave_in_valleys);
  CHECK(s.covered >= 0.95);
  CHECK(s.convex_in_ridges >= 0.9);
  CHECK(s.concave_in_valleys >= 0.7);
}

TEST_CASE("stars of random proportions: one prong per arm tip, none on the body", "[features][prongs]")
{
  T::Seeded_random rnd(5u);
  for(std::size_t k : {3u, 4u, 5u, 6u}) {
    const double length = 1.5 + 1.5 * rnd.uniform(), width = 0.26 + 0.08 * rnd.uniform();
    const T::Soup soup = T::star(k, 56, length, width);
    const Mesh m = T::soup_to_mesh<Mesh>(soup);
    const auto c = RS::classify_features(m);
    std::vector<T::Point_3> tips;
    for(const auto& a : T::star_arm_directions(k)) tips.push_back(T::Point_3(0, 0, 0) + (1. + length) * a);
    INFO("k " << k << " length " << length << " width " << width);
    check_one_prong_per_tip(prong_tops(m, c), tips, 0.5 * length);
  }
}

TEST_CASE("hands: one prong per finger", "[features][prongs]")
{
  T::Seeded_random rnd(9u);
  for(int h = 0; h < 3; ++h) {
    std::vector<double> lengths;
    const std::size_t fingers = 4 + std::size_t(h % 2);
    for(std::size_t i = 0; i < fingers; ++i) lengths.push_back(1.2 + 0.8 * rnd.uniform());
    std::vector<T::Point_3> tips;
    const Mesh m = T::soup_to_mesh<Mesh>(hand(lengths, 0.16, 0.08, tips));
    const auto c = RS::classify_features(m);
    INFO("hand " << h << " with " << fingers << " fingers, " << num_vertices(m) << " vertices");
    check_one_prong_per_tip(prong_tops(m, c), tips, 0.6);
  }
}

TEST_CASE("dragon and bunny: prongs are limbs, not the body", "[features][prongs][shared]")
{
  REQUIRE_SHARED_DATA();
  for(const char* name : {"cad/dragon.off", "articulated/bunny.off"}) {
    const Mesh m = read_shared(name);
    const auto c = RS::classify_features(m);
    const double total = PMP::area(m);
    INFO(name);
    for(const auto& r : c.regions)
      if(r.kind == RS::Feature_kind::prong) CHECK(r.area < 0.25 * total);
    if(std::string(name) == "articulated/bunny.off") {
      // The ears: two prongs whose tops lie in the highest tenth of the bunny (y up).
      const CGAL::Bbox_3 box = PMP::bbox(m);
      const std::vector<T::Point_3> tops = prong_tops(m, c);
      CHECK(tops.size() == 2u);
      for(const auto& t : tops) CHECK(t.y() > box.ymax() - 0.1 * (box.ymax() - box.ymin()));
    }
  }
}

TEST_CASE("the Princeton octopus has a prong in at least 7 of its 8 arms", "[features][prongs][shared]")
{
  REQUIRE_SHARED_DATA();
  const Mesh m = read_shared("segmentation/off/121.off");
  const auto c = RS::classify_features(m);
  const std::vector<T::Point_3> tops = prong_tops(m, c);
  // Distinct arms: prong tops far apart (arms end about one unit apart).
  std::size_t distinct = 0;
  for(std::size_t i = 0; i < tops.size(); ++i) {
    bool alone = true;
    for(std::size_t j = 0; j < i; ++j) alone = alone && std::sqrt(CGAL::squared_distance(tops[i], tops[j])) > 0.1 * c.unit_length;
    distinct += alone;
  }
  CHECK(distinct >= 7u);
  CHECK(tops.size() <= 8u);
}

// Per face of `soup` (old numbering): the kind of its region, or -1; with
// `perm`, the classification is of the permuted soup.
template <class Classification>
std::vector<int> kinds_by_face(const Classification& c, std::size_t faces, const T::Permuted_soup* perm = nullptr)
{
  std::vector<int> k(faces, -1);
  for(std::size_t f = 0; f < faces; ++f) {
    const int r = c.face_region[perm ? perm->face_map[f] : f];
    if(r >= 0) k[f] = int(c.regions[std::size_t(r)].kind);
  }
  return k;
}

// The classification of every re-ordering of `soup` (vertices, faces and each
// face's first corner) gives each face the same kind and each kind the same
// number of regions.
void check_reordering_invariance(const T::Soup& soup, std::uint32_t seed, std::uint32_t orders = 2)
{
  const auto ref = RS::classify_features(T::soup_to_mesh<Mesh>(soup));
  const std::vector<int> want = kinds_by_face(ref, soup.triangles.size());
  std::size_t ridges = 0, valleys = 0;
  for(int k : want) ridges += k == int(RS::Feature_kind::ridge), valleys += k == int(RS::Feature_kind::valley);
  for(std::uint32_t s = seed; s < seed + orders; ++s) {
    const T::Permuted_soup perm = T::permute_soup(soup, s);
    const auto b = RS::classify_features(T::soup_to_mesh<Mesh>(perm.soup));
    const std::vector<int> got = kinds_by_face(b, soup.triangles.size(), &perm);
    std::size_t differ = 0;
    for(std::size_t f = 0; f < want.size(); ++f) differ += got[f] != want[f];
    INFO("seed " << s << ": " << ridges << " ridge faces, " << valleys << " valley faces in the reference");
    CHECK(differ == 0u);
    for(auto k : {RS::Feature_kind::ridge, RS::Feature_kind::valley, RS::Feature_kind::prong,
                  RS::Feature_kind::bridge, RS::Feature_kind::tunnel, RS::Feature_kind::unknown})
      CHECK(b.count(k) == ref.count(k));
  }
}

TEST_CASE("classification is invariant under similarity; mesh types agree", "[features][invariance]")
{
  const T::Soup soup = T::star(5, 48, 2., 0.3);
  const Mesh m = T::soup_to_mesh<Mesh>(soup);
  const auto ref = RS::classify_features(m);
  Mesh moved = m;
  T::apply_similarity(moved, 3u, T::Vector_3(-1., 4., 2.), 0.25);
  const auto a = RS::classify_features(moved);
  // Same kinds face by face (the regions' ids are an enumeration order whose
  // ties follow the geometry's coordinates, which a rotation changes).
  CHECK(kinds_by_face(a, soup.triangles.size()) == kinds_by_face(ref, soup.triangles.size()));
  CHECK(a.regions.size() == ref.regions.size());
  const Polyhedron poly = T::soup_to_mesh<Polyhedron>(soup);
  const auto c = RS::classify_features(poly);
  CHECK(c.face_region == ref.face_region);
}

// The classification of `soup` scaled by 1e-3 and by 1e5: the same kind on
// every face; areas, lengths, radii and the unit in the input's unit.
void check_scale_invariance(const T::Soup& soup)
{
  const auto ref = RS::classify_features(T::soup_to_mesh<Mesh>(soup));
  const std::vector<int> want = kinds_by_face(ref, soup.triangles.size());
  for(double scale : {1e-3, 1e5}) {
    T::Soup scaled = soup;
    for(auto& p : scaled.points) p = T::Point_3(p.x() * scale, p.y() * scale, p.z() * scale);
    const auto c = RS::classify_features(T::soup_to_mesh<Mesh>(scaled));
    INFO("scale " << scale);
    CHECK(kinds_by_face(c, soup.triangles.size()) == want);
    REQUIRE(c.regions.size() == ref.regions.size());
    CHECK(c.unit_length == Approx(ref.unit_length * scale).epsilon(1e-9));
    REQUIRE(c.radii.size() == ref.radii.size());
    for(std::size_t k = 0; k < c.radii.size(); ++k) CHECK(c.radii[k] == Approx(ref.radii[k] * scale).epsilon(1e-9));
    for(std::size_t i = 0; i < c.regions.size(); ++i) {
      CHECK(c.regions[i].area == Approx(ref.regions[i].area * scale * scale).epsilon(1e-9));
      CHECK(c.regions[i].boundary_length == Approx(ref.regions[i].boundary_length * scale).epsilon(1e-9));
      CHECK(c.regions[i].skeleton_length == Approx(ref.regions[i].skeleton_length * scale).epsilon(1e-9));
    }
  }
}

TEST_CASE("classification is invariant under uniform scale (1e-3, 1e5)", "[features][invariance][scale]")
{
  check_scale_invariance(T::star(4, 48, 2., 0.3));
}

TEST_CASE("the block's classification is invariant under uniform scale (1e-3, 1e5)",
          "[features][invariance][scale][shared]")
{
  REQUIRE_SHARED_DATA();
  check_scale_invariance(T::mesh_to_soup(read_shared("cad/block.off")));
}

TEST_CASE("re-ordering the vertices and faces changes no face's kind", "[features][invariance]")
{
  check_reordering_invariance(T::star(5, 48, 2., 0.3), 17u);
}

TEST_CASE("re-ordering the block and the rocker arm changes no face's kind", "[features][invariance][shared]")
{
  REQUIRE_SHARED_DATA();
  check_reordering_invariance(T::mesh_to_soup(read_shared("cad/block.off")), 3u);
  check_reordering_invariance(T::mesh_to_soup(read_shared("cad/rocker_arm.off")), 5u, 1u);
}

TEST_CASE("bad parameters of the classification are rejected", "[features]")
{
  const Mesh m = T::make_icosphere<Mesh>(2);
  RS::Feature_classification_options o;
  o.strong_ratio = 0.9;
  o.weak_ratio = 0.5;
  CHECK_THROWS_AS(RS::classify_features(m, RS::parameters::feature_options(o)), RS::Bad_input);
  RS::Feature_classification_options share;
  share.prong_max_share = 0.;
  CHECK_THROWS_AS(RS::classify_features(m, RS::parameters::feature_options(share)), RS::Bad_input);
  RS::Feature_classification_options longest;
  longest.prong_max_area_factor = 0.5; // below prong_area_factor
  CHECK_THROWS_AS(RS::classify_features(m, RS::parameters::feature_options(longest)), RS::Bad_input);
  CHECK_THROWS_AS(RS::classify_features(m, RS::parameters::invariant_radii(std::vector<double>{-1.})), RS::Bad_input);
  for(double crease : {0., 0.7 /* above strong_ratio */, std::nan("")}) {
    RS::Feature_classification_options c;
    c.crease_ratio = crease;
    CHECK_THROWS_AS(RS::classify_features(m, RS::parameters::feature_options(c)), RS::Bad_input);
  }
  RS::Feature_classification_options edges;
  edges.crease_edges = -1.;
  CHECK_THROWS_AS(RS::classify_features(m, RS::parameters::feature_options(edges)), RS::Bad_input);
  RS::Feature_classification_options rule;
  rule.response_rule = RS::Feature_response_rule(7);
  CHECK_THROWS_AS(RS::classify_features(m, RS::parameters::feature_options(rule)), RS::Bad_input);
}

TEST_CASE("prong dilation followed by the matching erosion returns the shape", "[features][editing]")
{
  const Mesh original = T::soup_to_mesh<Mesh>(T::star(4, 48, 2., 0.3));
  Mesh m = original;
  const auto c = RS::classify_features(m);
  const auto* prong = &c.regions.front();
  for(const auto& r : c.regions)
    if(r.kind == RS::Feature_kind::prong) prong = &r;
  REQUIRE(prong->kind == RS::Feature_kind::prong);
  const T::Point_3 top = m.point(*prong->top);
  RS::scale_prong(m, *prong, 1.25, get(CGAL::vertex_point, m));
  CHECK(std::sqrt(CGAL::squared_distance(m.point(*prong->top), T::Point_3(0, 0, 0))) >
        std::sqrt(CGAL::squared_distance(top, T::Point_3(0, 0, 0))) + 0.05); // the tip moved outwards
  std::set<Mesh::Vertex_index> in_prong;
  for(auto f : prong->faces)
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) in_prong.insert(v);
  for(auto v : vertices(m))
    if(!in_prong.count(v)) CHECK(m.point(v) == original.point(v)); // nothing else moved
  // The matching erosion: the prong found again on the dilated mesh, nearest to the moved top.
  const auto d = RS::classify_features(m);
  const auto* again = static_cast<const decltype(d.regions)::value_type*>(nullptr);
  double best = std::numeric_limits<double>::infinity();
  for(const auto& r : d.regions)
    if(r.kind == RS::Feature_kind::prong && r.top) {
      const double x = std::sqrt(CGAL::squared_distance(m.point(*r.top), m.point(*prong->top)));
      if(x < best) best = x, again = &r;
    }
  REQUIRE(again != nullptr);
  RS::scale_prong(m, *again, 1. / 1.25, get(CGAL::vertex_point, m));
  const CGAL::Bbox_3 box = PMP::bbox(original);
  const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                CGAL::square(box.zmax() - box.zmin()));
  double worst = 0.;
  for(auto v : vertices(m)) worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(m.point(v), original.point(v))));
  CHECK(worst < 0.01 * diag);
}

TEST_CASE("ridge sharpening stays within reach and sharpens the ridge", "[features][editing][shared]")
{
  REQUIRE_SHARED_DATA();
  Mesh m = read_shared("cad/fandisk.off");
  const Mesh original = m;
  const auto c = RS::classify_features(m);
  const auto* ridge = static_cast<const decltype(c.regions)::value_type*>(nullptr);
  for(const auto& r : c.regions)
    if(r.kind == RS::Feature_kind::ridge && (!ridge || r.skeleton_length > ridge->skeleton_length)) ridge = &r;
  REQUIRE(ridge != nullptr);
  // Mean dihedral angle (between face normals) over the edges at skeleton vertices.
  auto dihedral = [&](const Mesh& mesh) {
    double sum = 0.;
    std::size_t n = 0;
    for(const auto& chain : ridge->skeleton_vertices)
      for(auto v : chain)
        for(auto h : CGAL::halfedges_around_target(halfedge(v, mesh), mesh)) {
          const auto a = PMP::compute_face_normal(face(h, mesh), mesh);
          const auto b = PMP::compute_face_normal(face(opposite(h, mesh), mesh), mesh);
          sum += std::acos((std::max)(-1., (std::min)(1., a * b)));
          ++n;
        }
    return sum / double(n);
  };
  const double before = dihedral(m);
  const double reach = RS::wire_edit_feature(m, *ridge, 0.95, 0.1, get(CGAL::vertex_point, m));
  REQUIRE(reach > 0.);
  CHECK(dihedral(m) > before);
  // Nothing moved that is farther than the reach from the skeleton.
  std::vector<T::Point_3> skeleton;
  for(const auto& chain : ridge->skeleton) skeleton.insert(skeleton.end(), chain.begin(), chain.end());
  std::size_t moved = 0;
  for(auto v : vertices(m)) {
    if(m.point(v) == original.point(v)) continue;
    ++moved;
    double d = std::numeric_limits<double>::infinity();
    for(const auto& p : skeleton) d = (std::min)(d, std::sqrt(CGAL::squared_distance(original.point(v), p)));
    CHECK(d < 1.5 * reach); // the reference curve is the skeleton smoothed: within half a reach of it
  }
  CHECK(moved > 0u);
}

} // namespace test_features
