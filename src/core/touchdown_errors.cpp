// The ranges of touchdown error bounds and models (landsite/touchdown_errors.hpp): in core, so
// that the option layer checks them where it parses them.

#include "landsite/touchdown_errors.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace landsite {
namespace {

bool finite_nonnegative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

std::optional<std::string> check_bounds(const ErrorBounds& bounds) {
  const Dispersion& d = bounds.dispersion;
  if (!finite_nonnegative(d.a) || !finite_nonnegative(d.b)) {
    return "the dispersion's semi-axes must be finite and >= 0";
  }
  if (!std::isfinite(d.angle_rad)) return "the dispersion's angle must be finite";
  if (!finite_nonnegative(bounds.heading_error_rad) || bounds.heading_error_rad >= kPi) {
    return "the heading error must be >= 0 and below 180 degrees";
  }
  return std::nullopt;
}

std::optional<std::string> check_model(const ErrorModel& model) {
  if (!finite_nonnegative(model.sx) || !finite_nonnegative(model.sy)) {
    return "the position sigmas must be finite and >= 0";
  }
  if (!std::isfinite(model.rho) || std::abs(model.rho) >= 1.0) {
    return "the correlation must satisfy |rho| < 1";
  }
  if (!finite_nonnegative(model.sigma_heading_rad) || model.sigma_heading_rad >= kPi) {
    return "the heading sigma must be >= 0 and below 180 degrees";
  }
  return std::nullopt;
}

double degrees_of(double rad) {
  const double deg = rad * (180.0 / kPi);
  if (!std::isfinite(deg)) return deg;
  // The product of the options' parser, tried on 1 to 17 significant digits: 17 always
  // reads back to deg, so the loop ends at the latest there.
  for (int digits = 1; digits <= 17; ++digits) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*g", digits, deg);
    const double given = std::strtod(text, nullptr);
    if (given * kRadPerDeg == rad) return given;
  }
  return deg;
}

}  // namespace landsite
