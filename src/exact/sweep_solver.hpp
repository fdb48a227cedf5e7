#pragma once
// Method "sweep": the exact nearest safe pose at each heading of an even sweep
// theta_i = 2 pi i / N, best over the sweep. Exact per heading, but a sweep proves nothing
// between its headings, so a found pose is `feasible`, never `optimal`. Keep-outs
// (SolveContext) are more obstacles for F at every heading.

#include <chrono>
#include <vector>

#include "core/solver.hpp"
#include "exact/heading_solver.hpp"

namespace landsite {

class SweepSolver final : public Solver {
 public:
  explicit SweepSolver(const SolverInputs& in);

 private:
  /// The best of the sweep's headings for `target` (see the file comment).
  SolveResult solve_target(Vec2 target, const SolveSettings& settings,
                           const SolveContext& ctx) override;

  const Scenario& scenario_;
  HeadingSolver heading_;
  std::vector<ConvexPolygon> keep_outs_;  // the polygons of the running solve's keep-outs
  // What the recent verifies of a heading's pose took (updated_reserve): the sweep keeps that
  // much of the limit.
  std::chrono::steady_clock::duration verify_cost_{};
};

}  // namespace landsite
