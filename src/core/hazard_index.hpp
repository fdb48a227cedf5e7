#pragma once
// Spatial index of the hazards (Boost.Geometry R-tree over their bounding boxes), built once per
// scenario so that a solve looks only at the hazards near the target (docs/scale.md: the work of
// a solve follows the hazards near the target, not the size of the map).

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "landsite/geometry.hpp"

namespace landsite {

class HazardIndex {
 public:
  /// kTree queries the R-tree; kScan tests every hazard instead (the reference for tests:
  /// both give the same set).
  enum class Mode : bool { kTree, kScan };

  /// Indexes the bounding boxes of `hazards`; the span must outlive the index.
  explicit HazardIndex(std::span<const ConvexPolygon> hazards, Mode mode = Mode::kTree);
  ~HazardIndex();
  HazardIndex(HazardIndex&&) noexcept;
  HazardIndex& operator=(HazardIndex&&) noexcept;

  /// Replaces `out` with the indices (ascending) of the hazards whose bounding box meets `box`.
  /// Allocates only when `out` must grow.
  void query(const Box2& box, std::vector<std::uint32_t>& out) const;

  [[nodiscard]] std::size_t size() const noexcept { return hazards_.size(); }

 private:
  struct Tree;
  std::span<const ConvexPolygon> hazards_;
  Mode mode_ = Mode::kTree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace landsite
