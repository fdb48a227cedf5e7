// `landsite solve [SCENARIO] [--target X,Y | --targets FILE] [--method M] [--json] [--svg FILE]`:
// the safe pose closest to each target, one result record per target (FORMATS.md).

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "landsite/frontend.hpp"
#include "landsite/io.hpp"
#include "landsite/render.hpp"
#include "landsite/solve.hpp"
#include "solve/reference_planner.hpp"

namespace landsite::cli {
namespace {

struct SolveOptions {
  std::string scenario_path = bundled_example("paper_map.json");
  std::string target;
  std::string targets_path;
  std::string method = "exact";
  std::string svg_path;
  std::string geojson_path;
  std::vector<std::string> hazard_files;
  bool json = false;
  SolveSettings settings;
  bool no_index = false;  // the tests' reference: scan every hazard
};

// Fills the settings that need checking beyond CLI11's validators; returns false after
// reporting a usage error.
bool finish_settings(SolveOptions& o) {
  if (!finish_solver_options(o.method, o.settings)) return false;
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
  const std::vector<std::filesystem::path> layers(o.hazard_files.begin(), o.hazard_files.end());
  auto scenario = load_scenario_or_report(o.scenario_path, layers);
  if (!scenario) return kExitBadInput;
  const auto targets = collect_targets(o, *scenario);
  if (!targets) return kExitBadInput;
  if (!o.svg_path.empty() && targets->size() != 1) {
    report_usage("--svg draws one landing: use it with a single target");
    return kExitBadInput;
  }
  if (!o.geojson_path.empty() && targets->size() != 1) {
    report_usage("--geojson writes one landing: use it with a single target");
    return kExitBadInput;
  }
  Planner planner =
      o.no_index ? make_scanning_planner(std::move(*scenario)) : Planner(std::move(*scenario));
  int exit_code = kExitOk;
  std::optional<SolveResult> last;
  for (Vec2 target : *targets) {
    SolveResult r = solve_record(planner, target, o.settings);
    if (!r.pose) exit_code = kExitNoPose;
    if (o.json) {
      fmt::print("{}\n", result_to_json(r, planner.scenario()));
    } else {
      fmt::print("{}\n", result_to_text(r, planner.scenario()));
    }
    std::fflush(stdout);
    last = std::move(r);
  }
  // FORMATS.md: nothing is written to an output file unless the command succeeds in full.
  if (!o.svg_path.empty() && exit_code == kExitOk) {
    RenderOptions ro;
    ro.target = last->target;
    ro.poses.push_back(
        {*last->pose, std::string(to_string(last->method)), true, method_info(last->method).rgb});
    if (auto err = render_to_file(planner.scenario(), ro, o.svg_path); !err) {
      report_error(o.svg_path, err.error());
      return kExitBadInput;
    }
  }
  if (!o.geojson_path.empty() && exit_code == kExitOk) {
    if (auto err =
            write_file_atomically(o.geojson_path, result_to_geojson(*last, planner.scenario()));
        !err) {
      report_error(o.geojson_path, err.error());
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
  add_method_option(cmd, o->method);
  cmd->add_flag("--json", o->json, "print result records as JSON (JSON Lines with --targets)");
  cmd->add_option("--svg", o->svg_path, "also draw the landing into this SVG/PNG/PDF file")
      ->check(non_empty("a file name"));
  cmd->add_option("--geojson", o->geojson_path,
                  "also write the landing as GeoJSON (target, F, placed footprint pieces)")
      ->check(non_empty("a file name"));
  cmd->add_option("--hazards", o->hazard_files,
                  "add the polygons of a GIS layer (GeoJSON, Shapefile, GeoPackage) as hazards; "
                  "repeatable")
      ->check(non_empty("a file name"));
  add_solver_options(cmd, o->settings);
  cmd->add_flag("--no-index", o->no_index,
                "scan every hazard instead of the spatial index (the tests' reference)");
  cmd->callback([o, &exit_code] { exit_code = run_solve(*o); });
}

}  // namespace landsite::cli
