#include "campaign/run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "campaign/chunks.hpp"
#include "campaign/results.hpp"
#include "campaign/store.hpp"
#include "experiments/folder.hpp"

namespace landsite::campaign {

std::atomic<int> g_stop_signal{0};

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Counts committed chunks and reports them: progress.json in the folder (for batch jobs, at
// most once a second and at the end) and, on a terminal, a line on stderr redrawn in place.
class Progress {
 public:
  Progress(const CampaignStore& store, std::size_t chunks_total, std::size_t trials_total,
           bool line, int ranks, unsigned jobs)
      : store_(store),
        chunks_total_(chunks_total),
        trials_total_(trials_total),
        line_(line),
        ranks_(ranks),
        jobs_(jobs),
        start_(Clock::now()) {}

  void already_done(std::size_t chunks, std::size_t trials) {
    chunks_done_ = chunks;
    trials_done_ = trials;
  }

  void add(std::size_t trials) {
    const std::lock_guard lock(mutex_);
    ++chunks_done_;
    trials_done_ += trials;
    trials_run_ += trials;
    report(false, "running");
  }

  void tick() {
    const std::lock_guard lock(mutex_);
    report(false, "running");
  }

  void finish(const char* state) {
    const std::lock_guard lock(mutex_);
    report(true, state);
    if (line_) std::fputc('\n', stderr);
  }

  [[nodiscard]] std::size_t chunks_done() const {
    const std::lock_guard lock(mutex_);
    return chunks_done_;
  }
  [[nodiscard]] std::size_t trials_run() const {
    const std::lock_guard lock(mutex_);
    return trials_run_;
  }
  [[nodiscard]] double elapsed_s() const { return seconds_since(start_); }

 private:
  // Rate over this session's trials only: a resumed run must not count the earlier ones.
  void report(bool force, const char* state) {
    const double elapsed = seconds_since(start_);
    const double rate = elapsed > 0.0 ? static_cast<double>(trials_run_) / elapsed : 0.0;
    const std::size_t left = trials_total_ - trials_done_;
    const double eta = rate > 0.0 ? static_cast<double>(left) / rate : -1.0;
    if (line_ && (force || elapsed - last_line_ >= 0.2)) {
      last_line_ = elapsed;
      fmt::print(stderr, "\r{}/{} trials ({}/{} chunks), {:.1f} trials/s, {} left   ", trials_done_,
                 trials_total_, chunks_done_, chunks_total_, rate,
                 eta >= 0.0 ? fmt::format("{:.0f} s", eta) : std::string("?"));
      std::fflush(stderr);
    }
    if (force || elapsed - last_file_ >= 1.0) {
      last_file_ = elapsed;
      const nlohmann::ordered_json j{
          {"state", state},
          {"chunks_done", chunks_done_},
          {"chunks_total", chunks_total_},
          {"trials_done", trials_done_},
          {"trials_total", trials_total_},
          {"trials_this_session", trials_run_},
          {"elapsed_s", elapsed},
          {"trials_per_s", rate},
          {"eta_s", eta >= 0.0 ? nlohmann::ordered_json(eta) : nlohmann::ordered_json(nullptr)},
          {"ranks", ranks_},
          {"jobs", jobs_}};
      // A progress file that cannot be written does not stop the campaign; the next try may.
      (void)store_.write_progress(j.dump(2) + "\n");
    }
  }

  const CampaignStore& store_;
  std::size_t chunks_total_;
  std::size_t trials_total_;
  bool line_;
  int ranks_;
  unsigned jobs_;
  Clock::time_point start_;
  mutable std::mutex mutex_;
  std::size_t chunks_done_ = 0;
  std::size_t trials_done_ = 0;
  std::size_t trials_run_ = 0;
  double last_line_ = -1.0;
  double last_file_ = -1.0;
};

// The chunks still to run, handed out in table order to rank 0's own worker and to the others.
class WorkQueue {
 public:
  void push(std::size_t id) { todo_.push_back(id); }
  std::optional<std::size_t> next() {
    const std::lock_guard lock(mutex_);
    if (g_stop_signal.load() != 0 || !outcome_.has_value() || todo_.empty()) return std::nullopt;
    const std::size_t id = todo_.front();
    todo_.pop_front();
    return id;
  }
  void fail(Error e) {
    const std::lock_guard lock(mutex_);
    if (outcome_.has_value()) outcome_ = Unexpected{std::move(e)};
  }
  /// Success, or the first failure.
  Expected<void> outcome() {
    const std::lock_guard lock(mutex_);
    return outcome_;
  }

 private:
  std::mutex mutex_;
  std::deque<std::size_t> todo_;
  Expected<void> outcome_;
};

// A committed chunk counts as done only if its rows are the chunk's; a damaged one (a row
// changed, missing or not a row at all) is run again, with a warning (docs/campaigns.md
// "Resuming").
bool chunk_is_done(const Plan& plan, const std::vector<Cell>& cells, const CampaignStore& store,
                   std::size_t id, const Chunk& chunk) {
  if (!store.has_chunk(id)) return false;
  const Expected<std::string> text = store.read_chunk(id);
  const std::optional<std::string> why =
      text ? check_chunk_rows(plan, cells[chunk.cell], chunk, *text)
           : std::optional<std::string>(text.error().message());
  if (!why) return true;
  fmt::print(stderr, "landsite: warning: {}: {}; the chunk is run again\n",
             store.chunk_path(id).string(), *why);
  return false;
}

Expected<RunOutcome> run_other_rank(const Plan& plan, const std::vector<Chunk>& chunks,
                                    const RunOptions& options, const Cluster& cluster) {
  if (!agree(cluster, false)) return RunOutcome{};  // rank 0 could not open the folder
  ChunkRunner runner(plan, options.jobs);
  if (auto err = work_for_rank0(
          cluster, [&](std::size_t id) { return runner.run(chunks.at(id)); },
          [] { return g_stop_signal.load() != 0; });
      !err) {
    return Unexpected{err.error()};
  }
  return RunOutcome{};
}

}  // namespace

Expected<RunOutcome> run_campaign(const Plan& plan, const RunOptions& options,
                                  const Cluster& cluster) {
  const std::vector<Chunk> chunks = chunks_of(plan, cells_of(plan));
  if (cluster.rank != 0) return run_other_rank(plan, chunks, options, cluster);

  const std::string load = experiments::load_average();
  auto store =
      CampaignStore::open(options.out, plan, options.plan_text, chunks.size(), options.resume);
  if (!agree(cluster, store.has_value())) return Unexpected{store.error()};

  std::size_t trials_total = 0;
  std::size_t done_chunks = 0;
  std::size_t done_trials = 0;
  WorkQueue queue;
  const std::vector<Cell> cells = cells_of(plan);
  for (std::size_t id = 0; id < chunks.size(); ++id) {
    trials_total += chunks[id].targets;
    if (chunk_is_done(plan, cells, *store, id, chunks[id])) {
      ++done_chunks;
      done_trials += chunks[id].targets;
    } else {
      queue.push(id);
    }
  }
  Progress progress(*store, chunks.size(), trials_total, options.progress_line, cluster.size,
                    options.jobs);
  progress.already_done(done_chunks, done_trials);
  progress.tick();

  // Commits are timed: rank 0 writes every chunk, which bounds a job's throughput
  // (docs/campaigns.md "A model for more nodes").
  std::atomic<std::int64_t> commit_ns{0};
  const auto commit = [&](std::size_t id, const std::string& rows) -> Expected<void> {
    const auto started = Clock::now();
    auto committed = store->commit(id, rows);
    commit_ns +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - started).count();
    if (!committed.has_value()) return committed;
    progress.add(chunks[id].targets);
    return {};
  };
  // Rank 0 works too: on this thread alone, or beside the hand-out under MPI.
  const auto local_worker = [&] {
    ChunkRunner runner(plan, options.jobs);
    while (const auto id = queue.next()) {
      auto rows = runner.run(chunks[*id]);
      if (!rows) return queue.fail(rows.error());
      if (auto err = commit(*id, *rows); !err) return queue.fail(err.error());
    }
  };
  HandoutStats handout;
  if (cluster.size == 1) {
    local_worker();
  } else {
    std::thread worker(local_worker);
    const auto served = serve_chunks(
        cluster, [&] { return queue.next(); },
        [&](std::size_t id, const std::string& rows) { return commit(id, rows); },
        [&] { progress.tick(); }, handout);
    if (!served.has_value()) queue.fail(served.error());
    worker.join();
  }
  if (auto err = queue.outcome(); !err) {
    progress.finish("failed");
    return Unexpected{err.error()};
  }

  RunOutcome outcome;
  outcome.chunks_done = progress.chunks_done();
  outcome.chunks_total = chunks.size();
  outcome.trials_run = progress.trials_run();
  outcome.finished = outcome.chunks_done == outcome.chunks_total;
  outcome.stop_signal = outcome.finished ? 0 : g_stop_signal.load();
  if (!outcome.finished) {
    outcome.wall_s = progress.elapsed_s();
    progress.finish("stopped");
    return outcome;
  }
  auto results = collect_results(plan, *store, chunks);
  if (!results) return Unexpected{results.error()};
  RunInfo info;
  info.ranks = cluster.size;
  info.jobs = options.jobs;
  info.wall_s = progress.elapsed_s();
  info.trials_run = outcome.trials_run;
  info.load_average = load;
  info.handout_chunks = handout.timed;
  info.handout_wait_s = handout.wait_s;
  info.commit_s = 1e-9 * static_cast<double>(commit_ns.load());
  if (auto err = write_campaign_outputs(plan, *results, info, store->dir()); !err) {
    return Unexpected{err.error()};
  }
  outcome.wall_s = progress.elapsed_s();
  progress.finish("finished");
  return outcome;
}

}  // namespace landsite::campaign
