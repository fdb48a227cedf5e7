#pragma once
/// \file touchdown_errors.hpp
/// The touchdown errors a solve can be asked to absorb (bounds) or to survive with a given
/// probability (a Gaussian model): plain values, so that the settings can hold them without
/// depending on the robust model (landsite/robust.hpp, docs/certificate.md "Robust poses").

#include <optional>
#include <string>

#include "landsite/geometry.hpp"

namespace landsite {

/// The set of position errors e: the ellipse with semi-axes a (along the direction angle_rad
/// from the x axis) and b. a = b = 0 is no position error.
struct Dispersion {
  double a = 0.0;
  double b = 0.0;
  double angle_rad = 0.0;

  bool operator==(const Dispersion&) const = default;
};

/// Touchdown errors that a robust pose must absorb: the touchdown (F + e, theta + d) for every
/// e in the ellipse and every |d| <= heading_error_rad.
struct ErrorBounds {
  Dispersion dispersion;
  double heading_error_rad = 0.0;  ///< in [0, pi)

  [[nodiscard]] bool any() const noexcept {
    return dispersion.a > 0.0 || dispersion.b > 0.0 || heading_error_rad > 0.0;
  }
  bool operator==(const ErrorBounds&) const = default;
};

/// Gaussian touchdown errors: position (sx, sy, correlation rho), heading (sigma_heading_rad),
/// independent of each other.
struct ErrorModel {
  double sx = 0.0;
  double sy = 0.0;
  double rho = 0.0;  ///< |rho| < 1
  double sigma_heading_rad = 0.0;
};

/// Checks the ranges the options document (docs/FORMATS.md): finite, axes >= 0, heading error
/// in [0, 180 deg). Returns the violated rule, or nothing.
std::optional<std::string> check_bounds(const ErrorBounds& bounds);
/// Sigmas finite and >= 0, |rho| < 1, heading sigma below 180 deg.
std::optional<std::string> check_model(const ErrorModel& model);

/// Degrees to radians as the options read an angle (docs/FORMATS.md "Solve options").
inline constexpr double kRadPerDeg = kPi / 180.0;

/// An angle held in radians, in degrees as it was given: the shortest decimal d with
/// d * kRadPerDeg == rad (30 degrees comes back as 30, not 29.999999999999996), else
/// rad * 180 / pi. For records and tables.
double degrees_of(double rad);

}  // namespace landsite
