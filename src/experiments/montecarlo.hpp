#pragma once
// The Monte Carlo experiment of the paper's Sec. IV.C-D as one call: uniform random targets,
// every method on each, and the summary statistics. The writers of its output folder are
// trials_csv.hpp, summary_json.hpp, report_markdown.hpp, montecarlo_figures.hpp and
// montecarlo_report.hpp.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experiments/summary.hpp"
#include "experiments/touchdowns.hpp"
#include "experiments/trials.hpp"
#include "landsite/expected.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"

namespace landsite::experiments {

/// What to run.
struct MonteCarloConfig {
  std::string scenario_path;     ///< shown in the report only
  std::size_t trials = 1000;     ///< paper: 1000
  std::uint64_t seed = 1;        ///< of UniformRng
  std::vector<Method> methods;   ///< in this order in every table
  SolveSettings settings;        ///< `method` is set per method
  unsigned jobs = 1;             ///< threads
  std::size_t drawn_trials = 8;  ///< at most this many trials drawn like the paper's Fig. 8
  /// --sigma/--sigma-heading: one touchdown error per trial (touchdowns.hpp), drawn with `seed`.
  std::optional<ErrorModel> touchdown_errors;
};

/// What a run produced.
struct MonteCarloRun {
  TrialGrid grid;
  Summary summary;
  double wall_s = 0.0;                     ///< the whole run, all threads
  std::string load_average;                ///< of the machine when the run started (folder.hpp)
  std::optional<TouchdownRun> touchdowns;  ///< with config.touchdown_errors only
  std::vector<TouchdownSummary> touchdown_summary;  ///< per method, with touchdowns only
};

/// Generates the targets, solves them, and summarises. Fails (kUsage) on zero trials, no
/// methods or zero jobs.
Expected<MonteCarloRun> run_monte_carlo(const Scenario& scenario, const MonteCarloConfig& config,
                                        const ProgressFn& progress = {});

}  // namespace landsite::experiments
