// The cluster over MPI (OpenMPI's C API): rank 0 answers requests, the others ask for work.
// Message layout, rank r -> 0 (tag kReport): int64 chunk done (-1: none), int64 stopping,
// double seconds waited for the previous answer, then the chunk's rows. 0 -> r (tag kAssign):
// one int64, the next chunk or -1 for stop.

// The C API only: the deprecated C++ bindings that mpi.h would pull in do not compile cleanly.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "campaign/cluster.hpp"
#include "campaign/run.hpp"

namespace landsite::campaign {
namespace {

constexpr int kReport = 1;
constexpr int kAssign = 2;
constexpr std::size_t kHeader = 2 * sizeof(std::int64_t) + sizeof(double);

// mpirun (OpenMPI) and srun (PMI / PMIx) set these in every process they start.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

}  // namespace

bool built_with_mpi() noexcept { return true; }

Cluster join_cluster() {
  Cluster c;
  if (!launched_by_mpi()) return c;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size);
  c.mpi = true;
  return c;
}

void leave_cluster(const Cluster& cluster) {
  if (cluster.mpi) MPI_Finalize();
}

[[noreturn]] void abort_cluster(const Cluster& cluster, int code) {
  if (cluster.mpi) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

bool agree(const Cluster& cluster, bool ok) {
  if (!cluster.mpi) return ok;
  int value = ok ? 1 : 0;
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value != 0;
}

Expected<void> serve_chunks(
    const Cluster& cluster, const std::function<std::optional<std::size_t>()>& next,
    const std::function<Expected<void>(std::size_t, const std::string&)>& commit,
    const std::function<void()>& idle, HandoutStats& stats) {
  if (!cluster.mpi) return {};
  int active = cluster.size - 1;
  Expected<void> committed;  // the first failed commit stops the hand-out
  std::vector<char> buffer;
  while (active > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kReport, MPI_COMM_WORLD, &flag, &status);
    if (flag == 0) {
      idle();
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    buffer.resize(static_cast<std::size_t>(count));
    MPI_Recv(buffer.data(), count, MPI_CHAR, status.MPI_SOURCE, kReport, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    std::int64_t done = -1;
    std::int64_t stopping = 0;
    double waited = 0.0;
    std::memcpy(&done, buffer.data(), sizeof done);
    std::memcpy(&stopping, buffer.data() + sizeof done, sizeof stopping);
    std::memcpy(&waited, buffer.data() + 2 * sizeof done, sizeof waited);
    if (waited > 0.0) {
      stats.wait_s += waited;
      ++stats.timed;
    }
    // The answer goes out before the commit (a file write with fsync): the rank works on its
    // next chunk while rank 0 writes the last one. A stopping rank stops everyone first.
    int none = 0;
    if (stopping != 0) g_stop_signal.compare_exchange_strong(none, SIGTERM);
    std::int64_t assign = -1;
    if (committed.has_value()) {
      if (const auto id = next()) assign = static_cast<std::int64_t>(*id);
    }
    if (assign >= 0) ++stats.chunks;
    MPI_Send(&assign, 1, MPI_INT64_T, status.MPI_SOURCE, kAssign, MPI_COMM_WORLD);
    if (assign < 0) --active;
    if (done >= 0 && committed.has_value()) {
      const std::string rows(buffer.data() + kHeader, buffer.size() - kHeader);
      committed = commit(static_cast<std::size_t>(done), rows);
    }
  }
  return committed;
}

Expected<void> work_for_rank0(const Cluster& cluster,
                              const std::function<Expected<std::string>(std::size_t)>& run,
                              const std::function<bool()>& stopping) {
  std::int64_t done = -1;
  std::string rows;
  double waited = 0.0;
  std::vector<char> message;
  for (;;) {
    const std::int64_t stop = stopping() ? 1 : 0;
    message.resize(kHeader + rows.size());
    std::memcpy(message.data(), &done, sizeof done);
    std::memcpy(message.data() + sizeof done, &stop, sizeof stop);
    std::memcpy(message.data() + 2 * sizeof done, &waited, sizeof waited);
    std::memcpy(message.data() + kHeader, rows.data(), rows.size());
    const auto sent = std::chrono::steady_clock::now();
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kReport,
             MPI_COMM_WORLD);
    std::int64_t assign = -1;
    MPI_Recv(&assign, 1, MPI_INT64_T, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    // The first answer waits for rank 0 to open the folder: start-up, not hand-out.
    if (done >= 0) {
      waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    }
    if (assign < 0) return {};
    auto result = run(static_cast<std::size_t>(assign));
    if (!result) {
      (void)cluster;
      return Unexpected{result.error()};
    }
    rows = std::move(*result);
    done = assign;
  }
}

}  // namespace landsite::campaign
