// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Region labels that stay the same across the frames of a mesh sequence
// (SPEC 3.7, resolution): the sequence-wide segmentation names the regions,
// and each frame's regions take the names of the sequence-wide regions they
// overlap most.

#ifndef REEB_SKELETON_SEQUENCE_CONSISTENT_LABELS_H
#define REEB_SKELETON_SEQUENCE_CONSISTENT_LABELS_H


#include <algorithm>
#include <cstddef>
#include <tuple>
#include <vector>

namespace Reeb_skeleton {

/// \ingroup PkgReebSkeletonSequence
/// Labels of the regions of every frame in the numbering of a reference
/// segmentation (the sequence-wide one), by vertex counts:
///
/// - each frame's regions and the reference regions are matched one to one,
///   greedily by decreasing number of shared vertices (ties: lower frame
///   region, then lower reference region), so that a vertex keeps its label
///   wherever its region persists;
/// - a frame region left without a match (the frame has more regions there)
///   that has more than half of its vertices in one reference region (the
///   frame splits that region) takes that region's label;
/// - any other takes an extra label, numbered from the number of reference
///   regions up: the extra label of an earlier frame whose region it shares
///   more than half of its vertices with, else a new one.
///
/// So labels are unique within a frame except for the pieces of a split
/// region, which share the region's label.
///
/// With `vertex_labels`, also the label of every vertex of every frame: its
/// region's, except in a frame region that holds more than half of the
/// vertices of each of two or more reference regions (the frame joined
/// regions that persist in it, e.g. its interval graph found one component
/// where the reference found two).  There a vertex whose reference region is
/// one of those keeps that region's label: the frame's region is cut for
/// its labels where the reference is, and each joined region keeps its
/// name; its other vertices take the region's label.
///
/// `reference[v]` and `frames[f][v]` are the regions of vertex `v`
/// (0 .. `reference_regions - 1`, 0 .. `frame_regions[f] - 1`).  Returns, per
/// frame, the label of each of its regions; `number_of_labels` gets the
/// total (reference regions plus extra labels).
inline std::vector<std::vector<std::size_t> >
consistent_labels(const std::vector<std::size_t>& reference, std::size_t reference_regions,
                  const std::vector<std::vector<std::size_t> >& frames, const std::vector<std::size_t>& frame_regions,
                  std::size_t& number_of_labels, std::vector<std::vector<std::size_t> >* vertex_labels = nullptr)
{
  const std::size_t n = reference.size();
  std::vector<std::size_t> reference_size(reference_regions, 0);
  for(std::size_t v = 0; v < n; ++v) ++reference_size[reference[v]];
  if(vertex_labels) vertex_labels->assign(frames.size(), std::vector<std::size_t>());
  std::vector<std::vector<std::size_t> > labels(frames.size());
  // Extra labels: the vertices of the region that created each one.
  std::vector<std::vector<char> > extra;
  for(std::size_t f = 0; f < frames.size(); ++f) {
    const std::vector<std::size_t>& own = frames[f];
    const std::size_t nr = frame_regions[f];
    // Shared vertex counts (frame region, reference region), sparse.
    std::vector<std::tuple<std::size_t, std::size_t, std::size_t> > pairs; // (region, reference, count)
    {
      std::vector<std::size_t> key(n);
      for(std::size_t v = 0; v < n; ++v) key[v] = own[v] * reference_regions + reference[v];
      std::sort(key.begin(), key.end());
      for(std::size_t i = 0; i < n;) {
        std::size_t j = i;
        while(j < n && key[j] == key[i]) ++j;
        pairs.emplace_back(key[i] / reference_regions, key[i] % reference_regions, j - i);
        i = j;
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
      if(std::get<2>(a) != std::get<2>(b)) return std::get<2>(a) > std::get<2>(b);
      if(std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) < std::get<0>(b);
      return std::get<1>(a) < std::get<1>(b);
    });
    const std::size_t none = std::size_t(-1);
    std::vector<std::size_t>& label = labels[f];
    label.assign(nr, none);
    std::vector<char> taken(reference_regions, 0);
    for(const auto& p : pairs) {
      const std::size_t r = std::get<0>(p), s = std::get<1>(p);
      if(label[r] != none || taken[s]) continue;
      label[r] = s;
      taken[s] = 1;
    }
    // Unmatched regions: a piece of a reference region (most of its
    // vertices lie in one: a region that this frame splits) takes its label;
    // else an earlier extra label, or a new one.
    std::vector<std::size_t> size(nr, 0);
    for(std::size_t v = 0; v < n; ++v) ++size[own[v]];
    for(const auto& p : pairs) {
      const std::size_t r = std::get<0>(p);
      if(label[r] == none && 2 * std::get<2>(p) > size[r]) label[r] = std::get<1>(p);
    }
    std::vector<char> extra_taken(extra.size(), 0);
    for(std::size_t r = 0; r < nr; ++r) {
      if(label[r] != none) continue;
      std::vector<std::size_t> shared(extra.size(), 0);
      for(std::size_t v = 0; v < n; ++v)
        if(own[v] == r)
          for(std::size_t e = 0; e < extra.size(); ++e) shared[e] += extra[e][v] ? 1 : 0;
      std::size_t best = none;
      for(std::size_t e = 0; e < extra.size(); ++e)
        if(!extra_taken[e] && 2 * shared[e] > size[r] && (best == none || shared[e] > shared[best])) best = e;
      if(best == none) {
        best = extra.size();
        extra.emplace_back(n, 0);
        extra_taken.push_back(0);
        for(std::size_t v = 0; v < n; ++v) extra.back()[v] = own[v] == r;
      }
      extra_taken[best] = 1;
      label[r] = reference_regions + best;
    }
    if(vertex_labels) {
      // Reference regions held (more than half of their vertices) by each
      // frame region; a region holding two or more is cut along them.
      std::vector<std::size_t> holds(nr, 0);
      for(const auto& p : pairs)
        if(2 * std::get<2>(p) > reference_size[std::get<1>(p)]) ++holds[std::get<0>(p)];
      std::vector<std::size_t> cut; // keys region * reference_regions + reference, sorted
      for(const auto& p : pairs)
        if(holds[std::get<0>(p)] >= 2 && 2 * std::get<2>(p) > reference_size[std::get<1>(p)])
          cut.push_back(std::get<0>(p) * reference_regions + std::get<1>(p));
      std::sort(cut.begin(), cut.end());
      std::vector<std::size_t>& out = (*vertex_labels)[f];
      out.resize(n);
      for(std::size_t v = 0; v < n; ++v)
        out[v] = std::binary_search(cut.begin(), cut.end(), own[v] * reference_regions + reference[v]) ? reference[v]
                                                                                                      : label[own[v]];
    }
  }
  number_of_labels = reference_regions + extra.size();
  return labels;
}

} // namespace Reeb_skeleton

#endif // REEB_SKELETON_SEQUENCE_CONSISTENT_LABELS_H
