// `landsite verify SCENARIO --pose X,Y,THETA [--json]`: the exact safety check with the true
// rotation. Exit 0 when safe (touching is safe), 1 when a lander piece overlaps a hazard.

#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "landsite/io.hpp"
#include "landsite/verify.hpp"

namespace landsite::cli {
namespace {

struct VerifyOptions {
  std::string scenario_path;
  std::string pose;
  bool json = false;
};

std::string report_text(const Pose2& pose, const VerifyReport& r) {
  std::string s = fmt::format("pose x = {:g}, y = {:g}, theta = {:g} rad: {}", pose.t.x, pose.t.y,
                              pose.theta, r.safe ? "safe" : "OVERLAPS");
  if (!r.in_region) s += " (F is outside the region)";
  if (std::isfinite(r.clearance)) {
    s += fmt::format("\n  clearance {:.6f} (lander[{}] to hazards[{}])", r.clearance,
                     r.nearest_piece, r.nearest_hazard);
  }
  for (const Overlap& o : r.overlaps) {
    s += fmt::format("\n  lander[{}] overlaps hazards[{}] by {:.6f}", o.lander_piece, o.hazard,
                     o.depth);
  }
  return s;
}

int run_verify(const VerifyOptions& o) {
  const auto pose = parse_pose(o.pose);
  if (!pose) {
    report_usage(fmt::format("--pose: '{}' is not three numbers X,Y,THETA", o.pose));
    return kExitBadInput;
  }
  const auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;
  const VerifyReport r = verify(*scenario, *pose);
  if (o.json) {
    fmt::print("{}\n", verify_to_json(*pose, r));
  } else {
    fmt::print("{}\n", report_text(*pose, r));
  }
  return r.safe ? kExitOk : kExitNoPose;
}

}  // namespace

void register_verify(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<VerifyOptions>();
  CLI::App* cmd = root.add_subcommand("verify", "check a pose exactly, with the true rotation");
  cmd->add_option("scenario", o->scenario_path, "scenario JSON")->required();
  cmd->add_option("--pose", o->pose, "X,Y,THETA (theta in radians)")->required();
  cmd->add_flag("--json", o->json, "print the report as JSON");
  cmd->callback([o, &exit_code] { exit_code = run_verify(*o); });
}

}  // namespace landsite::cli
