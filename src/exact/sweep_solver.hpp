#pragma once
// Method "sweep": the exact nearest safe pose at each heading of an even sweep
// theta_i = 2 pi i / N, best over the sweep. Exact per heading, but a sweep proves nothing
// between its headings, so a found pose is `feasible`, never `optimal`.

#include "core/hazard_index.hpp"
#include "exact/heading_solver.hpp"
#include "landsite/solve.hpp"

namespace landsite {

class SweepSolver {
 public:
  SweepSolver(const Scenario& scenario, const HazardIndex& index);
  SolveResult solve(Vec2 target, const SolveSettings& settings);

 private:
  const Scenario& scenario_;
  HeadingSolver heading_;
};

}  // namespace landsite
