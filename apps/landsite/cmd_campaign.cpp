// `landsite campaign PLAN --out DIR [--resume] [--jobs J] [--targets-per-map N] [--quiet]`: runs
// a campaign plan (docs/campaigns.md) in chunks, on J threads and, under mpirun or srun, on every
// MPI rank; commits each chunk to DIR as it finishes and writes the results once all are in.
// SIGINT / SIGTERM stop it at the next chunk boundary; --resume continues it.

#include <fmt/core.h>
#include <unistd.h>

#include <csignal>
#include <memory>
#include <optional>
#include <string>

#include "campaign/cluster.hpp"
#include "campaign/plan.hpp"
#include "campaign/run.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "experiments/trials.hpp"

namespace landsite::cli {
namespace {

struct CampaignOptions {
  std::string plan_path;
  std::string out;
  bool resume = false;
  unsigned jobs = experiments::default_jobs();
  std::optional<std::size_t> targets_per_map;
  bool quiet = false;
};

extern "C" void stop_at_chunk_boundary(int signal) {
  int none = 0;
  campaign::g_stop_signal.compare_exchange_strong(none, signal);
}

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = &stop_at_chunk_boundary;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int run_on_cluster(const CampaignOptions& o, const campaign::Cluster& cluster) {
  const bool speaker = cluster.rank == 0;  // one message per job, not one per rank
  const auto plan = campaign::read_plan(o.plan_path, o.targets_per_map);
  if (!plan) {
    if (speaker) report_error(o.plan_path, plan.error());
    return kExitBadInput;
  }
  const auto plan_text = read_file(o.plan_path);
  if (!plan_text) {
    if (speaker) report_error(o.plan_path, plan_text.error());
    return kExitBadInput;
  }
  campaign::RunOptions options;
  options.out = o.out;
  options.plan_text = *plan_text;
  options.resume = o.resume;
  options.jobs = o.jobs;
  options.progress_line = speaker && !o.quiet && ::isatty(STDERR_FILENO) == 1;
  install_stop_handlers();
  const auto outcome = campaign::run_campaign(*plan, options, cluster);
  if (!outcome) {
    report_error(cluster.rank == 0 ? "" : fmt::format("rank {}", cluster.rank), outcome.error());
    // A rank that fails mid-run cannot leave the others waiting for it.
    if (cluster.rank != 0 || outcome.error().code != ErrorCode::kUsage) {
      campaign::abort_cluster(cluster, kExitBadInput);
    }
    return kExitBadInput;
  }
  if (!speaker) return kExitOk;
  if (!outcome->finished) {
    fmt::print(stderr,
               "landsite: campaign stopped by signal {} at a chunk boundary: {} of {} chunks "
               "committed in {}; run it again with --resume to continue\n",
               outcome->stop_signal, outcome->chunks_done, outcome->chunks_total, o.out);
    return 128 + outcome->stop_signal;
  }
  if (!o.quiet) {
    fmt::print("{} trials solved in {:.1f} s on {} rank(s) x {} thread(s); results in {}\n",
               outcome->trials_run, outcome->wall_s, cluster.size, o.jobs, o.out);
  }
  return kExitOk;
}

int run_campaign_command(const CampaignOptions& o) {
  const campaign::Cluster cluster = campaign::join_cluster();
  const int code = run_on_cluster(o, cluster);
  campaign::leave_cluster(cluster);
  return code;
}

}  // namespace

void register_campaign(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<CampaignOptions>();
  CLI::App* cmd = root.add_subcommand(
      "campaign",
      "runs a campaign plan (maps x landers x option sets, every method on every target) in "
      "resumable chunks, over threads and MPI ranks (mpirun / srun); writes trials.csv, "
      "summary.json, figures and report.md into --out. Exit 0 when finished, 2 on bad input, "
      "128 + N when stopped by signal N (continue with --resume)");
  cmd->add_option("plan", o->plan_path, "plan JSON (docs/campaigns.md)")->required();
  cmd->add_option("--out", o->out, "output folder: new or empty, or the campaign's with --resume")
      ->required()
      ->check(non_empty("a folder"));
  cmd->add_flag("--resume", o->resume,
                "continue the campaign in --out (same plan): committed chunks are not run again");
  cmd->add_option("--jobs", o->jobs, "threads per process, one Planner each (default: the cores)")
      ->check(CLI::Range(1U, 4096U))
      ->capture_default_str();
  cmd->add_option("--targets-per-map", o->targets_per_map,
                  "override the plan's number of targets per map (a quick look)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}));
  cmd->add_flag("--quiet", o->quiet, "no progress line, nothing printed on success");
  cmd->callback([o, &exit_code] { exit_code = run_campaign_command(*o); });
}

}  // namespace landsite::cli
