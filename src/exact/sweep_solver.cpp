#include "exact/sweep_solver.hpp"

#include <chrono>

#include "core/result.hpp"

namespace landsite {

SweepSolver::SweepSolver(const Scenario& scenario, const HazardIndex& index)
    : scenario_(scenario), heading_(scenario, index) {}

SolveResult SweepSolver::solve(Vec2 target, const SolveSettings& settings) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  SolveResult result;
  result.method = Method::kSweep;
  result.target = target;
  const int n = settings.headings > 0 ? settings.headings : 360;
  double best = kInf;
  int done = 0;
  int rejected = 0;
  for (int i = 0; i < n && best > 0.0; ++i) {
    if (i > 0 &&
        std::chrono::duration<double>(Clock::now() - start).count() > settings.time_limit_s) {
      break;
    }
    const double theta = 2.0 * kPi * i / n;
    ++done;
    // Only a strictly closer point can improve the incumbent: the incumbent's distance is the
    // limit, which also keeps the obstacles and candidates to those near the target.
    const auto found = heading_.solve(theta, target, best, settings.use_index);
    if (!found || !(found->distance < best)) continue;
    if (accept_if_verified(result, scenario_, Pose2{found->p, theta})) {
      best = found->distance;
    } else {
      ++rejected;  // never expected: the heading solver and verify disagree
    }
  }
  result.status = result.pose ? Status::kFeasible : Status::kNoSolution;
  result.set_counter("headings", done);
  if (rejected > 0) result.set_counter("rejected", rejected);
  result.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return result;
}

}  // namespace landsite
