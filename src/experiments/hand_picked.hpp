#pragma once
// The paper's hand-picked trials: Fig. 7 (Sec. IV.A: on a grid of small hazards the conforming
// footprint lands where its enclosing circle cannot) and Table 1 / Fig. 8 (Sec. IV.B: three
// targets on the 20 x 20 map: among a dense field of small hazards, beside a large hazard, and
// one where coarse beats fine).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "experiments/trials.hpp"
#include "landsite/expected.hpp"
#include "landsite/scenario.hpp"
#include "landsite/solve.hpp"

namespace landsite::experiments {

/// One target solved by several methods.
struct PickedTrial {
  std::string label;                 ///< "1", "2", "3", "grid"
  std::string role;                  ///< why it was picked, in words
  Vec2 target;                       ///< L
  std::vector<Method> methods;       ///< in the order asked for
  std::vector<SolveResult> results;  ///< one per method
  /// Per method: the Euclidean distance from F to the nearest hazard (0 inside one, +inf with
  /// no hazards or no pose). Below the lander's enclosing radius, the circle about the pose
  /// overlaps a hazard: only the conforming footprint fits there.
  std::vector<double> hazard_distance;
};

/// Euclidean distance from p to the nearest hazard: 0 on or inside one, +inf with no hazards.
double distance_to_hazards(const Scenario& scenario, Vec2 p) noexcept;

/// Solves `target` by every method with one Planner and fills a PickedTrial.
PickedTrial solve_picked(Planner& planner, std::string label, std::string role, Vec2 target,
                         std::span<const Method> methods, const SolveSettings& settings);

/// Paper Fig. 7: the scenario's own target (or `target`) on a grid map.
struct GridConfig {
  std::string scenario_path;    ///< shown in the report
  std::vector<Method> methods;  ///< the conforming methods and circle
  SolveSettings settings;
  std::optional<Vec2> target;  ///< default: the scenario's
};

/// Runs the grid experiment; fails (kUsage) when there is no target.
Expected<PickedTrial> run_grid(const Scenario& scenario, const GridConfig& config);

/// Markdown of the grid experiment: the offsets table and what it shows; images are linked as
/// `image_prefix + "grid.png"`.
std::string grid_markdown(const Scenario& scenario, const PickedTrial& trial,
                          const std::string& image_prefix);

/// Writes grid.png, results.jsonl (result records) and report.md into `folder`.
Expected<void> write_grid_files(const Scenario& scenario, const GridConfig& config,
                                const PickedTrial& trial, const std::filesystem::path& folder);

/// Paper Table 1: two fixed targets and one found by search.
struct Table1Config {
  std::string scenario_path;
  std::vector<Method> methods;
  SolveSettings settings;
  Vec2 dense{6.0, 8.5};   ///< trial 1: among small hazards (the bundled map's own target)
  Vec2 large{4.0, 12.5};  ///< trial 2: on the edge of a large hazard (a paper failure cluster)
  std::size_t search_trials = 300;  ///< trial 3 is sought among this many uniform targets
  std::uint64_t seed = 1;           ///< of those targets
  unsigned jobs = 1;
};

/// The three trials and how trial 3 was found.
struct Table1 {
  std::vector<PickedTrial> trials;
  std::size_t searched = 0;  ///< targets searched for trial 3 (0: no search)
  std::string search_note;   ///< how trial 3 was found, or why there is none
};

/// Runs Table 1. Trial 3 is the target where coarse's offset is smallest relative to fine's
/// (coarse - fine most negative), sought in `search` when given (a Monte Carlo grid that holds
/// fine and coarse) or else among config.search_trials uniform targets; there is no trial 3
/// when coarse never beats fine, or when fine or coarse is not among the methods.
Expected<Table1> run_table1(const Scenario& scenario, const Table1Config& config,
                            const TrialGrid* search = nullptr);

/// Markdown table of Table 1 beside the paper's numbers, with the pictures
/// (`image_prefix + "trial_N.png"`).
std::string table1_markdown(const Table1& table, const std::string& image_prefix);

/// Writes trial_N.png, results.jsonl and report.md into `folder`.
Expected<void> write_table1_files(const Scenario& scenario, const Table1Config& config,
                                  const Table1& table, const std::filesystem::path& folder);

}  // namespace landsite::experiments
