#include "exact/heading_solver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "landsite/scenario.hpp"

namespace landsite {

HeadingSolver::HeadingSolver(const Scenario& scenario, const HazardIndex& index)
    : scenario_(scenario),
      cache_(scenario, index, meter_),
      growth_(scenario, cache_, meter_),
      relaxation_(scenario, cache_, growth_, meter_) {
  std::size_t piece_max = 0;
  for (const ConvexPolygon& p : scenario.lander) piece_max = std::max(piece_max, p.size());
  std::size_t hazard_max = 0;
  for (const ConvexPolygon& k : scenario.hazards) hazard_max = std::max(hazard_max, k.size());
  reserve_workspaces(piece_max + hazard_max);
}

// Room for the workspaces before the first solve (docs/certificate.md section 4, "Time limit"):
// a vector that doubles copies megabytes into fresh pages at once, and the first write of a
// fresh page costs microseconds on a virtual machine, so growth inside a solve ran milliseconds
// past a time limit in steps no clock reading could split. Address space for every (piece,
// hazard) pair up to a cap (its pages are touched a few at a time as obstacles are written, inside
// the loops that read the deadline); and where one obstacle spans many pages (a polygon of
// hundreds of vertices or more), the pages that the largest pair's obstacles, relaxed obstacles
// and candidates need are written now.
void HeadingSolver::reserve_workspaces(std::size_t largest_obstacle) {
  constexpr std::size_t kCap = std::size_t{1} << 16;  // 1 MB of Vec2 per buffer
  constexpr std::size_t kPageVertices = 4096 / sizeof(Vec2);
  std::size_t hazard_vertices = 0;
  for (const ConvexPolygon& k : scenario_.hazards) hazard_vertices += k.size();
  std::size_t lander_vertices = 0;
  for (const ConvexPolygon& h : scenario_.lander) lander_vertices += h.size();
  const std::size_t pieces = scenario_.lander.size();
  const std::size_t pairs = pieces * scenario_.hazards.size();
  const std::size_t all = pieces * hazard_vertices + scenario_.hazards.size() * lander_vertices;
  const std::size_t vertices = std::min(kCap, all);
  cache_.reserve(vertices, std::min(kCap, pairs));
  relaxation_.reserve(2 * vertices, std::min(kCap, pairs));
  free_ws_.edges.reserve(vertices);
  free_ws_.candidates.reserve(2 * vertices);
  if (largest_obstacle < kPageVertices) return;
  // The obstacles of one piece against the largest polygon, and their relaxation (kind 1 and
  // kind 2 points: some three times as many vertices) with every piece.
  const std::size_t big = std::min(2 * kCap, pieces * largest_obstacle);
  cache_.prefault(big);
  relaxation_.prefault(std::min(4 * kCap, 4 * big), largest_obstacle);  // kind 1 and 2, with room
  free_ws_.edges.resize(big);
  free_ws_.edges.clear();
  free_ws_.candidates.resize(std::min(4 * kCap, 4 * big));
  free_ws_.candidates.clear();
  free_ws_.core.resize(std::min(2 * kCap, 2 * largest_obstacle));
  free_ws_.core.clear();
}

void HeadingSolver::set_hazard_growth(std::vector<ConvexPolygon> base, std::vector<Vec2> growth) {
  growth_.set(std::move(base), std::move(growth), relaxation_.largest_piece_radius());
  relaxation_.reset_vertex_gaps();
}

std::optional<FreePoint> HeadingSolver::free_point(const ObstacleSet& obstacles, Vec2 target,
                                                   double limit, Vec2 sweep, double grow) {
  const double tol = scenario_.tolerance();
  FreePointQuery q;
  q.target = target;
  q.weights = scenario_.weights;
  // The bound and the exact solve count the same points as free: the region and the
  // obstacles with the same tolerance (docs/certificate.md section 4, "Termination"). Were
  // the bound's free set larger at zero width (as when it also admitted verify's whole
  // tolerance), poses in the difference would keep every bound finite while the exact solve
  // never finds them, and intervals would split without end.
  q.region = grow > 0.0 ? scenario_.region.inflated(grow) : scenario_.region;
  q.sweep = sweep;
  q.limit = limit;
  // A tenth of verify's tolerance: a point accepted here is deeper than verify allows by no
  // more than rounding (~1e-15 D_sr) plus the region clamp (also <= this), so verify passes it.
  // For the bound, counting shallow points as free only enlarges the free set: still a bound.
  q.inside_tol = 0.1 * tol;
  q.meter = &meter_;
  return nearest_free_point(obstacles, q, free_ws_);
}

PreparedHeading HeadingSolver::prepare(double theta_rad, Vec2 target, double limit) {
  // With grown hazards the bounds relax base (+) A(theta): built as the obstacles of this heading
  // are relaxed, and shared by the two bounds of a node.
  growth_.forget_base_obstacles();
  cache_.prepare(theta_rad, cache_.reach_box(target, limit), target, limit);
  return PreparedHeading(*this, target);
}

std::optional<FreePoint> HeadingSolver::solve_within(double theta_rad, double half_width,
                                                     Vec2 target, double limit) {
  PreparedHeading prepared = prepare(theta_rad, target, limit);
  if (meter_.expired()) return std::nullopt;
  if (half_width < 0.0) return prepared.solve(limit);
  return prepared.bound(half_width, limit);
}

std::optional<FreePoint> HeadingSolver::search(double theta_rad, double half_width, Vec2 target,
                                               double limit) {
  if (std::isfinite(limit)) return solve_within(theta_rad, half_width, target, limit);
  // No incumbent: grow the search radius so that the cost follows the hazards near the target.
  const Box2 r = scenario_.region.inflated(scenario_.tolerance());
  double cover = 0.0;  // W-distance from the target to the farthest region corner
  for (Vec2 corner : {r.min, r.max, Vec2{r.min.x, r.max.y}, Vec2{r.max.x, r.min.y}}) {
    cover = std::max(cover, weighted_offset(scenario_.weights, corner, target));
  }
  const double w_max = std::sqrt(std::max(scenario_.weights.x, scenario_.weights.y));
  double radius = std::max(2.0 * cache_.lander_radius() * w_max, 1e-3 * scenario_.d_sr() * w_max);
  for (;;) {
    const bool covers_region = radius > cover;
    const double lim = covers_region ? cover * (1.0 + 1e-9) + scenario_.tolerance() : radius;
    if (auto found = solve_within(theta_rad, half_width, target, lim)) return found;
    if (covers_region || meter_.expired()) return std::nullopt;
    radius *= 2.0;
  }
}

std::optional<FreePoint> HeadingSolver::solve(double theta_rad, Vec2 target, double limit) {
  return search(theta_rad, -1.0, target, limit);
}

std::optional<FreePoint> HeadingSolver::interval_bound(double theta_m, double half_width,
                                                       Vec2 target, double limit) {
  return search(theta_m, std::abs(half_width), target, limit);
}

std::optional<FreePoint> PreparedHeading::bound(double half_width, double limit) {
  return relaxed_free_point(std::abs(half_width), TurnAboutCentre{}, limit);
}

std::optional<FreePoint> PreparedHeading::bound_about(Vec2 centre, double half_width,
                                                      double limit) {
  const double w = std::min(std::abs(half_width), kPi);
  if (norm(centre) == 0.0) return bound(half_width, limit);
  const TurnAboutCentre turn = TurnAboutCentre::about(centre, w, solver_->scenario_.weights);
  auto found = relaxed_free_point(w, turn, limit + turn.sag);
  if (!found) return std::nullopt;
  found->distance = std::max(0.0, found->distance - turn.sag);
  return found;
}

// The exact obstacles built lazily, as the relaxed ones are (relaxed_free_point): the nearest
// free point of the obstacles built so far is the answer once no obstacle left unbuilt can hold
// it, which its box tells (an obstacle holds a point deeper than the query's depth only if its
// box does).
std::optional<FreePoint> PreparedHeading::solve(double limit) {
  HeadingSolver& s = *solver_;
  const double depth = 0.1 * s.scenario_.tolerance();  // the query's (free_point())
  s.cache_.build_holding(target_, depth);
  for (;;) {
    if (s.meter_.expired()) return std::nullopt;
    const auto found = s.free_point(s.cache_.obstacles(), target_, limit);
    if (!found || s.meter_.expired()) return found;
    if (!s.cache_.build_holding(found->p, depth)) {
      if (s.meter_.expired()) return std::nullopt;
      return found;
    }
  }
}

std::optional<Vec2> PreparedHeading::contact_centre(Vec2 p) const {
  return landsite::contact_centre(solver_->scenario_, solver_->cache_, p);
}

const ObstacleSet& PreparedHeading::obstacles() const noexcept {
  return solver_->cache_.obstacles();
}

const ObstacleSet& PreparedHeading::bound_obstacles() const noexcept {
  return solver_->relaxation_.relaxed();
}

void PreparedHeading::relax_all(double half_width, Vec2 centre) {
  HeadingSolver& s = *solver_;
  s.cache_.build_all();
  s.relaxation_.begin(std::abs(half_width), s.bound_slack_, centre);
  for (std::size_t i = 0; i < s.cache_.obstacles().size() && !s.meter_.expired(); ++i) {
    s.relaxation_.relax(i);
  }
}

bool PreparedHeading::relax_holding(std::size_t i, Vec2 p, double depth) {
  HeadingSolver& s = *solver_;
  s.relaxed_mark_[i] = 1;
  const ObstacleSet& relaxed = s.relaxation_.relaxed();
  const std::size_t before = relaxed.size();
  s.relaxation_.relax(i);
  return relaxed.size() > before && deeper_than(relaxed, before, p, depth);
}

// The interval bound's nearest free point, relaxing only the obstacles that can matter
// (docs/certificate.md section 4, "Lazy relaxation"). The free set of any subset of the relaxed
// obstacles holds the free set of all of them, so its nearest point is never farther: still a
// lower bound. Each relaxed obstacle lies inside its exact one C_hk(theta_m), so a point that no
// exact obstacle of the rest holds deeper than the depth test's tolerance is free of their
// relaxed obstacles too; once the nearest free point of the subset is such a point, it is the
// nearest free point of the whole set. Otherwise the obstacles that hold it are relaxed and
// added, and the query runs again: a handful of rounds, each on a few obstacles, where relaxing
// every obstacle within the limit cost more than the queries (about half of them end up
// relaxed on the paper map).
std::optional<FreePoint> PreparedHeading::relaxed_free_point(double half_width,
                                                             const TurnAboutCentre& turn,
                                                             double limit) {
  HeadingSolver& s = *solver_;
  const ObstacleSet& exact = s.cache_.obstacles();
  s.relaxation_.begin(half_width, s.bound_slack_, turn.centre);
  // Half the free-point query's own depth tolerance (free_point()): a relaxed obstacle, inside
  // its exact one up to rounding, then holds the point by less than the query counts as inside.
  const double depth = 0.05 * s.scenario_.tolerance();
  // Every obstacle that may hold the target built first (build_holding).
  s.cache_.build_holding(target_, depth);
  s.relaxed_mark_.assign(exact.size(), 0);
  // The obstacles that hold the target are nearly always among those that matter.
  for (std::size_t i = 0; i < exact.size(); ++i) {
    if (deeper_than(exact, i, target_, depth)) relax_holding(i, target_, 2.0 * depth);
  }
  for (;;) {
    if (s.meter_.expired()) return std::nullopt;
    const auto found = s.free_point(s.relaxation_.relaxed(), target_, limit, turn.sweep, turn.grow);
    if (!found || s.meter_.charge(static_cast<std::int64_t>(exact.size()))) return found;
    s.cache_.build_holding(found->p, depth);
    if (s.meter_.expired()) return std::nullopt;
    s.relaxed_mark_.resize(exact.size(), 0);
    bool blocked = false;
    for (std::size_t i = 0; i < exact.size(); ++i) {
      if (s.relaxed_mark_[i] != 0 || !deeper_than(exact, i, found->p, depth)) continue;
      if (s.meter_.charge(static_cast<std::int64_t>(exact.vertices(i).size()))) {
        return std::nullopt;
      }
      blocked = relax_holding(i, found->p, 2.0 * depth) || blocked;
    }
    if (!blocked) return found;
  }
}

}  // namespace landsite
