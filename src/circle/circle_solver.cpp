#include "circle/circle_solver.hpp"

#include <algorithm>
#include <cmath>

#include "core/result.hpp"

namespace landsite {

CircleSolver::CircleSolver(const SolverInputs& in) : scenario_(in.scenario), index_(in.index) {
  near_.reserve(scenario_.hazards.size());
}

std::optional<circle::FreeCentre> CircleSolver::nearest_centre(
    Vec2 target, double r, const Deadline& deadline, std::span<const ConvexPolygon> keep_outs) {
  stats_ = Stats{};
  const Box2& region = scenario_.region;
  const Vec2 w = scenario_.weights;
  double cover = 0.0;  // W-distance from the target to the farthest region corner
  for (Vec2 corner : {region.min, region.max, Vec2{region.min.x, region.max.y},
                      Vec2{region.max.x, region.min.y}}) {
    cover = std::max(cover, weighted_offset(w, corner, target));
  }
  // Grow the search radius as the exact solver does (exact/heading_solver.cpp), so that the
  // cost follows the hazards near the target, not the size of the map: a round with limit R
  // needs only the hazards whose grown box comes within R of the target, and finds the answer
  // whenever it lies within R.
  const double w_max = std::sqrt(std::max(w.x, w.y));
  double radius = std::max(2.0 * r * w_max, 1e-3 * scenario_.d_sr() * w_max);
  circle::CentreQuery q;
  q.target = target;
  q.weights = w;
  q.region = region;
  q.radius = r;
  // A tenth of verify's tolerance: a centre accepted here is closer than r to a hazard by no
  // more than this plus the region clamp (also <= this), and the footprint lies inside the
  // circle, so verify (tolerance 1e-9 D_sr) passes the pose.
  q.inside_tol = 0.1 * scenario_.tolerance();
  q.deadline = deadline.at();
  for (;;) {
    const bool covers_region = radius > cover;
    q.limit = covers_region ? cover * (1.0 + 1e-9) + scenario_.tolerance() : radius;
    const double rx = q.limit / std::sqrt(w.x) + r;
    const double ry = q.limit / std::sqrt(w.y) + r;
    index_.query({{target.x - rx, target.y - ry}, {target.x + rx, target.y + ry}}, near_);
    const auto found = keep_outs.empty()
                           ? circle::nearest_free_centre(scenario_.hazards, near_, q, ws_)
                           : nearest_centre_outside(keep_outs, q);
    ++stats_.rounds;
    stats_.hazards = ws_.live.size();
    stats_.candidates = ws_.candidates.size();
    if (ws_.timed_out) {
      stats_.timed_out = true;
      return std::nullopt;
    }
    if (found || covers_region) return found;
    if (deadline.passed()) {
      stats_.timed_out = true;
      return std::nullopt;
    }
    radius *= 2.0;
  }
}

std::optional<circle::FreeCentre> CircleSolver::nearest_centre_outside(
    std::span<const ConvexPolygon> keep_outs, const circle::CentreQuery& q) {
  // Ranked alternatives only: the hazards within reach of this round and the keep-outs, in one
  // list of their own (a copy of the near hazards, not of the map).
  obstacles_.clear();
  for (std::uint32_t k : near_) obstacles_.push_back(scenario_.hazards[k]);
  obstacles_.insert(obstacles_.end(), keep_outs.begin(), keep_outs.end());
  obstacle_index_.resize(obstacles_.size());
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    obstacle_index_[i] = static_cast<std::uint32_t>(i);
  }
  return circle::nearest_free_centre(obstacles_, obstacle_index_, q, ws_);
}

double CircleSolver::hazard_distance(Vec2 p) {
  if (scenario_.hazards.empty()) return kInf;
  double reach = std::max(scenario_.lander_radius(), 1e-3 * scenario_.d_sr());
  for (;;) {
    index_.query({{p.x - reach, p.y - reach}, {p.x + reach, p.y + reach}}, near_);
    double best = kInf;
    for (std::uint32_t k : near_) {
      const ConvexPolygon& h = scenario_.hazards[k];
      best = std::min(best, circle::signed_distance_to_polygon(h.vertices(), h.normals(), p));
    }
    // Every hazard within `reach` of p meets the query box, so a nearest one found within
    // reach is the nearest of all.
    if (best <= reach || near_.size() == scenario_.hazards.size()) return best;
    reach *= 2.0;
  }
}

SolveResult CircleSolver::solve_target(Vec2 target, const SolveSettings& settings,
                                       const SolveContext& ctx) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  SolveResult result;
  result.method = Method::kCircle;
  result.target = target;
  const double r = settings.footprint_radius.value_or(scenario_.lander_radius());
  result.set_counter("footprint_radius", r);
  std::vector<ConvexPolygon> keep_outs;
  for (const KeepOut& ko : ctx.keep_outs) {
    // At least a hair wide, so that the polygon is valid; rounded by r it still contains the
    // keep-out disc (see the file comment).
    const double inner = std::max(ko.radius - r, scenario_.tolerance());
    keep_outs.push_back(circumscribed_polygon(ko.centre, inner, KeepOut::kKeepOutSides));
  }
  const auto found = nearest_centre(target, r, ctx.deadline, keep_outs);
  result.time_limit_reached = stats_.timed_out;
  if (!found) {
    // Covering the whole region without a free candidate proves that none exists.
    result.status = stats_.timed_out ? Status::kNoSolution : Status::kInfeasible;
  } else if (accept_if_verified(result, scenario_, Pose2{found->p, 0.0})) {
    result.status = Status::kOptimal;
    result.set_counter("circle_clearance", hazard_distance(found->p) - r);
  } else {
    // Only possible with a footprint_radius below the enclosing radius: the circle no longer
    // contains the footprint, and the circle's answer overlaps a hazard. No pose, no claim.
    result.status = Status::kNoSolution;
    result.set_counter("rejected", 1.0);
  }
  result.set_counter("rounds", stats_.rounds);
  result.set_counter("hazards_near", static_cast<double>(stats_.hazards));
  result.set_counter("candidates", static_cast<double>(stats_.candidates));
  result.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return result;
}

}  // namespace landsite
