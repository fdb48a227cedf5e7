#pragma once
// A campaign's results, made from its committed chunks once all of them are in: the trials table
// (trials.csv), the summary per cell with confidence intervals (summary.json), the figures that
// compare cells and report.md (docs/campaigns.md "Outputs"). Everything is read back from the
// chunk files, so a resumed campaign ends with the same files as an uninterrupted one.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "campaign/chunks.hpp"
#include "campaign/plan.hpp"
#include "campaign/store.hpp"
#include "experiments/summary.hpp"
#include "experiments/trials.hpp"
#include "landsite/expected.hpp"

namespace landsite::campaign {

/// One cell's trials (every map of it, in table order) and their statistics.
struct CellResults {
  Cell cell;
  std::string name;
  experiments::TrialGrid grid;
  experiments::Summary summary;
};

/// How the run was executed, for the report (not part of the trials table).
struct RunInfo {
  int ranks = 1;
  unsigned jobs = 1;
  double wall_s = 0.0;             ///< this session only (a resumed run counts from its restart)
  std::size_t trials_run = 0;      ///< trials solved in this session
  std::string load_average;        ///< when this session started
  std::size_t handout_chunks = 0;  ///< timed hand-outs to ranks other than 0 (MPI)
  double handout_wait_s = 0.0;     ///< their wait from request to answer, summed
  double commit_s = 0.0;           ///< rank 0's time writing this session's chunks, summed
};

/// Everything the outputs show.
struct CampaignResults {
  std::string trials_csv;  ///< header and every chunk's rows in chunk order
  std::vector<CellResults> cells;
};

/// Reads every chunk back and summarises each cell (experiments::summarize, ties within the
/// cell's optimality tolerance).
Expected<CampaignResults> collect_results(const Plan& plan, const CampaignStore& store,
                                          const std::vector<Chunk>& chunks);

/// One parsed row of the trials table; fails (kInvalid) on a row that is not one.
Expected<SolveResult> parse_trial_row(std::string_view row);

/// Why `text`, a committed chunk file, is not the rows `chunk` of `cell` makes: a row count
/// other than targets x methods, a row whose key (cell, map, target, names, seed, the trial's
/// target, method) is not the one of its place, a row whose fields do not parse
/// (parse_trial_row); std::nullopt when it is (docs/campaigns.md "Resuming").
std::optional<std::string> check_chunk_rows(const Plan& plan, const Cell& cell, const Chunk& chunk,
                                            std::string_view text);

/// summary.json: the plan, then per cell its statistics (experiments/summary_json) and the 95%
/// intervals of each method's no-pose rate (Wilson), mean offset and mean time.
std::string campaign_summary_json(const Plan& plan, const CampaignResults& results,
                                  const RunInfo& run);

/// Writes trials.csv, summary.json, offsets.png, no_pose.png and report.md into the store's
/// folder (each file atomically).
Expected<void> write_campaign_outputs(const Plan& plan, const CampaignResults& results,
                                      const RunInfo& run, const std::filesystem::path& dir);

}  // namespace landsite::campaign
