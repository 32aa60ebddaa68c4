// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Princeton segmentation benchmark (Chen, Golovinskiy, Funkhouser 2009)
// on the models found in <shared>/segmentation: our enhanced topological
// skeleton's part map against CGAL's Shape Diameter Function segmentation,
// both scored against every human segmentation of each model.
//
// Usage: segmentation_benchmark [SHARED_DIR [MODEL_ID...]]
// SHARED_DIR defaults to the CMake cache variable REEB_SKELETON_SHARED_DIR.
// Output: one JSON line per model and method, then a summary table.  Our
// method runs five times: with the package's defaults ("tierny"), without
// the merge of parts ("unmerged", merge_parts(false)), with the crossing
// by caps alone ("cap", extrema_crossing(epsilon_ball_or_cap), the default
// until the crossing through the sum) and with the paper's literal rules ("literal": 1-ring extrema crossed within epsilon, every strong concavity
// minimum, the sweep's regions as they are), and with the limbs' boundaries
// moved to their creases ("junctions", junction_boundaries(true)).  Part counts are also given
// against the median count of the humans' segmentations of the model.
// Nothing here was tuned on these models.

#include "benchmark_support.h"

#include "segmentation_metrics.h"
#include <Reeb_skeleton/enhanced_topological_skeleton.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>
#include <CGAL/version.h>

#include <boost/version.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Face_index face_descriptor;
namespace fs = std::filesystem;
namespace RS = Reeb_skeleton;

// PSB v1.0 ids come in blocks of 20 per category (the benchmark's
// data/README.txt); 261-280 (spring) is not part of the segmentation study.
const std::array<const char*, 20> psb_categories = {
  "human", "cup",  "glasses", "airplane", "ant",  "chair", "octopus", "table", "teddy", "hand",
  "plier", "fish", "bird",    "spring",   "armadillo", "bust", "mech", "bearing", "vase", "fourleg"};

std::string category_of(int id)
{
  if(id < 1 || id > 400) return "unknown";
  return psb_categories[std::size_t((id - 1) / 20)];
}

bool is_articulated(const std::string& c)
{
  static const std::set<std::string> a = {"human", "hand", "fourleg", "octopus", "ant", "teddy", "armadillo", "plier"};
  return a.count(c) != 0;
}

// Reads `file` into `m`, and checks that face i of `m` is polygon i of the
// file (the .seg files are indexed by file order, and `read_polygon_mesh`
// repairs and orients the soup first, which could drop or reorder faces).
bool read_in_file_order(const std::string& file, Mesh& m, std::string& why)
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(file, points, polygons)) {
    why = "cannot read the file";
    return false;
  }
  if(!CGAL::IO::read_polygon_mesh(file, m) || m.is_empty()) {
    why = "not a polygon mesh";
    return false;
  }
  if(m.number_of_faces() != polygons.size()) {
    why = "the mesh has " + std::to_string(m.number_of_faces()) + " faces, the file " +
          std::to_string(polygons.size());
    return false;
  }
  for(face_descriptor f : m.faces()) {
    std::vector<Point> a, b;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) a.push_back(m.point(v));
    for(std::size_t i : polygons[std::size_t(f)]) b.push_back(points[i]);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if(a != b) {
      why = "face " + std::to_string(std::size_t(f)) + " is not the file's face " + std::to_string(std::size_t(f));
      return false;
    }
  }
  return true;
}

bool read_seg(const fs::path& file, std::size_t faces, std::vector<long>& labels)
{
  std::ifstream in(file);
  labels.clear();
  long l;
  while(in >> l) labels.push_back(l);
  return in.eof() && labels.size() == faces;
}

std::size_t count_segments(const std::vector<std::size_t>& labels)
{
  return std::set<std::size_t>(labels.begin(), labels.end()).size();
}

std::string number(double x)
{
  if(!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// Wall-clock and CPU seconds: the machine may be shared, CPU time is the steadier figure.
struct Stopwatch
{
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  std::pair<double, double> seconds() const
  {
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(),
            double(std::clock() - cpu) / CLOCKS_PER_SEC};
  }
};

// Mean of the defined (non-NaN) values; NaN when there is none.
struct Mean
{
  double sum = 0.;
  int n = 0;
  void add(double x)
  {
    if(std::isfinite(x)) {
      sum += x;
      ++n;
    }
  }
  double value() const { return n ? sum / n : std::nan(""); }
};

struct Score
{
  std::string model, category, method;
  std::size_t segments = 0;
  double cd = 0., hd = 0., rm = 0., rf = 0., ri = 0., gce = 0., lce = 0.;
  double seconds = 0., cpu_seconds = 0.; // of the segmentation only, wall clock and process CPU
  int references = 0, cd_defined = 0;
  double human_median_segments = 0.; // median part count of the model's human segmentations
};

double median_segment_count(const std::vector<std::vector<long> >& humans)
{
  std::vector<double> counts;
  for(const auto& h : humans) counts.push_back(double(std::set<long>(h.begin(), h.end()).size()));
  std::sort(counts.begin(), counts.end());
  const std::size_t n = counts.size();
  return n == 0 ? 0. : n % 2 ? counts[n / 2] : 0.5 * (counts[n / 2 - 1] + counts[n / 2]);
}

Score score(const Mesh& m, const std::vector<std::size_t>& labels, const std::vector<std::vector<long> >& humans)
{
  Score s;
  Mean cd, hd, rm, rf, ri, gce, lce;
  for(const auto& h : humans) {
    const RS::Segmentation_metrics r = RS::segmentation_metrics(m, labels, h);
    cd.add(r.cut_discrepancy);
    hd.add(r.hamming.distance);
    rm.add(r.hamming.missing_rate);
    rf.add(r.hamming.false_alarm_rate);
    ri.add(r.rand_index_error);
    gce.add(r.consistency.global);
    lce.add(r.consistency.local);
  }
  s.cd = cd.value(), s.hd = hd.value(), s.rm = rm.value(), s.rf = rf.value(), s.ri = ri.value();
  s.gce = gce.value(), s.lce = lce.value();
  s.references = int(humans.size());
  s.cd_defined = cd.n;
  s.segments = count_segments(labels);
  s.human_median_segments = median_segment_count(humans);
  return s;
}

void print_json(const Score& s)
{
  std::cout << "{\"bench\":\"segmentation\",\"model\":\"" << s.model << "\",\"category\":\"" << s.category
            << "\",\"method\":\"" << s.method << "\",\"segments\":" << s.segments << ",\"cd\":" << number(s.cd)
            << ",\"hd\":" << number(s.hd) << ",\"rm\":" << number(s.rm) << ",\"rf\":" << number(s.rf)
            << ",\"ri_error\":" << number(s.ri) << ",\"gce\":" << number(s.gce) << ",\"lce\":" << number(s.lce)
            << ",\"seconds\":" << number(s.seconds) << ",\"cpu_seconds\":" << number(s.cpu_seconds)
            << ",\"human_median_segments\":" << number(s.human_median_segments)
            << ",\"segments_over_human_median\":" << number(double(s.segments) / s.human_median_segments)
            << ",\"references\":" << s.references
            << ",\"cd_defined\":" << s.cd_defined << "}" << std::endl;
}

std::string cell(double x, int precision = 3)
{
  if(!std::isfinite(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", precision, x);
  return buf;
}

void print_row(const std::string& model, const std::string& category, const std::string& method,
               const std::string& segments, double over_human, double cd, double hd, double ri, double gce, double lce,
               double seconds, double cpu_seconds)
{
  char buf[300];
  std::snprintf(buf, sizeof buf, "| %-9s | %-9s | %-7s | %8s | %7s | %6s | %6s | %6s | %6s | %6s | %8s | %8s |",
                model.c_str(), category.c_str(), method.c_str(), segments.c_str(), cell(over_human, 2).c_str(),
                cell(cd).c_str(),
                cell(hd).c_str(), cell(ri).c_str(), cell(gce).c_str(), cell(lce).c_str(), cell(seconds, 2).c_str(),
                cell(cpu_seconds, 2).c_str());
  std::cout << buf << "\n";
}

void print_average(const std::vector<Score>& scores, const std::string& label, const std::string& method,
                   bool articulated_only)
{
  Mean segments, cd, hd, ri, gce, lce, seconds, cpu;
  std::vector<double> over_human; // part count / the humans' median, per model
  int models = 0;
  for(const Score& s : scores) {
    if(s.method != method || (articulated_only && !is_articulated(s.category))) continue;
    ++models;
    segments.add(double(s.segments));
    if(s.human_median_segments > 0.) over_human.push_back(double(s.segments) / s.human_median_segments);
    cd.add(s.cd), hd.add(s.hd), ri.add(s.ri), gce.add(s.gce), lce.add(s.lce), seconds.add(s.seconds);
    cpu.add(s.cpu_seconds);
  }
  if(models == 0) return;
  std::sort(over_human.begin(), over_human.end());
  const double median_over_human = over_human.empty() ? std::nan("") : over_human[over_human.size() / 2];
  print_row(label, std::to_string(models) + " models", method, cell(segments.value(), 1), median_over_human,
            cd.value(), hd.value(),
            ri.value(), gce.value(), lce.value(), seconds.value(), cpu.value());
}

} // namespace

int main(int argc, char** argv)
{
  const fs::path shared = argc > 1 ? fs::path(argv[1]) : fs::path(REEB_SKELETON_SHARED_DIR);
  std::set<std::string> only;
  for(int i = 2; i < argc; ++i) only.insert(argv[i]);

  std::cout << "# segmentation_benchmark: build type " << REEB_SKELETON_BUILD_TYPE << ", flags \""
            << REEB_SKELETON_CXX_FLAGS << "\", compiler " << REEB_SKELETON_CXX_COMPILER << ", CGAL " << CGAL_VERSION_STR
            << ", Boost " << BOOST_LIB_VERSION <<
#ifdef NDEBUG
    ", NDEBUG"
#else
    ", assertions on"
#endif
            << std::endl;

  const fs::path off_dir = shared / "segmentation" / "off", seg_dir = shared / "segmentation" / "seg";
  if(shared.empty() || !fs::is_directory(off_dir)) {
    std::cout << "# no PSB models in '" << off_dir.string() << "': skipped (pass the shared data directory as argv[1])"
              << std::endl;
    return 0;
  }

  std::vector<int> ids;
  for(const auto& entry : fs::directory_iterator(off_dir)) {
    const fs::path p = entry.path();
    if(p.extension() != ".off") continue;
    const std::string stem = p.stem().string();
    if(stem.empty() || stem.find_first_not_of("0123456789") != std::string::npos) continue;
    if(!only.empty() && !only.count(stem)) continue;
    ids.push_back(std::stoi(stem));
  }
  std::sort(ids.begin(), ids.end());

  std::vector<Score> scores;
  for(int id : ids) {
    const std::string model = std::to_string(id), category = category_of(id);
    Mesh m;
    std::string why;
    if(!read_in_file_order((off_dir / (model + ".off")).string(), m, why)) {
      std::cout << "# model " << model << " skipped: " << why << std::endl;
      continue;
    }
    std::vector<std::vector<long> > humans;
    std::vector<std::pair<int, fs::path> > seg_files;
    if(fs::is_directory(seg_dir / model))
      for(const auto& entry : fs::directory_iterator(seg_dir / model)) {
        const std::string name = entry.path().filename().string(), prefix = model + "_";
        if(entry.path().extension() != ".seg" || name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string k = entry.path().stem().string().substr(prefix.size());
        if(k.empty() || k.find_first_not_of("0123456789") != std::string::npos) continue;
        seg_files.emplace_back(std::stoi(k), entry.path());
      }
    std::sort(seg_files.begin(), seg_files.end());
    for(const auto& sf : seg_files) {
      std::vector<long> labels;
      if(read_seg(sf.second, m.number_of_faces(), labels))
        humans.push_back(std::move(labels));
      else
        std::cout << "# " << sf.second.string() << " skipped: not one label per face" << std::endl;
    }
    if(humans.empty()) {
      std::cout << "# model " << model << " skipped: no human segmentation" << std::endl;
      continue;
    }

    // (a) our method: the part map of the enhanced topological skeleton,
    // with the package's defaults, then with the paper's literal rules.
    // "unmerged": the defaults without the merge of parts (merge_parts(false));
    // "cap": the defaults with the crossing by caps alone
    // (extrema_crossing(epsilon_ball_or_cap)), without the sum of the two
    // distances.
    // "junctions": the defaults with junction_boundaries(true).
    auto run_method = [&](const std::string& method) {
      namespace P = RS::parameters;
      if(method == "literal")
        return RS::enhanced_topological_skeleton(m, P::extrema_rule(RS::Extrema_rule::literal)
                                                      .extrema_crossing(RS::Extrema_crossing::epsilon_ball)
                                                      .constriction_rule(RS::Constriction_rule::concavity)
                                                      .connected_parts(false)
                                                      .merge_parts(false));
      if(method == "unmerged") return RS::enhanced_topological_skeleton(m, P::merge_parts(false));
      if(method == "cap")
        return RS::enhanced_topological_skeleton(m, P::extrema_crossing(RS::Extrema_crossing::epsilon_ball_or_cap));
      if(method == "junctions") return RS::enhanced_topological_skeleton(m, P::junction_boundaries(true));
      return RS::enhanced_topological_skeleton(m);
    };
    for(const char* method : {"tierny", "unmerged", "cap", "literal", "junctions"}) {
      try {
        const Stopwatch watch;
        const auto r = run_method(method);
        const std::pair<double, double> t = watch.seconds();
        Score s = score(m, r.face_node, humans);
        s.model = model, s.category = category, s.method = method, s.seconds = t.first, s.cpu_seconds = t.second;
        print_json(s);
        scores.push_back(s);
      } catch(const std::exception& e) {
        std::cout << "{\"bench\":\"segmentation\",\"model\":\"" << model << "\",\"method\":\"" << method
                  << "\",\"error\":\"" << RS::benchmark::json_escape(e.what()) << "\"}" << std::endl;
      }
    }

    // (b) the peer: CGAL's Shape Diameter Function segmentation, default parameters.
    try {
      auto sid = m.add_property_map<face_descriptor, std::size_t>("f:segmentation_benchmark_sdf", 0).first;
      const Stopwatch watch;
      CGAL::segmentation_via_sdf_values(m, sid);
      const std::pair<double, double> t = watch.seconds();
      std::vector<std::size_t> labels(m.number_of_faces());
      for(face_descriptor f : m.faces()) labels[std::size_t(f)] = sid[f];
      m.remove_property_map(sid);
      Score s = score(m, labels, humans);
      s.model = model, s.category = category, s.method = "sdf", s.seconds = t.first, s.cpu_seconds = t.second;
      print_json(s);
      scores.push_back(s);
    } catch(const std::exception& e) {
      std::cout << "{\"bench\":\"segmentation\",\"model\":\"" << model << "\",\"method\":\"sdf\",\"error\":\""
                << RS::benchmark::json_escape(e.what()) << "\"}" << std::endl;
    }

    // Reference row: each human segmentation scored against the others
    // (leave one out), the benchmark's measure of human consistency.
    if(humans.size() > 1) {
      Score s;
      Mean cd, hd, rm, rf, ri, gce, lce, segments;
      for(std::size_t k = 0; k < humans.size(); ++k) {
        std::vector<std::vector<long> > others;
        for(std::size_t l = 0; l < humans.size(); ++l)
          if(l != k) others.push_back(humans[l]);
        std::vector<std::size_t> labels(humans[k].size());
        std::map<long, std::size_t> compact;
        for(std::size_t f = 0; f < labels.size(); ++f)
          labels[f] = compact.emplace(humans[k][f], compact.size()).first->second;
        const Score one = score(m, labels, others);
        cd.add(one.cd), hd.add(one.hd), rm.add(one.rm), rf.add(one.rf), ri.add(one.ri);
        gce.add(one.gce), lce.add(one.lce), segments.add(double(one.segments));
        s.cd_defined += one.cd_defined;
      }
      s.cd = cd.value(), s.hd = hd.value(), s.rm = rm.value(), s.rf = rf.value(), s.ri = ri.value();
      s.gce = gce.value(), s.lce = lce.value();
      s.segments = std::size_t(std::lround(segments.value()));
      s.references = int(humans.size());
      s.human_median_segments = median_segment_count(humans);
      s.model = model, s.category = category, s.method = "human";
      s.seconds = s.cpu_seconds = std::nan("");
      print_json(s);
      scores.push_back(s);
    }
  }

  // Summary: per model, then averages per method (CD over the models where it is defined).
  std::cout << "\nMetrics averaged over the human segmentations of each model (lower is better; "
               "RI = 1 - Rand index):\n\n";
  std::cout << "| model     | category  | method  | segments | /humans |   CD   |   HD   |   RI   |  GCE   |  LCE   |  wall s  |  CPU s   |\n";
  std::cout << "|-----------|-----------|---------|----------|---------|--------|--------|--------|--------|--------|----------|----------|\n";
  for(const Score& s : scores)
    print_row(s.model, s.category, s.method, std::to_string(s.segments),
              s.human_median_segments > 0. ? double(s.segments) / s.human_median_segments : std::nan(""), s.cd, s.hd,
              s.ri, s.gce, s.lce, s.seconds, s.cpu_seconds);
  const std::array<const char*, 7> methods = {"tierny", "unmerged", "cap", "literal", "junctions", "sdf", "human"};
  for(const char* method : methods) print_average(scores, "all", method, false);
  for(const char* method : methods) print_average(scores, "artic.", method, true);
  std::cout << "\n/humans: part count over the median part count of the model's human segmentations (in the "
               "averages: the median of that ratio over the models)\n";
  std::cout << "\nmethods: tierny = enhanced_topological_skeleton() part map (the package's defaults), unmerged = "
               "the same with merge_parts(false), cap = the same with extrema_crossing(epsilon_ball_or_cap), "
               "literal = the "
               "same with the paper's rules (extrema_rule literal, extrema_crossing epsilon_ball, constriction_rule "
               "concavity, connected_parts "
               "false, merge_parts false), junctions = the defaults with junction_boundaries(true), sdf = "
               "CGAL::segmentation_via_sdf_values() with default parameters, human = each human "
               "segmentation against the other humans of the model (leave one out; seconds not measured)\n";
  std::cout << "articulated categories: human, hand, fourleg, octopus, ant, teddy, armadillo, plier\n";
  std::cout << "CD is undefined when one segmentation has no cut (a single segment); averages of CD "
               "leave those models out:";
  for(const char* method : methods) {
    int defined = 0, total = 0;
    for(const Score& s : scores)
      if(s.method == method) ++total, defined += std::isfinite(s.cd) ? 1 : 0;
    std::cout << " " << method << " " << defined << "/" << total;
  }
  std::cout << " models\n";
  return 0;
}
