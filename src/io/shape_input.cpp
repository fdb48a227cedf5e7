// Shapes of any input format to convex pieces (shape_input.hpp, docs/shapes.md).

#include "io/shape_input.hpp"

#include <fmt/format.h>

namespace landsite {
namespace {

// Largest vertex count sent to ConvexPolygon::from_points, whose checks are quadratic
// (10^4 vertices take ~0.5 s); larger convex outlines take the decomposition path, which
// validates in O(n log n) and returns the same single piece.
constexpr std::size_t kMaxConvexFastPath = 10000;

// Rings up to this size always try from_points first (its cost is negligible there), so that
// their messages stay what they always were.
constexpr std::size_t kSmallRing = 256;

// True when some vertex clearly turns against the ring's orientation: then the ring is not
// convex, and the quadratic checks of from_points would only be spent to say so.
bool clearly_reflex(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n < 4) return false;
  Box2 box;
  for (Vec2 p : v) box.expand(p);
  const double scale = std::max(box.size().x, box.size().y);
  const double sign = signed_area2(v) >= 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = v[(i + n - 1) % n];
    const Vec2 b = v[(i + 1) % n];
    if (sign * cross(v[i] - a, b - v[i]) < -1e-9 * scale * scale) return true;
  }
  return false;
}

std::string ring_item(const std::string& item, bool plain, const std::string& ring) {
  if (ring.empty() || (plain && ring == "outer")) return item;
  return item + "." + ring;
}

}  // namespace

Expected<void> add_shape(Shape shape, const std::string& item, bool plain,
                         const LoadOptions& options, ShapeList& list) {
  std::size_t vertices = shape.outer.size();
  for (const std::vector<Vec2>& hole : shape.holes) vertices += hole.size();
  if (vertices > kMaxShapeVertices) {
    return Unexpected{Error{
        ErrorCode::kInvalid, item,
        fmt::format("has {} vertices; at most {} are accepted", vertices, kMaxShapeVertices)}};
  }
  std::vector<ConvexPolygon> pieces;
  bool convex_done = false;
  if (plain && shape.outer.size() <= kMaxConvexFastPath &&
      !(options.decompose_nonconvex && shape.outer.size() > kSmallRing &&
        clearly_reflex(shape.outer))) {
    // A convex vertex list is its own piece, with the messages and the cost it always had.
    Expected<ConvexPolygon> poly = ConvexPolygon::from_points(shape.outer);
    if (poly) {
      pieces.push_back(std::move(*poly));
      convex_done = true;
    } else if (!options.decompose_nonconvex || poly.error().detail.rfind("is not convex", 0) != 0) {
      return Unexpected{Error{ErrorCode::kInvalid, item, poly.error().detail}};
    }
  } else if (!options.decompose_nonconvex) {
    return Unexpected{
        Error{ErrorCode::kInvalid, item,
              "must be a convex polygon without holes (decomposition is switched off)"}};
  }
  if (!convex_done) {
    Expected<std::vector<ConvexPolygon>> decomposed = decompose(shape);
    if (!decomposed) {
      return Unexpected{Error{ErrorCode::kInvalid, ring_item(item, plain, decomposed.error().item),
                              decomposed.error().detail}};
    }
    pieces = std::move(*decomposed);
  }
  const std::size_t index = list.shapes.size();
  for (ConvexPolygon& piece : pieces) {
    list.pieces.push_back(std::move(piece));
    list.shape_of.push_back(index);
  }
  list.shapes.push_back(std::move(shape));
  return {};
}

}  // namespace landsite
