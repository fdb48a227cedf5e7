// The hazards that `landsite export-miqp` keeps (MiqpSolver::hazards_within_reach): every hazard
// it drops is one that no pose with F in the region touches, at any heading (docs/miqp.md
// "Export"), checked by the exact verify at random poses; hazards that reach into the region's
// border strip are kept.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "core/hazard_index.hpp"
#include "landsite/verify.hpp"
#include "miqp/miqp_solver.hpp"
#include "support/miqp_scenarios.hpp"

namespace landsite {
namespace {

// A map whose hazards lie inside, across and around the region at distances on both sides of
// the lander's radius.
Scenario ring_map(std::mt19937& rng) {
  Scenario s = test::small_scenario(rng, 2, 3, 6);
  const double r = s.lander_radius();
  std::uniform_real_distribution<> angle(0.0, 2.0 * kPi);
  std::uniform_real_distribution<> gap(-0.5 * r, 3.0 * r);
  const Vec2 c = (s.region.min + s.region.max) * 0.5;
  for (int k = 0; k < 40; ++k) {
    // A point on the region's boundary, pushed out by a random gap; a small hazard about it.
    const double a = angle(rng);
    const Vec2 dir{std::cos(a), std::sin(a)};
    const double to_edge = 0.5 * s.d_sr() / std::max(std::abs(dir.x), std::abs(dir.y));
    s.hazards.push_back(test::random_convex(rng, c + dir * (to_edge + gap(rng)), 0.2 * r, 5));
  }
  return s;
}

TEST(ExportReach, EveryDroppedHazardIsOutOfReachOfEveryPoseInTheRegion) {
  std::mt19937 rng(15);
  int dropped_total = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const Scenario s = ring_map(rng);
    const HazardIndex index(s.hazards);
    const HazardIndex scan(s.hazards, HazardIndex::Mode::kScan);
    const MiqpSolver solver({s, index});
    const std::vector<std::uint32_t> kept = solver.hazards_within_reach();
    EXPECT_EQ(kept, MiqpSolver({s, scan}).hazards_within_reach());
    EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
    // The map of the dropped hazards only.
    Scenario dropped = s;
    dropped.hazards.clear();
    for (std::uint32_t k = 0; k < s.hazards.size(); ++k) {
      if (!std::binary_search(kept.begin(), kept.end(), k)) dropped.hazards.push_back(s.hazards[k]);
    }
    dropped_total += static_cast<int>(dropped.hazards.size());
    // Poses on the region's boundary (the closest F can come) and inside, every heading.
    std::uniform_real_distribution<> u(0.0, 1.0);
    for (int i = 0; i < 2000; ++i) {
      Vec2 f{s.region.min.x + u(rng) * s.region.size().x,
             s.region.min.y + u(rng) * s.region.size().y};
      const bool low = u(rng) < 0.5;
      if (i % 4 == 0) f.x = low ? s.region.min.x : s.region.max.x;
      if (i % 4 == 2) f.y = low ? s.region.min.y : s.region.max.y;
      const Pose2 pose{f, u(rng) * 2.0 * kPi};
      ASSERT_TRUE(verify(dropped, pose).safe) << "trial " << trial << " pose " << f.x << "," << f.y;
    }
  }
  EXPECT_GT(dropped_total, 20);  // the test drops hazards at all
}

TEST(ExportReach, HazardsTouchingTheBorderStripAreKept) {
  std::mt19937 rng(7);
  Scenario s = test::small_scenario(rng, 1, 2, 5);
  const double r = s.lander_radius();
  const double x = s.region.max.x;
  const double y = 0.5 * (s.region.min.y + s.region.max.y);
  // Within reach: its nearest point is 0.9 r beyond the right edge; out of reach: 1.1 r.
  s.hazards.push_back(test::polygon({{x + 0.9 * r, y}, {x + 3 * r, y - r}, {x + 3 * r, y + r}}));
  s.hazards.push_back(test::polygon({{x + 1.1 * r, y}, {x + 3 * r, y - r}, {x + 3 * r, y + r}}));
  const HazardIndex index(s.hazards);
  const MiqpSolver solver({s, index});
  const std::vector<std::uint32_t> kept = solver.hazards_within_reach();
  const auto n = static_cast<std::uint32_t>(s.hazards.size());
  EXPECT_TRUE(std::binary_search(kept.begin(), kept.end(), n - 2));
  EXPECT_FALSE(std::binary_search(kept.begin(), kept.end(), n - 1));
  // The kept one is really touched by a pose in the region: F on the edge, farthest vertex
  // turned to face it.
  Scenario near_only = s;
  near_only.hazards = {s.hazards[n - 2]};
  bool touched = false;
  for (int h = 0; h < 3600 && !touched; ++h) {
    touched = !verify(near_only, Pose2{{x, y}, h * kPi / 1800.0}).safe;
  }
  EXPECT_TRUE(touched);
}

}  // namespace
}  // namespace landsite
