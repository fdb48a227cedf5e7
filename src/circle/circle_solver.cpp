#include "circle/circle_solver.hpp"

#include <algorithm>
#include <cmath>

#include "core/result.hpp"

namespace landsite {

CircleSolver::CircleSolver(const Scenario& scenario, const HazardIndex& index)
    : scenario_(scenario), index_(index) {
  near_.reserve(scenario.hazards.size());
}

std::optional<circle::FreeCentre> CircleSolver::nearest_centre(
    Vec2 target, double r, bool use_index, std::chrono::steady_clock::time_point deadline) {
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
  q.deadline = deadline;
  for (;;) {
    const bool covers_region = radius > cover;
    q.limit = covers_region ? cover * (1.0 + 1e-9) + scenario_.tolerance() : radius;
    const double rx = q.limit / std::sqrt(w.x) + r;
    const double ry = q.limit / std::sqrt(w.y) + r;
    index_.query({{target.x - rx, target.y - ry}, {target.x + rx, target.y + ry}}, near_,
                 use_index);
    const auto found = circle::nearest_free_centre(scenario_.hazards, near_, q, ws_);
    ++stats_.rounds;
    stats_.hazards = ws_.live.size();
    stats_.candidates = ws_.candidates.size();
    if (ws_.timed_out) {
      stats_.timed_out = true;
      return std::nullopt;
    }
    if (found || covers_region) return found;
    if (std::chrono::steady_clock::now() > deadline) {
      stats_.timed_out = true;
      return std::nullopt;
    }
    radius *= 2.0;
  }
}

double CircleSolver::hazard_distance(Vec2 p, bool use_index) {
  if (scenario_.hazards.empty()) return kInf;
  double reach = std::max(scenario_.lander_radius(), 1e-3 * scenario_.d_sr());
  for (;;) {
    index_.query({{p.x - reach, p.y - reach}, {p.x + reach, p.y + reach}}, near_, use_index);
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

SolveResult CircleSolver::solve(Vec2 target, const SolveSettings& settings) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  SolveResult result;
  result.method = Method::kCircle;
  result.target = target;
  const double r = settings.footprint_radius > 0.0 && std::isfinite(settings.footprint_radius)
                       ? settings.footprint_radius
                       : scenario_.lander_radius();
  result.set_counter("footprint_radius", r);
  auto deadline = Clock::time_point::max();
  // Limits beyond a year are no limit (and would overflow the clock's representation).
  if (settings.time_limit_s < 3.2e7) {
    deadline = start + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(std::max(settings.time_limit_s, 0.0)));
  }
  const auto found = nearest_centre(target, r, settings.use_index, deadline);
  if (!found) {
    // Covering the whole region without a free candidate proves that none exists.
    result.status = stats_.timed_out ? Status::kNoSolution : Status::kInfeasible;
  } else if (accept_if_verified(result, scenario_, Pose2{found->p, 0.0})) {
    result.status = Status::kOptimal;
    result.set_counter("circle_clearance", hazard_distance(found->p, settings.use_index) - r);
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
