#include "core/result.hpp"

#include <cmath>
#include <cstring>

namespace landsite {

std::string_view to_string(Status s) noexcept {
  switch (s) {
    case Status::kOptimal:
      return "optimal";
    case Status::kFeasible:
      return "feasible";
    case Status::kInfeasible:
      return "infeasible";
    case Status::kNoSolution:
      return "no_solution";
  }
  return "no_solution";
}

void SolveResult::set_counter(const char* name, double value) noexcept {
  for (std::size_t i = 0; i < counter_count; ++i) {
    if (std::strcmp(counters[i].name, name) == 0) {
      counters[i].value = value;
      return;
    }
  }
  if (counter_count < kMaxCounters) counters[counter_count++] = Counter{name, value};
}

std::optional<double> SolveResult::counter(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < counter_count; ++i) {
    if (name == counters[i].name) return counters[i].value;
  }
  return std::nullopt;
}

double wrap_angle(double theta_rad) noexcept {
  double t = std::remainder(theta_rad, 2.0 * kPi);  // in [-pi, pi]
  if (t <= -kPi) t += 2.0 * kPi;
  return t;
}

bool accept_if_verified(SolveResult& result, const Scenario& scenario, const Pose2& pose) {
  const Pose2 p{pose.t, wrap_angle(pose.theta)};
  const VerifyReport report = verify(scenario, p);
  if (!report.safe || !report.in_region) return false;
  result.pose = p;
  result.offset = weighted_offset(scenario.weights, p.t, result.target);
  result.offset_pct = 100.0 * result.offset / scenario.d_sr();
  result.clearance = report.clearance;
  return true;
}

}  // namespace landsite
