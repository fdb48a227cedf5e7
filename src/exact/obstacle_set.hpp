#pragma once
// Flat storage of convex configuration-space obstacles (no per-obstacle allocation): the
// vertices and outward normals of obstacle i are the slices [begin[i], begin[i+1]).

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "landsite/geometry.hpp"

namespace landsite {

/// Outward unit normals of a CCW vertex list, out[i] for edge i -> i+1; as edge_normals, but with
/// a plain square root: edges of obstacles are never long or short enough for hypot's
/// overflow protection to matter, and this runs for every obstacle of every solve.
inline void unit_normals(std::span<const Vec2> verts, std::span<Vec2> out) noexcept {
  const std::size_t n = verts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = verts[i + 1 == n ? 0 : i + 1] - verts[i];
    out[i] = Vec2{e.y, -e.x} / std::sqrt(e.x * e.x + e.y * e.y);
  }
}

class ObstacleSet {
 public:
  void clear() noexcept {
    begin_.assign(1, 0);
    boxes_.clear();
    tags_.clear();
  }
  /// Makes room for `count` more vertices and returns where to write them; `commit` then
  /// closes the obstacle with the number actually written. The buffers only grow (a warm
  /// solve reuses them without touching the heap).
  std::span<Vec2> reserve_vertices(std::size_t count) {
    const std::size_t start = begin_.back();
    if (verts_.size() < start + count) {
      // Grown by what is needed only, within a capacity that doubles: a warm set never grows,
      // and a growing one touches its fresh pages a few at a time inside the build loop that
      // reads the deadline (work_meter.hpp) instead of megabytes at once.
      if (verts_.capacity() < start + count) reserve(2 * (start + count), 0);
      verts_.resize(start + count);
      normals_.resize(start + count);
    }
    return {verts_.data() + start, count};
  }
  /// Room for `vertices` vertices written now, so that their pages are in memory before a solve
  /// needs them (the first write of a fresh page costs microseconds on a virtual machine).
  void prefault(std::size_t vertices) {
    if (verts_.size() >= vertices) return;
    verts_.resize(vertices);
    normals_.resize(vertices);
  }
  /// Capacity for `vertices` vertices and `obstacles` obstacles (address space only: the pages
  /// are touched as obstacles are written).
  void reserve(std::size_t vertices, std::size_t obstacles) {
    verts_.reserve(vertices);
    normals_.reserve(vertices);
    begin_.reserve(obstacles + 1);
    boxes_.reserve(obstacles);
    tags_.reserve(obstacles);
  }
  /// Drops the vertices reserved since the last commit (the obstacle turned out empty).
  void cancel() noexcept {}
  /// Where the normals of the vertices of reserve_vertices(count) go, for a caller that knows
  /// them (commit_with_normals).
  std::span<Vec2> reserved_normals(std::size_t count) noexcept {
    return {normals_.data() + begin_.back(), count};
  }
  /// Closes the obstacle whose `count` CCW vertices were written at reserve_vertices().
  void commit(std::size_t count, std::uint32_t tag) {
    const std::size_t start = begin_.back();
    unit_normals({verts_.data() + start, count}, {normals_.data() + start, count});
    commit_with_normals(count, tag);
  }
  /// The same when the outward unit normals were written at reserved_normals() as well.
  void commit_with_normals(std::size_t count, std::uint32_t tag) {
    const std::size_t start = begin_.back();
    const std::span<const Vec2> v{verts_.data() + start, count};
    Box2 box;
    for (Vec2 p : v) box.expand(p);
    boxes_.push_back(box);
    begin_.push_back(static_cast<std::uint32_t>(start + count));
    tags_.push_back(tag);
  }

  [[nodiscard]] std::size_t size() const noexcept { return boxes_.size(); }
  /// Vertices the set holds without growing.
  [[nodiscard]] std::size_t capacity() const noexcept { return verts_.capacity(); }
  [[nodiscard]] std::span<const Vec2> vertices(std::size_t i) const noexcept {
    return {verts_.data() + begin_[i], begin_[i + 1] - begin_[i]};
  }
  [[nodiscard]] std::span<const Vec2> normals(std::size_t i) const noexcept {
    return {normals_.data() + begin_[i], begin_[i + 1] - begin_[i]};
  }
  [[nodiscard]] const Box2& box(std::size_t i) const noexcept { return boxes_[i]; }
  /// What the caller stored with the obstacle (piece * hazard_count + hazard, say).
  [[nodiscard]] std::uint32_t tag(std::size_t i) const noexcept { return tags_[i]; }

 private:
  std::vector<Vec2> verts_;
  std::vector<Vec2> normals_;
  std::vector<std::uint32_t> begin_{0};
  std::vector<Box2> boxes_;
  std::vector<std::uint32_t> tags_;
};

}  // namespace landsite
