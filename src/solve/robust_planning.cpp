#include "solve/robust_planning.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/solve_context.hpp"
#include "landsite/robust.hpp"
#include "landsite/verify.hpp"

namespace landsite {
namespace {

// Transformed scenarios kept for reuse (a guaranteed-probability solve uses 9 splits).
constexpr std::size_t kCacheSize = 12;
// The splits p_pos = P^alpha tried first; the best one is then refined between its neighbours.
constexpr double kSplits[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};

// What is left of the deadline, as the limit of an inner solve: 0 once it has passed (the
// inner solve then returns at once, flagged), no limit for no deadline.
double seconds_left(const Deadline& deadline) {
  if (deadline.at() == Deadline::Clock::time_point::max()) return kInf;
  const auto left = deadline.at() - Deadline::Clock::now();
  return std::max(0.0, std::chrono::duration<double>(left).count());
}

SolveSettings without_errors(const SolveSettings& settings) {
  SolveSettings inner = settings;
  inner.error_bounds.reset();
  inner.error_model.reset();
  inner.min_safe_probability.reset();
  return inner;
}

bool better(const SolveResult& a, const SolveResult& b) {
  if (a.pose.has_value() != b.pose.has_value()) return a.pose.has_value();
  return a.offset < b.offset;
}

}  // namespace

PlannerCore* RobustPlanning::cached_planner(const ErrorBounds& bounds) const {
  const auto hit = std::find_if(cache_.begin(), cache_.end(),
                                [&](const auto& entry) { return entry.first == bounds; });
  return hit == cache_.end() ? nullptr : hit->second.get();
}

PlannerCore& RobustPlanning::planner_for(const ErrorBounds& bounds, Method method) {
  if (PlannerCore* hit = cached_planner(bounds)) {
    hit->prepare(method);
    return *hit;
  }
  if (cache_.size() >= kCacheSize) cache_.erase(cache_.begin());
  const auto start = std::chrono::steady_clock::now();
  const Dispersion& d = bounds.dispersion;
  std::optional<GrownHazards> growth;
  if (d.a > 0.0 && d.b > 0.0) {
    // The grown hazards are the original ones (+) the ellipse polygon (robust_scenario): the
    // interval bound relaxes the original hazards and adds the polygon (certificate.md 8.1).
    growth = GrownHazards{original_.hazards, ellipse_polygon(d)};
  }
  cache_.emplace_back(bounds,
                      std::make_unique<PlannerCore>(robust_scenario(original_, bounds),
                                                    HazardIndex::Mode::kTree, std::move(growth)));
  cache_.back().second->prepare(method);
  build_cost_ = std::chrono::steady_clock::now() - start;
  return *cache_.back().second;
}

// One deadline for the whole robust solve, whatever the number of error bounds it tries
// (docs/certificate.md section 4, "Time limit").
SolveResult RobustPlanning::solve(Vec2 target, const SolveSettings& settings) {
  const Deadline deadline = Deadline::after(settings.time_limit_or_default());
  if (settings.min_safe_probability) return solve_probability(target, settings, deadline);
  return solve_bounds(target, settings, *settings.error_bounds, deadline);
}

SolveResult RobustPlanning::solve_bounds(Vec2 target, const SolveSettings& settings,
                                         const ErrorBounds& bounds, const Deadline& deadline) {
  const auto start = std::chrono::steady_clock::now();
  PlannerCore& inner = planner_for(bounds, settings.method);
  SolveSettings inner_settings = without_errors(settings);
  // The inner solve ends early by what the checks below took last time, so that they still end
  // by the deadline (a verify of a map of 3000 hazards costs about 75 microseconds).
  inner_settings.time_limit_s = seconds_left(deadline.earlier_by(verify_cost_));
  SolveResult result = inner.solve(target, inner_settings);
  const auto verify_start = std::chrono::steady_clock::now();
  result.error_bounds = bounds;
  if (result.pose) {
    // The inner solve verified the pose in the conservative scenario (robust); every pose is
    // also verified with the true rotation at its own heading, and its clearance is that one.
    const VerifyReport plain = verify(original_, *result.pose);
    if (!plain.safe) {
      result.pose.reset();
      result.status = Status::kNoSolution;
      result.offset = result.offset_pct = kInf;
      result.alternatives.clear();
    } else {
      result.set_counter("robust_clearance", result.clearance);
      result.clearance = plain.clearance;
    }
  }
  // One verify per alternative: it keeps the safe ones, with their true clearance.
  std::erase_if(result.alternatives, [&](Alternative& a) {
    const VerifyReport plain = verify(original_, a.pose);
    a.clearance = plain.clearance;
    return !plain.safe;
  });
  verify_cost_ = updated_reserve(verify_cost_, std::chrono::steady_clock::now() - verify_start);
  result.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

SolveResult RobustPlanning::solve_probability(Vec2 target, const SolveSettings& settings,
                                              const Deadline& deadline) {
  const auto start = std::chrono::steady_clock::now();
  const ErrorModel model = settings.error_model.value_or(ErrorModel{});
  // Aim a hair above P so that the rounding of the quantiles cannot leave the product below it.
  const double p = *settings.min_safe_probability;
  const double aim = p + (1.0 - p) * 1e-9;
  const bool has_position = model.sx > 0.0 || model.sy > 0.0;
  const bool has_heading = model.sigma_heading_rad > 0.0;
  std::vector<double> alphas;
  if (has_position && has_heading) {
    alphas.assign(std::begin(kSplits), std::end(kSplits));
  } else {
    alphas.push_back(has_position ? 1.0 : 0.0);
  }
  SolveResult best;
  best.method = settings.method;
  best.target = target;
  double best_alpha = -1.0;
  // Whether the deadline stopped a split's solve or left a split untried: the closest pose
  // over the splits tried is still a valid guarantee, but not the search's full answer.
  bool stopped = false;
  const auto try_split = [&](double alpha) {
    if (deadline.passed()) {
      stopped = true;
      return;
    }
    const SplitBounds split = split_bounds(model, aim, alpha);
    // Building a split's scenario costs what the last build took (87 ms on a map of 3000
    // hazards), and cannot be stopped: after the first split, one that would not be built by
    // the deadline is left untried.
    if (best_alpha >= 0.0 && cached_planner(split.bounds) == nullptr &&
        deadline.earlier_by(build_cost_).passed()) {
      stopped = true;
      return;
    }
    SolveResult r = solve_bounds(target, settings, split.bounds, deadline);
    stopped = stopped || r.time_limit_reached;
    r.safe_probability_bound = split.probability;
    if (best_alpha < 0.0 || better(r, best)) {
      best = std::move(r);
      best_alpha = alpha;
    }
  };
  for (const double alpha : alphas) try_split(alpha);
  if (alphas.size() > 1 && best.pose) {
    // The offset is not monotone in alpha in general; halve the step around the best split.
    const double centre = best_alpha;
    for (const double alpha : {centre - 0.05, centre + 0.05}) {
      if (alpha > 0.0 && alpha < 1.0) try_split(alpha);
    }
  }
  if (stopped) {
    // No claim of the whole search from a stopped one (as every method under a time limit).
    best.time_limit_reached = true;
    if (best.status == Status::kOptimal) best.status = Status::kFeasible;
    if (best.status == Status::kInfeasible) best.status = Status::kNoSolution;
  }
  best.set_counter("split_alpha", best_alpha);
  best.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return best;
}

}  // namespace landsite
