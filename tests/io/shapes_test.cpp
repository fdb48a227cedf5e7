// Scenarios with hazards and lander pieces of any shape (docs/shapes.md): they load as convex
// pieces mapped to the shapes as given, and the exact optimum on a non-convex map equals the
// optimum on the same map written out by hand as convex pieces.

#include <gtest/gtest.h>

#include <string>

#include "landsite/io.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"

namespace landsite {
namespace {

Scenario load(const std::string& text) {
  Expected<LoadedScenario> r = parse_scenario(text);
  EXPECT_TRUE(r) << (r ? "" : r.error().message());
  return r ? std::move(r->scenario) : Scenario{};
}

// A U-shaped crater rim, an L-shaped ridge and a square rough patch with a safe hole, and the
// same map with every shape cut into convex pieces by hand.
const char* kLander = R"("lander": [[[-0.4, -0.3], [0.4, -0.3], [0.4, 0.3], [-0.4, 0.3]]])";
const std::string kNonConvex =
    std::string(R"({"region": {"min": [0, 0], "max": [20, 20]}, )") + kLander + R"(, "hazards": [
  [[2, 2], [8, 2], [8, 8], [6, 8], [6, 4], [4, 4], [4, 8], [2, 8]],
  [[11, 2], [18, 2], [18, 4], [13, 4], [13, 9], [11, 9]],
  {"outer": [[4, 11], [16, 11], [16, 18], [4, 18]], "holes": [[[8, 13], [12, 13], [12, 16], [8, 16]]]}
]})";
const std::string kHandMade =
    std::string(R"({"region": {"min": [0, 0], "max": [20, 20]}, )") + kLander + R"(, "hazards": [
  [[2, 2], [8, 2], [8, 4], [2, 4]], [[2, 4], [4, 4], [4, 8], [2, 8]], [[6, 4], [8, 4], [8, 8], [6, 8]],
  [[11, 2], [18, 2], [18, 4], [11, 4]], [[11, 4], [13, 4], [13, 9], [11, 9]],
  [[4, 11], [16, 11], [16, 13], [4, 13]], [[4, 16], [16, 16], [16, 18], [4, 18]],
  [[4, 13], [8, 13], [8, 16], [4, 16]], [[12, 13], [16, 13], [16, 16], [12, 16]]
]})";

TEST(Shapes, NonConvexHazardsLoadAsPiecesMappedToTheirShapes) {
  const Scenario s = load(kNonConvex);
  ASSERT_EQ(s.hazard_shapes.size(), 3u);
  ASSERT_EQ(s.hazard_shape_of.size(), s.hazards.size());
  std::vector<double> area(3, 0.0);
  for (std::size_t i = 0; i < s.hazards.size(); ++i) {
    area[s.hazard_of_piece(i)] += s.hazards[i].area();
  }
  EXPECT_DOUBLE_EQ(area[0], 36.0 - 8.0);
  EXPECT_DOUBLE_EQ(area[1], 14.0 + 10.0);
  EXPECT_DOUBLE_EQ(area[2], 84.0 - 12.0);
  EXPECT_EQ(s.hazard_shapes[2].holes.size(), 1u);
  EXPECT_FALSE(verify(s, Pose2{{10, 14.5}, 0.0}).overlaps.size() > 0);  // inside the hole
  const VerifyReport hit = verify(s, Pose2{{3, 6}, 0.0});
  ASSERT_FALSE(hit.safe);
  EXPECT_EQ(s.hazard_of_piece(hit.overlaps[0].hazard), 0u);
}

TEST(Shapes, ConvexInputKeepsOnePiecePerHazard) {
  const Scenario s = load(kHandMade);
  EXPECT_EQ(s.hazards.size(), 9u);
  EXPECT_EQ(s.hazard_shapes.size(), 9u);
  for (std::size_t i = 0; i < s.hazards.size(); ++i) EXPECT_EQ(s.hazard_of_piece(i), i);
}

TEST(Shapes, NonConvexLanderIsTheUnionOfItsPieces) {
  const Scenario s = load(R"({"region": {"min": [0, 0], "max": [10, 10]},
    "lander": [[[-1, -1], [1, -1], [1, 1], [0.5, 1], [0.5, 0], [-0.5, 0], [-0.5, 1], [-1, 1]]],
    "hazards": [[[4, 4], [6, 4], [6, 6], [4, 6]]]})");
  EXPECT_GE(s.lander.size(), 3u);
  EXPECT_EQ(s.lander_shapes.size(), 1u);
  double area = 0.0;
  for (const ConvexPolygon& p : s.lander) area += p.area();
  EXPECT_DOUBLE_EQ(area, 4.0 - 1.0);
  // The notch of the U straddles a thin hazard: safe only because the notch is open.
  const Scenario t = load(R"({"region": {"min": [0, 0], "max": [10, 10]},
    "lander": [[[-1, -1], [1, -1], [1, 1], [0.5, 1], [0.5, 0], [-0.5, 0], [-0.5, 1], [-1, 1]]],
    "hazards": [[[4.8, 5.2], [5.2, 5.2], [5.2, 7], [4.8, 7]]]})");
  EXPECT_TRUE(verify(t, Pose2{{5, 5}, 0.0}).safe);
}

TEST(Shapes, ExactOptimumEqualsTheHandMadeConvexMap) {
  Planner shaped(load(kNonConvex));
  Planner hand(load(kHandMade));
  const Scenario hand_scenario = load(kHandMade);
  SolveSettings settings;
  settings.method = Method::kExact;
  const Vec2 targets[] = {{5, 3}, {5, 6}, {12, 6}, {10, 14.5}, {6, 15}, {15, 3}, {3, 12}};
  for (Vec2 target : targets) {
    const SolveResult a = shaped.solve(target, settings);
    const SolveResult b = hand.solve(target, settings);
    ASSERT_EQ(a.status, Status::kOptimal) << target.x << "," << target.y;
    ASSERT_EQ(b.status, Status::kOptimal);
    EXPECT_NEAR(a.offset, b.offset, 2e-6 * 20.0) << target.x << "," << target.y;
    // The pose found on the decomposed map is safe against the hand-made pieces too.
    ASSERT_TRUE(a.pose);
    EXPECT_TRUE(verify(hand_scenario, *a.pose).safe);
  }
}

}  // namespace
}  // namespace landsite
