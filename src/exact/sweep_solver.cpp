#include "exact/sweep_solver.hpp"

#include <chrono>
#include <cmath>

#include "core/result.hpp"
#include "exact/exact_solver.hpp"
#include "exact/polygon_offset.hpp"

namespace landsite {

using Clock = std::chrono::steady_clock;

SweepSolver::SweepSolver(const Scenario& scenario, const HazardIndex& index)
    : scenario_(scenario), heading_(scenario, index) {}

int SweepSolver::sweep(Vec2 target, const SolveSettings& settings, double elapsed_limit_s,
                       const Clock::time_point& start, SolveResult& result, int& rejected) {
  const int n = settings.headings > 0 ? settings.headings : 360;
  double best = kInf;
  int done = 0;
  for (int i = 0; i < n && best > 0.0; ++i) {
    if (i > 0 && std::chrono::duration<double>(Clock::now() - start).count() > elapsed_limit_s) {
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
  return done;
}

SolveResult SweepSolver::solve(Vec2 target, const SolveSettings& settings) {
  const auto start = Clock::now();
  SolveResult result;
  result.method = Method::kSweep;
  result.target = target;
  int rejected = 0;
  heading_.set_keep_outs({});
  const int done = sweep(target, settings, settings.time_limit_s, start, result, rejected);
  result.status = result.pose ? Status::kFeasible : Status::kNoSolution;
  result.set_counter("headings", done);

  if (result.pose && settings.alternatives > 0) {
    const double separation =
        settings.separation > 0.0 ? settings.separation : 2.0 * scenario_.lander_radius();
    keep_outs_.clear();
    keep_outs_.push_back(
        circumscribed_polygon(result.pose->t, separation, ExactSolver::kKeepOutSides));
    for (int k = 0; k < settings.alternatives; ++k) {
      if (std::chrono::duration<double>(Clock::now() - start).count() > settings.time_limit_s) {
        break;
      }
      heading_.set_keep_outs(keep_outs_);
      SolveResult alt;
      alt.target = target;
      sweep(target, settings, settings.time_limit_s, start, alt, rejected);
      if (!alt.pose) break;
      const Pose2 p = *alt.pose;
      bool separated = norm(p.t - result.pose->t) >= separation - scenario_.tolerance();
      for (const Alternative& a : result.alternatives) {
        separated = separated && norm(p.t - a.pose.t) >= separation - scenario_.tolerance();
      }
      if (!separated) break;
      result.alternatives.push_back(Alternative{p, alt.offset, alt.clearance});
      keep_outs_.push_back(circumscribed_polygon(p.t, separation, ExactSolver::kKeepOutSides));
    }
    heading_.set_keep_outs({});
  }
  if (rejected > 0) result.set_counter("rejected", rejected);
  result.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return result;
}

}  // namespace landsite
