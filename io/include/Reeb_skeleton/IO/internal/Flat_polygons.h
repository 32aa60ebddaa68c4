// Copyright (c) 2026 Reeb_skeleton developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Polygons of a soup in two flat arrays (offsets and indices) instead of a
// vector per polygon: a million small allocations, and the page faults of
// their memory, cost more than parsing a 1M-face file.

#ifndef REEB_SKELETON_IO_INTERNAL_FLAT_POLYGONS_H
#define REEB_SKELETON_IO_INTERNAL_FLAT_POLYGONS_H

#include <cstddef>
#include <vector>

namespace Reeb_skeleton {
namespace IO {
namespace internal {

class Flat_polygons
{
public:
  /// One polygon: a range of vertex indices.
  struct Polygon
  {
    const std::size_t* first;
    const std::size_t* last;
    const std::size_t* begin() const { return first; }
    const std::size_t* end() const { return last; }
    std::size_t size() const { return std::size_t(last - first); }
    std::size_t operator[](std::size_t i) const { return first[i]; }
  };

  Flat_polygons() : offsets_(1, 0) {}

  void clear() { offsets_.assign(1, 0), indices_.clear(); }
  void reserve(std::size_t polygons, std::size_t indices)
  {
    offsets_.reserve(polygons + 1);
    indices_.reserve(indices);
  }
  /// Appends a polygon of `k` vertices and returns where to write them.
  std::size_t* add(std::size_t k)
  {
    indices_.resize(indices_.size() + k);
    offsets_.push_back(indices_.size());
    return indices_.data() + (indices_.size() - k);
  }
  template <class Range> void add(const Range& polygon)
  {
    std::size_t* out = add(std::size_t(polygon.size()));
    for(auto v : polygon) *out++ = std::size_t(v);
  }

  std::size_t size() const { return offsets_.size() - 1; }
  Polygon operator[](std::size_t f) const
  {
    return Polygon{indices_.data() + offsets_[f], indices_.data() + offsets_[f + 1]};
  }

private:
  std::vector<std::size_t> offsets_;
  std::vector<std::size_t> indices_;
};

} // namespace internal
} // namespace IO
} // namespace Reeb_skeleton

#endif // REEB_SKELETON_IO_INTERNAL_FLAT_POLYGONS_H
