#pragma once
// The face every method's solver shows the Planner (docs/design.md "Adding a method"): built
// once per scenario by its factory, then `solve` for each target. A solver depends on the
// result, the settings and the solve context, never on the Planner above it.

#include <memory>
#include <span>
#include <vector>

#include "core/hazard_index.hpp"
#include "core/solve_context.hpp"
#include "landsite/geometry.hpp"
#include "landsite/result.hpp"
#include "landsite/scenario.hpp"
#include "landsite/settings.hpp"

namespace landsite {

/// Every hazard of a scenario is base[k] (+) shape (the growth polygon about the origin): the
/// grown map of a margin, or the conservative map of error bounds. The exact method's interval
/// bound relaxes the base hazards and adds the shape (docs/certificate.md section 8.1,
/// "Relaxing grown hazards"); the other methods do not need it.
struct GrownHazards {
  std::vector<ConvexPolygon> base;
  std::vector<Vec2> shape;
};

/// What a factory builds a solver from; each must outlive the solver.
struct SolverInputs {
  const Scenario& scenario;
  const HazardIndex& index;
  const GrownHazards* growth = nullptr;  ///< set when the scenario's hazards are grown
};

class Solver {
 public:
  Solver() = default;
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;
  virtual ~Solver() = default;

  /// The method's answer for `target`: every pose it holds has passed accept_if_verified
  /// (core/result.hpp), the deadline and keep-outs of `ctx` are honoured, and the status is
  /// one of the method table's row (landsite/methods.hpp). Not virtual, so that its default
  /// context is stated once for every method (a default argument of a virtual function is the
  /// static type's, not the override's).
  SolveResult solve(Vec2 target, const SolveSettings& settings, const SolveContext& ctx = {}) {
    return solve_target(target, settings, ctx);
  }

 private:
  /// What a method implements: `solve` for one target.
  virtual SolveResult solve_target(Vec2 target, const SolveSettings& settings,
                                   const SolveContext& ctx) = 0;
};

/// Builds one method's solver (its workspaces sized for the scenario).
using SolverFactory = std::unique_ptr<Solver> (*)(const SolverInputs& inputs);

}  // namespace landsite
