#include "exact/heading_solver.hpp"

#include <algorithm>
#include <cmath>

namespace landsite {

HeadingSolver::HeadingSolver(const Scenario& scenario, const HazardIndex& index)
    : scenario_(scenario), index_(index), lander_radius_(scenario.lander_radius()) {
  rotated_.resize(scenario.lander.size());
  for (std::size_t h = 0; h < scenario.lander.size(); ++h) {
    rotated_[h].resize(scenario.lander[h].size());
  }
  piece_box_.resize(scenario.lander.size());
  near_.reserve(scenario.hazards.size());
}

Box2 HeadingSolver::reach_box(Vec2 target, double limit) const noexcept {
  const Vec2 w = scenario_.weights;
  const double rx = limit / std::sqrt(w.x) + lander_radius_;
  const double ry = limit / std::sqrt(w.y) + lander_radius_;
  return {{target.x - rx, target.y - ry}, {target.x + rx, target.y + ry}};
}

void HeadingSolver::build_obstacles(double theta_rad, const Box2& query_box, Vec2 target,
                                    double limit, bool use_index, ObstacleSet& out) {
  out.clear();
  index_.query(query_box, near_, use_index);
  if (near_.empty()) return;
  const double c = std::cos(theta_rad);
  const double s = std::sin(theta_rad);
  // -R(theta) is a rotation by theta + pi, so the reflected pieces stay CCW.
  for (std::size_t h = 0; h < scenario_.lander.size(); ++h) {
    const auto v = scenario_.lander[h].vertices();
    Box2 box;
    for (std::size_t i = 0; i < v.size(); ++i) {
      rotated_[h][i] = -rotate(v[i], c, s);
      box.expand(rotated_[h][i]);
    }
    piece_box_[h] = box;
  }
  const std::uint32_t hazard_count = static_cast<std::uint32_t>(scenario_.hazards.size());
  for (std::size_t h = 0; h < rotated_.size(); ++h) {
    for (std::uint32_t k : near_) {
      const ConvexPolygon& hazard = scenario_.hazards[k];
      const Box2& hb = hazard.bbox();
      const Box2 sum_box{hb.min + piece_box_[h].min, hb.max + piece_box_[h].max};
      if (weighted_distance_to_box(scenario_.weights, target, sum_box) >= limit) continue;
      const auto slot = out.reserve_vertices(hazard.size() + rotated_[h].size());
      const std::size_t n = minkowski_sum(hazard.vertices(), rotated_[h], slot);
      out.commit(n, static_cast<std::uint32_t>(h) * hazard_count + k);
    }
  }
}

std::optional<FreePoint> HeadingSolver::solve_within(double theta_rad, Vec2 target, double limit,
                                                     bool use_index) {
  build_obstacles(theta_rad, reach_box(target, limit), target, limit, use_index, obstacles_);
  FreePointQuery q;
  q.target = target;
  q.weights = scenario_.weights;
  q.region = scenario_.region;
  q.limit = limit;
  // A tenth of verify's tolerance: a point accepted here is deeper than verify allows by no
  // more than rounding (~1e-15 D_sr) plus the region clamp (also <= this), so verify passes it.
  q.inside_tol = 0.1 * scenario_.tolerance();
  return nearest_free_point(obstacles_, q, free_ws_);
}

std::optional<FreePoint> HeadingSolver::solve(double theta_rad, Vec2 target, double limit,
                                              bool use_index) {
  if (std::isfinite(limit)) return solve_within(theta_rad, target, limit, use_index);
  // No incumbent: grow the search radius so that the cost follows the hazards near the target.
  const Box2& r = scenario_.region;
  double cover = 0.0;  // W-distance from the target to the farthest region corner
  for (Vec2 corner : {r.min, r.max, Vec2{r.min.x, r.max.y}, Vec2{r.max.x, r.min.y}}) {
    cover = std::max(cover, weighted_offset(scenario_.weights, corner, target));
  }
  const double w_max = std::sqrt(std::max(scenario_.weights.x, scenario_.weights.y));
  double radius = std::max(2.0 * lander_radius_ * w_max, 1e-3 * scenario_.d_sr() * w_max);
  for (;;) {
    const bool covers_region = radius > cover;
    const double lim = covers_region ? cover * (1.0 + 1e-9) + scenario_.tolerance() : radius;
    if (auto found = solve_within(theta_rad, target, lim, use_index)) return found;
    if (covers_region) return std::nullopt;
    radius *= 2.0;
  }
}

}  // namespace landsite
