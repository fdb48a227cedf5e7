// `landsite render SCENARIO [--pose X,Y,THETA] [--target X,Y] -o FILE`: a picture of the map,
// the target and a footprint (.svg, .png or .pdf).

#include <fmt/core.h>

#include <memory>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "landsite/render.hpp"

namespace landsite::cli {
namespace {

struct RenderCommandOptions {
  std::string scenario_path;
  std::string pose;
  std::string target;
  std::string output;
  bool pieces = false;
};

int run_render(const RenderCommandOptions& o) {
  RenderOptions ro;
  ro.show_pieces = o.pieces;
  if (!o.pose.empty()) {
    const auto pose = parse_pose(o.pose);
    if (!pose) {
      report_usage(fmt::format("--pose: '{}' is not three numbers X,Y,THETA", o.pose));
      return kExitBadInput;
    }
    ro.poses.push_back({*pose, "", true, 0x1f5fd6});
  }
  if (!o.target.empty()) {
    const auto target = parse_point(o.target);
    if (!target) {
      report_usage(fmt::format("--target: '{}' is not two numbers X,Y", o.target));
      return kExitBadInput;
    }
    ro.target = *target;
  }
  const auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;
  if (!ro.target) ro.target = scenario->target;
  if (auto err = render_to_file(*scenario, ro, o.output); !err) {
    report_error(o.output, err.error());
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

void register_render(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd = root.add_subcommand("render", "draw the map, a target and a footprint");
  cmd->add_option("scenario", o->scenario_path, "scenario JSON")->required();
  cmd->add_option("--pose", o->pose, "footprint pose X,Y,THETA (theta in radians)")
      ->check(non_empty("X,Y,THETA"));
  cmd->add_option("--target", o->target, "target X,Y (default: the scenario's)")
      ->check(non_empty("X,Y"));
  cmd->add_option("-o,--output", o->output, "output file: .svg, .png or .pdf")->required();
  cmd->add_flag("--pieces", o->pieces,
                "also draw the convex pieces that non-convex hazards and lander pieces were "
                "decomposed into");
  cmd->callback([o, &exit_code] { exit_code = run_render(*o); });
}

}  // namespace landsite::cli
