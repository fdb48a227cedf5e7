#pragma once
// Kernels on the boundary of a hazard grown by a disc (a "rounded polygon"): the W-nearest
// points of a circular arc, and the crossings of offset segments and arcs with each other.
//
// Symbols (used in this folder once defined here):
//   r          the disc radius (the lander's enclosing circle about F);
//   W          diag(qx, qy), the weights of Scenario::weights; |d|_W = sqrt(qx dx^2 + qy dy^2);
//   arc(c, n0, n1)  the points c + r u with u a unit vector going counter-clockwise from n0 to
//              n1. At a vertex of a convex polygon the arc spans the exterior angle, which is
//              in (0, pi) for a strictly convex polygon, so every arc here spans less than pi.
//
// The W-nearest point of an arc (the one-dimensional minimisation the circle solver needs):
// with X = sqrt(qx) x, Y = sqrt(qy) y the circle becomes the axis-aligned ellipse
// (A cos phi, B sin phi), A = r sqrt(qx), B = r sqrt(qy), and the W-distance becomes the
// Euclidean distance to the scaled target (X0, Y0) (relative to the centre). Reflect so that
// X0, Y0 >= 0. Half the derivative of g(phi) = |P(phi) - T|^2 is
//   h(phi) = (B^2 - A^2) sin phi cos phi + A X0 sin phi - B Y0 cos phi,
// and inside an open quadrant h = sin phi cos phi k(phi) with
//   k(phi) = (B^2 - A^2) + A X0 / cos phi - B Y0 / sin phi.
// For X0, Y0 > 0: k is increasing on quadrant 1 (one root: the global minimum), decreasing on
// quadrant 3 (one root: the global maximum), concave on quadrant 2 and convex on quadrant 4
// (up to two roots each: one local minimum and one local maximum). So every local minimum of g
// is bracketed by sign changes that the analysis gives in advance; we find each by safeguarded
// Newton steps inside its bracket, and the extremum of k in quadrants 2 and 4 by the same on
// k' (monotone there). No root can be missed by sampling, because nothing is sampled. When
// X0 = 0 or Y0 = 0 h factors and its roots are in closed form; when A = B the minimum lies on
// the ray from the centre through the target.
//
// Error bound: each root is located to within ~1e-15 rad (or at the double-precision limit of
// its bracket), and every candidate is evaluated exactly on the arc, so candidates are never
// off the arc; the W-offset of the returned optimum exceeds the true one by at most
// r sqrt(max(qx, qy)) x ~1e-14, far below 1e-6 D_sr. Near a double root (the target on the
// evolute of the ellipse) the extremum of k is added as a candidate as well, and there
// |g'| <= 2 |k| is at rounding level on the whole stretch between it and the lost root, so the
// bound holds there too.

#include <cstddef>
#include <span>

#include "landsite/geometry.hpp"

namespace landsite::circle {

/// A circular arc of radius r about `centre`, going counter-clockwise from the unit direction
/// n0 to the unit direction n1; its span is < pi.
struct Arc {
  Vec2 centre;
  Vec2 n0;
  Vec2 n1;
};

/// True when the unit direction u lies on the arc from n0 to n1 (span < pi), allowing `slack`
/// (a sine, ~ an angle in radians) at either end.
[[nodiscard]] inline bool in_arc(Vec2 n0, Vec2 n1, Vec2 u, double slack = 0.0) noexcept {
  return cross(n0, u) >= -slack && cross(u, n1) >= -slack;
}

/// The most candidates arc_local_minima writes.
inline constexpr std::size_t kMaxArcMinima = 6;

/// Writes into `out` the points of the arc (radius r) where the W-distance to `target` may have
/// an interior local minimum along the arc (every such minimum is among them; a few extra
/// points may be too), and returns how many. The arc's end points are not included.
std::size_t arc_local_minima(const Arc& arc, double r, Vec2 weights, Vec2 target,
                             std::span<Vec2, kMaxArcMinima> out) noexcept;

/// Crossings of segment [a, b] with the arc (radius r): writes up to 2 points, returns how many.
/// Near-tangent contacts (within `slack` x r) give the foot point, so a tangency is never lost.
std::size_t segment_arc_crossings(Vec2 a, Vec2 b, const Arc& arc, double r, double slack,
                                  std::span<Vec2, 2> out) noexcept;

/// Crossings of two arcs of the same radius r: up to 2 points. Arcs about the same centre give
/// none (they meet, if at all, at their end points, which are candidates of their own).
std::size_t arc_arc_crossings(const Arc& p, const Arc& q, double r, double slack,
                              std::span<Vec2, 2> out) noexcept;

/// The crossing of segments [a, b] and [c, d] with the parameters allowed to exceed [0, 1] by
/// `slack` (then clamped), so that a crossing at an end point survives rounding; parallel
/// segments give none.
bool segment_crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double slack, Vec2& out) noexcept;

/// Tight bounding box of the arc (radius r).
Box2 arc_box(const Arc& arc, double r) noexcept;

/// Signed Euclidean distance from p to a CCW convex polygon: the distance when outside, minus
/// the distance to the boundary when inside.
double signed_distance_to_polygon(std::span<const Vec2> verts, std::span<const Vec2> normals,
                                  Vec2 p) noexcept;

}  // namespace landsite::circle
