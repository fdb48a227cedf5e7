// `landsite export-miqp [SCENARIO] --target X,Y --method fine|coarse --reference-angle DEG
// -o FILE.lp`: the paper's MIQP (Eq. 13) at one reference angle in CPLEX LP format, so that
// Gurobi, CPLEX, SCIP or any MIQP solver reading LP files can solve the problem that methods
// fine and coarse solve by branch and bound.

#include <fmt/core.h>

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "landsite/io.hpp"
#include "landsite/solve.hpp"
#include "miqp/lp_export.hpp"
#include "miqp/miqp_solver.hpp"

namespace landsite::cli {
namespace {

struct ExportOptions {
  std::string scenario_path = bundled_example("paper_map.json");
  std::string target;
  std::string method = "fine";
  std::string output;
  std::string axes = "paper";
  std::string constraint_form = "paper";
  double reference_angle_deg = 0.0;
  MiqpSettings miqp;
  bool all_hazards = false;
  SolveSettings settings;
};

int run_export(ExportOptions& o) {
  if (o.method != "fine" && o.method != "coarse") {
    report_usage(fmt::format("--method: '{}' is not fine or coarse", o.method));
    return kExitBadInput;
  }
  o.settings.method = o.method == "fine" ? Method::kFine : Method::kCoarse;
  if (o.axes != "paper" && o.axes != "complete") {
    report_usage(fmt::format("--axes: '{}' is not paper or complete", o.axes));
    return kExitBadInput;
  }
  o.miqp.complete_axes = o.axes == "complete";
  if (o.constraint_form != "paper" && o.constraint_form != "vertex") {
    report_usage(fmt::format("--constraint-form: '{}' is not paper or vertex", o.constraint_form));
    return kExitBadInput;
  }
  o.miqp.vertex_form = o.constraint_form == "vertex";
  o.settings.miqp = o.miqp;
  std::optional<Vec2> target;
  if (!o.target.empty()) {
    target = parse_point(o.target);
    if (!target) {
      report_usage(fmt::format("--target: '{}' is not two numbers X,Y", o.target));
      return kExitBadInput;
    }
  }
  const auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;
  if (!target) target = scenario->target;
  if (!target) {
    report_usage(
        fmt::format("{}: no target: the scenario has none; give --target X,Y", o.scenario_path));
    return kExitBadInput;
  }
  // Hazards farther than the lander's radius from the region cannot touch it (docs/miqp.md
  // "Export"); --all-hazards keeps every one, the faithful size.
  const MiqpExport exported = export_instance(*scenario, *target, o.settings,
                                              o.reference_angle_deg * kPi / 180.0, o.all_hazards);
  const MiqpInstance& instance = exported.instance;
  const std::string title =
      fmt::format("scenario {} ({}), target ({:.17g}, {:.17g}); {} of {} hazards{}",
                  o.scenario_path, scenario->name.empty() ? "unnamed" : scenario->name, target->x,
                  target->y, exported.hazards, scenario->hazards.size(),
                  o.all_hazards ? "" : " (those within the lander's radius of the region)");
  const std::string text = to_cplex_lp(instance, title);
  // FORMATS.md: nothing is written unless the command succeeds in full (atomic write).
  if (auto err = write_file_atomically(o.output, text); !err) {
    report_error(o.output, err.error());
    return kExitBadInput;
  }
  fmt::print("{}: {} variables ({} binary), {} rows of Eq. 10c, {} of Eq. 10d; {} of {} hazards\n",
             o.output, 3 + instance.binaries.size(), instance.binaries.size(), instance.rows.size(),
             instance.pairs.size(), exported.hazards, scenario->hazards.size());
  return kExitOk;
}

}  // namespace

void register_export_miqp(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = root.add_subcommand(
      "export-miqp", "write the paper's MIQP (Eq. 13) at one reference angle as a CPLEX LP file");
  cmd->add_option("scenario", o->scenario_path, "scenario JSON (default: the bundled example)");
  cmd->add_option("--target", o->target, "desired landing location X,Y (default: the file's)")
      ->check([](const std::string& v) { return v.empty() ? "is empty, not X,Y" : std::string(); });
  cmd->add_option("--method", o->method, "search set: fine or coarse")->capture_default_str();
  cmd->add_option("--reference-angle", o->reference_angle_deg, "theta_R/S in degrees")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output, "the LP file to write")->required();
  cmd->add_option("--reference-angles", o->miqp.reference_angles,
                  "N: attitude bounds +/- 180/N degrees")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  cmd->add_option("--big-m", o->miqp.big_m, "big-M D_i (default D_sr)")->check(positive_number());
  cmd->add_option("--axes", o->axes, "paper, or complete (adds lander normals)")
      ->capture_default_str();
  cmd->add_option("--constraint-form", o->constraint_form, "paper or vertex")
      ->capture_default_str();
  cmd->add_flag("--all-hazards", o->all_hazards,
                "write every hazard, also those that cannot touch the lander in the region");
  cmd->callback([o, &exit_code] { exit_code = run_export(*o); });
}

}  // namespace landsite::cli
