// `landsite experiment grid|table1|paper|dispersion`: the paper's hand-picked experiments, the
// whole of its Sec. IV in one run, and the price of safety under touchdown errors.
//   grid    Fig. 7: on the grid map the conforming footprint lands where its circle cannot.
//   table1  Table 1 / Fig. 8: three targets on the 20 x 20 map, drawn, with every offset.
//   paper   the Monte Carlo run, grid and table1 together, and the results document beside the
//           paper's numbers (docs/results.md, through scripts/reproduce-results).
//   dispersion  mean offset against a guaranteed probability of a safe touchdown, conforming
//           footprint and circle (docs/certificate.md section 8.5).
// Every subcommand writes its folder (--out) as a whole, only when everything succeeded.

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "experiments/dispersion.hpp"
#include "experiments/folder.hpp"
#include "experiments/hand_picked.hpp"
#include "experiments/paper_run.hpp"
#include "experiments/report_markdown.hpp"
#include "landsite/io.hpp"

namespace landsite::cli {
namespace {

namespace fs = std::filesystem;
namespace ex = experiments;

std::string default_grid_map() { return bundled_example("grid_map.json"); }

std::optional<std::vector<Method>> methods_or_report(const std::string& text) {
  auto methods = ex::parse_method_list(text);
  if (!methods) {
    report_usage(fmt::format("--methods: {}", methods.error().message()));
    return std::nullopt;
  }
  return std::move(*methods);
}

std::optional<std::uint64_t> seed_or_report(const std::string& text) {
  const auto seed = ex::parse_seed(text);
  if (!seed) {
    report_usage(fmt::format("--seed: {}", seed.error().message()));
    return std::nullopt;
  }
  return *seed;
}

bool point_or_report(const std::string& option, const std::string& text, Vec2& out) {
  const auto p = parse_point(text);
  if (!p) {
    report_usage(fmt::format("{}: '{}' is not two numbers X,Y", option, text));
    return false;
  }
  out = *p;
  return true;
}

void print_offsets(const ex::PickedTrial& t) {
  fmt::print("L = ({:g}, {:g}):", t.target.x, t.target.y);
  for (const SolveResult& r : t.results) {
    if (ex::has_pose(r.status)) {
      fmt::print("  {} {:.3f}%", to_string(r.method), r.offset_pct);
    } else {
      fmt::print("  {} {}", to_string(r.method), to_string(r.status));
    }
  }
  fmt::print("\n");
}

// ---- grid ------------------------------------------------------------------------------------

struct GridOptions {
  std::string scenario_path = default_grid_map();
  std::string target;
  std::string methods = "exact,fine,coarse,circle";
  std::string out;
};

int run_grid_command(const GridOptions& o) {
  const auto methods = methods_or_report(o.methods);
  if (!methods) return kExitBadInput;
  ex::GridConfig config;
  config.scenario_path = o.scenario_path;
  config.methods = *methods;
  if (!o.target.empty()) {
    Vec2 p;
    if (!point_or_report("--target", o.target, p)) return kExitBadInput;
    config.target = p;
  }
  if (auto err = ex::check_output_folder(o.out); !err) {
    report_error("--out", err.error());
    return kExitBadInput;
  }
  const auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;
  const auto trial = ex::run_grid(*scenario, config);
  if (!trial) {
    report_error(o.scenario_path, trial.error());
    return kExitBadInput;
  }
  if (auto err = ex::write_folder_atomically(o.out,
                                             [&](const fs::path& dir) {
                                               return ex::write_grid_files(*scenario, config,
                                                                           *trial, dir);
                                             });
      !err) {
    report_error("--out", err.error());
    return kExitBadInput;
  }
  print_offsets(*trial);
  return kExitOk;
}

// ---- table1 ----------------------------------------------------------------------------------

struct Table1Options {
  std::string scenario_path = bundled_example("paper_map.json");
  std::string methods = "exact,fine,coarse,circle";
  std::string dense = "6,8.5";
  std::string large = "4,12.5";
  std::string out;
  std::size_t search = 300;
  std::string seed = "1";
  unsigned jobs = ex::default_jobs();
};

int run_table1_command(const Table1Options& o) {
  const auto methods = methods_or_report(o.methods);
  if (!methods) return kExitBadInput;
  ex::Table1Config config;
  config.scenario_path = o.scenario_path;
  config.methods = *methods;
  config.search_trials = o.search;
  const auto seed = seed_or_report(o.seed);
  if (!seed) return kExitBadInput;
  config.seed = *seed;
  config.jobs = o.jobs;
  if (!point_or_report("--dense", o.dense, config.dense)) return kExitBadInput;
  if (!point_or_report("--large", o.large, config.large)) return kExitBadInput;
  if (auto err = ex::check_output_folder(o.out); !err) {
    report_error("--out", err.error());
    return kExitBadInput;
  }
  const auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;
  const auto table = ex::run_table1(*scenario, config);
  if (!table) {
    report_error(o.scenario_path, table.error());
    return kExitBadInput;
  }
  if (auto err = ex::write_folder_atomically(o.out,
                                             [&](const fs::path& dir) {
                                               return ex::write_table1_files(*scenario, config,
                                                                             *table, dir);
                                             });
      !err) {
    report_error("--out", err.error());
    return kExitBadInput;
  }
  for (const ex::PickedTrial& t : table->trials) {
    fmt::print("trial {} ({}): ", t.label, t.role);
    print_offsets(t);
  }
  fmt::print("{}\n", table->search_note);
  return kExitOk;
}

// ---- paper -----------------------------------------------------------------------------------

struct PaperOptions {
  std::string map_path = bundled_example("paper_map.json");
  std::string grid_path = default_grid_map();
  std::string methods = "exact,fine,coarse,circle";
  std::string out;
  std::string doc;
  std::string source_label;
  std::size_t trials = 1000;
  std::string seed = "1";
  unsigned jobs = ex::default_jobs();
};

// `to`'s folder as seen from the folder holding `doc`, with a trailing slash ("results/").
std::string link_prefix(const fs::path& doc, const fs::path& to) {
  std::error_code ec;
  const fs::path from = fs::weakly_canonical(fs::absolute(doc, ec).parent_path(), ec);
  const fs::path dest = fs::weakly_canonical(fs::absolute(to, ec), ec);
  const fs::path rel = dest.lexically_relative(from);
  return rel.empty() || rel == "." ? std::string() : rel.generic_string() + "/";
}

int run_paper_command(const PaperOptions& o) {
  const auto methods = methods_or_report(o.methods);
  if (!methods) return kExitBadInput;
  if (auto err = ex::check_output_folder(o.out); !err) {
    report_error("--out", err.error());
    return kExitBadInput;
  }
  if (!o.doc.empty()) {
    std::error_code ec;
    const fs::path parent =
        fs::path(o.doc).has_parent_path() ? fs::path(o.doc).parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec) || fs::is_directory(o.doc, ec)) {
      report_usage(
          fmt::format("--doc: '{}' cannot be written: its folder does not exist or it is "
                      "a folder",
                      o.doc));
      return kExitBadInput;
    }
  }
  const auto map = load_scenario_or_report(o.map_path);
  if (!map) return kExitBadInput;
  const auto grid_map = load_scenario_or_report(o.grid_path);
  if (!grid_map) return kExitBadInput;

  const auto seed = seed_or_report(o.seed);
  if (!seed) return kExitBadInput;
  ex::PaperConfig config;
  config.map_path = o.map_path;
  config.grid_path = o.grid_path;
  config.trials = o.trials;
  config.seed = *seed;
  config.methods = *methods;
  config.jobs = o.jobs;
  config.source_label = o.source_label;
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  const auto start = std::chrono::steady_clock::now();
  bool finished = false;
  const auto run = ex::run_paper(*map, *grid_map, config, [&](std::size_t done, std::size_t total) {
    if (!tty || finished) return;
    finished = done == total;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print(stderr, "\rMonte Carlo: {}/{} trials, {:.1f} s{}", done, total, s,
               done == total ? "\n" : "");
    std::fflush(stderr);
  });
  if (!run) {
    report_error("", run.error());
    return kExitBadInput;
  }
  if (auto err = ex::write_folder_atomically(o.out,
                                             [&](const fs::path& dir) {
                                               return ex::write_paper_files(*map, *grid_map, config,
                                                                            *run, dir);
                                             });
      !err) {
    report_error("--out", err.error());
    return kExitBadInput;
  }
  if (!o.doc.empty()) {
    const std::string md =
        ex::results_markdown(*map, *grid_map, config, *run, link_prefix(o.doc, o.out));
    if (auto err = write_file_atomically(o.doc, md); !err) {
      report_error(o.doc, err.error());
      return kExitBadInput;
    }
  }
  fmt::print("{}", ex::summary_tables_markdown(run->mc.summary));
  fmt::print("\nwritten to {}{}\n", o.out, o.doc.empty() ? "" : " and " + o.doc);
  return kExitOk;
}

// ---- dispersion ------------------------------------------------------------------------------

struct DispersionOptions {
  std::string scenario_path = bundled_example("paper_map.json");
  std::string methods = "exact,circle";
  std::string probabilities = "0.5,0.8,0.9,0.95,0.99,0.999";
  std::size_t targets = ex::DispersionConfig{}.targets;
  std::uint64_t samples = ex::DispersionConfig{}.samples;
  std::string seed = "1";
  unsigned jobs = ex::default_jobs();
  bool quick = false;
  std::string out;
  std::string doc;
  SolveSettings errors;  ///< only --sigma and --sigma-heading (error_model)
};

// --quick: a run of seconds for tests and a first look (4 targets, 3 probabilities, 2000
// samples per pose), for each of these options that was not given.
void apply_quick(const CLI::App& cmd, DispersionOptions& o) {
  if (cmd.count("--targets") == 0) o.targets = 4;
  if (cmd.count("--probabilities") == 0) o.probabilities = "0.5,0.9,0.99";
  if (cmd.count("--samples") == 0) o.samples = 2000;
}

bool dispersion_config_or_report(const DispersionOptions& o, ex::DispersionConfig& config) {
  const auto methods = methods_or_report(o.methods);
  if (!methods) return false;
  const auto seed = seed_or_report(o.seed);
  if (!seed) return false;
  const auto p = parse_numbers(o.probabilities);
  if (!p || p->empty()) {
    report_usage(fmt::format("--probabilities: '{}' is not a list of numbers", o.probabilities));
    return false;
  }
  const std::optional<ErrorModel>& model = o.errors.error_model;
  config.scenario_path = o.scenario_path;
  config.methods = *methods;
  config.seed = *seed;
  config.probabilities = *p;
  config.targets = o.targets;
  config.samples = o.samples;
  config.jobs = o.jobs;
  if (model) config.model = *model;
  if (auto err = ex::check_dispersion_config(config); !err) {
    report_usage(err.error().message());
    return false;
  }
  return true;
}

int run_dispersion_command(const CLI::App& cmd, DispersionOptions& o) {
  if (o.quick) apply_quick(cmd, o);
  ex::DispersionConfig config;
  if (!dispersion_config_or_report(o, config)) return kExitBadInput;
  if (auto err = ex::check_output_folder(o.out); !err) {
    report_error("--out", err.error());
    return kExitBadInput;
  }
  if (!o.doc.empty() && !fs::is_regular_file(o.doc)) {
    report_usage(fmt::format("--doc: '{}' is not an existing file", o.doc));
    return kExitBadInput;
  }
  const auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  const auto run = ex::run_dispersion(*scenario, config, [&](std::size_t done, std::size_t total) {
    if (!tty) return;
    fmt::print(stderr, "\rdispersion: {}/{} target solves{}", done, total,
               done == total ? "\n" : "");
    std::fflush(stderr);
  });
  if (!run) {
    report_error(o.scenario_path, run.error());
    return kExitBadInput;
  }
  if (auto err = ex::write_folder_atomically(o.out,
                                             [&](const fs::path& dir) {
                                               return ex::write_dispersion_files(*scenario, config,
                                                                                 *run, dir);
                                             });
      !err) {
    report_error("--out", err.error());
    return kExitBadInput;
  }
  if (!o.doc.empty()) {
    const auto old = read_file(o.doc);
    if (!old) {
      report_error(o.doc, old.error());
      return kExitBadInput;
    }
    const std::string section =
        ex::dispersion_markdown(*scenario, config, *run, link_prefix(o.doc, o.out));
    if (auto err = write_file_atomically(o.doc, ex::splice_dispersion_section(*old, section));
        !err) {
      report_error(o.doc, err.error());
      return kExitBadInput;
    }
  }
  fmt::print("{}", ex::dispersion_markdown(*scenario, config, *run, ""));
  fmt::print("\nwritten to {}{}\n", o.out, o.doc.empty() ? "" : " and " + o.doc);
  return kExitOk;
}

}  // namespace

void register_experiment(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "experiment",
      "the paper's experiments: grid (Fig. 7), table1 (Table 1), paper (all of Sec. "
      "IV and the results document); dispersion (offset against P(safe touchdown))");
  cmd->require_subcommand(1);

  auto g = std::make_shared<GridOptions>();
  CLI::App* grid = cmd->add_subcommand(
      "grid", "conforming footprint against its enclosing circle on a grid of small hazards");
  grid->add_option("scenario", g->scenario_path, "scenario JSON (default: the bundled grid map)");
  grid->add_option("--target", g->target, "target X,Y (default: the scenario's)");
  grid->add_option("--methods", g->methods, "comma-separated methods")->capture_default_str();
  grid->add_option("--out", g->out, "output folder, written as a whole")->required();
  grid->callback([g, &exit_code] { exit_code = run_grid_command(*g); });

  auto t = std::make_shared<Table1Options>();
  CLI::App* table1 = cmd->add_subcommand(
      "table1", "three hand-picked targets on the 20 x 20 map, drawn, with every offset");
  table1->add_option("scenario", t->scenario_path, "scenario JSON (default: the paper map)");
  table1->add_option("--methods", t->methods, "comma-separated methods")->capture_default_str();
  table1->add_option("--dense", t->dense, "trial 1: target X,Y among small hazards")
      ->capture_default_str();
  table1->add_option("--large", t->large, "trial 2: target X,Y beside a large hazard")
      ->capture_default_str();
  table1->add_option("--search", t->search, "trial 3: uniform targets searched for coarse < fine")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}))
      ->capture_default_str();
  table1->add_option("--seed", t->seed, "seed of the searched targets")->capture_default_str();
  table1->add_option("--jobs", t->jobs, "threads for the search")
      ->check(CLI::Range(1U, 4096U))
      ->capture_default_str();
  table1->add_option("--out", t->out, "output folder, written as a whole")->required();
  table1->callback([t, &exit_code] { exit_code = run_table1_command(*t); });

  auto p = std::make_shared<PaperOptions>();
  CLI::App* paper = cmd->add_subcommand(
      "paper", "Monte Carlo, grid and table1 together, and the results document");
  paper->add_option("--map", p->map_path, "the 20 x 20 map")->capture_default_str();
  paper->add_option("--grid", p->grid_path, "the grid map")->capture_default_str();
  paper->add_option("--trials", p->trials, "Monte Carlo targets")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}))
      ->capture_default_str();
  paper->add_option("--seed", p->seed, "seed of the target generator")->capture_default_str();
  paper->add_option("--methods", p->methods, "comma-separated methods")->capture_default_str();
  paper->add_option("--jobs", p->jobs, "threads, one Planner each")
      ->check(CLI::Range(1U, 4096U))
      ->capture_default_str();
  paper->add_option("--out", p->out, "output folder (figures, reports), written as a whole")
      ->required();
  paper->add_option("--doc", p->doc, "also write the results document here, linking into --out");
  paper->add_option("--source-label", p->source_label,
                    "what was built (a commit), named in the document");
  paper->callback([p, &exit_code] { exit_code = run_paper_command(*p); });

  auto d = std::make_shared<DispersionOptions>();
  CLI::App* dispersion = cmd->add_subcommand(
      "dispersion",
      "mean offset against a guaranteed probability of a safe touchdown, conforming footprint "
      "(exact) and circle, on random targets");
  dispersion->add_option("scenario", d->scenario_path, "scenario JSON (default: the paper map)");
  dispersion->add_option("--targets", d->targets, "random targets (uniform in the region)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}))
      ->capture_default_str();
  dispersion->add_option("--seed", d->seed, "seed of the targets and of the assess samples")
      ->capture_default_str();
  dispersion
      ->add_option("--probabilities", d->probabilities,
                   "guaranteed probabilities P, increasing, each in (0, 1)")
      ->capture_default_str();
  dispersion->add_option("--methods", d->methods, "comma-separated methods")->capture_default_str();
  add_solver_options(dispersion, d->errors, {"sigma", "sigma-heading"});
  dispersion->add_option("--samples", d->samples, "assess samples per pose")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{100000000}))
      ->capture_default_str();
  dispersion->add_option("--jobs", d->jobs, "threads, one Planner each")
      ->check(CLI::Range(1U, 4096U))
      ->capture_default_str();
  dispersion->add_flag("--quick", d->quick,
                       "a run of seconds: 4 targets, P = 0.5, 0.9, 0.99, 2000 samples per pose "
                       "(each unless given)");
  dispersion->add_option("--out", d->out, "output folder, written as a whole")->required();
  dispersion->add_option("--doc", d->doc,
                         "also put the results section into this Markdown file (replaced there "
                         "on a new run), linking into --out");
  dispersion->callback(
      [d, dispersion, &exit_code] { exit_code = run_dispersion_command(*dispersion, *d); });
}

}  // namespace landsite::cli
