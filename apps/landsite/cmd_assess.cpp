// `landsite assess [SCENARIO] (--pose X,Y,THETA | --target X,Y [--method M] [solve options])
//  --sigma SX,SY[,RHO] --sigma-heading DEG [--samples N] [--seed S] [--threads T] [--json]`:
// the Monte Carlo probability of a safe touchdown under Gaussian touchdown errors, each
// sampled touchdown checked exactly, with its 95 % Wilson interval (docs/certificate.md
// "Probability of a safe touchdown").

#include <fmt/core.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "landsite/io.hpp"
#include "landsite/robust.hpp"
#include "landsite/solve.hpp"

namespace landsite::cli {
namespace {

struct AssessOptions {
  std::string scenario_path = bundled_example("paper_map.json");
  std::string pose;
  std::string target;
  std::string method = "exact";
  std::uint64_t samples = 100000;
  std::uint64_t seed = 1;
  int threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  bool json = false;
  SolveSettings settings;
};

// The solve settings for --target: the method, its options, and either error bounds or the
// model with a required probability. The model is the one being assessed: without a required
// probability the solve does not use it.
bool finish_solve_settings(AssessOptions& o) {
  if (!o.settings.min_safe_probability) o.settings.error_model.reset();
  return finish_solver_options(o.method, o.settings);
}

int run_assess(AssessOptions& o) {
  const std::optional<ErrorModel> model = o.settings.error_model;
  if (!model) {
    report_usage("assess needs the error model: --sigma SX,SY[,RHO] and/or --sigma-heading DEG");
    return kExitBadInput;
  }
  if (o.pose.empty() == o.target.empty()) {
    report_usage("give exactly one of --pose X,Y,THETA and --target X,Y");
    return kExitBadInput;
  }
  if (o.samples == 0) {
    report_usage("--samples: must be at least 1");
    return kExitBadInput;
  }
  std::optional<Pose2> pose;
  std::optional<Vec2> target;
  if (!o.pose.empty()) {
    pose = parse_pose(o.pose);
    if (!pose) {
      report_usage(fmt::format("--pose: '{}' is not three numbers X,Y,THETA", o.pose));
      return kExitBadInput;
    }
  } else {
    target = parse_point(o.target);
    if (!target) {
      report_usage(fmt::format("--target: '{}' is not two numbers X,Y", o.target));
      return kExitBadInput;
    }
    if (!finish_solve_settings(o)) return kExitBadInput;
  }
  const auto scenario = load_scenario_or_report(o.scenario_path);
  if (!scenario) return kExitBadInput;
  nlohmann::ordered_json j;
  std::string solved_text;
  if (target) {
    Planner planner(*scenario);
    const SolveResult r = planner.solve(*target, o.settings);
    j["solve"] = nlohmann::ordered_json::parse(result_to_json(r, *scenario));
    if (!r.pose) {
      fmt::print("{}\n", o.json ? j.dump() : "no safe pose to assess");
      return kExitNoPose;
    }
    pose = r.pose;
    if (std::isfinite(r.safe_probability_bound)) {
      solved_text = fmt::format(" (solved by {}, proven P(safe) >= {:.6f})", to_string(r.method),
                                r.safe_probability_bound);
    } else {
      solved_text = fmt::format(" (solved by {})", to_string(r.method));
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const Assessment a = assess(*scenario, *pose, *model, o.samples, o.seed, o.threads);
  const double time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    j["pose"] = {{"x", pose->t.x}, {"y", pose->t.y}, {"theta", pose->theta}};
    j["p_safe"] = a.p_safe;
    j["ci_low"] = a.ci_low;
    j["ci_high"] = a.ci_high;
    j["samples"] = a.samples;
    j["safe"] = a.safe;
    j["seed"] = o.seed;
    j["sigma"] = {model->sx, model->sy, model->rho};
    j["sigma_heading"] = degrees_of(model->sigma_heading_rad);
    j["time_ms"] = time_ms;
    fmt::print("{}\n", j.dump());
  } else {
    fmt::print(
        "pose x = {:g}, y = {:g}, theta = {:g} rad{}\n  P(safe) = {:.6f}, 95 % interval "
        "[{:.6f}, {:.6f}] ({} of {} sampled touchdowns safe, seed {})\n",
        pose->t.x, pose->t.y, pose->theta, solved_text, a.p_safe, a.ci_low, a.ci_high, a.safe,
        a.samples, o.seed);
  }
  return kExitOk;
}

}  // namespace

void register_assess(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<AssessOptions>();
  CLI::App* cmd =
      root.add_subcommand("assess", "probability of a safe touchdown under Gaussian errors");
  cmd->add_option("scenario", o->scenario_path, "scenario JSON (default: the bundled example)");
  cmd->add_option("--pose", o->pose, "the pose to assess X,Y,THETA (theta in radians)")
      ->check(non_empty("X,Y,THETA"));
  cmd->add_option("--target", o->target, "solve for this target X,Y, then assess the pose")
      ->check(non_empty("X,Y"));
  add_method_option(cmd, o->method);
  cmd->add_option("--samples", o->samples, "number of sampled touchdowns")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the sampled errors")->capture_default_str();
  cmd->add_option("--threads", o->threads, "threads (the estimate does not depend on it)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--json", o->json, "print the estimate as JSON");
  // The solve options, with --sigma/--sigma-heading (the model assessed) among them.
  add_solver_options(cmd, o->settings);
  cmd->callback([o, &exit_code] { exit_code = run_assess(*o); });
}

}  // namespace landsite::cli
