// `landsite montecarlo [SCENARIO] --trials N --seed S --methods M,... --out DIR [--jobs J]
//  [--sigma SX,SY[,RHO] --sigma-heading DEG]`: the paper's Monte Carlo experiment (Sec. IV.C):
// uniform random targets, each solved by every method; with the error model, one touchdown
// error per trial applied to every pose and the actual touchdown checked exactly
// (docs/certificate.md section 8.5). Writes trials.csv, summary.json, the figures and report.md
// into DIR, all or nothing.

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "experiments/folder.hpp"
#include "experiments/montecarlo.hpp"
#include "experiments/montecarlo_report.hpp"
#include "experiments/report_markdown.hpp"
#include "landsite/solve.hpp"

namespace landsite::cli {
namespace {

struct MonteCarloOptions {
  std::string scenario_path = bundled_example("paper_map.json");
  std::string methods = "exact,fine,coarse,circle";
  std::string out;
  std::size_t trials = 1000;
  std::string seed = "1";
  unsigned jobs = experiments::default_jobs();
  std::size_t draw = 8;
  bool quiet = false;
  SolveSettings settings;
};

// A one-line bar, redrawn in place; only on a terminal, so that logs and pipes stay clean.
class ProgressBar {
 public:
  ProgressBar() : enabled_(::isatty(STDERR_FILENO) == 1), start_(Clock::now()) {}
  void update(std::size_t done, std::size_t total) {
    if (!enabled_ || total == 0 || finished_) return;
    finished_ = done == total;
    constexpr int kWidth = 40;
    const int filled = static_cast<int>(kWidth * done / total);
    const double s = std::chrono::duration<double>(Clock::now() - start_).count();
    fmt::print(stderr, "\r[{}{}] {}/{} trials, {:.1f} s", std::string(filled, '#'),
               std::string(kWidth - filled, '.'), done, total, s);
    if (done == total) fmt::print(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool finished_ = false;
  Clock::time_point start_;
};

int run_montecarlo(MonteCarloOptions& o) {
  const auto methods = experiments::parse_method_list(o.methods);
  if (!methods) {
    report_usage(fmt::format("--methods: {}", methods.error().message()));
    return kExitBadInput;
  }
  const auto seed = experiments::parse_seed(o.seed);
  if (!seed) {
    report_usage(fmt::format("--seed: {}", seed.error().message()));
    return kExitBadInput;
  }
  // --sigma/--sigma-heading: one touchdown error per trial. The solves use the model only to
  // guarantee --min-safe-probability.
  const std::optional<ErrorModel> touchdown_errors = o.settings.error_model;
  if (!o.settings.min_safe_probability) o.settings.error_model.reset();
  if (!finish_solver_options(*methods, o.settings)) return kExitBadInput;
  // Checked before the trials run: a bad --out is found in milliseconds, not after minutes.
  if (auto err = experiments::check_output_folder(o.out); !err) {
    report_error("--out", err.error());
    return kExitBadInput;
  }
  const auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;

  experiments::MonteCarloConfig config;
  config.scenario_path = o.scenario_path;
  config.trials = o.trials;
  config.seed = *seed;
  config.methods = *methods;
  config.settings = o.settings;
  config.jobs = o.jobs;
  config.drawn_trials = o.draw;
  config.touchdown_errors = touchdown_errors;
  ProgressBar bar;
  const auto run = experiments::run_monte_carlo(
      *scenario, config, [&bar](std::size_t done, std::size_t total) { bar.update(done, total); });
  if (!run) {
    report_error("", run.error());
    return kExitBadInput;
  }
  if (auto err = experiments::write_folder_atomically(o.out,
                                                      [&](const std::filesystem::path& dir) {
                                                        return experiments::write_monte_carlo_files(
                                                            *scenario, config, *run, dir);
                                                      });
      !err) {
    report_error("--out", err.error());
    return kExitBadInput;
  }
  if (!o.quiet) {
    fmt::print("{}", experiments::summary_tables_markdown(run->summary));
    if (run->touchdowns) {
      fmt::print("\n{}",
                 experiments::touchdown_table_markdown(*run->touchdowns, run->touchdown_summary));
    }
    fmt::print("\n{} trials x {} methods in {:.1f} s on {} threads; written to {}\n", o.trials,
               methods->size(), run->wall_s, o.jobs, o.out);
  }
  // Trials without a pose are measurements of the methods, not a failure of the command.
  return kExitOk;
}

}  // namespace

void register_montecarlo(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<MonteCarloOptions>();
  CLI::App* cmd = root.add_subcommand(
      "montecarlo",
      "uniform random targets solved by every method (paper Sec. IV.C); writes trials.csv, "
      "summary.json, figures and report.md into --out. Exit 0 once everything is written (trials "
      "without a pose are results, not errors), 2 on bad input");
  cmd->add_option("scenario", o->scenario_path, "scenario JSON (default: the bundled paper map)");
  cmd->add_option("--trials", o->trials, "number of random targets")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the target generator (mt19937_64)")
      ->capture_default_str();
  add_methods_option(cmd, o->methods);
  cmd->add_option("--out", o->out, "output folder, written as a whole when the run succeeds")
      ->required();
  cmd->add_option("--jobs", o->jobs, "threads, one Planner each (default: the cores)")
      ->check(CLI::Range(1U, 4096U))
      ->capture_default_str();
  cmd->add_option("--draw", o->draw, "draw at most this many telling trials (cf. Fig. 8)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1000}))
      ->capture_default_str();
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  // The settings of `landsite solve`, each for the methods of the run that honour it; among
  // them --sigma/--sigma-heading: one touchdown error per trial, drawn with --seed, applied to
  // every method's pose.
  add_solver_options(cmd, o->settings);
  cmd->callback([o, &exit_code] { exit_code = run_montecarlo(*o); });
}

}  // namespace landsite::cli
