// `landsite verify SCENARIO --pose X,Y,THETA [--json]`: the exact safety check with the true
// rotation. Exit 0 when safe (touching is safe), 1 when a lander piece overlaps a hazard.

#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "landsite/robust.hpp"
#include "landsite/verify.hpp"
#include "robust_options.hpp"

namespace landsite::cli {
namespace {

struct VerifyOptions {
  std::string scenario_path;
  std::string pose;
  bool json = false;
  ErrorOptionText error_text;
};

nlohmann::json report_json(const Pose2& pose, const VerifyReport& r) {
  nlohmann::json j;
  j["pose"] = {{"x", pose.t.x}, {"y", pose.t.y}, {"theta", pose.theta}};
  j["safe"] = r.safe;
  j["in_region"] = r.in_region;
  if (std::isfinite(r.clearance)) {
    j["clearance"] = r.clearance;
    j["nearest"] = {{"lander_piece", r.nearest_piece}, {"hazard", r.nearest_hazard}};
  } else {
    j["clearance"] = nullptr;  // no hazards at all
  }
  j["overlaps"] = nlohmann::json::array();
  for (const Overlap& o : r.overlaps) {
    j["overlaps"].push_back(
        {{"lander_piece", o.lander_piece}, {"hazard", o.hazard}, {"depth", o.depth}});
  }
  return j;
}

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
  std::optional<ErrorBounds> bounds;
  if (!finish_error_bounds(o.error_text, bounds)) return kExitBadInput;
  const auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;
  const VerifyReport r = verify(*scenario, *pose);
  if (!bounds) {
    if (o.json) {
      fmt::print("{}\n", report_json(*pose, r).dump());
    } else {
      fmt::print("{}\n", report_text(*pose, r));
    }
    return r.safe ? kExitOk : kExitNoPose;
  }
  // The robust check (docs/certificate.md "Robust poses"): the exact check in the conservative
  // scenario; the pose must also pass the plain check at its own heading.
  const VerifyReport robust = verify_robust(robust_scenario(*scenario, *bounds), *pose);
  const bool safe = r.safe && robust.safe;
  if (o.json) {
    nlohmann::json j = report_json(*pose, r);
    j["robust"] = report_json(*pose, robust);
    j["robust"].erase("pose");
    j["dispersion"] = {bounds->dispersion.a, bounds->dispersion.b,
                       bounds->dispersion.angle_rad * 180.0 / kPi};
    j["heading_error"] = bounds->heading_error_rad * 180.0 / kPi;
    j["safe"] = safe;
    fmt::print("{}\n", j.dump());
  } else {
    fmt::print("{}\nrobust (every touchdown within the error bounds): {}\n", report_text(*pose, r),
               robust.safe ? "safe" : "NOT SAFE");
    if (std::isfinite(robust.clearance)) {
      fmt::print("  robust clearance {:.6f} (lander[{}] to hazards[{}])\n", robust.clearance,
                 robust.nearest_piece, robust.nearest_hazard);
    }
  }
  return safe ? kExitOk : kExitNoPose;
}

}  // namespace

void register_verify(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<VerifyOptions>();
  CLI::App* cmd = root.add_subcommand("verify", "check a pose exactly, with the true rotation");
  cmd->add_option("scenario", o->scenario_path, "scenario JSON")->required();
  cmd->add_option("--pose", o->pose, "X,Y,THETA (theta in radians)")->required();
  cmd->add_flag("--json", o->json, "print the report as JSON");
  add_error_bound_options(cmd, o->error_text);
  cmd->callback([o, &exit_code] { exit_code = run_verify(*o); });
}

}  // namespace landsite::cli
