#pragma once
// Turning a user's shape into the convex pieces the solvers see, for every input format
// (scenario JSON, GIS layers): validation with messages naming the item, the convex fast path
// that keeps a convex polygon's messages and cost as they were, decomposition otherwise.

#include <optional>
#include <string>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/io.hpp"
#include "landsite/shape.hpp"

namespace landsite {

/// Largest accepted vertex count of one shape (all rings). Validation sweeps the edges and
/// the triangulation is O(n log n); 10^5 vertices load in well under a second.
inline constexpr std::size_t kMaxShapeVertices = 100000;

/// The pieces, the kept shapes and the piece -> shape map of one list (hazards or lander).
struct ShapeList {
  std::vector<ConvexPolygon> pieces;
  std::vector<Shape> shapes;
  std::vector<std::size_t> shape_of;
};

/// Validates `shape` and appends its convex pieces and the shape itself to `list`. `item` names
/// it in errors (`hazards[3]`); `plain` says the shape was given as a bare vertex list, so that
/// an error of its outer ring is named `hazards[3]` rather than `hazards[3].outer`.
Expected<void> add_shape(Shape shape, const std::string& item, bool plain,
                         const LoadOptions& options, ShapeList& list);

}  // namespace landsite
