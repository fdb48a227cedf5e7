// `landsite solve [SCENARIO] [--target X,Y | --targets FILE] [--method M] [--json] [--svg FILE]`:
// the safe pose closest to each target, one result record per target (FORMATS.md).

#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "landsite/io.hpp"
#include "landsite/render.hpp"
#include "landsite/solve.hpp"
#include "robust_options.hpp"

namespace landsite::cli {
namespace {

struct SolveOptions {
  std::string scenario_path = LANDSITE_DEFAULT_SCENARIO;
  std::string target;
  std::string targets_path;
  std::string method = "exact";
  std::string svg_path;
  bool json = false;
  SolveSettings settings;
  SolverOptionText solver_text;
  ErrorOptionText error_text;
};

std::string describe(const SolveResult& r, const Scenario& s) {
  std::string line = fmt::format("target ({:g}, {:g}): {} [{}]", r.target.x, r.target.y,
                                 to_string(r.status), to_string(r.method));
  if (r.pose) {
    line += fmt::format(
        "\n  pose      x = {:.6f}, y = {:.6f}, theta = {:.6f} rad ({:.3f} deg)"
        "\n  offset    {:.6f} ({:.3f} % of D_sr = {:g})"
        "\n  clearance {:.6f}",
        r.pose->t.x, r.pose->t.y, r.pose->theta, r.pose->theta * 180.0 / kPi, r.offset,
        r.offset_pct, s.d_sr(), r.clearance);
  } else {
    line += "\n  no safe pose";
  }
  if (std::isfinite(r.bound)) line += fmt::format("\n  bound     {:.6f}", r.bound);
  if (r.error_bounds) {
    const ErrorBounds& e = *r.error_bounds;
    line += fmt::format("\n  robust    ellipse {:g} x {:g} at {:g} deg, heading +/- {:g} deg",
                        e.dispersion.a, e.dispersion.b, e.dispersion.angle_rad * 180.0 / kPi,
                        e.heading_error_rad * 180.0 / kPi);
  }
  if (std::isfinite(r.safe_probability_bound)) {
    line += fmt::format("\n  P(safe) >= {:.6f} (proven)", r.safe_probability_bound);
  }
  for (std::size_t i = 0; i < r.counter_count; ++i) {
    line += fmt::format("\n  {:<9} {:g}", r.counters[i].name, r.counters[i].value);
  }
  for (std::size_t i = 0; i < r.alternatives.size(); ++i) {
    const Alternative& a = r.alternatives[i];
    line += fmt::format("\n  alternative {}: x = {:.6f}, y = {:.6f}, theta = {:.6f}, offset {:.6f}",
                        i + 1, a.pose.t.x, a.pose.t.y, a.pose.theta, a.offset);
  }
  line += fmt::format("\n  time      {:.3f} ms", r.time_ms);
  return line;
}

// Landing errors: bounds (robust poses), or a model with a required probability.
bool finish_error_options(SolveOptions& o) {
  if (!finish_error_bounds(o.error_text, o.settings.error_bounds)) return false;
  std::optional<ErrorModel> model;
  if (!finish_error_model(o.error_text, model)) return false;
  if (model && !o.error_text.min_safe_probability) {
    report_usage("--sigma/--sigma-heading on solve need --min-safe-probability");
    return false;
  }
  return finish_safe_probability(o.error_text, model, o.settings);
}

// Fills the settings that need checking beyond CLI11's validators; returns false after
// reporting a usage error.
bool finish_settings(SolveOptions& o) {
  const auto method = parse_method(o.method);
  if (!method) {
    report_usage(fmt::format("--method: unknown method '{}' (sweep, exact, fine, coarse, circle)",
                             o.method));
    return false;
  }
  o.settings.method = *method;
  if (!finish_solver_options(o.solver_text, o.settings)) return false;
  if (!finish_error_options(o)) return false;
  if (!o.target.empty() && !o.targets_path.empty()) {
    report_usage("--target and --targets exclude each other");
    return false;
  }
  return true;
}

// The targets to solve: --target, else --targets FILE, else the scenario's own.
std::optional<std::vector<Vec2>> collect_targets(const SolveOptions& o, const Scenario& s) {
  if (!o.target.empty()) {
    const auto p = parse_point(o.target);
    if (!p) {
      report_usage(fmt::format("--target: '{}' is not two numbers X,Y", o.target));
      return std::nullopt;
    }
    return std::vector<Vec2>{*p};
  }
  if (!o.targets_path.empty()) {
    auto targets = load_targets(o.targets_path);
    if (!targets) {
      report_error(o.targets_path, targets.error());
      return std::nullopt;
    }
    return std::move(*targets);
  }
  if (s.target) return std::vector<Vec2>{*s.target};
  report_usage(
      fmt::format("{}: no target: the scenario has none; give --target X,Y or --targets FILE",
                  o.scenario_path));
  return std::nullopt;
}

int run_solve(SolveOptions& o) {
  if (!finish_settings(o)) return kExitBadInput;
  const auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;
  const auto targets = collect_targets(o, *scenario);
  if (!targets) return kExitBadInput;
  if (!o.svg_path.empty() && targets->size() != 1) {
    report_usage("--svg draws one landing: use it with a single target");
    return kExitBadInput;
  }
  Planner planner(*scenario);
  int exit_code = kExitOk;
  std::optional<SolveResult> last;
  for (Vec2 target : *targets) {
    SolveResult r = planner.solve(target, o.settings);
    if (!r.pose) exit_code = kExitNoPose;
    if (o.json) {
      fmt::print("{}\n", result_to_json(r, planner.scenario()));
    } else {
      fmt::print("{}\n", describe(r, planner.scenario()));
    }
    std::fflush(stdout);
    last = std::move(r);
  }
  // FORMATS.md: nothing is written to an output file unless the command succeeds in full.
  if (!o.svg_path.empty() && exit_code == kExitOk) {
    RenderOptions ro;
    ro.target = last->target;
    ro.poses.push_back({*last->pose, std::string(to_string(last->method)), true, 0x1f5fd6});
    if (auto err = render_to_file(planner.scenario(), ro, o.svg_path)) {
      report_error(o.svg_path, *err);
      return kExitBadInput;
    }
  }
  return exit_code;
}

}  // namespace

void register_solve(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<SolveOptions>();
  CLI::App* cmd = root.add_subcommand("solve", "the safe landing pose closest to each target");
  cmd->add_option("scenario", o->scenario_path, "scenario JSON (default: the bundled example)");
  cmd->add_option("--target", o->target, "desired landing location X,Y (overrides the file's)")
      ->check(non_empty("X,Y"));
  cmd->add_option("--targets", o->targets_path, "CSV of targets x,y: one record per line")
      ->check(non_empty("a file name"));
  cmd->add_option("--method", o->method, "sweep, exact, fine, coarse or circle")
      ->capture_default_str();
  cmd->add_option("--headings", o->settings.headings, "sweep: number of evenly spaced headings")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print result records as JSON (JSON Lines with --targets)");
  cmd->add_option("--svg", o->svg_path, "also draw the landing into this SVG/PNG/PDF file")
      ->check(non_empty("a file name"));
  cmd->add_option("--alternatives", o->settings.alternatives, "also report K ranked backups")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--separation", o->settings.separation, "minimum distance between ranked poses")
      ->check(CLI::NonNegativeNumber);
  add_solver_options(cmd, o->settings, o->solver_text, "seconds per target");
  add_error_bound_options(cmd, o->error_text);
  add_error_model_options(cmd, o->error_text);
  cmd->add_option(
      "--min-safe-probability", o->error_text.min_safe_probability,
      "with --sigma/--sigma-heading: the closest pose proven safe with this probability");
  cmd->callback([o, &exit_code] { exit_code = run_solve(*o); });
}

}  // namespace landsite::cli
