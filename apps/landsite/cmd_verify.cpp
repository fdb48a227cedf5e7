// `landsite verify SCENARIO --pose X,Y,THETA [--json]`: the exact safety check with the true
// rotation. Exit 0 when safe (touching is safe), 1 when a lander piece overlaps a hazard.

#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "landsite/io.hpp"
#include "landsite/robust.hpp"
#include "landsite/verify.hpp"

namespace landsite::cli {
namespace {

struct VerifyOptions {
  std::string scenario_path;
  std::string pose;
  bool json = false;
  SolveSettings errors;  ///< only --dispersion and --heading-error (error_bounds)
};

// "lander[0] ... hazards[3]", with " (convex piece 5)" when the shape was decomposed.
std::string piece_name(const char* list, std::size_t user, std::size_t piece, bool decomposed) {
  return decomposed ? fmt::format("{}[{}] (convex piece {})", list, user, piece)
                    : fmt::format("{}[{}]", list, user);
}

std::string report_text(const Pose2& pose, const VerifyReport& r, const Scenario& sc) {
  const bool hazards_split =
      sc.hazards.size() != sc.hazard_shapes.size() && !sc.hazard_shapes.empty();
  const bool lander_split =
      sc.lander.size() != sc.lander_shapes.size() && !sc.lander_shapes.empty();
  const auto lander = [&](std::size_t k) {
    return piece_name("lander", sc.lander_shape_of_piece(k), k, lander_split);
  };
  const auto hazard = [&](std::size_t k) {
    return piece_name("hazards", sc.hazard_of_piece(k), k, hazards_split);
  };
  std::string s = fmt::format("pose x = {:g}, y = {:g}, theta = {:g} rad: {}", pose.t.x, pose.t.y,
                              pose.theta, r.safe ? "safe" : "OVERLAPS");
  if (!r.in_region) s += " (F is outside the region)";
  if (std::isfinite(r.clearance)) {
    s += fmt::format("\n  clearance {:.6f} ({} to {})", r.clearance, lander(r.nearest_piece),
                     hazard(r.nearest_hazard));
  }
  for (const Overlap& o : r.overlaps) {
    s += fmt::format("\n  {} overlaps {} by {:.6f}", lander(o.lander_piece), hazard(o.hazard),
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
  const std::optional<ErrorBounds>& bounds = o.errors.error_bounds;
  const auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;
  const VerifyReport r = verify(*scenario, *pose);
  if (!bounds) {
    if (o.json) {
      fmt::print("{}\n", verify_to_json(*pose, r, *scenario));
    } else {
      fmt::print("{}\n", report_text(*pose, r, *scenario));
    }
    return r.safe ? kExitOk : kExitNoPose;
  }
  // The robust check (docs/certificate.md "Robust poses"): the exact check in the conservative
  // scenario; the pose must also pass the plain check at its own heading.
  const VerifyReport robust = verify_robust(robust_scenario(*scenario, *bounds), *pose);
  const bool safe = r.safe && robust.safe;
  if (o.json) {
    nlohmann::json j = nlohmann::json::parse(verify_to_json(*pose, r, *scenario));
    j["robust"] = nlohmann::json::parse(verify_to_json(*pose, robust, *scenario));
    j["robust"].erase("pose");
    j["dispersion"] = {bounds->dispersion.a, bounds->dispersion.b,
                       degrees_of(bounds->dispersion.angle_rad)};
    j["heading_error"] = degrees_of(bounds->heading_error_rad);
    j["safe"] = safe;
    fmt::print("{}\n", j.dump());
  } else {
    fmt::print("{}\nrobust (every touchdown within the error bounds): {}\n",
               report_text(*pose, r, *scenario), robust.safe ? "safe" : "NOT SAFE");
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
  add_solver_options(cmd, o->errors, {"dispersion", "heading-error"});
  cmd->callback([o, &exit_code] { exit_code = run_verify(*o); });
}

}  // namespace landsite::cli
