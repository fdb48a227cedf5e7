#pragma once
// summary.json: the statistics of summary.hpp, machine readable. The pieces (statistics, settings,
// the per-method / paired / gap blocks) are shared by every command that writes a summary.

#include <nlohmann/json.hpp>
#include <string>

#include "experiments/montecarlo.hpp"
#include "experiments/summary.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"

namespace landsite::experiments {

using OrderedJson = nlohmann::ordered_json;

/// count, mean, median, p95, min, max (null for a value of an empty sample).
OrderedJson stats_json(const Stats& s);

/// Every field of the settings, MIQP settings as an object; no time limit is null.
OrderedJson settings_json(const SolveSettings& s);

/// {"tie_tolerance_pct", "per_method", "paired", "gap_to_optimum"}: the statistics of a run.
OrderedJson statistics_json(const Summary& s);

/// {"sigma", "sigma_heading", "seed", "errors", "per_method"}: montecarlo --sigma's touchdowns
/// (touchdowns.hpp); per method trials, touchdowns, safe, p_safe, ci_low, ci_high (of safe /
/// touchdowns, Wilson) and safe_of_trials (safe / trials).
OrderedJson touchdowns_json(const TouchdownRun& run, const std::vector<TouchdownSummary>& summary);

/// summary.json (pretty-printed): the scenario, settings, seed and machine, then per method,
/// paired and gap statistics (summary.hpp), and with touchdown errors "touchdown_errors". Timings
/// appear only under keys that contain "time"; everything else is the same for the same seed and
/// build, whatever the number of threads.
std::string summary_json(const Scenario& scenario, const MonteCarloConfig& config,
                         const MonteCarloRun& run);

}  // namespace landsite::experiments
