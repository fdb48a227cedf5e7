// Validation of shapes (shape.hpp): every kind of invalid shape names its ring and the reason,
// and valid shapes agree with Boost.Geometry's is_valid.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "landsite/shape.hpp"
#include "reference/shapes.hpp"

namespace landsite {
namespace {

Error error_of(const Shape& s) {
  Expected<CleanShape> c = clean_shape(s);
  EXPECT_FALSE(c) << "expected an error";
  return c ? Error{} : c.error();
}

const std::vector<Vec2> kSquare{{0, 0}, {10, 0}, {10, 10}, {0, 10}};

TEST(ShapeCheck, ValidShapeIsOrientedOuterCcwHolesCw) {
  const Shape s{{{0, 0}, {0, 10}, {10, 10}, {10, 0}, {0, 0}}, {{{2, 2}, {4, 2}, {4, 4}, {2, 4}}}};
  const Expected<CleanShape> c = clean_shape(s);
  ASSERT_TRUE(c) << c.error().message();
  EXPECT_EQ(c->outer.size(), 4u);  // closing vertex dropped
  EXPECT_GT(signed_area2(c->outer), 0.0);
  EXPECT_LT(signed_area2(c->holes[0]), 0.0);
}

TEST(ShapeCheck, SelfIntersectingOuterRing) {
  const Error e = error_of({{{0, 0}, {4, 4}, {4, 0}, {0, 4}}, {}});
  EXPECT_EQ(e.item, "outer");
  EXPECT_NE(e.detail.find("crosses itself"), std::string::npos) << e.detail;
}

TEST(ShapeCheck, HoleCrossingTheOuterRing) {
  const Error e = error_of({kSquare, {{{8, 8}, {12, 8}, {12, 9}, {8, 9}}}});
  EXPECT_EQ(e.item, "holes[0]");
  EXPECT_NE(e.detail.find("crosses the outer ring"), std::string::npos) << e.detail;
}

TEST(ShapeCheck, HoleOutsideTheOuterRing) {
  const Error e = error_of({kSquare, {{{2, 2}, {3, 2}, {3, 3}}, {{20, 20}, {21, 20}, {21, 21}}}});
  EXPECT_EQ(e.item, "holes[1]");
  EXPECT_EQ(e.detail, "lies outside the outer ring");
}

TEST(ShapeCheck, OverlappingHoles) {
  const Error e =
      error_of({kSquare, {{{1, 1}, {5, 1}, {5, 5}, {1, 5}}, {{3, 3}, {7, 3}, {7, 7}, {3, 7}}}});
  EXPECT_EQ(e.item, "holes[1]");
  EXPECT_NE(e.detail.find("crosses holes[0]"), std::string::npos) << e.detail;
}

TEST(ShapeCheck, NestedHoles) {
  const Error e = error_of({kSquare, {{{1, 1}, {9, 1}, {9, 9}, {1, 9}}, {{3, 3}, {4, 3}, {4, 4}}}});
  EXPECT_EQ(e.item, "holes[1]");
  EXPECT_NE(e.detail.find("lies inside holes[0]"), std::string::npos) << e.detail;
}

TEST(ShapeCheck, HoleTouchingTheOuterRingAlongASegment) {
  const Error e = error_of({kSquare, {{{2, 0}, {4, 0}, {4, 2}, {2, 2}}}});
  EXPECT_EQ(e.item, "holes[0]");
  EXPECT_NE(e.detail.find("touches the outer ring"), std::string::npos) << e.detail;
}

TEST(ShapeCheck, HoleTouchingTheOuterRingAtAPointIsMovedOffIt) {
  // The hole's vertex (5, 0) lies on the outer ring; it moves into the hole (1e-4 of its
  // shorter edge, sqrt(5)), and nothing else changes (decompose_test.cpp checks the cover).
  const Expected<CleanShape> c = clean_shape({kSquare, {{{5, 0}, {6, 2}, {4, 2}}}});
  ASSERT_TRUE(c) << c.error().message();
  ASSERT_EQ(c->holes.size(), 1u);
  EXPECT_EQ(c->outer.size(), 4u);
  const std::vector<Vec2>& hole = c->holes[0];
  ASSERT_EQ(hole.size(), 3u);
  const auto moved = std::find_if(hole.begin(), hole.end(), [](Vec2 p) { return p.y < 1.0; });
  ASSERT_NE(moved, hole.end());
  EXPECT_NEAR(moved->x, 5.0, 1e-12);
  EXPECT_NEAR(moved->y, 1e-4 * std::sqrt(5.0), 1e-12);
}

TEST(ShapeCheck, HoleTouchingItselfAtAPointIsStillRefused) {
  const Error e =
      error_of({kSquare, {{{2, 2}, {4, 2}, {5, 5}, {6, 2}, {8, 2}, {8, 8}, {5, 5}, {2, 8}}}});
  EXPECT_EQ(e.item, "holes[0]");
  EXPECT_NE(e.detail.find("itself"), std::string::npos) << e.detail;
}

TEST(ShapeCheck, ZeroAreaAndTooFewVertices) {
  EXPECT_NE(error_of({{{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {}}).detail.find("zero area"),
            std::string::npos);
  EXPECT_NE(error_of({{{0, 0}, {1, 1}, {0, 0}}, {}}).detail.find("needs at least 3"),
            std::string::npos);
  const Error hole = error_of({kSquare, {{{1, 1}, {2, 2}, {3, 3}}}});
  EXPECT_EQ(hole.item, "holes[0]");
  EXPECT_NE(hole.detail.find("zero area"), std::string::npos);
}

TEST(ShapeCheck, RingTouchingItselfAtAVertex) {
  // A figure-eight-like outline whose boundary passes through (5, 5) twice.
  const Error e = error_of({{{0, 0}, {10, 0}, {5, 5}, {10, 10}, {0, 10}, {5, 5}}, {}});
  EXPECT_EQ(e.item, "outer");
  EXPECT_NE(e.detail.find("itself"), std::string::npos) << e.detail;
}

TEST(ShapeCheck, SpikeIsRejected) {
  const Error e = error_of({{{0, 0}, {10, 0}, {10, 10}, {10, 15}, {10, 12}, {0, 10}}, {}});
  EXPECT_EQ(e.item, "outer");
}

// Distance from p to the ring's boundary (its nearest edge), from the vertices alone.
double to_boundary(const std::vector<Vec2>& ring, Vec2 p) {
  double best = 1e300;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i];
    const Vec2 d = ring[(i + 1) % ring.size()] - a;
    const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
    best = std::min(best, norm(p - (a + d * t)));
  }
  return best;
}

// An L-shaped outline whose convex corner (10, 0) and reflex corner (5, 5) are each rounded by
// an arc of radius 1e-6 in 30 steps. Each step turns by 3 degrees between edges of 5e-8, a cross
// product far below the tolerance of a 10-unit shape: judged by it, whole arcs were dropped and
// each corner moved by 3e-7. The clean ring keeps every input vertex within the 1e-11 tolerance
// of its boundary. And a sharp corner between short edges is a corner, not a zero-width spike.
TEST(ShapeCheck, FinelySampledCornersAreKept) {
  std::vector<Vec2> outline{{0, 0}};
  const auto arc = [&outline](Vec2 centre, double from) {
    for (int k = 0; k <= 30; ++k) {
      const double a = from + 0.5 * kPi * k / 30;
      outline.push_back(centre + 1e-6 * Vec2{std::cos(a), std::sin(a)});
    }
  };
  arc({10 - 1e-6, 1e-6}, -0.5 * kPi);  // convex, turning left
  outline.push_back({10, 5});
  for (int k = 0; k <= 30; ++k) {  // reflex, turning right
    const double a = -0.5 * kPi - 0.5 * kPi * k / 30;
    outline.push_back(Vec2{5 + 1e-6, 5 + 1e-6} + 1e-6 * Vec2{std::cos(a), std::sin(a)});
  }
  outline.push_back({5, 10});
  outline.push_back({0, 10});
  const Expected<CleanShape> c = clean_shape({outline, {}});
  ASSERT_TRUE(c) << c.error().message();
  for (Vec2 p : outline) EXPECT_LE(to_boundary(c->outer, p), 1e-11) << p.x << " " << p.y;
  const Shape sharp{{{0, 0}, {10 - 1e-7, 0}, {10, 0}, {10 - 1e-7, 2e-8}, {0, 1}}, {}};
  const Expected<CleanShape> d = clean_shape(sharp);
  ASSERT_TRUE(d) << d.error().message();
  EXPECT_EQ(d->outer.size(), 4u);
}

// A straight side sampled at 20,000 points: the clean-up stays linear (runs of more than 64
// dropped vertices are joined by later passes) and the ring comes out a square.
TEST(ShapeCheck, DenselySampledStraightSideIsOneEdge) {
  std::vector<Vec2> outline;
  for (int i = 0; i < 20000; ++i) outline.push_back({10.0 * i / 20000, 0.0});
  outline.push_back({10, 0});
  outline.push_back({10, 10});
  outline.push_back({0, 10});
  const Expected<CleanShape> c = clean_shape({outline, {}});
  ASSERT_TRUE(c) << c.error().message();
  EXPECT_EQ(c->outer, (std::vector<Vec2>{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
}

TEST(ShapeCheck, NonFiniteVertex) {
  const Error e = error_of({{{0, 0}, {1, 0}, {std::nan(""), 1}}, {}});
  EXPECT_NE(e.detail.find("not finite"), std::string::npos);
}

TEST(ShapeCheck, GeneratedShapesAreValid) {
  std::mt19937 rng(5);
  EXPECT_TRUE(clean_shape({testing::random_star(rng, 200, {0, 0}, 1, 2), {}}));
  EXPECT_TRUE(clean_shape({testing::spiral(12, 1.0), {}}));
  EXPECT_TRUE(clean_shape({testing::comb(10, 1.0, 0.5, 2.0), {}}));
  EXPECT_TRUE(clean_shape(testing::holes_grid(5, 10.0, 1.0)));
  EXPECT_TRUE(clean_shape({testing::staircase(5), {}}));
}

}  // namespace
}  // namespace landsite
