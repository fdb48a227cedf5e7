#pragma once
// The one pool of worker threads (docs/design.md "Front ends"): every loop that spreads
// independent items over threads (targets of a solve, trials of an experiment, samples of an
// assessment) hands them out through parallel_for, one item at a time, so that slow items do
// not hold up a fixed share.

#include <cstddef>
#include <functional>

namespace landsite {

/// Called on the calling thread about ten times a second while the items run: `done` of
/// `total` items are complete.
using ParallelProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Runs work(worker, item) once for every item in [0, count), on min(workers, count) workers
/// (at least one), worker numbers 0, 1, ...: each worker takes the next item not yet taken, so
/// which worker runs an item depends on timing, and results must not (a worker's state, such as
/// a Planner, must answer every item alike). Without `progress` the calling thread is worker 0;
/// with it, the calling thread reports and the workers run on threads of their own. When a
/// thread cannot be started, the others (and, if none started, the calling thread) do its
/// items. The first exception a work item throws stops the others after their current item and
/// is rethrown here, once every worker has stopped.
void parallel_for(std::size_t count, std::size_t workers,
                  const std::function<void(std::size_t worker, std::size_t item)>& work,
                  const ParallelProgress& progress = {});

}  // namespace landsite
