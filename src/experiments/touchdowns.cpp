#include "experiments/touchdowns.hpp"

#include <fmt/format.h>

#include "experiments/report_markdown.hpp"
#include "experiments/summary.hpp"
#include "landsite/verify.hpp"
#include "robust/probability.hpp"

namespace landsite::experiments {

TouchdownRun sample_touchdowns(const Scenario& scenario, const TrialGrid& grid,
                               const ErrorModel& model, std::uint64_t seed) {
  TouchdownRun run;
  run.model = model;
  run.seed = seed;
  run.errors.reserve(grid.targets.size());
  run.touchdowns.resize(grid.results.size());
  for (std::size_t i = 0; i < grid.targets.size(); ++i) {
    const Pose2 e = sample_error(model, seed, i);
    run.errors.push_back(e);
    for (std::size_t m = 0; m < grid.methods.size(); ++m) {
      const SolveResult& r = grid.at(i, m);
      if (!r.pose) continue;
      const Pose2 actual{r.pose->t + e.t, r.pose->theta + e.theta};
      const VerifyReport report = verify(scenario, actual);
      run.touchdowns[i * grid.methods.size() + m] = {true, report.safe, report.clearance};
    }
  }
  return run;
}

std::vector<TouchdownSummary> summarize_touchdowns(const TrialGrid& grid, const TouchdownRun& run) {
  std::vector<TouchdownSummary> out;
  for (std::size_t m = 0; m < grid.methods.size(); ++m) {
    std::uint64_t with_pose = 0;
    std::uint64_t safe = 0;
    for (std::size_t i = 0; i < grid.targets.size(); ++i) {
      const Touchdown& t = run.touchdowns[i * grid.methods.size() + m];
      with_pose += t.has_pose ? 1 : 0;
      safe += t.safe ? 1 : 0;
    }
    TouchdownSummary s;
    s.method = grid.methods[m];
    s.trials = grid.targets.size();
    s.given_pose = wilson_interval(safe, with_pose);
    if (with_pose == 0) s.given_pose.p_safe = s.given_pose.ci_low = s.given_pose.ci_high = kNaN;
    s.safe_of_trials =
        s.trials == 0 ? kNaN : static_cast<double>(safe) / static_cast<double>(s.trials);
    out.push_back(s);
  }
  return out;
}

std::string touchdown_table_markdown(const TouchdownRun& run,
                                     const std::vector<TouchdownSummary>& summary) {
  std::string md = fmt::format(
      "Touchdown errors: each trial draws one Gaussian error (sigma {:g}, {:g}, rho {:g}; "
      "heading sigma {:g} deg; seed {}), applied to every method's pose; the actual touchdown "
      "is checked exactly (verify, true rotation). P(safe) is over the trials with a pose, with "
      "its 95 % Wilson interval.\n\n"
      "| method | touchdowns | safe | P(safe) | 95 % interval | safe of all trials |\n"
      "| --- | ---: | ---: | ---: | --- | ---: |\n",
      run.model.sx, run.model.sy, run.model.rho, degrees_of(run.model.sigma_heading_rad), run.seed);
  for (const TouchdownSummary& s : summary) {
    md += fmt::format("| {} | {} | {} | {} | [{}, {}] | {} |\n", to_string(s.method),
                      s.given_pose.samples, s.given_pose.safe, format_fixed(s.given_pose.p_safe, 4),
                      format_fixed(s.given_pose.ci_low, 4), format_fixed(s.given_pose.ci_high, 4),
                      format_fixed(s.safe_of_trials, 4));
  }
  return md;
}

}  // namespace landsite::experiments
