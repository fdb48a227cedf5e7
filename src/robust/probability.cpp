// Quantiles that turn a required probability into error bounds (docs/certificate.md "A
// guaranteed probability"), the Wilson interval, and the counter-based error sampler.

#include "robust/probability.hpp"

#include <cmath>

#include "landsite/robust.hpp"

namespace landsite {
namespace {

// Acklam's rational approximation of the normal quantile (relative error 1.15e-9).
double acklam(double p) noexcept {
  constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                          1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                          6.680131188771972e+01, -1.328068155288572e+01};
  constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                          -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                          3.754408661907416e+00};
  constexpr double p_low = 0.02425;
  if (p < p_low) {
    const double q = std::sqrt(-2.0 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  if (p > 1.0 - p_low) return -acklam(1.0 - p);
  const double q = p - 0.5;
  const double r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

// splitmix64: a bijective mixer of 64-bit counters (Steele et al. 2014).
std::uint64_t mix(std::uint64_t z) noexcept {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A uniform in (0, 1), never 0 (the log below).
double uniform(std::uint64_t bits) noexcept {
  return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
}

}  // namespace

double normal_quantile(double p) noexcept {
  if (!(p > 0.0 && p < 1.0)) return p <= 0.0 ? -kInf : kInf;
  double x = acklam(p);
  // One Halley step on Phi(x) - p, Phi(x) = erfc(-x / sqrt 2) / 2.
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * kPi) * std::exp(0.5 * x * x);
  x -= u / (1.0 + 0.5 * x * u);
  return x;
}

double heading_probability(double sigma, double bound) noexcept {
  if (!(sigma > 0.0)) return 1.0;
  return std::erf(bound / (sigma * std::sqrt(2.0)));
}

Dispersion dispersion_for(const ErrorModel& model, double p) {
  const double r = std::sqrt(-2.0 * std::log1p(-p));
  // Eigen-decomposition of Sigma = [[sx^2, rho sx sy], [rho sx sy, sy^2]].
  const double xx = model.sx * model.sx;
  const double yy = model.sy * model.sy;
  const double xy = model.rho * model.sx * model.sy;
  const double mean = 0.5 * (xx + yy);
  const double half_gap = std::hypot(0.5 * (xx - yy), xy);
  Dispersion d;
  d.a = r * std::sqrt(mean + half_gap);
  d.b = r * std::sqrt(std::max(0.0, mean - half_gap));
  d.angle_rad = 0.5 * std::atan2(2.0 * xy, xx - yy);
  return d;
}

double heading_bound_for(const ErrorModel& model, double p) {
  return model.sigma_heading_rad * normal_quantile(0.5 * (1.0 + p));
}

SplitBounds split_bounds(const ErrorModel& model, double p_min, double alpha) {
  const bool has_position = model.sx > 0.0 || model.sy > 0.0;
  const bool has_heading = model.sigma_heading_rad > 0.0;
  if (!has_position) alpha = 0.0;
  if (!has_heading) alpha = 1.0;
  SplitBounds out;
  double p_pos = 1.0;
  double p_heading = 1.0;
  if (has_position) {
    p_pos = std::pow(p_min, alpha);
    out.bounds.dispersion = dispersion_for(model, p_pos);
  }
  if (has_heading) {
    p_heading = std::pow(p_min, 1.0 - alpha);
    out.bounds.heading_error_rad = heading_bound_for(model, p_heading);
    // The quantile is rounded; state the probability the bound actually has.
    p_heading = heading_probability(model.sigma_heading_rad, out.bounds.heading_error_rad);
  }
  out.probability = p_pos * p_heading;
  return out;
}

Assessment wilson_interval(std::uint64_t safe, std::uint64_t samples) noexcept {
  Assessment a;
  a.samples = samples;
  a.safe = safe;
  if (samples == 0) return a;
  constexpr double z = 1.959963984540054;  // Phi^-1(0.975)
  const double n = static_cast<double>(samples);
  const double p = static_cast<double>(safe) / n;
  const double z2n = z * z / n;
  const double centre = (p + 0.5 * z2n) / (1.0 + z2n);
  const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / n + 0.25 * z2n / n);
  a.p_safe = p;
  a.ci_low = std::max(0.0, centre - half);
  a.ci_high = std::min(1.0, centre + half);
  return a;
}

Pose2 sample_error(const ErrorModel& model, std::uint64_t seed, std::uint64_t index) noexcept {
  const std::uint64_t base = mix(mix(seed) + index);
  // Box-Muller: two independent standard normals from two uniforms, a third pair for heading.
  const double r1 = std::sqrt(-2.0 * std::log(uniform(mix(base + 1))));
  const double t1 = 2.0 * kPi * uniform(mix(base + 2));
  const double z1 = r1 * std::cos(t1);
  const double z2 = r1 * std::sin(t1);
  const double r2 = std::sqrt(-2.0 * std::log(uniform(mix(base + 3))));
  const double z3 = r2 * std::cos(2.0 * kPi * uniform(mix(base + 4)));
  Pose2 e;
  e.t = {model.sx * z1, model.sy * (model.rho * z1 + std::sqrt(1.0 - model.rho * model.rho) * z2)};
  e.theta = model.sigma_heading_rad * z3;
  return e;
}

}  // namespace landsite
