// Probabilities: the quantiles against their definitions, the Wilson interval against known
// values, assess against a closed form (a half-plane hazard) and against plain counting with
// verify, and its independence of the thread count.

#include "robust/probability.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "landsite/robust.hpp"
#include "landsite/verify.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

using testing::paper_lander;
using testing::polygon;

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(Quantiles, NormalQuantileInvertsTheCdf) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  for (const double p : {1e-12, 1e-6, 0.01, 0.02425, 0.3, 0.7, 0.99, 0.999999}) {
    EXPECT_NEAR(normal_cdf(normal_quantile(p)), p, 1e-14 + 1e-12 * p) << p;
  }
}

TEST(Quantiles, HeadingBoundHasItsProbability) {
  const ErrorModel m{0.0, 0.0, 0.0, 0.05};
  for (const double p : {0.5, 0.9, 0.999}) {
    EXPECT_NEAR(heading_probability(m.sigma_heading_rad, heading_bound_for(m, p)), p, 1e-13);
  }
}

TEST(Quantiles, EllipseHoldsItsProbabilityOfGaussianErrors) {
  // Counting sampled errors inside the ellipse against p (chi-square, 2 dof).
  const ErrorModel m{0.3, 0.1, 0.6, 0.0};
  for (const double p : {0.5, 0.9, 0.99}) {
    const Dispersion d = dispersion_for(m, p);
    int inside = 0;
    constexpr int kN = 200000;
    for (int i = 0; i < kN; ++i) {
      const Vec2 e = rotate(sample_error(m, 7, i).t, -d.angle_rad);
      if (std::pow(e.x / d.a, 2) + std::pow(e.y / d.b, 2) <= 1.0) ++inside;
    }
    const double sd = std::sqrt(p * (1.0 - p) / kN);
    EXPECT_NEAR(static_cast<double>(inside) / kN, p, 5.0 * sd) << p;
  }
}

TEST(Quantiles, SplitMeetsTheRequiredProbability) {
  const ErrorModel m{0.2, 0.1, 0.0, 0.03};
  for (const double alpha : {0.1, 0.5, 0.9}) {
    const SplitBounds s = split_bounds(m, 0.99, alpha);
    EXPECT_NEAR(s.probability, 0.99, 1e-12);
    EXPECT_GT(s.bounds.dispersion.a, 0.0);
    EXPECT_GT(s.bounds.heading_error_rad, 0.0);
  }
  // No heading sigma: the whole probability goes to the ellipse and the heading is exact.
  const SplitBounds only = split_bounds({0.2, 0.1, 0.0, 0.0}, 0.99, 0.5);
  EXPECT_EQ(only.bounds.heading_error_rad, 0.0);
  EXPECT_NEAR(only.probability, 0.99, 1e-15);
  EXPECT_NEAR(only.bounds.dispersion.a, 0.2 * std::sqrt(-2.0 * std::log(0.01)), 1e-12);
}

TEST(Wilson, KnownIntervals) {
  const Assessment a = wilson_interval(50, 100);
  EXPECT_NEAR(a.ci_low, 0.4038315, 1e-6);
  EXPECT_NEAR(a.ci_high, 0.5961685, 1e-6);
  const Assessment all = wilson_interval(1000, 1000);
  EXPECT_EQ(all.p_safe, 1.0);
  EXPECT_NEAR(all.ci_high, 1.0, 1e-12);
  EXPECT_NEAR(all.ci_low, 0.99617, 1e-5);
}

// A lander of one unit square piece, and one hazard: the half-plane x >= 2 (a huge box).
Scenario half_plane_scenario() {
  Scenario s;
  s.region = {{-10, -10}, {10, 10}};
  s.lander = {polygon({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})};
  s.hazards = {polygon({{2, -1000}, {1000, -1000}, {1000, 1000}, {2, 1000}})};
  return s;
}

TEST(Assess, HalfPlaneHazardMatchesTheNormalProbability) {
  // Without heading error the square's right edge sits at F.x + e.x + 0.5: safe iff
  // e.x <= 2 - 0.5 - F.x, a normal probability.
  const Scenario s = half_plane_scenario();
  const ErrorModel m{0.4, 0.7, 0.3, 0.0};
  for (const double fx : {0.0, 1.0, 1.4}) {
    const Assessment a = assess(s, {{fx, 0.0}, 0.0}, m, 100000, 3);
    const double exact = normal_cdf((1.5 - fx) / 0.4);
    EXPECT_LE(a.ci_low - 1e-3, exact) << fx;
    EXPECT_GE(a.ci_high + 1e-3, exact) << fx;
    EXPECT_NEAR(a.p_safe, exact, 5.0 * std::sqrt(exact * (1 - exact) / 1e5) + 1e-4) << fx;
  }
}

TEST(Assess, EqualsPlainCountingWithVerify) {
  Scenario s;
  s.region = {{0, 0}, {20, 20}};
  s.lander = paper_lander();
  std::mt19937 rng(2);
  for (int k = 0; k < 30; ++k) {
    s.hazards.push_back(testing::random_hazard(rng,
                                               {std::uniform_real_distribution<double>(4, 16)(rng),
                                                std::uniform_real_distribution<double>(4, 16)(rng)},
                                               0.8));
  }
  const ErrorModel m{0.6, 0.4, -0.2, 0.2};
  const Pose2 pose{{10.0, 10.0}, 0.3};
  constexpr int kN = 3000;
  int safe = 0;
  for (int i = 0; i < kN; ++i) {
    const Pose2 e = sample_error(m, 9, i);
    if (verify(s, {pose.t + e.t, pose.theta + e.theta}).safe) ++safe;
  }
  const Assessment a = assess(s, pose, m, kN, 9);
  EXPECT_EQ(a.safe, static_cast<std::uint64_t>(safe));
  EXPECT_GT(safe, 0);
  EXPECT_LT(safe, kN);
}

TEST(Assess, DeterministicAndIndependentOfThreads) {
  const Scenario s = half_plane_scenario();
  const ErrorModel m{0.4, 0.4, 0.0, 0.5};
  const Assessment one = assess(s, {{1.0, 0.0}, 0.2}, m, 50000, 42, 1);
  const Assessment three = assess(s, {{1.0, 0.0}, 0.2}, m, 50000, 42, 3);
  const Assessment again = assess(s, {{1.0, 0.0}, 0.2}, m, 50000, 42, 1);
  EXPECT_EQ(one.safe, three.safe);
  EXPECT_EQ(one.safe, again.safe);
  const Assessment other = assess(s, {{1.0, 0.0}, 0.2}, m, 50000, 43, 1);
  EXPECT_NE(one.safe, other.safe);
}

}  // namespace
}  // namespace landsite
