#pragma once
// Running a campaign (docs/campaigns.md): the chunks not yet in the output folder are run, by
// this process's threads and, under MPI, by every other rank; each is committed as it comes in;
// once all are in, the results are written. A stop request (SIGINT, SIGTERM) ends the run at the
// next chunk boundary with every finished chunk committed, so that --resume goes on from there.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <string>

#include "campaign/cluster.hpp"
#include "campaign/plan.hpp"
#include "landsite/expected.hpp"

namespace landsite::campaign {

/// Set from a signal handler (lock-free): the signal number that asked the campaign to stop,
/// 0 while none did.
extern std::atomic<int> g_stop_signal;

/// How to run.
struct RunOptions {
  std::filesystem::path out;
  std::string plan_text;  ///< copied into the folder as plan.json
  bool resume = false;
  unsigned jobs = 1;           ///< threads per rank
  bool progress_line = false;  ///< redraw a progress line on stderr (a terminal)
};

/// How it ended.
struct RunOutcome {
  bool finished = false;  ///< every chunk is in and the results are written
  int stop_signal = 0;    ///< the signal that stopped it, when not finished
  std::size_t chunks_done = 0;
  std::size_t chunks_total = 0;
  std::size_t trials_run = 0;  ///< in this session
  double wall_s = 0.0;
};

/// Runs the campaign on `cluster` (every rank calls it). Rank 0 opens the folder (a usage
/// error, before any work, on a folder of another plan or, without `resume`, one in use) and
/// returns the outcome; other ranks return once rank 0 lets them go.
Expected<RunOutcome> run_campaign(const Plan& plan, const RunOptions& options,
                                  const Cluster& cluster);

}  // namespace landsite::campaign
