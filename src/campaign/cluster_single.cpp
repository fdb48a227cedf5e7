// The cluster of a build without MPI: one process.

#include <cstdlib>

#include "campaign/cluster.hpp"

namespace landsite::campaign {

bool built_with_mpi() noexcept { return false; }

Cluster join_cluster() { return {}; }

void leave_cluster(const Cluster& /*cluster*/) {}

[[noreturn]] void abort_cluster(const Cluster& /*cluster*/, int code) { std::exit(code); }

bool agree(const Cluster& /*cluster*/, bool ok) { return ok; }

Expected<void> serve_chunks(
    const Cluster& /*cluster*/, const std::function<std::optional<std::size_t>()>& /*next*/,
    const std::function<Expected<void>(std::size_t, const std::string&)>& /*commit*/,
    const std::function<void()>& /*idle*/, HandoutStats& /*stats*/) {
  return {};  // no other rank to serve
}

Expected<void> work_for_rank0(const Cluster& /*cluster*/,
                              const std::function<Expected<std::string>(std::size_t)>& /*run*/,
                              const std::function<bool()>& /*stopping*/) {
  return make_error(ErrorCode::kUsage, "", "this build has no MPI");
}

}  // namespace landsite::campaign
