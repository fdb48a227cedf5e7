// Shapes of any input format to convex pieces (shape_input.hpp, docs/shapes.md).

#include "io/shape_input.hpp"

#include <fmt/format.h>

namespace landsite {
namespace {

// Largest vertex count sent to ConvexPolygon::from_points, whose checks are quadratic
// (10^4 vertices take ~0.5 s); larger convex outlines take the decomposition path, which
// validates in O(n log n) and returns the same single piece.
constexpr std::size_t kMaxConvexFastPath = 10000;

std::string ring_item(const std::string& item, bool plain, const std::string& ring) {
  if (ring.empty() || (plain && ring == "outer")) return item;
  return item + "." + ring;
}

}  // namespace

std::optional<Error> add_shape(Shape shape, const std::string& item, bool plain,
                               const LoadOptions& options, ShapeList& list) {
  std::size_t vertices = shape.outer.size();
  for (const std::vector<Vec2>& hole : shape.holes) vertices += hole.size();
  if (vertices > kMaxShapeVertices) {
    return Error{
        ErrorCode::kInvalid, item,
        fmt::format("has {} vertices; at most {} are accepted", vertices, kMaxShapeVertices)};
  }
  std::vector<ConvexPolygon> pieces;
  bool convex_done = false;
  if (plain && shape.outer.size() <= kMaxConvexFastPath) {
    // A convex vertex list is its own piece, with the messages and the cost it always had.
    Expected<ConvexPolygon> poly = ConvexPolygon::from_points(shape.outer);
    if (poly) {
      pieces.push_back(std::move(*poly));
      convex_done = true;
    } else if (!options.decompose_nonconvex || poly.error().detail.rfind("is not convex", 0) != 0) {
      return Error{ErrorCode::kInvalid, item, poly.error().detail};
    }
  } else if (!options.decompose_nonconvex) {
    return Error{ErrorCode::kInvalid, item,
                 "must be a convex polygon without holes (decomposition is switched off)"};
  }
  if (!convex_done) {
    Expected<std::vector<ConvexPolygon>> decomposed = decompose(shape);
    if (!decomposed) {
      return Error{ErrorCode::kInvalid, ring_item(item, plain, decomposed.error().item),
                   decomposed.error().detail};
    }
    pieces = std::move(*decomposed);
  }
  const std::size_t index = list.shapes.size();
  for (ConvexPolygon& piece : pieces) {
    list.pieces.push_back(std::move(piece));
    list.shape_of.push_back(index);
  }
  list.shapes.push_back(std::move(shape));
  return std::nullopt;
}

}  // namespace landsite
