#pragma once
// Every experiment of the paper's Sec. IV in one run, and the document that sets our numbers
// beside the paper's (docs/results.md): the Monte Carlo run on the 20 x 20 map (Figs. 9-10,
// Sec. IV.D), the grid map (Fig. 7) and the hand-picked trials (Table 1, Fig. 8).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "experiments/hand_picked.hpp"
#include "experiments/montecarlo.hpp"
#include "landsite/expected.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"

namespace landsite::experiments {

/// What to run.
struct PaperConfig {
  std::string map_path;   ///< the 20 x 20 map (examples/paper_map.json), for the report
  std::string grid_path;  ///< the grid map (examples/grid_map.json), for the report
  std::size_t trials = 1000;
  std::uint64_t seed = 1;
  std::vector<Method> methods;  ///< asked for; those this build lacks are left out and named
  SolveSettings settings;       ///< the paper's parameters by default
  unsigned jobs = 1;
  std::string source_label;  ///< what was built, e.g. a commit; shown when not empty
};

/// Everything the document shows.
struct PaperRun {
  MonteCarloConfig mc_config;
  MonteCarloRun mc;
  GridConfig grid_config;
  PickedTrial grid;
  Table1Config table1_config;
  Table1 table1;
};

/// Runs the three experiments. Fails (kUsage) when none of the methods is provided.
Expected<PaperRun> run_paper(const Scenario& map, const Scenario& grid_map,
                             const PaperConfig& config, const ProgressFn& progress = {});

/// Writes montecarlo/, grid/ and table1/ (each as the single commands would) and results.md
/// (links relative to `folder`) into `folder`.
Expected<void> write_paper_files(const Scenario& map, const Scenario& grid_map,
                                 const PaperConfig& config, const PaperRun& run,
                                 const std::filesystem::path& folder);

/// The results document; figures are linked as `prefix + "montecarlo/offsets.png"` etc.
std::string results_markdown(const Scenario& map, const Scenario& grid_map,
                             const PaperConfig& config, const PaperRun& run,
                             const std::string& prefix);

}  // namespace landsite::experiments
