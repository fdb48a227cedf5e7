#include "exact/obstacle_cache.hpp"

#include <algorithm>
#include <cmath>

#include "exact/free_point.hpp"
#include "geometry/weighted.hpp"

namespace landsite {

ObstacleCache::ObstacleCache(const Scenario& scenario, const HazardIndex& index, WorkMeter& meter)
    : scenario_(scenario),
      index_(index),
      meter_(meter),
      lander_radius_(scenario.lander_radius()),
      rotated_(scenario.lander.size()),
      rotated_normals_(scenario.lander.size()),
      piece_box_(scenario.lander.size()) {
  for (std::size_t h = 0; h < scenario.lander.size(); ++h) {
    rotated_[h].resize(scenario.lander[h].size());
    rotated_normals_[h].resize(scenario.lander[h].size());
  }
  near_.reserve(scenario.hazards.size());
}

void ObstacleCache::reserve(std::size_t vertices, std::size_t pairs) {
  obstacles_.reserve(vertices, pairs);
  pending_.reserve(pairs);
}

Box2 ObstacleCache::reach_box(Vec2 target, double limit) const noexcept {
  const Vec2 w = scenario_.weights;
  const double rx = limit / std::sqrt(w.x) + lander_radius_;
  const double ry = limit / std::sqrt(w.y) + lander_radius_;
  return {{target.x - rx, target.y - ry}, {target.x + rx, target.y + ry}};
}

void ObstacleCache::prepare(double theta_rad, const Box2& query_box, Vec2 target, double limit) {
  collect_pairs(theta_rad, query_box, target, limit, obstacles_);
}

void ObstacleCache::turn_pieces(double theta_rad) {
  const double c = std::cos(theta_rad);
  const double s = std::sin(theta_rad);
  // -R(theta) is a rotation by theta + pi, so the reflected pieces stay CCW.
  for (std::size_t h = 0; h < scenario_.lander.size(); ++h) {
    const auto v = scenario_.lander[h].vertices();
    const auto nrm = scenario_.lander[h].normals();
    Box2 box;
    for (std::size_t i = 0; i < v.size(); ++i) {
      rotated_[h][i] = -rotate(v[i], c, s);
      rotated_normals_[h][i] = -rotate(nrm[i], c, s);
      box.expand(rotated_[h][i]);
    }
    piece_box_[h] = box;
  }
}

void ObstacleCache::collect_pairs(double theta_rad, const Box2& query_box, Vec2 target,
                                  double limit, ObstacleSet& out) {
  out.clear();
  pending_.clear();
  if (meter_.expired()) return;
  index_.query(query_box, near_);
  if (meter_.charge(static_cast<std::int64_t>(near_.size()))) return;
  if (!near_.empty()) turn_pieces(theta_rad);
  for (std::size_t h = 0; h < rotated_.size() && !near_.empty(); ++h) {
    for (std::uint32_t k : near_) {
      // The box of hazard (+) piece is the sum of their boxes (the merge's extreme vertices are
      // sums of extreme vertices), up to a rounding far below any depth build_holding asks.
      const Box2& hb = scenario_.hazards[k].bbox();
      const Box2 sum_box{hb.min + piece_box_[h].min, hb.max + piece_box_[h].max};
      if (meter_.charge(1)) return;
      if (weighted_distance_to_box(scenario_.weights, target, sum_box) >= limit) continue;
      pending_.push_back({static_cast<std::uint32_t>(h), k, sum_box});
    }
  }
  for (std::size_t i = 0; i < keep_outs_.size(); ++i) {
    const ConvexPolygon& ko = keep_outs_[i];
    if (weighted_distance_to_box(scenario_.weights, target, ko.bbox()) >= limit) continue;
    const auto slot = out.reserve_vertices(ko.size());
    std::copy(ko.vertices().begin(), ko.vertices().end(), slot.begin());
    out.commit(ko.size(), kKeepOutTag + static_cast<std::uint32_t>(i));
  }
}

void ObstacleCache::append_obstacle(const PendingPair& pair, ObstacleSet& out) {
  const ConvexPolygon& hazard = scenario_.hazards[pair.k];
  const std::span<const Vec2> piece = rotated_[pair.h];
  // The merge and the normals: eight units per vertex of the sum (work_meter.hpp).
  if (meter_.charge(8 * static_cast<std::int64_t>(hazard.size() + piece.size()))) return;
  const std::size_t room = hazard.size() + piece.size();
  const auto slot = out.reserve_vertices(room);
  const std::size_t n = minkowski_sum(hazard.vertices(), hazard.normals(), piece,
                                      rotated_normals_[pair.h], slot, out.reserved_normals(room));
  out.commit_with_normals(n, pair.h * hazard_count() + pair.k);
}

void ObstacleCache::build_all() {
  for (const PendingPair& pair : pending_) append_obstacle(pair, obstacles_);
  pending_.clear();
}

void ObstacleCache::build_into(double theta_rad, const Box2& query_box, Vec2 target, double limit,
                               ObstacleSet& out) {
  collect_pairs(theta_rad, query_box, target, limit, out);
  for (const PendingPair& pair : pending_) {
    if (meter_.expired()) return;
    append_obstacle(pair, out);
  }
  pending_.clear();
}

// An obstacle holds p deeper than `depth` only if its box does, so the pairs whose box does not
// are left for later (docs/certificate.md section 4, "Lazy relaxation").
bool ObstacleCache::build_holding(Vec2 p, double depth) {
  if (meter_.charge(static_cast<std::int64_t>(pending_.size()))) return false;  // a box test each
  bool held = false;
  std::size_t kept = 0;
  for (std::size_t j = 0; j < pending_.size(); ++j) {
    if (!pending_[j].box.inflated(-depth).contains(p)) {
      pending_[kept++] = pending_[j];
      continue;
    }
    const std::size_t built = obstacles_.size();
    append_obstacle(pending_[j], obstacles_);
    if (obstacles_.size() == built) {
      // The meter stopped the build: the caller sees it and uses nothing, and the pairs not
      // built stay pending, so the lists stay whole.
      for (; j < pending_.size(); ++j) pending_[kept++] = pending_[j];
      pending_.resize(kept);
      return false;
    }
    held = deeper_than(obstacles_, built, p, depth) || held;
  }
  pending_.resize(kept);
  return held;
}

}  // namespace landsite
