#pragma once
// Kernels of the weighted norm |d|_W = sqrt(qx dx^2 + qy dy^2) that the nearest-free-point
// searches of the exact solver (docs/certificate.md section 2, Fact 2) and of the circle
// baseline share: the distance to a box, which decides what is within reach, and the W-closest
// point of a segment, which is a candidate of both searches.

#include "landsite/geometry.hpp"

namespace landsite {

/// W-distance from `target` to a box (0 inside).
double weighted_distance_to_box(Vec2 weights, Vec2 target, const Box2& box) noexcept;

/// The W-closest point of segment [a, b] to `target`.
Vec2 weighted_projection(Vec2 weights, Vec2 a, Vec2 b, Vec2 target) noexcept;

}  // namespace landsite
