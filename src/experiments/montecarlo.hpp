#pragma once
// The Monte Carlo experiment of the paper's Sec. IV.C-D as one call: uniform random targets,
// every method on each, the summary statistics, and the output folder (trials.csv,
// summary.json, figures, report.md).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/summary.hpp"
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
};

/// What a run produced.
struct MonteCarloRun {
  TrialGrid grid;
  Summary summary;
  double wall_s = 0.0;       ///< the whole run, all threads
  std::string load_average;  ///< of the machine when the run started (folder.hpp)
};

/// Generates the targets, solves them, and summarises. Fails (kUsage) on zero trials, no
/// methods or zero jobs.
Expected<MonteCarloRun> run_monte_carlo(const Scenario& scenario, const MonteCarloConfig& config,
                                        const ProgressFn& progress = {});

/// trials.csv: a header, then one row per trial and method, in trial then method order:
/// trial, target_x, target_y, method, status, x, y, theta, offset, offset_pct, clearance,
/// time_ms, bound, then one column per counter name (in order of first appearance; empty where
/// a method has no such counter). Numbers are written in the shortest form that reads back to
/// the same double; time_ms to the microsecond; a missing value is an empty field.
std::string trials_csv(const TrialGrid& grid);

/// summary.json (pretty-printed): the scenario, settings, seed and machine, then per method,
/// paired and gap statistics (summary.hpp). Timings appear only under keys that contain "time";
/// everything else is the same for the same seed and build, whatever the number of threads.
std::string summary_json(const Scenario& scenario, const MonteCarloConfig& config,
                         const MonteCarloRun& run);

/// A trial worth drawing, and why.
struct TellingTrial {
  std::size_t trial = 0;
  std::string why;
};

/// The most telling trials, at most `max_count`, each once: the extremes of every paired
/// difference (the first pair first), each method's largest gap to the certified optimum, and
/// one trial per method where it found no pose but another method did.
std::vector<TellingTrial> telling_trials(const TrialGrid& grid, const Summary& summary,
                                         std::size_t max_count);

/// Colour of a method in every figure (0xRRGGBB).
unsigned method_colour(Method method) noexcept;

/// Markdown tables of the summary: per method, paired, gap to the optimum (when exact ran).
std::string summary_tables_markdown(const Summary& summary);

/// The settings as a Markdown bullet list.
std::string settings_markdown(const SolveSettings& settings);

/// Writes trials.csv, summary.json, the figures and report.md into `folder` (an existing
/// folder, normally the new one of write_folder_atomically).
std::optional<Error> write_monte_carlo_files(const Scenario& scenario,
                                             const MonteCarloConfig& config,
                                             const MonteCarloRun& run,
                                             const std::filesystem::path& folder);

}  // namespace landsite::experiments
