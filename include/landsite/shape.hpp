#pragma once
/// \file shape.hpp
/// Hazards and lander pieces of any shape: a simple polygon with holes, convex or not, in
/// either orientation (FORMATS.md "Scenario file"), validated and decomposed into convex
/// pieces that cover it exactly (docs/shapes.md).

#include <cstddef>
#include <optional>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/geometry.hpp"

namespace landsite {

/// A polygon as a user gives it: an outer ring and holes, each a vertex list (any orientation,
/// a repeated closing vertex allowed).
struct Shape {
  std::vector<Vec2> outer;
  std::vector<std::vector<Vec2>> holes;
};

/// A validated shape: rings without repeated or collinear vertices, the outer ring CCW and the
/// holes CW (the region is on the left of every ring).
struct CleanShape {
  std::vector<Vec2> outer;
  std::vector<std::vector<Vec2>> holes;
};

/// Checks that `shape` is a simple polygon with holes and non-zero area: every ring has at
/// least 3 distinct vertices, non-zero area and no self-contact; every hole lies inside the
/// outer ring; no two rings touch or cross; no hole lies inside another. On failure `item`
/// names the ring ("outer" is "", a hole "holes[k]") and `detail` the reason, e.g.
/// {"holes[0]", "crosses the outer ring near (3, 4)"}.
Expected<CleanShape> clean_shape(const Shape& shape);

/// Convex pieces covering a validated shape exactly (docs/shapes.md): their union is the shape,
/// their interiors are disjoint, and every vertex is a vertex of the shape. A convex shape
/// without holes is its own single piece. Triangulation then Hertel-Mehlhorn merging: for a
/// shape with r reflex vertices and h holes at most 2r - h + 1 pieces (at most 4 times the
/// optimum without holes). Fails (kInvalid) only when the triangulator does not cover the shape.
Expected<std::vector<ConvexPolygon>> convex_pieces(const CleanShape& shape);

/// clean_shape then convex_pieces.
Expected<std::vector<ConvexPolygon>> decompose(const Shape& shape);

}  // namespace landsite
