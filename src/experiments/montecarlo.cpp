#include "experiments/montecarlo.hpp"

#include <chrono>

#include "experiments/folder.hpp"

namespace landsite::experiments {

Expected<MonteCarloRun> run_monte_carlo(const Scenario& scenario, const MonteCarloConfig& config,
                                        const ProgressFn& progress) {
  if (config.trials == 0) return make_error(ErrorCode::kUsage, "trials", "must be at least 1");
  const std::string load = load_average();
  const auto start = std::chrono::steady_clock::now();
  auto grid = run_trials(scenario, uniform_targets(scenario.region, config.trials, config.seed),
                         config.methods, config.settings, config.jobs, progress);
  if (!grid) return Unexpected{grid.error()};
  MonteCarloRun run;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.load_average = load;
  run.summary = summarize(*grid, scenario.d_sr(), 100.0 * config.settings.tolerance_or_default());
  run.grid = std::move(*grid);
  if (config.touchdown_errors) {
    run.touchdowns = sample_touchdowns(scenario, run.grid, *config.touchdown_errors, config.seed);
    run.touchdown_summary = summarize_touchdowns(run.grid, *run.touchdowns);
  }
  return run;
}

}  // namespace landsite::experiments
