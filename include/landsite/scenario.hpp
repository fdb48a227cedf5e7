#pragma once
/// \file scenario.hpp
/// A validated landing problem: the safety map (hazards in the surface frame S), the lander's
/// footprint (pieces in the lander frame F), the region that F must stay in, and the
/// optional desired landing location L (FORMATS.md, "Scenario file").

#include <optional>
#include <string>
#include <vector>

#include "landsite/geometry.hpp"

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
/// non-empty. Returns the first violation, or nothing.
std::optional<Error> validate(const Scenario& s);

}  // namespace landsite
