// verify, the independent safety check: touching is safe, overlaps are found with the right
// (piece, hazard) pairs and depths, the clearance is the brute-force minimum distance, and the
// tolerance is a fraction of D_sr (so a scenario behaves the same in any unit).

#include "landsite/verify.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "landsite/scenario.hpp"
#include "reference/brute_force.hpp"

namespace landsite {
namespace {

using testing::Rng;
using testing::uniform;

ConvexPolygon poly(std::vector<Vec2> pts) {
  auto p = ConvexPolygon::from_points(pts);
  EXPECT_TRUE(p.has_value());
  return std::move(p).value();
}

ConvexPolygon box(Vec2 lo, Vec2 hi) { return poly({lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}); }

// Region [0, 20]^2 (D_sr = 20); a lander made of a body [-1, 1]^2 and two feet beside it.
Scenario base_scenario() {
  Scenario s;
  s.region = {{0, 0}, {20, 20}};
  s.lander.push_back(box({-1, -1}, {1, 1}));           // piece 0: body
  s.lander.push_back(box({1.5, -0.5}, {2.5, 0.5}));    // piece 1: right foot
  s.lander.push_back(box({-2.5, -0.5}, {-1.5, 0.5}));  // piece 2: left foot
  return s;
}

TEST(Verify, NoHazardsIsSafeWithInfiniteClearance) {
  const Scenario s = base_scenario();
  const VerifyReport r = verify(s, Pose2{{10, 10}, 0.3});
  EXPECT_TRUE(r.safe);
  EXPECT_TRUE(r.in_region);
  EXPECT_EQ(r.clearance, kInf);
  EXPECT_TRUE(r.overlaps.empty());
}

TEST(Verify, TouchingIsSafe) {
  Scenario s = base_scenario();
  // At F = (10, 10): the right foot's right edge is x = 12.5, the body's top edge y = 11.
  s.hazards.push_back(box({12.5, 9}, {14, 11}));  // edge on edge with the right foot
  s.hazards.push_back(box({9, 11}, {11, 12}));    // edge on edge with the body
  s.hazards.push_back(box({11, 11}, {12, 12}));   // corner to corner with the body
  const VerifyReport r = verify(s, Pose2{{10, 10}, 0.0});
  EXPECT_TRUE(r.safe);
  EXPECT_TRUE(r.overlaps.empty());
  EXPECT_EQ(r.clearance, 0.0);

  // Touching under a true rotation, in floating point: the body turned by 45 degrees has a
  // vertex at x = 10 + sqrt(2); a hazard whose left edge is there touches it.
  Scenario t = base_scenario();
  t.lander.resize(1);
  const double x = 10.0 + std::sqrt(2.0);
  t.hazards.push_back(poly({{x, 9}, {x + 2, 9}, {x + 2, 11}, {x, 11}}));
  const VerifyReport rt = verify(t, Pose2{{10, 10}, kPi / 4});
  EXPECT_TRUE(rt.safe);
  // Contact up to rounding (either side of it: an overlap within the tolerance is reported as 0).
  EXPECT_NEAR(rt.clearance, 0.0, 1e-12);
  // A little further in is an overlap; a little further out is a gap.
  const VerifyReport in = verify(t, Pose2{{10.001, 10}, kPi / 4});
  EXPECT_FALSE(in.safe);
  ASSERT_EQ(in.overlaps.size(), 1U);
  EXPECT_NEAR(in.overlaps[0].depth, 0.001, 1e-9);
  const VerifyReport out = verify(t, Pose2{{9.999, 10}, kPi / 4});
  EXPECT_TRUE(out.safe);
  EXPECT_NEAR(out.clearance, 0.001, 1e-9);
}

TEST(Verify, OverlapsNameThePairsAndDepths) {
  Scenario s = base_scenario();
  // F = (10, 10), theta = 0: right foot [11.5, 12.5] x [9.5, 10.5], left foot
  // [7.5, 8.5] x [9.5, 10.5], body [9, 11]^2.
  s.hazards.push_back(box({3, 3}, {4, 4}));            // 0: far away
  s.hazards.push_back(box({12.3, 9}, {13, 11}));       // 1: right foot, depth 0.2
  s.hazards.push_back(box({7.0, 10.45}, {8.0, 12}));   // 2: left foot, depth 0.05 (from above)
  s.hazards.push_back(box({10.2, 11.6}, {11.5, 13}));  // 3: apart, gap 0.6 to the body
  s.hazards.push_back(box({9.5, 8.0}, {10.5, 9.3}));   // 4: body, depth 0.3 (from below)
  const VerifyReport r = verify(s, Pose2{{10, 10}, 0.0});
  EXPECT_FALSE(r.safe);
  EXPECT_TRUE(r.in_region);
  ASSERT_EQ(r.overlaps.size(), 3U);
  // In (piece, hazard) order.
  EXPECT_EQ(r.overlaps[0].lander_piece, 0U);
  EXPECT_EQ(r.overlaps[0].hazard, 4U);
  EXPECT_NEAR(r.overlaps[0].depth, 0.3, 1e-12);
  EXPECT_EQ(r.overlaps[1].lander_piece, 1U);
  EXPECT_EQ(r.overlaps[1].hazard, 1U);
  EXPECT_NEAR(r.overlaps[1].depth, 0.2, 1e-12);
  EXPECT_EQ(r.overlaps[2].lander_piece, 2U);
  EXPECT_EQ(r.overlaps[2].hazard, 2U);
  EXPECT_NEAR(r.overlaps[2].depth, 0.05, 1e-12);
  // The clearance is the deepest overlap, negated, at its pair.
  EXPECT_NEAR(r.clearance, -0.3, 1e-12);
  EXPECT_EQ(r.nearest_piece, 0U);
  EXPECT_EQ(r.nearest_hazard, 4U);

  // Turned by 90 degrees (true rotation) the feet point up and down: the right foot becomes
  // [9.5, 10.5] x [11.5, 12.5] and meets hazard 3 (depth 0.3 along x), the left foot becomes
  // [9.5, 10.5] x [7.5, 8.5] and meets hazard 4 (depth 0.5 along y); the body is unchanged.
  const VerifyReport q = verify(s, Pose2{{10, 10}, kPi / 2});
  EXPECT_FALSE(q.safe);
  ASSERT_EQ(q.overlaps.size(), 3U);
  EXPECT_EQ(q.overlaps[0].lander_piece, 0U);
  EXPECT_EQ(q.overlaps[0].hazard, 4U);
  EXPECT_NEAR(q.overlaps[0].depth, 0.3, 1e-12);
  EXPECT_EQ(q.overlaps[1].lander_piece, 1U);
  EXPECT_EQ(q.overlaps[1].hazard, 3U);
  EXPECT_NEAR(q.overlaps[1].depth, 0.3, 1e-12);
  EXPECT_EQ(q.overlaps[2].lander_piece, 2U);
  EXPECT_EQ(q.overlaps[2].hazard, 4U);
  EXPECT_NEAR(q.overlaps[2].depth, 0.5, 1e-12);
  EXPECT_NEAR(q.clearance, -0.5, 1e-12);
  EXPECT_EQ(q.nearest_piece, 2U);
  EXPECT_EQ(q.nearest_hazard, 4U);
  // Clear of everything at F = (16, 16): the nearest pair is the left foot
  // [13.5, 14.5] x [15.5, 16.5] and hazard 3's corner (11.5, 13), corner to corner.
  const VerifyReport clear = verify(s, Pose2{{16, 16}, 0.0});
  EXPECT_TRUE(clear.safe);
  EXPECT_NEAR(clear.clearance, std::hypot(2.0, 2.5), 1e-12);
  EXPECT_EQ(clear.nearest_piece, 2U);
  EXPECT_EQ(clear.nearest_hazard, 3U);
}

TEST(Verify, InRegionUsesTheToleranceOnF) {
  const Scenario s = base_scenario();
  EXPECT_TRUE(verify(s, Pose2{{0, 0}, 0}).in_region);  // on the corner
  EXPECT_TRUE(verify(s, Pose2{{20, 7}, 0}).in_region);
  EXPECT_TRUE(verify(s, Pose2{{20 + 0.5 * s.tolerance(), 7}, 0}).in_region);
  EXPECT_FALSE(verify(s, Pose2{{20 + 2.0 * s.tolerance(), 7}, 0}).in_region);
  EXPECT_FALSE(verify(s, Pose2{{-1, 7}, 0}).in_region);
}

// Brute force over every (piece, hazard) pair, sharing no code with verify: edge-pair
// distances for separated pairs.
TEST(Verify, ClearanceIsTheBruteForceMinimumDistance) {
  Rng rng(2024);
  int safe = 0;
  int unsafe = 0;
  for (int t = 0; t < 400; ++t) {
    Scenario s;
    s.region = {{0, 0}, {20, 20}};
    const int pieces = std::uniform_int_distribution<int>(1, 4)(rng);
    for (int h = 0; h < pieces; ++h) {
      s.lander.push_back(testing::random_convex(rng, {uniform(rng, -1, 1), uniform(rng, -1, 1)},
                                                uniform(rng, 0.2, 0.8)));
    }
    const int hazards = std::uniform_int_distribution<int>(1, 12)(rng);
    for (int k = 0; k < hazards; ++k) {
      s.hazards.push_back(testing::random_convex(rng, {uniform(rng, 5, 15), uniform(rng, 5, 15)},
                                                 uniform(rng, 0.3, 2.0)));
    }
    const Pose2 pose{{uniform(rng, 5, 15), uniform(rng, 5, 15)}, uniform(rng, -kPi, kPi)};
    const VerifyReport r = verify(s, pose);

    double min_distance = kInf;
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    bool borderline = false;
    for (std::size_t h = 0; h < s.lander.size(); ++h) {
      std::vector<Vec2> placed;
      for (Vec2 v : s.lander[h].vertices()) placed.push_back(pose.apply(v));
      for (std::size_t k = 0; k < s.hazards.size(); ++k) {
        const std::vector<Vec2> hz = testing::to_vector(s.hazards[k].vertices());
        if (testing::brute_overlap(placed, hz)) {
          pairs.emplace_back(h, k);
        } else {
          const double d = testing::brute_distance(placed, hz);
          min_distance = std::min(min_distance, d);
          borderline = borderline || d < 1e-6;
        }
      }
    }
    if (borderline) continue;  // rounding decides contacts; the touching tests cover them
    ASSERT_EQ(r.overlaps.size(), pairs.size()) << t;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      EXPECT_EQ(r.overlaps[i].lander_piece, pairs[i].first) << t;
      EXPECT_EQ(r.overlaps[i].hazard, pairs[i].second) << t;
      EXPECT_GT(r.overlaps[i].depth, 0.0);
    }
    EXPECT_EQ(r.safe, pairs.empty());
    if (pairs.empty()) {
      ++safe;
      EXPECT_NEAR(r.clearance, min_distance, 1e-12) << t;
      // The nearest pair attains it.
      const ConvexPolygon placed = s.lander[r.nearest_piece].transformed(pose);
      EXPECT_NEAR(testing::brute_distance(placed, s.hazards[r.nearest_hazard]), r.clearance, 1e-12);
    } else {
      ++unsafe;
      EXPECT_LT(r.clearance, 0.0);
      // Minus the deepest overlap, which the brute-force translation search confirms.
      double deepest = 0.0;
      for (const Overlap& o : r.overlaps) deepest = std::max(deepest, o.depth);
      EXPECT_DOUBLE_EQ(r.clearance, -deepest);
      if (t % 10 == 0) {
        const Overlap& o = r.overlaps.front();
        const double brute = testing::brute_penetration_depth(
            s.lander[o.lander_piece].transformed(pose), s.hazards[o.hazard], 180);
        EXPECT_LE(o.depth, brute + 1e-9);
        EXPECT_GE(o.depth / std::cos(kPi / 180) + 1e-9, brute);
      }
    }
  }
  EXPECT_GT(safe, 50);
  EXPECT_GT(unsafe, 50);
}

// The same scenario in different units: an overlap of 0.3 tolerance is contact, 3 tolerances
// is an overlap, whatever the scale; the tolerance is 1e-9 D_sr.
TEST(Verify, ToleranceIsRelativeToDsr) {
  for (double unit : {1e-3, 1.0, 1e3, 1e6}) {
    Scenario s;
    s.region = {{0, 0}, {20 * unit, 10 * unit}};  // D_sr = 20 unit (the longer side)
    s.lander.push_back(box({-unit, -unit}, {unit, unit}));
    EXPECT_DOUBLE_EQ(s.tolerance(), 1e-9 * 20 * unit);
    const double tol = s.tolerance();
    const Vec2 f{10 * unit, 5 * unit};
    for (double depth_in_tol : {0.3, 3.0}) {
      // A hazard whose left edge is `depth` inside the lander's right edge.
      Scenario t = s;
      const double x = f.x + unit - depth_in_tol * tol;
      t.hazards.push_back(
          poly({{x, f.y - unit}, {x + unit, f.y - unit}, {x + unit, f.y + unit}, {x, f.y + unit}}));
      const VerifyReport r = verify(t, Pose2{f, 0.0});
      if (depth_in_tol < 1.0) {
        EXPECT_TRUE(r.safe) << unit;
        EXPECT_EQ(r.clearance, 0.0) << unit;  // contact within the tolerance
        // An explicit tolerance of 0 makes the same contact an overlap.
        EXPECT_FALSE(verify(t, Pose2{f, 0.0}, 0.0).safe) << unit;
      } else {
        EXPECT_FALSE(r.safe) << unit;
        ASSERT_EQ(r.overlaps.size(), 1U);
        EXPECT_NEAR(r.overlaps[0].depth, depth_in_tol * tol, 1e-3 * tol) << unit;
        // A looser explicit tolerance accepts it.
        EXPECT_TRUE(verify(t, Pose2{f, 0.0}, 10.0 * tol).safe) << unit;
      }
    }
  }
}

TEST(Verify, FarFromOriginScenario) {
  // A map at 1e7 offsets (D_sr = 20): coordinates carry ~2e-9 of rounding, below the
  // tolerance 2e-8, so an exact contact stays safe and a 1e-6 overlap is still found.
  const Vec2 off{1e7, -1e7};
  Scenario s;
  s.region = {off, off + Vec2{20, 20}};
  s.lander.push_back(box({-1, -1}, {1, 1}));
  s.hazards.push_back(box(off + Vec2{11.0, 9.0}, off + Vec2{12.0, 11.0}));
  EXPECT_TRUE(verify(s, Pose2{off + Vec2{10, 10}, 0.0}).safe);
  EXPECT_TRUE(verify(s, Pose2{off + Vec2{10, 10}, 2 * kPi}).safe);  // the same turn
  const VerifyReport r = verify(s, Pose2{off + Vec2{10 + 1e-6, 10}, 0.0});
  EXPECT_FALSE(r.safe);
  ASSERT_EQ(r.overlaps.size(), 1U);
  EXPECT_NEAR(r.overlaps[0].depth, 1e-6, 1e-8);
}

}  // namespace
}  // namespace landsite
