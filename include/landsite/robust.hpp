#pragma once
/// \file robust.hpp
/// Landing errors (docs/certificate.md "Robust poses"): poses that stay safe for every
/// touchdown error within given bounds, the conservative scenario that every method solves to
/// find them, the probability of a safe touchdown under Gaussian errors (Monte Carlo with exact
/// checks) and the bounds that guarantee a probability.

#include <cstdint>
#include <optional>
#include <string>

#include "landsite/geometry.hpp"
#include "landsite/scenario.hpp"
#include "landsite/touchdown_errors.hpp"
#include "landsite/verify.hpp"

namespace landsite {

// ---- the conservative model (docs/certificate.md "Robust poses") -------------------------

/// Sides of the polygon circumscribing the ellipse: its boundary lies within
/// max(a, b) (1 / cos(pi / 16) - 1) < 1.97 % of max(a, b) outside the ellipse (32 sides: 0.49 %,
/// but the exact solve on the paper map took 1.5 times as long).
inline constexpr int kEllipseSides = 16;
/// Largest heading step of a piece's rotation hull: each arc between two steps lies within its
/// sagitta r (1 - cos(2 deg)) < 6.1e-4 r of its chord (a heading error of up to 2 degrees takes
/// one step: two copies of the piece; smaller steps add copies for little: the hull's own
/// 2 r sin(D / 2) dominates, and with the earlier tangent-point hull 2-degree steps took 1.2 times
/// as long on the paper map).
inline constexpr double kRotationStepRad = 4.0 * kPi / 180.0;

/// A convex polygon containing the ellipse: the regular kEllipseSides-gon circumscribing the
/// unit circle, mapped by the ellipse's affine map (an affine image of a polygon containing the
/// disc contains the image of the disc). Vertices only; degenerate (a segment or a point) when
/// an axis is 0.
std::vector<Vec2> ellipse_polygon(const Dispersion& dispersion);

/// A convex polygon containing the union of R(d) piece over |d| <= half_range: the hull of the
/// piece rotated to the headings -h, -h + step, ..., h, with its edges moved out by the largest
/// sagitta of a vertex's arc over one step (each arc lies within it of its chord, which the hull
/// holds) and its corners mitered. half_range = 0 returns the piece.
ConvexPolygon rotation_hull(const ConvexPolygon& piece, double half_range);

/// The conservative scenario: every hazard replaced by the hull of hazard (+) ellipse polygon
/// (the exact Minkowski sum of two convex polygons) and every lander piece by its rotation
/// hull. A pose safe in it (verify, touching allowed) is safe for every touchdown within the
/// bounds in the original scenario.
Scenario robust_scenario(const Scenario& scenario, const ErrorBounds& bounds);

/// How far the conservative model can be from the true one (docs/certificate.md): every
/// conservative hazard lies within `hazard_slack` of the true grown hazard and every
/// conservative piece within `lander_slack` of the true union of its rotations, so a pose
/// robust with every hazard grown by hazard_slack + lander_slack is safe in the conservative
/// model.
struct ModelSlack {
  double hazard_slack = 0.0;
  double lander_slack = 0.0;
};
ModelSlack model_slack(const Scenario& scenario, const ErrorBounds& bounds);

/// The robust check: verify in the conservative scenario (built once by the caller with
/// robust_scenario). Safe means safe for every touchdown within the bounds.
VerifyReport verify_robust(const Scenario& robust, const Pose2& pose);

// ---- probabilities (docs/certificate.md "A guaranteed probability") ----------------------

/// P(|d| <= bound) for d ~ N(0, sigma^2); 1 when sigma = 0.
double heading_probability(double sigma, double bound) noexcept;

/// The ellipse {e : e' Sigma^-1 e <= r^2} with r^2 = -2 ln(1 - p): probability p under
/// N(0, Sigma) (chi-square with 2 degrees of freedom). p in (0, 1).
Dispersion dispersion_for(const ErrorModel& model, double p);
/// The heading bound of probability p: sigma Phi^-1((1 + p) / 2).
double heading_bound_for(const ErrorModel& model, double p);

/// The error bounds for the split p_pos = P^alpha, p_heading = P^(1 - alpha) (alpha in [0,1]):
/// their joint probability is p_pos p_heading = P (independent errors). A zero sigma takes
/// none of P.
struct SplitBounds {
  ErrorBounds bounds;
  double probability = 1.0;  ///< proven lower bound on P(safe touchdown) of a robust pose
};
SplitBounds split_bounds(const ErrorModel& model, double p_min, double alpha);

/// Counts of the Monte Carlo estimate and its 95 % Wilson score interval.
struct Assessment {
  std::uint64_t samples = 0;
  std::uint64_t safe = 0;
  double p_safe = 0.0;
  double ci_low = 0.0;
  double ci_high = 1.0;
};
/// One sampled touchdown error of sample `index`: a pure function of (seed, index) (counter-
/// based), so an estimate does not depend on how samples are split over threads.
Pose2 sample_error(const ErrorModel& model, std::uint64_t seed, std::uint64_t index) noexcept;

/// P(safe touchdown) at `pose`: `samples` touchdowns (pose.t + e, pose.theta + d) with errors
/// from sample_error, each checked exactly (the true rotation, the same SAT depth test and
/// tolerance as verify) against the hazards near it; `threads` >= 1 share the samples.
/// A touchdown whose F leaves the region counts as safe (the region bounds the aim point, not
/// the surface).
Assessment assess(const Scenario& scenario, const Pose2& pose, const ErrorModel& model,
                  std::uint64_t samples, std::uint64_t seed, int threads = 1);

}  // namespace landsite
