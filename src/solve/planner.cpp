// The public Planner (landsite/solve.hpp): a PlannerCore for the map, and the robust planning
// of landing errors (docs/certificate.md section 8), set up on the first solve that asks for it.

#include <memory>

#include "landsite/solve.hpp"
#include "solve/planner_core.hpp"
#include "solve/reference_planner.hpp"
#include "solve/robust_planning.hpp"

namespace landsite {

struct Planner::Impl {
  Impl(Scenario map, HazardIndex::Mode mode) : core(std::move(map), mode) {}

  PlannerCore core;
  // Robust poses and guaranteed probabilities, set up on the first solve that asks for them.
  std::unique_ptr<RobustPlanning> robust;
};

Planner::Planner(Scenario scenario)
    : impl_(std::make_unique<Impl>(std::move(scenario), HazardIndex::Mode::kTree)) {}
Planner::Planner(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

const Scenario& Planner::scenario() const noexcept { return impl_->core.map(); }

SolveResult Planner::solve(Vec2 target, const SolveSettings& settings) {
  if (settings.error_bounds || settings.min_safe_probability) {
    // Robust poses (docs/certificate.md section 8): solved on the conservative scenario by
    // planner cores of their own, each in its own local frame.
    if (!impl_->robust) impl_->robust = std::make_unique<RobustPlanning>(impl_->core.map());
    return impl_->robust->solve(target, settings);
  }
  return impl_->core.solve(target, settings);
}

Planner make_scanning_planner(Scenario scenario) {
  return Planner(std::make_unique<Planner::Impl>(std::move(scenario), HazardIndex::Mode::kScan));
}

}  // namespace landsite
