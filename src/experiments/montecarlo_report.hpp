#pragma once
// The output folder of `landsite montecarlo`: trials.csv, summary.json, the figures and
// report.md.

#include <filesystem>
#include <optional>

#include "experiments/montecarlo.hpp"
#include "landsite/expected.hpp"
#include "landsite/scenario.hpp"

namespace landsite::experiments {

/// Writes trials.csv, summary.json, the figures and report.md into `folder` (an existing
/// folder, normally the new one of write_folder_atomically).
Expected<void> write_monte_carlo_files(const Scenario& scenario, const MonteCarloConfig& config,
                                       const MonteCarloRun& run,
                                       const std::filesystem::path& folder);

}  // namespace landsite::experiments
