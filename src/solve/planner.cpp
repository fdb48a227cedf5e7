// The Planner: one scenario, its spatial index and every method's workspace; dispatches a solve
// by method so that callers never branch on it.

#include <chrono>

#include "circle/circle_solver.hpp"
#include "core/hazard_index.hpp"
#include "exact/exact_solver.hpp"
#include "exact/polygon_offset.hpp"
#include "exact/sweep_solver.hpp"
#include "landsite/solve.hpp"
#include "miqp/miqp_solver.hpp"
#include "solve/robust_planning.hpp"

namespace landsite {

struct Planner::Impl {
  explicit Impl(Scenario s)
      : scenario(std::move(s)),
        index(scenario.hazards),
        sweep(scenario, index),
        exact(scenario, index),
        circle(scenario, index),
        miqp(scenario, index) {}

  Scenario scenario;
  HazardIndex index;
  SweepSolver sweep;
  ExactSolver exact;
  // The same scenario with every hazard grown by `grown_margin`, built on the first solve with
  // that margin and kept for the next ones (--margin).
  std::unique_ptr<Planner> grown;
  double grown_margin = 0.0;
  CircleSolver circle;
  MiqpSolver miqp;
  // Robust poses and guaranteed probabilities, set up on the first solve that asks for them.
  std::unique_ptr<RobustPlanning> robust;
};

Planner::Planner(Scenario scenario) : impl_(std::make_unique<Impl>(std::move(scenario))) {}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

const Scenario& Planner::scenario() const noexcept { return impl_->scenario; }

SolveResult Planner::solve(Vec2 target, const SolveSettings& settings) {
  if (settings.error_bounds || settings.min_safe_probability) {
    if (!impl_->robust) impl_->robust = std::make_unique<RobustPlanning>(impl_->scenario);
    return impl_->robust->solve(target, settings);
  }
  if (settings.margin > 0.0) {
    // Safety margin: every method solves, and verifies against, the hazards grown by it
    // (grow_hazards: the grown polygons contain hazard (+) disc(margin)).
    if (!impl_->grown || impl_->grown_margin != settings.margin) {
      impl_->grown = std::make_unique<Planner>(grow_hazards(impl_->scenario, settings.margin));
      impl_->grown_margin = settings.margin;
    }
    SolveSettings inner = settings;
    inner.margin = 0.0;
    SolveResult result = impl_->grown->solve(target, inner);
    result.set_counter("margin", settings.margin);
    return result;
  }
  switch (settings.method) {
    case Method::kExact:
      return impl_->exact.solve(target, settings);
    case Method::kSweep:
      return impl_->sweep.solve(target, settings);
    case Method::kCircle:
      return impl_->circle.solve(target, settings);
    case Method::kFine:
    case Method::kCoarse:
      return impl_->miqp.solve(target, settings);
    default:
      break;
  }
  // A method that this build does not provide yet: no pose, no claim.
  SolveResult result;
  result.method = settings.method;
  result.target = target;
  result.status = Status::kNoSolution;
  return result;
}

}  // namespace landsite
