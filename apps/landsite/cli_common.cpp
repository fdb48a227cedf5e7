#include "cli_common.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <vector>

namespace landsite::cli {

std::optional<std::vector<double>> parse_numbers(std::string_view text) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string_view field = text.substr(start, comma - start);
    while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
    while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
    if (!field.empty() && field.front() == '+') field.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (field.empty() || ec != std::errc() || end != field.data() + field.size() ||
        !std::isfinite(v)) {
      return std::nullopt;
    }
    values.push_back(v);
    start = comma + 1;
  }
  return values;
}

void report_error(std::string_view file, const Error& error) {
  if (file.empty()) {
    fmt::print(stderr, "landsite: error: {}\n", error.message());
  } else {
    fmt::print(stderr, "landsite: error: {}: {}\n", file, error.message());
  }
}

void report_usage(std::string_view message) {
  fmt::print(stderr, "landsite: error: {}\n", message);
}

std::optional<Scenario> load_scenario_or_report(const std::string& path) {
  auto loaded = load_scenario(path);
  if (!loaded) {
    report_error(path, loaded.error());
    return std::nullopt;
  }
  for (const std::string& w : loaded->warnings) {
    fmt::print(stderr, "landsite: warning: {}: {}\n", path, w);
  }
  return std::move(loaded->scenario);
}

CLI::Validator non_empty(std::string what) {
  return CLI::Validator(
      [what](std::string& v) { return v.empty() ? "is empty, not " + what : std::string(); }, "",
      "non-empty");
}

void add_solver_options(CLI::App* cmd, SolveSettings& settings, SolverOptionText& text,
                        const std::string& time_limit_help) {
  cmd->add_option("--time-limit", settings.time_limit_s, time_limit_help)
      ->check(CLI::PositiveNumber);
  cmd->add_option("--tolerance", settings.tolerance, "optimality tolerance, fraction of D_sr")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--margin", settings.margin, "grow every hazard by this distance")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--footprint-radius", settings.footprint_radius,
                  "circle: radius (default: the lander's enclosing radius)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-index", text.no_index, "scan every hazard instead of the spatial index");
  cmd->add_option("--reference-angles", settings.miqp.reference_angles,
                  "fine/coarse: number of reference angles theta_R/S")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  cmd->add_option("--reference-angle", settings.miqp.reference_angle_deg,
                  "fine/coarse: solve this reference angle (degrees) only");
  cmd->add_option("--iteration-factor", settings.miqp.iteration_factor,
                  "fine/coarse: Lambda = factor x tree depth")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--zeta", settings.miqp.zeta, "fine/coarse: iteration reduction factor")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--tau", settings.miqp.tau, "fine/coarse: feasibility tolerance")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--big-m", settings.miqp.big_m, "fine/coarse: big-M D_i (default D_sr)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--axes", text.axes, "fine/coarse: paper, or complete (adds lander normals)")
      ->capture_default_str();
  cmd->add_flag("--prune", settings.miqp.prune,
                "fine/coarse: drop hazard pairs that cannot touch the lander near the target");
  cmd->add_option("--constraint-form", text.constraint_form, "fine/coarse: paper or vertex")
      ->capture_default_str();
}

bool finish_solver_options(const SolverOptionText& text, SolveSettings& settings) {
  if (text.axes != "paper" && text.axes != "complete") {
    report_usage(fmt::format("--axes: '{}' is not paper or complete", text.axes));
    return false;
  }
  if (text.constraint_form != "paper" && text.constraint_form != "vertex") {
    report_usage(
        fmt::format("--constraint-form: '{}' is not paper or vertex", text.constraint_form));
    return false;
  }
  settings.miqp.complete_axes = text.axes == "complete";
  settings.miqp.vertex_form = text.constraint_form == "vertex";
  settings.use_index = !text.no_index;
  return true;
}

std::optional<Vec2> parse_point(std::string_view text) {
  const auto v = parse_numbers(text);
  if (!v || v->size() != 2) return std::nullopt;
  return Vec2{(*v)[0], (*v)[1]};
}

std::optional<Pose2> parse_pose(std::string_view text) {
  const auto v = parse_numbers(text);
  if (!v || v->size() != 3) return std::nullopt;
  return Pose2{{(*v)[0], (*v)[1]}, (*v)[2]};
}

}  // namespace landsite::cli
