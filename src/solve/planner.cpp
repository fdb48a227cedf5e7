// The Planner: one scenario, its spatial index and every method's workspace; dispatches a solve
// by method so that callers never branch on it.

#include <chrono>

#include "circle/circle_solver.hpp"
#include "core/hazard_index.hpp"
#include "exact/sweep_solver.hpp"
#include "landsite/solve.hpp"

namespace landsite {

struct Planner::Impl {
  explicit Impl(Scenario s)
      : scenario(std::move(s)),
        index(scenario.hazards),
        sweep(scenario, index),
        circle(scenario, index) {}

  Scenario scenario;
  HazardIndex index;
  SweepSolver sweep;
  CircleSolver circle;
};

Planner::Planner(Scenario scenario) : impl_(std::make_unique<Impl>(std::move(scenario))) {}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

const Scenario& Planner::scenario() const noexcept { return impl_->scenario; }

SolveResult Planner::solve(Vec2 target, const SolveSettings& settings) {
  switch (settings.method) {
    case Method::kSweep:
      return impl_->sweep.solve(target, settings);
    case Method::kCircle:
      return impl_->circle.solve(target, settings);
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
