// The exact per-heading solver against independent code: a dense grid of F positions, each
// checked by verify (SAT on the placed pieces), and the sweep solver's invariants.

#include "exact/heading_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/hazard_index.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

using testing::paper_lander;
using testing::polygon;
using testing::random_map;  // aimed at a hazard's middle: the answer is never the target

bool safe_at(const Scenario& s, Vec2 f, double theta) {
  const VerifyReport r = verify(s, Pose2{f, theta});
  return r.safe && r.in_region;
}

struct GridSummary {
  double nearest_safe = kInf;        // over the grid
  double closer_than_answer = kInf;  // the closest safe grid point beating the answer, if any
};

GridSummary sweep_grid(const Scenario& s, Vec2 target, double theta, double answer, int n) {
  GridSummary g;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const Vec2 f{s.region.min.x + s.region.size().x * i / n,
                   s.region.min.y + s.region.size().y * j / n};
      const double d = weighted_offset(s.weights, f, target);
      if (d >= g.nearest_safe && d >= answer - 1e-9) continue;  // cannot change the summary
      if (!safe_at(s, f, theta)) continue;
      g.nearest_safe = std::min(g.nearest_safe, d);
      if (d < answer - 1e-9) g.closer_than_answer = std::min(g.closer_than_answer, d);
    }
  }
  return g;
}

class HeadingSolverGrid : public ::testing::TestWithParam<unsigned> {};

TEST_P(HeadingSolverGrid, NoSafeGridPointIsCloserAndTheAnswerIsSafe) {
  const unsigned seed = GetParam();
  Scenario s = random_map(seed, 14);
  if (seed % 2 == 1) s.weights = {1.0, 3.0};  // the elliptical norm, too
  const HazardIndex index(s.hazards);
  HeadingSolver solver(s, index);
  const Vec2 target = *s.target;
  const int n = 160;
  const double spacing = s.region.size().x / n;
  for (double theta : {0.0, 0.7, 2.0 * kPi / 3.0, kPi, -1.3}) {
    const auto found = solver.solve(theta, target);
    ASSERT_TRUE(found.has_value()) << "seed " << seed << " theta " << theta;
    ASSERT_GT(found->distance, 0.0);
    EXPECT_TRUE(safe_at(s, found->p, theta)) << "seed " << seed << " theta " << theta;
    EXPECT_NEAR(found->distance, weighted_offset(s.weights, found->p, target), 1e-12);
    const GridSummary g = sweep_grid(s, target, theta, found->distance, n);
    // Exactness: no safe point at all is closer than the answer, so no grid point either.
    EXPECT_EQ(g.closer_than_answer, kInf)
        << "seed " << seed << " theta " << theta << ": safe grid point at " << g.closer_than_answer
        << " beats the answer " << found->distance;
    // And the answer is not far from the grid's best (the free set here is fat).
    const double w = std::sqrt(std::max(s.weights.x, s.weights.y));
    EXPECT_LE(found->distance, g.nearest_safe + 1e-12);
    EXPECT_GE(found->distance, g.nearest_safe - 2.0 * spacing * w - 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, HeadingSolverGrid, ::testing::Values(1u, 2u, 3u, 4u, 5u, 6u));

TEST(HeadingSolver, SafeTargetIsItsOwnAnswer) {
  Scenario s;
  s.region = {{0.0, 0.0}, {10.0, 10.0}};
  s.lander = paper_lander();
  s.hazards.push_back(polygon({{6.0, 6.0}, {8.0, 6.0}, {8.0, 8.0}, {6.0, 8.0}}));
  const HazardIndex index(s.hazards);
  HeadingSolver solver(s, index);
  const auto found = solver.solve(0.3, {2.0, 2.0});
  ASSERT_TRUE(found);
  EXPECT_EQ(found->distance, 0.0);
  EXPECT_EQ(found->p, (Vec2{2.0, 2.0}));
}

TEST(HeadingSolver, TargetInsideASquareHazardMovesToTheNearestSide) {
  // Square lander piece of half-side 0.5 at theta = 0, square hazard [4,6]^2: C = [3.5,6.5]^2,
  // so from (5, 4.2) the nearest free F is (5, 3.5), at distance 0.7.
  Scenario s;
  s.region = {{0.0, 0.0}, {10.0, 10.0}};
  s.lander = {polygon({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})};
  s.hazards = {polygon({{4.0, 4.0}, {6.0, 4.0}, {6.0, 6.0}, {4.0, 6.0}})};
  const HazardIndex index(s.hazards);
  HeadingSolver solver(s, index);
  const auto found = solver.solve(0.0, {5.0, 4.2});
  ASSERT_TRUE(found);
  EXPECT_NEAR(found->distance, 0.7, 1e-12);
  EXPECT_NEAR(found->p.x, 5.0, 1e-12);
  EXPECT_NEAR(found->p.y, 3.5, 1e-12);
  // Rotated by 45 degrees the piece reaches 0.5 sqrt 2 below its centre.
  const auto turned = solver.solve(kPi / 4.0, {5.0, 4.2});
  ASSERT_TRUE(turned);
  EXPECT_NEAR(turned->distance, 4.2 - (4.0 - 0.5 * std::sqrt(2.0)), 1e-9);
}

TEST(HeadingSolver, WeightsChooseTheCheaperAxis) {
  // Same square; the target at the centre is 1.5 from every side. With qy = 4 a vertical step
  // costs twice as much, so the answer leaves sideways.
  Scenario s;
  s.region = {{0.0, 0.0}, {10.0, 10.0}};
  s.lander = {polygon({{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}})};
  s.hazards = {polygon({{4.0, 4.0}, {6.0, 4.0}, {6.0, 6.2}, {4.0, 6.2}})};
  s.weights = {1.0, 4.0};
  const HazardIndex index(s.hazards);
  HeadingSolver solver(s, index);
  const auto found = solver.solve(0.0, {5.0, 5.0});
  ASSERT_TRUE(found);
  EXPECT_NEAR(found->distance, 1.5, 1e-12);
  EXPECT_NEAR(std::abs(found->p.x - 5.0), 1.5, 1e-12);
}

TEST(HeadingSolver, RegionFullyCoveredHasNoSafePoint) {
  Scenario s;
  s.region = {{0.0, 0.0}, {4.0, 4.0}};
  s.lander = paper_lander();
  s.hazards = {polygon({{-1.0, -1.0}, {5.0, -1.0}, {5.0, 5.0}, {-1.0, 5.0}})};
  const HazardIndex index(s.hazards);
  HeadingSolver solver(s, index);
  EXPECT_FALSE(solver.solve(0.4, {2.0, 2.0}).has_value());
}

TEST(HeadingSolver, TargetOutsideTheRegionLandsOnItsBoundary) {
  Scenario s;
  s.region = {{0.0, 0.0}, {10.0, 10.0}};
  s.lander = paper_lander();
  const HazardIndex index(s.hazards);
  HeadingSolver solver(s, index);
  const auto found = solver.solve(0.0, {12.0, 5.0});
  ASSERT_TRUE(found);
  EXPECT_NEAR(found->distance, 2.0, 1e-12);
  EXPECT_EQ(found->p, (Vec2{10.0, 5.0}));
}

TEST(HeadingSolver, IndexAndFullScanAgree) {
  for (unsigned seed = 10; seed < 20; ++seed) {
    const Scenario s = random_map(seed, 40);
    const HazardIndex index(s.hazards);
    const HazardIndex scan(s.hazards, HazardIndex::Mode::kScan);
    HeadingSolver a(s, index);
    HeadingSolver b(s, scan);
    for (double theta : {0.0, 1.0, 2.5}) {
      const auto with_index = a.solve(theta, *s.target, kInf);
      const auto full_scan = b.solve(theta, *s.target, kInf);
      ASSERT_EQ(with_index.has_value(), full_scan.has_value());
      if (with_index) {
        EXPECT_EQ(with_index->p, full_scan->p) << "seed " << seed;
        EXPECT_EQ(with_index->distance, full_scan->distance);
      }
    }
  }
}

TEST(SweepSolver, EveryPoseVerifiesAndNoHeadingOfTheSweepDoesBetter) {
  for (unsigned seed = 30; seed < 36; ++seed) {
    const Scenario s = random_map(seed, 25);
    Planner planner(s);
    SolveSettings settings;
    settings.method = Method::kSweep;
    settings.headings = 36;
    const SolveResult r = planner.solve(*s.target, settings);
    ASSERT_EQ(r.status, Status::kFeasible) << "seed " << seed;
    ASSERT_TRUE(r.pose);
    const VerifyReport v = verify(s, *r.pose);
    EXPECT_TRUE(v.safe && v.in_region);
    EXPECT_GE(r.clearance, 0.0);
    EXPECT_NEAR(r.offset, weighted_offset(s.weights, r.pose->t, *s.target), 1e-12);
    EXPECT_NEAR(r.offset_pct, 100.0 * r.offset / s.d_sr(), 1e-12);
    // Each heading of the sweep on its own, from scratch, never beats the sweep's answer.
    const HazardIndex index(s.hazards);
    HeadingSolver single(s, index);
    for (int i = 0; i < *settings.headings; ++i) {
      const auto found = single.solve(2.0 * kPi * i / *settings.headings, *s.target);
      if (found) {
        EXPECT_GE(found->distance, r.offset - 1e-12) << "heading " << i;
      }
    }
  }
}

TEST(SweepSolver, NoSafeHeadingIsNoSolution) {
  Scenario s;
  s.region = {{0.0, 0.0}, {4.0, 4.0}};
  s.lander = paper_lander();
  s.hazards = {polygon({{-1.0, -1.0}, {5.0, -1.0}, {5.0, 5.0}, {-1.0, 5.0}})};
  Planner planner(s);
  SolveSettings settings;
  settings.method = Method::kSweep;
  settings.headings = 12;
  const SolveResult r = planner.solve({2.0, 2.0}, settings);
  EXPECT_EQ(r.status, Status::kNoSolution);
  EXPECT_FALSE(r.pose);
}

}  // namespace
}  // namespace landsite
