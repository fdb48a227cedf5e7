#pragma once
// Chunks: the unit of work that is handed out, run and committed (docs/campaigns.md "Chunks").
// The trials of a plan, in the order of the trials table (cell, then map, then target index),
// are cut into chunks of at most plan.chunk_targets targets of one map, so that a chunk needs
// one scenario. The cut depends on the plan only, never on the number of processes or threads.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "campaign/plan.hpp"
#include "landsite/expected.hpp"
#include "landsite/frontend.hpp"

namespace landsite::campaign {

/// The trials of one chunk: targets first_target .. first_target + targets - 1 of one map.
struct Chunk {
  std::size_t cell = 0;  ///< index into cells_of(plan)
  std::size_t map = 0;   ///< map of the cell's map entry
  std::size_t first_target = 0;
  std::size_t targets = 0;
};

/// Every chunk of the plan, in table order.
std::vector<Chunk> chunks_of(const Plan& plan, const std::vector<Cell>& cells);

/// The columns of the trials table (trials.csv), in order, comma-separated.
extern const std::string_view kTrialColumns;

/// The first fields of a trial's rows, each followed by a comma: cell, map, target, map_name,
/// map_seed, lander, option_set, target_x, target_y (the trial's identity and its target `at`).
void append_trial_key(std::string& out, const Plan& plan, const Cell& cell, std::size_t map,
                      std::size_t target, Vec2 at);

/// The rows of one trial and method of the trials table: the trial's identity and cell, its
/// target, the result record's fields (experiments::append_result_fields), the alternatives as
/// x:y:theta:offset:clearance separated by ';', and the counters as name=value separated by ';'.
void append_trial_row(std::string& out, const Plan& plan, const Cell& cell, std::size_t map,
                      std::size_t target, const SolveResult& result);

/// Runs chunks on `jobs` threads of this process, keeping one Planner per thread for the map of
/// the last chunk (consecutive chunks mostly share their map).
class ChunkRunner {
 public:
  ChunkRunner(const Plan& plan, unsigned jobs);
  /// The chunk's rows of the trials table, every method on every target.
  Expected<std::string> run(const Chunk& chunk);

 private:
  const Plan& plan_;
  std::vector<Cell> cells_;
  unsigned jobs_;
  std::optional<Scenario> scenario_;
  std::optional<PlannerSet> planners_;  // of scenario_, rebuilt when it changes
  std::size_t map_source_ = 0, map_ = 0, lander_ = 0;
};

}  // namespace landsite::campaign
