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
#include "solve/local_frame.hpp"

namespace landsite {

struct Planner::Impl {
  explicit Impl(Scenario s)
      : map(std::move(s)),
        frame(map),
        scenario(frame.to_local(map)),
        index(scenario.hazards),
        sweep(scenario, index),
        exact(scenario, index),
        circle(scenario, index),
        miqp(scenario, index) {}

  SolveResult solve(Vec2 target, const SolveSettings& settings);

  Scenario map;  // as given
  // Every method solves the map moved to its region's centre (local_frame.hpp); only the
  // answer goes back to map coordinates.
  LocalFrame frame;
  Scenario scenario;  // the map in the local frame
  // The scenario that the last solve verified its poses against (the grown one with --margin).
  const Scenario* verified = nullptr;
  HazardIndex index;
  SweepSolver sweep;
  ExactSolver exact;
  // The same scenario with every hazard grown by `grown_margin`, built on the first solve with
  // that margin and kept for the next ones (--margin).
  std::unique_ptr<Planner> grown;
  double grown_margin = 0.0;
  CircleSolver circle;
  MiqpSolver miqp;
};

Planner::Planner(Scenario scenario) : impl_(std::make_unique<Impl>(std::move(scenario))) {}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

const Scenario& Planner::scenario() const noexcept { return impl_->map; }

SolveResult Planner::solve(Vec2 target, const SolveSettings& settings) {
  SolveResult local = impl_->solve(impl_->frame.to_local(target), settings);
  return impl_->frame.to_map(std::move(local), *impl_->verified, target, settings);
}

// In the local frame.
SolveResult Planner::Impl::solve(Vec2 target, const SolveSettings& settings) {
  verified = &scenario;
  if (settings.margin > 0.0) {
    // Safety margin: every method solves, and verifies against, the hazards grown by it
    // (grow_hazards: the grown polygons contain hazard (+) disc(margin)).
    if (!grown || grown_margin != settings.margin) {
      grown = std::make_unique<Planner>(grow_hazards(scenario, settings.margin));
      grown_margin = settings.margin;
    }
    SolveSettings inner = settings;
    inner.margin = 0.0;
    SolveResult result = grown->solve(target, inner);
    verified = &grown->scenario();
    result.set_counter("margin", settings.margin);
    return result;
  }
  switch (settings.method) {
    case Method::kExact:
      return exact.solve(target, settings);
    case Method::kSweep:
      return sweep.solve(target, settings);
    case Method::kCircle:
      return circle.solve(target, settings);
    case Method::kFine:
    case Method::kCoarse:
      return miqp.solve(target, settings);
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
