#!/usr/bin/env python3
# Copyright (c) 2026 Reeb_skeleton developers.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The mutation check of doc/testing.md: breaks one key function at a time
# (wrong sign, off-by-one, a skipped step), rebuilds the test programs that
# should notice, runs them and records which test cases fail; then restores
# the source (always, also on error) and rebuilds.  A mutation that no test
# case notices is a hole in the tests.  One JSON line per mutation.
#
#   test/support/mutation_check.py BUILD_DIR [--tests-from COMMIT] [ID ...]
#
# from the source tree.  --tests-from runs the test files as they were at
# COMMIT (put in place for the run, restored afterwards): what the tests of
# that commit caught.
#
# Builds with -j1 and ccache; about 2 minutes of CPU per mutation and program.

import json
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

INC = "include/Reeb_skeleton/"

# id, file, old text, new text, what it breaks, test files whose programs to rebuild and run
MUTATIONS = [
    ("dijkstra-first-label", INC + "internal/Graph_distances.h",
     "if(du < d[u] && du <= radius) {",
     "if(d[u] == infinity() && du <= radius) {",
     "edge Dijkstra keeps the first distance found, never relaxes again",
     ["test_distances"]),
    ("ring-radius-off-by-one", INC + "internal/Graph_distances.h",
     "!front.empty() && level <= radius;",
     "!front.empty() && level < radius;",
     "ring distance: the last ring inside the radius is dropped",
     ["test_distances"]),
    ("low-pass-drops-top-term", INC + "Refinement/low_pass_filter.h",
     "      s += 2. * c[k] * cur;",
     "      if(k < terms) s += 2. * c[k] * cur;",
     "ideal low-pass filter: the highest kept frequency is dropped (off-by-one)",
     ["test_filters"]),
    ("minima-no-prominence", INC + "Refinement/internal/Constriction_refinement.h",
     "if(std::min(left, right) - g[t] >= -min_prominence * deepest) result.push_back(t);",
     "result.push_back(t);",
     "strong minima: the prominence test is skipped",
     ["test_filters"]),
    ("defect-boundary-2pi", INC + "Curvature/Gaussian_curvature.h",
     "(this->triangles().on_boundary[v] ? internal::pi : 2. * internal::pi)",
     "(2. * internal::pi)",
     "Gaussian curvature: a boundary vertex gets the interior angle defect 2 pi - sum",
     ["test_curvature"]),
    ("sweep-no-loops", INC + "Sweep/Contour_sweep_engine.h",
     "if(lost > 0) vis.loops(v, parts.front(), lost, *this);",
     "(void)lost;",
     "contour sweep: the handles closed at a degenerate saddle are not reported",
     ["test_sweep"]),
    ("cycles-one-component", INC + "skeleton_topology.h",
     "return num_edges(g) + nc - num_vertices(g);",
     "return num_edges(g) + 1 - num_vertices(g);",
     "cycle count E - V + C with C taken as 1",
     ["test_skeleton"]),
    ("mapping-inverted", INC + "Mapping/feature_point_mapping_function.h",
     "f[v] = 1. - d[v] / dmax[comp[v]];",
     "f[v] = d[v] / dmax[comp[v]];",
     "mapping function: d / max d instead of 1 - d / max d (wrong sign)",
     ["test_skeleton"]),
    ("crossed-no-blocking", INC + "Feature_points/crossed_extrema_feature_points.h",
     "    if(blocked[v]) continue;\n    r.points.push_back(v);",
     "    r.points.push_back(v);",
     "crossed extrema: candidates within epsilon of an accepted point are accepted too",
     ["test_skeleton"]),
    ("isolated-off-by-one", INC + "check_input.h",
     "  if(isolated > 0)\n    throw Bad_input(Input_problem::isolated_vertex,",
     "  if(isolated > 1)\n    throw Bad_input(Input_problem::isolated_vertex,",
     "check_input: a single isolated vertex is let through",
     ["test_io"]),
    ("repair-merge-no-remap", INC + "repair_triangle_soup.h",
     "if(r.merged_points > 0) vertex_step(internal::map_by_value(before, points), points.size());",
     "(void)before;",
     "repair: the vertex maps are not updated after merging points",
     ["test_io"]),
]


def build(build_dir, target):
    env = dict(os.environ, CCACHE_BASEDIR=os.environ.get("CCACHE_BASEDIR", "/work/main"))
    r = subprocess.run(["cmake", "--build", build_dir, "-j1", "--target", target], env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return r.returncode == 0, r.stdout[-2000:]


def program_of(build_dir, test_file):
    """The test program that holds a test file (test/CMakeLists.txt groups them)."""
    with open(os.path.join(build_dir, "test", "test_programs.txt")) as f:
        return dict(line.split() for line in f if line.strip())[test_file]


def failing_cases(build_dir, test_file):
    """Names of the failing test cases of one test file (all its cases, [shared] included)."""
    program = os.path.join(build_dir, "test", program_of(build_dir, test_file))
    only = ["-#", "[#" + test_file + "]"]
    with tempfile.NamedTemporaryFile(suffix=".xml", delete=False) as f:
        out = f.name
    try:
        subprocess.run([program] + only + ["-r", "junit", "-o", out],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=900)
        listed = subprocess.run([program] + only + ["--list-test-names-only"],
                                stdout=subprocess.PIPE, text=True).stdout.splitlines()
        names = sorted((n.strip() for n in listed if n.strip()), key=len, reverse=True)
        failed = set()
        for case in ET.parse(out).getroot().iter("testcase"):
            if case.find("failure") is not None or case.find("error") is not None:
                name = case.get("name", "")  # "case" or "case/section"
                failed.add(next((n for n in names if name.startswith(n)), name))
        return sorted(failed)
    finally:
        os.remove(out)


def main():
    args = sys.argv[1:]
    build_dir = args.pop(0)
    tests_from = None
    if args[:1] == ["--tests-from"]:
        tests_from = args[1]
        args = args[2:]
    wanted = set(args)
    for ident, path, old, new, what, programs in MUTATIONS:
        if wanted and ident not in wanted:
            continue
        original = open(path).read()
        if original.count(old) != 1:
            print(json.dumps({"mutation": ident, "error": "the text to break is not found once in " + path}), flush=True)
            continue
        result = {"mutation": ident, "file": path, "what": what, "caught_by": {}}
        if tests_from:
            result["tests_from"] = tests_from
        saved = {}
        try:
            open(path, "w").write(original.replace(old, new))
            for program in programs:
                if tests_from:
                    source = "test/" + program + ".cpp"
                    saved[source] = open(source).read()
                    old_text = subprocess.run(["git", "show", tests_from + ":" + source], stdout=subprocess.PIPE,
                                              text=True, check=True).stdout
                    open(source, "w").write(old_text)
                ok, log = build(build_dir, program_of(build_dir, program))
                result["caught_by"][program] = failing_cases(build_dir, program) if ok else ["(does not compile)"]
        finally:
            open(path, "w").write(original)
            for source, text in saved.items():
                open(source, "w").write(text)
        result["caught"] = any(result["caught_by"].values())
        print(json.dumps(result), flush=True)
        for program in programs:  # back to the real code (ccache: a cache hit)
            build(build_dir, program_of(build_dir, program))


if __name__ == "__main__":
    main()
