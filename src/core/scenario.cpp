// Scenario invariants and the quantities derived from them (D_sr, enclosing radius).

#include "landsite/scenario.hpp"

#include <algorithm>
#include <cmath>

namespace landsite {

double Scenario::d_sr() const noexcept {
  const Vec2 size = region.size();
  return std::max(size.x, size.y);
}

double Scenario::lander_radius() const noexcept {
  double r = 0.0;
  for (const ConvexPolygon& piece : lander) r = std::max(r, piece.radius_about({0.0, 0.0}));
  return r;
}

double weighted_offset(Vec2 weights, Vec2 f, Vec2 l) noexcept {
  const Vec2 d = f - l;
  return std::sqrt(weights.x * d.x * d.x + weights.y * d.y * d.y);
}

Expected<void> validate(const Scenario& s) {
  const auto finite = [](Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); };
  if (!finite(s.region.min) || !finite(s.region.max)) {
    return Unexpected{Error{ErrorCode::kInvalid, "region", "bounds must be finite numbers"}};
  }
  if (!(s.region.min.x < s.region.max.x) || !(s.region.min.y < s.region.max.y)) {
    return Unexpected{
        Error{ErrorCode::kInvalid, "region", "min must be smaller than max in both axes"}};
  }
  if (s.lander.empty()) {
    return Unexpected{Error{ErrorCode::kInvalid, "lander", "needs at least one polygon"}};
  }
  if (!finite(s.weights) || !(s.weights.x > 0.0) || !(s.weights.y > 0.0)) {
    return Unexpected{Error{ErrorCode::kInvalid, "weights", "both weights must be finite and > 0"}};
  }
  const auto bad_map = [](const std::vector<std::size_t>& map, std::size_t pieces,
                          std::size_t shapes) {
    if (map.empty()) return shapes != 0;
    if (map.size() != pieces) return true;
    return std::any_of(map.begin(), map.end(), [shapes](std::size_t k) { return k >= shapes; });
  };
  if (bad_map(s.hazard_shape_of, s.hazards.size(), s.hazard_shapes.size())) {
    return Unexpected{
        Error{ErrorCode::kInvalid, "hazards", "every piece must map to one kept shape"}};
  }
  if (bad_map(s.lander_shape_of, s.lander.size(), s.lander_shapes.size())) {
    return Unexpected{
        Error{ErrorCode::kInvalid, "lander", "every piece must map to one kept shape"}};
  }
  if (s.target && !finite(*s.target)) {
    return Unexpected{Error{ErrorCode::kInvalid, "target", "must be two finite numbers"}};
  }
  return {};
}

}  // namespace landsite
