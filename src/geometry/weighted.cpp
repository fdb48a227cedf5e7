#include "geometry/weighted.hpp"

#include <algorithm>
#include <cmath>

namespace landsite {

double weighted_distance_to_box(Vec2 weights, Vec2 target, const Box2& box) noexcept {
  const double dx = std::max({0.0, box.min.x - target.x, target.x - box.max.x});
  const double dy = std::max({0.0, box.min.y - target.y, target.y - box.max.y});
  return std::sqrt(weights.x * dx * dx + weights.y * dy * dy);
}

Vec2 weighted_projection(Vec2 weights, Vec2 a, Vec2 b, Vec2 target) noexcept {
  // Minimise (a + t e - L)^T W (a + t e - L) over t in [0, 1]: t = e^T W (L - a) / e^T W e.
  const Vec2 e = b - a;
  const Vec2 we{weights.x * e.x, weights.y * e.y};
  const double len2 = dot(we, e);
  if (len2 <= 0.0) return a;
  const double t = std::clamp(dot(we, target - a) / len2, 0.0, 1.0);
  return a + e * t;
}

}  // namespace landsite
