#pragma once
// The processes of a campaign: this one alone, or the ranks of an MPI job (docs/campaigns.md
// "MPI"). Rank 0 reads and writes the output folder and hands out chunks, one at a time, to
// whichever rank asks; every other rank asks, runs the chunk on its threads and sends the rows
// back with its next request (one round trip per chunk). Built without MPI, or started without
// mpirun / srun, a campaign is one process and none of this sends anything.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "landsite/expected.hpp"

namespace landsite::campaign {

struct Cluster {
  int rank = 0;
  int size = 1;
  bool mpi = false;  ///< MPI was started (and must be finalised)
};

/// Whether this build can run over MPI.
bool built_with_mpi() noexcept;

/// Starts MPI (threads: only the calling thread talks to MPI) when this build has it and the
/// process was launched by mpirun or srun (their environment variables say so); otherwise a
/// cluster of one.
Cluster join_cluster();

/// Ends MPI when join_cluster started it.
void leave_cluster(const Cluster& cluster);

/// Ends every rank of the job with `code` (MPI_Abort), or this process alone.
[[noreturn]] void abort_cluster(const Cluster& cluster, int code);

/// Rank 0's `ok` on every rank (an MPI broadcast): every rank goes on, or every rank stops.
bool agree(const Cluster& cluster, bool ok);

/// What a rank measured of the hand-out.
struct HandoutStats {
  std::size_t chunks = 0;  ///< chunks handed to other ranks
  std::size_t timed = 0;   ///< round trips timed (every one but each rank's first, start-up)
  double wait_s = 0.0;     ///< summed over those: from sending a request to the answer
};

/// Rank 0: answers the other ranks' requests until each was told to stop. `next` gives the next
/// chunk (none: no more work, or stopping); `commit` takes a chunk's rows from another rank,
/// after that rank got its answer. A rank stopped by a signal stops the whole job (g_stop_signal
/// of run.hpp is set to SIGTERM). `idle` is called about every
/// millisecond while no request waits. Returns the first error of `commit`.
Expected<void> serve_chunks(
    const Cluster& cluster, const std::function<std::optional<std::size_t>()>& next,
    const std::function<Expected<void>(std::size_t chunk, const std::string& rows)>& commit,
    const std::function<void()>& idle, HandoutStats& stats);

/// Ranks other than 0: asks for chunks, runs them with `run`, sends the rows back, until rank 0
/// says stop. `stopping` is polled before each request and sent along.
Expected<void> work_for_rank0(const Cluster& cluster,
                              const std::function<Expected<std::string>(std::size_t)>& run,
                              const std::function<bool()>& stopping);

}  // namespace landsite::campaign
