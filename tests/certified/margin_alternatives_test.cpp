// Safety margins (hazards grown conservatively, for every method) and ranked alternatives
// (separated, safe, in order), checked against their definitions.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/grown_scenario.hpp"
#include "core/hazard_index.hpp"
#include "exact/heading_solver.hpp"
#include "geometry/polygon_offset.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

using testing::distance_to_polygon;
using testing::paper_lander;
using testing::polygon;
using testing::random_hazard;
using testing::random_map;

TEST(Margin, GrownPolygonContainsTheDiscSumAndStaysCloseToIt) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-50.0, 50.0);
  std::uniform_real_distribution<double> size(0.01, 5.0);
  for (int trial = 0; trial < 200; ++trial) {
    const ConvexPolygon h = random_hazard(rng, {coord(rng), coord(rng)}, size(rng));
    const double margin = std::pow(10.0, -3.0 + 4.0 * (trial % 50) / 50.0);  // 1e-3 .. 10
    const ConvexPolygon g = grow_polygon(h, margin);
    // Contains hazard (+) disc(margin): every vertex pushed out by the margin in any direction
    // (the sum's boundary is made of those arcs and of the edges moved out).
    for (const Vec2 v : h.vertices()) {
      for (int k = 0; k < 720; ++k) {
        const Vec2 p = v + rotate(Vec2{margin, 0.0}, 2.0 * kPi * k / 720);
        EXPECT_LE(max_edge_distance(g.vertices(), g.normals(), p), 1e-12 * (1.0 + margin))
            << "trial " << trial;
      }
    }
    // Not much more: every vertex of the grown polygon within (margin + pad) / cos(7.5 deg) of
    // h, the pad 1e-11 of its largest coordinate (polygon_offset.hpp).
    double largest = margin;
    for (const Vec2 v : h.vertices()) largest = std::max({largest, std::abs(v.x), std::abs(v.y)});
    const double reach = (margin + 1e-11 * largest) / std::cos(0.5 * kMarginArcStep);
    for (const Vec2 v : g.vertices()) {
      EXPECT_LE(distance_to_polygon(h, v), reach * (1 + 1e-9)) << "trial " << trial;
    }
    EXPECT_LE(g.size(), h.size() + 24 + 1);
  }
  const ConvexPolygon square = polygon({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}});
  EXPECT_EQ(grow_polygon(square, 0.0).vertices().size(), 4u);
}

TEST(Margin, TinyMarginsKeepEveryCornerOfTheHazard) {
  // A margin far below the hazard's size puts a corner's tangent points within ConvexPolygon's
  // collinearity tolerance of each other; the clean-up used to drop them all and cut the corner
  // off (found by fuzz_solver: an unsafe pose with --margin 1e-9; its input is in the corpus as
  // tiny_margin_corner). Before the fix 2048 of these 120,000 polygons left a hazard vertex
  // outside, by up to 1 unit.
  std::mt19937 rng(5);
  int grown_count = 0;
  for (int t = 0; t < 20000; ++t) {
    const auto h = testing::random_far_hull(rng, 3 + t % 5);
    if (!h) continue;
    for (const double margin : {1e-12, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6}) {
      const ConvexPolygon g = grow_polygon(*h, margin);
      ++grown_count;
      for (const Vec2 v : h->vertices()) {
        ASSERT_LE(max_edge_distance(g.vertices(), g.normals(), v), -margin)
            << "hazard " << t << ", margin " << margin;
      }
    }
  }
  EXPECT_GT(grown_count, 100000);
}

TEST(Margin, GrowsEveryObstacleOfTheScenario) {
  const Scenario s = random_map(4, 30);
  const Scenario g = grow_hazards(s, 0.25);
  ASSERT_EQ(g.hazards.size(), s.hazards.size());
  for (std::size_t k = 0; k < s.hazards.size(); ++k) {
    EXPECT_GT(g.hazards[k].area(), s.hazards[k].area());
    for (const Vec2 v : s.hazards[k].vertices()) {
      // Every original vertex lies at least the margin inside the grown hazard.
      EXPECT_LE(max_edge_distance(g.hazards[k].vertices(), g.hazards[k].normals(), v),
                -0.25 + 1e-9);
    }
  }
  EXPECT_EQ(g.lander.size(), s.lander.size());
  EXPECT_EQ(g.region.min, s.region.min);
}

TEST(Margin, EveryMethodKeepsTheMarginFromTheOriginalHazards) {
  const Scenario s = random_map(5, 25);
  Planner planner(s);
  const double margin = 0.3;
  for (const Method m : {Method::kExact, Method::kSweep, Method::kCircle}) {
    SolveSettings settings;
    settings.method = m;
    settings.headings = 90;
    settings.margin = margin;
    const SolveResult r = planner.solve(*s.target, settings);
    ASSERT_TRUE(r.pose) << to_string(m);
    EXPECT_EQ(r.counter("margin"), margin);
    // Safe against the grown hazards (the result's clearance is measured to them) ...
    EXPECT_GE(r.clearance, 0.0);
    // ... so at least the margin away from every original hazard.
    const VerifyReport original = verify(s, *r.pose);
    EXPECT_TRUE(original.safe);
    EXPECT_GE(original.clearance, margin * (1.0 - 1e-9)) << to_string(m);
    // And never closer to the target than without the margin.
    SolveSettings plain = settings;
    plain.margin = 0.0;
    const SolveResult p = planner.solve(*s.target, plain);
    ASSERT_TRUE(p.pose);
    if (m == Method::kExact) {
      EXPECT_GE(r.offset, p.offset - 1e-6 * s.d_sr());
    }
  }
}

TEST(Margin, CertifiedOptimumWithAMarginMatchesTheGrownScenarioSolvedDirectly) {
  const Scenario s = random_map(6, 20);
  Planner with_margin(s);
  Planner grown(grow_hazards(s, 0.2));
  SolveSettings settings;
  settings.margin = 0.2;
  const SolveResult a = with_margin.solve(*s.target, settings);
  const SolveResult b = grown.solve(*s.target, SolveSettings{});
  ASSERT_EQ(a.status, Status::kOptimal);
  ASSERT_EQ(b.status, Status::kOptimal);
  ASSERT_TRUE(a.pose && b.pose);
  // The same problem, certified twice: with a margin the bound relaxes the hazards themselves
  // and adds the margin polygon (docs/certificate.md 8.1), so the bounds differ, but each
  // optimum is within the tolerance of the other, and no bound exceeds either optimum.
  const double tol = SolveSettings{}.tolerance_or_default() * s.d_sr();
  EXPECT_NEAR(a.offset, b.offset, tol);
  EXPECT_LE(a.bound, b.offset + 1e-12);
  EXPECT_LE(b.bound, a.offset + 1e-12);
  EXPECT_GE(a.bound, a.offset - tol);
  EXPECT_EQ(verify(grow_hazards(s, 0.2), *a.pose).safe, true);
}

void expect_ranked_and_separated(const Scenario& s, const SolveResult& r, double separation) {
  ASSERT_TRUE(r.pose);
  std::vector<Pose2> poses = {*r.pose};
  double previous = r.offset;
  for (const Alternative& a : r.alternatives) {
    const VerifyReport v = verify(s, a.pose);
    EXPECT_TRUE(v.safe && v.in_region);
    EXPECT_EQ(a.clearance, v.clearance);
    EXPECT_NEAR(a.offset, weighted_offset(s.weights, a.pose.t, r.target), 1e-12);
    EXPECT_GE(a.offset, previous - 1e-6 * s.d_sr());  // ranked by offset
    previous = a.offset;
    for (const Pose2& p : poses) EXPECT_GE(norm(a.pose.t - p.t), separation - 1e-9);
    poses.push_back(a.pose);
  }
}

TEST(Alternatives, SeparatedSafeAndRankedForExactAndSweep) {
  for (unsigned seed = 41; seed < 44; ++seed) {
    const Scenario s = random_map(seed, 25);
    Planner planner(s);
    for (const Method m : {Method::kExact, Method::kSweep}) {
      SolveSettings settings;
      settings.method = m;
      settings.headings = 120;
      settings.alternatives = 3;
      settings.separation = 1.5;
      const SolveResult r = planner.solve(*s.target, settings);
      EXPECT_EQ(r.alternatives.size(), 3u) << to_string(m) << " seed " << seed;
      expect_ranked_and_separated(s, r, 1.5);
    }
  }
}

TEST(Alternatives, EachIsTheCertifiedOptimumOutsideTheKeepOutsOfTheEarlierOnes) {
  const Scenario s = random_map(45, 25);
  Planner planner(s);
  SolveSettings settings;
  settings.alternatives = 2;
  settings.separation = 2.0;
  const SolveResult r = planner.solve(*s.target, settings);
  ASSERT_EQ(r.status, Status::kOptimal);
  ASSERT_EQ(r.alternatives.size(), 2u);
  // Independent check of the first alternative: exact per-heading solves over a dense sweep,
  // outside the same keep-out about the primary pose, never beat it.
  const HazardIndex index(s.hazards);
  HeadingSolver single(s, index);
  const std::vector<ConvexPolygon> keep_out = {circumscribed_polygon(r.pose->t, 2.0, 64)};
  single.set_keep_outs(keep_out);
  for (int i = 0; i < 360; ++i) {
    const auto f = single.solve(2.0 * kPi * i / 360, *s.target);
    if (f) {
      EXPECT_GE(f->distance, r.alternatives[0].offset - 1e-6 * s.d_sr()) << "heading " << i;
    }
  }
}

TEST(Alternatives, ZeroSeparationMeansFootprintsThatCannotOverlap) {
  const Scenario s = random_map(46, 20);
  Planner planner(s);
  SolveSettings settings;
  settings.alternatives = 2;
  const SolveResult r = planner.solve(*s.target, settings);
  ASSERT_EQ(r.alternatives.size(), 2u);
  expect_ranked_and_separated(s, r, 2.0 * s.lander_radius());
}

TEST(Alternatives, StopWhenNoFurtherSeparatedPoseExists) {
  // An empty 3 x 3 region and a separation of 1.8: the primary pose is the centre, and only
  // the four corners' neighbourhoods are 1.8 from it and from each other.
  Scenario s;
  s.region = {{0.0, 0.0}, {3.0, 3.0}};
  s.lander = paper_lander();
  Planner planner(s);
  SolveSettings settings;
  settings.alternatives = 10;
  settings.separation = 1.8;
  const SolveResult r = planner.solve({1.5, 1.5}, settings);
  ASSERT_TRUE(r.pose);
  EXPECT_EQ(r.offset, 0.0);
  EXPECT_GE(r.alternatives.size(), 1u);
  EXPECT_LE(r.alternatives.size(), 4u);
  ASSERT_FALSE(r.alternatives.empty());
  // The nearest point 1.8 from the centre (the keep-out polygon reaches 1.8 / cos(pi / 64)).
  EXPECT_GE(r.alternatives[0].offset, 1.8 - 1e-9);
  EXPECT_LE(r.alternatives[0].offset, 1.8 / std::cos(kPi / 64) + 1e-6 * s.d_sr());
  expect_ranked_and_separated(s, r, 1.8);
}

}  // namespace
}  // namespace landsite
