#pragma once
// Robust poses and guaranteed probabilities for every method (docs/certificate.md "Robust
// poses", "A guaranteed probability"): the scenario is transformed by the conservative model
// once per set of error bounds, any method solves the transformed scenario, and the pose is
// verified twice: robustly in the transformed scenario (by the inner solve) and with the true
// rotation at its own heading in the original one.

#include <chrono>
#include <memory>
#include <utility>
#include <vector>

#include "landsite/result.hpp"
#include "landsite/scenario.hpp"
#include "landsite/settings.hpp"
#include "solve/planner_core.hpp"

namespace landsite {

class Deadline;

class RobustPlanning {
 public:
  /// `original` must outlive this object (the Planner's own scenario).
  explicit RobustPlanning(const Scenario& original) : original_(original) {}

  /// settings.error_bounds or settings.min_safe_probability is set.
  SolveResult solve(Vec2 target, const SolveSettings& settings);

 private:
  SolveResult solve_bounds(Vec2 target, const SolveSettings& settings, const ErrorBounds& bounds,
                           const Deadline& deadline);
  SolveResult solve_probability(Vec2 target, const SolveSettings& settings,
                                const Deadline& deadline);
  // The planner core of the conservative scenario for `bounds`, built (with the method's solver,
  // so that build_cost_ holds all of it) when it is not cached.
  PlannerCore& planner_for(const ErrorBounds& bounds, Method method);
  // The core of the conservative scenario for `bounds` when it is built already, else null.
  [[nodiscard]] PlannerCore* cached_planner(const ErrorBounds& bounds) const;

  const Scenario& original_;
  // Transformed scenarios by error bounds, most recent last; a guaranteed-probability solve
  // visits a handful of splits per target, and the next target visits the same ones.
  std::vector<std::pair<ErrorBounds, std::unique_ptr<PlannerCore>>> cache_;
  // What the recent checks of an inner solve's poses against the original map took
  // (updated_reserve).
  std::chrono::steady_clock::duration verify_cost_{};
  // What building the last transformed scenario's planner took.
  std::chrono::steady_clock::duration build_cost_{};
};

}  // namespace landsite
