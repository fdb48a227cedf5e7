#pragma once
// Method "sweep": the exact nearest safe pose at each heading of an even sweep
// theta_i = 2 pi i / N, best over the sweep. Exact per heading, but a sweep proves nothing
// between its headings, so a found pose is `feasible`, never `optimal`.
//
// Ranked alternatives: the sweep is repeated with keep-out polygons (regular 64-gons
// circumscribing discs of radius `separation`) about every pose found so far.

#include <chrono>
#include <vector>

#include "core/hazard_index.hpp"
#include "exact/heading_solver.hpp"
#include "landsite/solve.hpp"

namespace landsite {

class SweepSolver {
 public:
  SweepSolver(const Scenario& scenario, const HazardIndex& index);
  SolveResult solve(Vec2 target, const SolveSettings& settings);

 private:
  // One sweep into `result` (pose, offset, clearance); returns the number of headings solved.
  int sweep(Vec2 target, const SolveSettings& settings, double elapsed_limit_s,
            const std::chrono::steady_clock::time_point& start, SolveResult& result, int& rejected);

  const Scenario& scenario_;
  HeadingSolver heading_;
  std::vector<ConvexPolygon> keep_outs_;
};

}  // namespace landsite
