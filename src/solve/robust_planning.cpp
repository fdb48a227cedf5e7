#include "solve/robust_planning.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "landsite/robust.hpp"
#include "landsite/verify.hpp"

namespace landsite {
namespace {

// Transformed scenarios kept for reuse (a guaranteed-probability solve uses 9 splits).
constexpr std::size_t kCacheSize = 12;
// The splits p_pos = P^alpha tried first; the best one is then refined between its neighbours.
constexpr double kSplits[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};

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

Planner& RobustPlanning::planner_for(const ErrorBounds& bounds) {
  const auto hit = std::find_if(cache_.begin(), cache_.end(),
                                [&](const auto& entry) { return entry.first == bounds; });
  if (hit != cache_.end()) return *hit->second;
  if (cache_.size() >= kCacheSize) cache_.erase(cache_.begin());
  cache_.emplace_back(bounds, std::make_unique<Planner>(robust_scenario(original_, bounds)));
  const Dispersion& d = bounds.dispersion;
  if (d.a > 0.0 && d.b > 0.0) {
    // The grown hazards are the original ones (+) the ellipse polygon (robust_scenario): the
    // interval bound relaxes the original hazards and adds the polygon (certificate.md 8.1).
    cache_.back().second->set_hazard_growth(original_.hazards, ellipse_polygon(d));
  }
  return *cache_.back().second;
}

SolveResult RobustPlanning::solve(Vec2 target, const SolveSettings& settings) {
  if (settings.min_safe_probability) return solve_probability(target, settings);
  return solve_bounds(target, settings, *settings.error_bounds);
}

SolveResult RobustPlanning::solve_bounds(Vec2 target, const SolveSettings& settings,
                                         const ErrorBounds& bounds) {
  const auto start = std::chrono::steady_clock::now();
  Planner& inner = planner_for(bounds);
  SolveResult result = inner.solve(target, without_errors(settings));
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
  std::erase_if(result.alternatives,
                [&](const Alternative& a) { return !verify(original_, a.pose).safe; });
  for (Alternative& a : result.alternatives) a.clearance = verify(original_, a.pose).clearance;
  result.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

SolveResult RobustPlanning::solve_probability(Vec2 target, const SolveSettings& settings) {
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
  const auto try_split = [&](double alpha) {
    const SplitBounds split = split_bounds(model, aim, alpha);
    SolveResult r = solve_bounds(target, settings, split.bounds);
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
  best.set_counter("split_alpha", best_alpha);
  best.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return best;
}

}  // namespace landsite
