#include "robust_options.hpp"

#include <fmt/core.h>

#include "cli_common.hpp"
#include "landsite/robust.hpp"

namespace landsite::cli {
namespace {

constexpr double kRadPerDeg = kPi / 180.0;

}  // namespace

void add_error_bound_options(CLI::App* cmd, ErrorOptionText& text) {
  cmd->add_option("--dispersion", text.dispersion,
                  "robust: position error ellipse A,B[,ANGLE_DEG] (semi-axes, axis A's angle)")
      ->check(non_empty("A,B[,ANGLE_DEG]"));
  cmd->add_option("--heading-error", text.heading_error_deg,
                  "robust: heading error bound in degrees, [0, 180)");
}

void add_error_model_options(CLI::App* cmd, ErrorOptionText& text) {
  cmd->add_option("--sigma", text.sigma,
                  "Gaussian position error SX,SY[,RHO] (standard deviations, correlation)")
      ->check(non_empty("SX,SY[,RHO]"));
  cmd->add_option("--sigma-heading", text.sigma_heading_deg,
                  "Gaussian heading error, standard deviation in degrees");
}

bool finish_error_bounds(const ErrorOptionText& text, std::optional<ErrorBounds>& out) {
  out.reset();
  if (text.dispersion.empty() && !text.heading_error_deg) return true;
  ErrorBounds bounds;
  if (!text.dispersion.empty()) {
    const auto v = parse_numbers(text.dispersion);
    if (!v || v->size() < 2 || v->size() > 3) {
      report_usage(fmt::format("--dispersion: '{}' is not A,B or A,B,ANGLE_DEG", text.dispersion));
      return false;
    }
    bounds.dispersion = {(*v)[0], (*v)[1], v->size() == 3 ? (*v)[2] * kRadPerDeg : 0.0};
  }
  if (text.heading_error_deg) bounds.heading_error_rad = *text.heading_error_deg * kRadPerDeg;
  if (auto why = check_bounds(bounds)) {
    report_usage(fmt::format("--dispersion/--heading-error: {}", *why));
    return false;
  }
  out = bounds;
  return true;
}

bool finish_error_model(const ErrorOptionText& text, std::optional<ErrorModel>& out) {
  out.reset();
  if (text.sigma.empty() && !text.sigma_heading_deg) return true;
  ErrorModel model;
  if (!text.sigma.empty()) {
    const auto v = parse_numbers(text.sigma);
    if (!v || v->size() < 2 || v->size() > 3) {
      report_usage(fmt::format("--sigma: '{}' is not SX,SY or SX,SY,RHO", text.sigma));
      return false;
    }
    model.sx = (*v)[0];
    model.sy = (*v)[1];
    model.rho = v->size() == 3 ? (*v)[2] : 0.0;
  }
  if (text.sigma_heading_deg) model.sigma_heading_rad = *text.sigma_heading_deg * kRadPerDeg;
  if (auto why = check_model(model)) {
    report_usage(fmt::format("--sigma/--sigma-heading: {}", *why));
    return false;
  }
  out = model;
  return true;
}

bool finish_safe_probability(const ErrorOptionText& text, const std::optional<ErrorModel>& model,
                             SolveSettings& settings) {
  const auto& p = text.min_safe_probability;
  if (!p) return true;
  if (!(*p > 0.0 && *p < 1.0)) {
    report_usage(fmt::format("--min-safe-probability: {} is not in (0, 1)", *p));
    return false;
  }
  if (!model) {
    report_usage("--min-safe-probability needs the error model --sigma and/or --sigma-heading");
    return false;
  }
  if (settings.error_bounds) {
    report_usage(
        "--min-safe-probability chooses the error bounds: drop --dispersion/--heading-error");
    return false;
  }
  settings.error_model = model;
  settings.min_safe_probability = p;
  return true;
}

}  // namespace landsite::cli
