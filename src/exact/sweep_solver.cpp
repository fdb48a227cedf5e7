#include "exact/sweep_solver.hpp"

#include <chrono>
#include <cmath>

#include "core/result.hpp"

namespace landsite {

using Clock = std::chrono::steady_clock;

SweepSolver::SweepSolver(const SolverInputs& in)
    : scenario_(in.scenario), heading_(in.scenario, in.index) {}

SolveResult SweepSolver::solve_target(Vec2 target, const SolveSettings& settings,
                                      const SolveContext& ctx) {
  const auto start = Clock::now();
  SolveResult result;
  result.method = Method::kSweep;
  result.target = target;
  keep_outs_.clear();
  for (const KeepOut& ko : ctx.keep_outs) keep_outs_.push_back(ko.polygon);
  heading_.set_keep_outs(keep_outs_);
  const int n = settings.headings_or_default();
  // The headings' solves stop by the deadline less the time of one verify, so that the verify
  // of a pose found just before it still ends by it (docs/certificate.md section 4, "Time
  // limit"); inside a heading the heading solver's work meter reads the clock.
  const Deadline deadline = ctx.deadline.earlier_by(verify_cost_);
  heading_.set_deadline(deadline);
  double best = kInf;
  int done = 0;
  int rejected = 0;
  for (int i = 0; i < n && best > 0.0; ++i) {
    if (deadline.passed()) {
      result.time_limit_reached = true;
      break;
    }
    const double theta = 2.0 * kPi * i / n;
    // Only a strictly closer point can improve the incumbent: the incumbent's distance is the
    // limit, which also keeps the obstacles and candidates to those near the target.
    const auto found = heading_.solve(theta, target, best);
    if (heading_.stopped()) {
      result.time_limit_reached = true;  // this heading unfinished: it is not counted
      break;
    }
    ++done;
    if (!found || !(found->distance < best)) continue;
    const auto verify_start = Clock::now();
    const bool verified = accept_if_verified(result, scenario_, Pose2{found->p, theta});
    verify_cost_ = updated_reserve(verify_cost_, Clock::now() - verify_start);
    if (verified) {
      best = found->distance;
    } else {
      ++rejected;  // never expected: the heading solver and verify disagree
    }
  }
  heading_.set_keep_outs({});
  result.status = result.pose ? Status::kFeasible : Status::kNoSolution;
  result.set_counter("headings", done);
  if (rejected > 0) result.set_counter("rejected", rejected);
  result.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return result;
}

}  // namespace landsite
