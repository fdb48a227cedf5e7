#pragma once
/// \file settings.hpp
/// The settings of a solve. A setting left unset (std::nullopt) means "the default", stated
/// next to it; nothing uses a magic value for that. Which method honours which setting is in
/// the method table (landsite/methods.hpp); check_settings (landsite/options.hpp) refuses a
/// setting that the chosen method would ignore.

#include <optional>

#include "landsite/result.hpp"
#include "landsite/touchdown_errors.hpp"

namespace landsite {

/// The time limit of a solve when none is given: no library call, command or server request
/// runs longer than this by default (docs/design.md "Every run ends"). Far above any solve of
/// the bundled maps (milliseconds) and of the 100,000-hazard field of docs/scale.md.
inline constexpr double kDefaultTimeLimitS = 60.0;

/// Settings of the paper's MIQP (Sec. III-IV); defaults are the paper's.
struct MiqpSettings {
  int reference_angles = 18;  ///< theta_R/S = 0, 360/N, ... degrees (paper: 18 x 20 deg)
  std::optional<double> reference_angle_deg;  ///< solve this one reference angle only
  double iteration_factor = 20.0;             ///< Lambda = iteration_factor x tree depth
  double zeta = 0.5;                  ///< Alg. 3 line 11: Lambda <- zeta Lambda per incumbent
  double tau = 1.11e-13;              ///< feasibility tolerance of the relaxed binaries
  std::optional<double> big_m;        ///< D_i; unset: D_sr
  std::optional<double> upper_bound;  ///< D_sr of Eq. 10c; unset: the region's longest side
  std::optional<double> attitude_half_range_rad;  ///< Eq. 10b bound; unset: half the step
  bool complete_axes = false;                     ///< add the lander's normals (beyond the paper)
  bool prune = false;                             ///< drop hazard pairs that cannot touch near L
  bool vertex_form = false;                       ///< one row per lander vertex (docs/miqp.md)

  bool operator==(const MiqpSettings&) const = default;
};

/// Read, never written, during a solve.
struct SolveSettings {
  /// The certified optimum over every heading unless another method is asked for.
  Method method = Method::kExact;
  std::optional<int> headings;             ///< sweep: headings 0, 2 pi / N, ...; unset: 360
  std::optional<double> time_limit_s;      ///< wall-clock limit per target; unset: the default
  std::optional<double> tolerance;         ///< exact: a fraction of D_sr; unset: 1e-6
  double margin = 0.0;                     ///< hazards grown by this distance (scenario units)
  std::optional<double> footprint_radius;  ///< circle: unset: the lander's enclosing radius
  int alternatives = 0;                    ///< extra ranked poses to report
  /// Minimum distance between ranked poses; unset: the lander's enclosing diameter, so that
  /// the footprints of two ranked poses cannot overlap.
  std::optional<double> separation;
  /// fine/coarse: unset means the paper's settings (MiqpSettings{}).
  std::optional<MiqpSettings> miqp;
  /// Robust poses (--dispersion, --heading-error): safe for every touchdown within the bounds
  /// (docs/certificate.md section 8), for every method; unset: the aim point and heading are
  /// exact.
  std::optional<ErrorBounds> error_bounds;
  /// Gaussian touchdown errors (--sigma, --sigma-heading); with min_safe_probability the
  /// solve returns the closest pose whose P(safe touchdown) is proven at least that.
  std::optional<ErrorModel> error_model;
  std::optional<double> min_safe_probability;  ///< in (0, 1); needs error_model

  static constexpr int kDefaultHeadings = 360;
  static constexpr double kDefaultTolerance = 1e-6;

  [[nodiscard]] double time_limit_or_default() const noexcept {
    return time_limit_s.value_or(kDefaultTimeLimitS);
  }
  [[nodiscard]] int headings_or_default() const noexcept {
    return headings.value_or(kDefaultHeadings);
  }
  [[nodiscard]] double tolerance_or_default() const noexcept {
    return tolerance.value_or(kDefaultTolerance);
  }
  [[nodiscard]] MiqpSettings miqp_or_default() const { return miqp.value_or(MiqpSettings{}); }
  /// The MIQP settings to change (emplaced with the paper's defaults when unset).
  MiqpSettings& miqp_settings() {
    if (!miqp) miqp.emplace();
    return *miqp;
  }
};

}  // namespace landsite
