#pragma once
/// \file scenario.hpp
/// A validated landing problem: the safety map (hazards in the surface frame S), the lander's
/// footprint (pieces in the lander frame F), the region that F must stay in, and the
/// optional desired landing location L (FORMATS.md, "Scenario file").

#include <optional>
#include <string>
#include <vector>

#include "landsite/geometry.hpp"
#include "landsite/shape.hpp"

namespace landsite {

/// Invariants (established by the loader): region.min < region.max in both axes, at least one
/// lander piece, weights > 0 and finite.
struct Scenario {
  std::string name;
  Box2 region;                         ///< bounds on F, surface frame S
  std::vector<ConvexPolygon> lander;   ///< pieces, lander frame F (origin: centroid of feet)
  std::vector<ConvexPolygon> hazards;  ///< surface frame S
  std::optional<Vec2> target;          ///< L, surface frame S
  Vec2 weights{1.0, 1.0};              ///< diagonal of Q for x and y (paper Eq. 1)

  /// The hazards and lander pieces as the user gave them (any simple polygon, with holes;
  /// docs/shapes.md). The solvers see only their convex pieces above; records and pictures
  /// speak of these. Empty when every piece is its own shape (a scenario built from convex
  /// pieces in code).
  std::vector<Shape> hazard_shapes;
  std::vector<Shape> lander_shapes;
  /// hazards[i] is a piece of hazard_shapes[hazard_shape_of[i]]; likewise for the lander.
  std::vector<std::size_t> hazard_shape_of;
  std::vector<std::size_t> lander_shape_of;

  /// The user's index of the hazard that piece `piece` of `hazards` belongs to (the piece's own
  /// index when no shapes are kept).
  [[nodiscard]] std::size_t hazard_of_piece(std::size_t piece) const noexcept {
    return piece < hazard_shape_of.size() ? hazard_shape_of[piece] : piece;
  }
  /// The same for lander pieces.
  [[nodiscard]] std::size_t lander_shape_of_piece(std::size_t piece) const noexcept {
    return piece < lander_shape_of.size() ? lander_shape_of[piece] : piece;
  }

  /// D_sr: the region's longest side (FORMATS.md, "Conventions").
  [[nodiscard]] double d_sr() const noexcept;
  /// Largest distance from F to any lander vertex: the enclosing circle about F.
  [[nodiscard]] double lander_radius() const noexcept;
  /// The length below which two geometric quantities are not told apart: 1e-9 D_sr.
  /// Relative, never absolute, so that a map in millimetres behaves like one in kilometres;
  /// 1e-9 is ~10^7 times double rounding at the map's scale yet far below any physical margin.
  [[nodiscard]] double tolerance() const noexcept { return 1e-9 * d_sr(); }
};

/// sqrt(qx (f.x - l.x)^2 + qy (f.y - l.y)^2) (FORMATS.md "offset").
double weighted_offset(Vec2 weights, Vec2 f, Vec2 l) noexcept;

/// Validates a scenario assembled in code (the loader calls it too): region, weights, lander
/// non-empty, the piece-to-shape maps (empty, or one entry per piece naming a kept shape).
/// Returns the first violation, or nothing.
Expected<void> validate(const Scenario& s);

}  // namespace landsite
