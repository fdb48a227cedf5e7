// The conservative model contains what it claims to contain (dense sampling of the true sets)
// and stays within its stated slack.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "landsite/robust.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

using testing::paper_lander;
using testing::random_hazard;

ConvexPolygon hull_of(const std::vector<Vec2>& pts) {
  return *ConvexPolygon::from_points(convex_hull(pts));
}

TEST(EllipsePolygon, ContainsTheEllipseAndStaysWithinTheSlack) {
  for (const Dispersion d : {Dispersion{1.0, 1.0, 0.0}, Dispersion{3.0, 0.5, 0.7},
                             Dispersion{0.2, 2.0, -2.0}, Dispersion{1e-3, 5e-4, 1.0}}) {
    const ConvexPolygon poly = hull_of(ellipse_polygon(d));
    const double c = std::cos(d.angle_rad);
    const double s = std::sin(d.angle_rad);
    for (int k = 0; k < 3600; ++k) {
      const double phi = 2.0 * kPi * k / 3600;
      const Vec2 p = rotate(Vec2{d.a * std::cos(phi), d.b * std::sin(phi)}, c, s);
      EXPECT_LE(max_edge_distance(poly.vertices(), poly.normals(), p), 1e-14 * d.a);
    }
    // Every vertex lies within the slack of the ellipse: scaled back onto the unit circle.
    const double slack = model_slack(Scenario{}, ErrorBounds{d, 0.0}).hazard_slack;
    for (const Vec2 v : poly.vertices()) {
      const Vec2 u = rotate(v, c, -s);
      const double radius = std::hypot(u.x / d.a, u.y / d.b);
      EXPECT_LE((radius - 1.0) * std::max(d.a, d.b), slack * (1.0 + 1e-9));
    }
  }
}

// The true slack of the ellipse polygon: the largest distance from one of its vertices to the
// ellipse (the distance to a convex set is convex, so over the polygon it is largest at a
// vertex), by brute force over 20,000 points of the ellipse's boundary.
double sampled_slack(const Dispersion& d) {
  const double c = std::cos(d.angle_rad);
  const double s = std::sin(d.angle_rad);
  double worst = 0.0;
  for (const Vec2 v : ellipse_polygon(d)) {
    double nearest = kInf;
    for (int k = 0; k < 20000; ++k) {
      const double phi = 2.0 * kPi * k / 20000;
      nearest =
          std::min(nearest, norm(v - rotate(Vec2{d.a * std::cos(phi), d.b * std::sin(phi)}, c, s)));
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

// The stated hazard slack is an upper bound and a tight one: within 1.1 of the true slack for
// axis ratios up to 2 (within rounding for a circle), within 2 up to a ratio of 10 (the bound
// uses the longer axis where the polygon's vertices near the shorter one stick out less).
TEST(EllipsePolygon, HazardSlackIsTightWithinAStatedFactor) {
  struct Case {
    Dispersion d;
    double factor;
  };
  for (const Case& k : {Case{{1.0, 1.0, 0.0}, 1.0 + 1e-6}, Case{{0.4, 0.4, 1.3}, 1.0 + 1e-6},
                        Case{{1.0, 0.8, 0.3}, 1.1}, Case{{2.0, 1.0, -0.9}, 1.1},
                        Case{{3.0, 0.5, 0.7}, 2.0}, Case{{0.2, 2.0, -2.0}, 2.0}}) {
    const double slack = model_slack(Scenario{}, ErrorBounds{k.d, 0.0}).hazard_slack;
    const double truth = sampled_slack(k.d);
    EXPECT_GE(slack, truth * (1.0 - 1e-6)) << k.d.a << " x " << k.d.b;
    EXPECT_LE(slack, k.factor * truth) << k.d.a << " x " << k.d.b;
  }
}

TEST(EllipsePolygon, DegenerateAxisGivesASegment) {
  const auto pts = ellipse_polygon({2.0, 0.0, 0.0});
  for (const Vec2 p : pts) EXPECT_EQ(p.y, 0.0);
  double reach = 0.0;
  for (const Vec2 p : pts) reach = std::max(reach, std::abs(p.x));
  EXPECT_GE(reach, 2.0);
}

TEST(RotationHull, ContainsEveryRotationOfThePiece) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  for (int trial = 0; trial < 60; ++trial) {
    const ConvexPolygon piece = random_hazard(rng, {coord(rng), coord(rng)}, 0.2 + trial * 0.02);
    const double half = (0.1 + trial) * kPi / 180.0 * 2.5;  // 0.25 to 150 degrees
    const ConvexPolygon hull = rotation_hull(piece, half);
    double worst = -kInf;
    for (int k = 0; k <= 2000; ++k) {
      const double d = -half + 2.0 * half * k / 2000;
      for (const Vec2 v : piece.vertices()) {
        worst = std::max(worst, max_edge_distance(hull.vertices(), hull.normals(), rotate(v, d)));
      }
    }
    EXPECT_LE(worst, 1e-12) << "trial " << trial;
  }
}

TEST(RotationHull, SlackBoundsTheDistanceToTheSweptSet) {
  // The hull's vertices lie within lander_slack of the piece (d = 0), hence of the swept set.
  Scenario s;
  s.lander = paper_lander();
  for (const double deg : {0.5, 2.0, 5.0, 20.0}) {
    const ErrorBounds bounds{{}, deg * kPi / 180.0};
    const double slack = model_slack(s, bounds).lander_slack;
    EXPECT_GT(slack, 0.0);
    // Analytic bound (docs/certificate.md 8.1): a vertex of the copies' hull is a vertex at
    // radius r turned by at most D, 2 r sin(D / 2) from it, and the offset by the sagitta
    // r (1 - cos(step / 2)) moves it by that over cos(phi / 2), phi the exterior angle, at most
    // the piece's largest.
    const int steps =
        static_cast<int>(std::ceil(2.0 * bounds.heading_error_rad / kRotationStepRad));
    const double step = 2.0 * bounds.heading_error_rad / std::max(1, steps);
    double bound = 0.0;
    for (const ConvexPolygon& piece : s.lander) {
      const double r = piece.radius_about({0.0, 0.0});
      const auto nrm = piece.normals();
      double half_cos = 1.0;  // cos(phi / 2) of the sharpest corner
      for (std::size_t i = 0; i < nrm.size(); ++i) {
        const double c = dot(nrm[(i + nrm.size() - 1) % nrm.size()], nrm[i]);
        half_cos = std::min(half_cos, std::sqrt(0.5 * (1.0 + c)));
      }
      bound = std::max(bound, r * (2.0 * std::sin(bounds.heading_error_rad / 2.0) +
                                   (1.0 - std::cos(step / 2.0)) / half_cos));
    }
    EXPECT_LE(slack, bound + 1e-9) << deg << " degrees";
  }
}

TEST(RobustScenario, HazardsContainTheirSumWithTheEllipse) {
  std::mt19937 rng(5);
  Scenario s;
  s.region = {{0, 0}, {10, 10}};
  s.lander = paper_lander();
  for (int k = 0; k < 20; ++k) s.hazards.push_back(random_hazard(rng, {5.0, 5.0}, 1.0));
  const ErrorBounds bounds{{0.7, 0.3, 0.4}, 0.0};
  const Scenario r = robust_scenario(s, bounds);
  ASSERT_EQ(r.hazards.size(), s.hazards.size());
  for (std::size_t k = 0; k < s.hazards.size(); ++k) {
    for (const Vec2 v : s.hazards[k].vertices()) {
      for (int j = 0; j < 720; ++j) {
        const double phi = 2.0 * kPi * j / 720;
        const Vec2 e = rotate(Vec2{0.7 * std::cos(phi), 0.3 * std::sin(phi)}, 0.4);
        EXPECT_LE(max_edge_distance(r.hazards[k].vertices(), r.hazards[k].normals(), v + e), 1e-12);
      }
    }
  }
  EXPECT_EQ(r.lander.size(), s.lander.size());
}

TEST(RobustScenario, TinyEllipsesKeepEveryCornerOfTheHazard) {
  // An ellipse far below the hazard's size puts the sum's vertices at a corner within
  // ConvexPolygon's collinearity tolerance of each other: its clean-up used to be able to cut the
  // corner off (as for tiny margins, Margin.TinyMarginsKeepEveryCornerOfTheHazard). Every grown
  // hazard must hold each hazard vertex at least min(A, B) inside, less the clean-up's
  // straightness tolerance (the sum is the exact one to within it, docs/certificate.md 8.1).
  std::mt19937 rng(6);
  int hazards = 0;
  for (int t = 0; t < 3000; ++t) {
    const auto h = testing::random_far_hull(rng, 3 + t % 5);
    if (!h) continue;
    ++hazards;
    Scenario s;
    s.region = {{-60.0, -60.0}, {60.0, 60.0}};
    s.lander = paper_lander();
    s.hazards.push_back(*h);
    for (const double a : {1e-12, 1e-10, 1e-8, 1e-6}) {
      const Scenario robust = robust_scenario(s, ErrorBounds{Dispersion{a, 0.5 * a, 0.3}, 0.0});
      const double clean_up = 2.0 * straightness_tolerance(robust.hazards[0].vertices());
      ASSERT_TRUE(holds_with_room(robust.hazards[0], *h, 0.5 * a - clean_up))
          << "hazard " << t << ", a " << a;
    }
  }
  EXPECT_GT(hazards, 2000);
}

TEST(ErrorBounds, RangesAreChecked) {
  EXPECT_FALSE(check_bounds({{1.0, 0.5, 0.3}, 0.1}));
  EXPECT_TRUE(check_bounds({{-1.0, 0.5, 0.0}, 0.0}));
  EXPECT_TRUE(check_bounds({{1.0, std::nan(""), 0.0}, 0.0}));
  EXPECT_TRUE(check_bounds({{1.0, 1.0, kInf}, 0.0}));
  EXPECT_TRUE(check_bounds({{}, kPi}));
  EXPECT_TRUE(check_bounds({{}, -0.1}));
  EXPECT_FALSE(check_model({1.0, 2.0, 0.99, 0.1}));
  EXPECT_TRUE(check_model({1.0, 2.0, 1.0, 0.1}));
  EXPECT_TRUE(check_model({1.0, 2.0, -1.5, 0.1}));
  EXPECT_TRUE(check_model({-1.0, 2.0, 0.0, 0.1}));
  EXPECT_TRUE(check_model({1.0, 2.0, 0.0, std::nan("")}));
}

}  // namespace
}  // namespace landsite
