// Hand-made cases for the small kernels: Pose2 (apply, inverse, compose, angles of +/- pi),
// segment helpers, point in polygon, edge distances, the convex hull and Box2.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "landsite/geometry.hpp"
#include "reference/brute_force.hpp"

namespace landsite {
namespace {

using testing::Rng;
using testing::uniform;

void expect_near(Vec2 a, Vec2 b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
}

TEST(Pose2, ApplyRotatesCounterClockwiseThenTranslates) {
  const Pose2 p{{3, 4}, kPi / 2};
  expect_near(p.apply({1, 0}), {3, 5}, 1e-15);
  expect_near(p.apply({0, 1}), {2, 4}, 1e-15);
  expect_near(p.apply({0, 0}), {3, 4}, 0.0);
  const Pose2 identity{};
  EXPECT_EQ(identity.apply({1.5, -2.5}), (Vec2{1.5, -2.5}));
}

TEST(Pose2, AnglesOfPlusMinusPi) {
  // +pi and -pi are the same rotation: (x, y) -> (-x, -y).
  for (double theta : {kPi, -kPi}) {
    const Pose2 p{{0, 0}, theta};
    expect_near(p.apply({1, 0}), {-1, 0}, 1e-15);
    expect_near(p.apply({0, 2}), {0, -2}, 1e-15);
    expect_near(p.inverse().apply(p.apply({0.3, 0.7})), {0.3, 0.7}, 1e-15);
  }
  const Pose2 a{{1, 2}, kPi};
  const Pose2 b{{1, 2}, -kPi};
  expect_near(a.apply({5, -3}), b.apply({5, -3}), 1e-14);
  // Composing two half turns is a full turn.
  const Pose2 full = a.compose(a);
  expect_near(full.apply({5, -3}), {5, -3}, 1e-14);
  EXPECT_NEAR(full.theta, 2 * kPi, 1e-15);
}

TEST(Pose2, InverseAndComposeOnRandomMotions) {
  Rng rng(11);
  for (int t = 0; t < 1000; ++t) {
    const Pose2 a = testing::random_pose(rng, 100.0);
    const Pose2 b = testing::random_pose(rng, 100.0);
    const Pose2 c = testing::random_pose(rng, 100.0);
    const Vec2 p{uniform(rng, -50, 50), uniform(rng, -50, 50)};
    expect_near(a.inverse().apply(a.apply(p)), p, 1e-12);
    expect_near(a.apply(a.inverse().apply(p)), p, 1e-12);
    // (a * b)(p) = a(b(p)); associativity; a * a^-1 = identity.
    expect_near(a.compose(b).apply(p), a.apply(b.apply(p)), 1e-12);
    expect_near(a.compose(b).compose(c).apply(p), a.compose(b.compose(c)).apply(p), 1e-11);
    const Pose2 id = a.compose(a.inverse());
    expect_near(id.t, {0, 0}, 1e-12);
    EXPECT_NEAR(std::remainder(id.theta, 2 * kPi), 0.0, 1e-15);
    // Rigid: distances are preserved.
    const Vec2 q{uniform(rng, -50, 50), uniform(rng, -50, 50)};
    EXPECT_NEAR(norm(a.apply(p) - a.apply(q)), norm(p - q), 1e-12);
  }
}

TEST(Vec2, CrossPerpRotate) {
  EXPECT_EQ(cross({1, 0}, {0, 1}), 1.0);
  EXPECT_EQ(cross({0, 1}, {1, 0}), -1.0);
  EXPECT_EQ(perp({2, 3}), (Vec2{-3, 2}));
  expect_near(rotate({1, 0}, kPi / 4), {std::sqrt(0.5), std::sqrt(0.5)}, 1e-15);
  EXPECT_DOUBLE_EQ(norm({3, 4}), 5.0);
  EXPECT_DOUBLE_EQ(norm2({3, 4}), 25.0);
}

TEST(Segments, ClosestPointAndDistance) {
  const Vec2 a{0, 0};
  const Vec2 b{4, 0};
  EXPECT_EQ(closest_point_on_segment(a, b, {1, 3}), (Vec2{1, 0}));
  EXPECT_EQ(closest_point_on_segment(a, b, {-2, 1}), a);  // clamped to the ends
  EXPECT_EQ(closest_point_on_segment(a, b, {9, -1}), b);
  EXPECT_EQ(closest_point_on_segment(a, b, {2, 0}), (Vec2{2, 0}));  // on the segment
  EXPECT_DOUBLE_EQ(distance_to_segment(a, b, {1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(distance_to_segment(a, b, {7, 4}), 5.0);
  EXPECT_DOUBLE_EQ(distance_to_segment(a, b, {2, 0}), 0.0);
  // A zero-length segment is its point.
  EXPECT_EQ(closest_point_on_segment(a, a, {3, 4}), a);
  EXPECT_DOUBLE_EQ(distance_to_segment(a, a, {3, 4}), 5.0);
}

TEST(Segments, ClosestPointAgreesWithReferenceOnRandomSegments) {
  Rng rng(5);
  for (int t = 0; t < 2000; ++t) {
    const double off = t % 2 == 0 ? 0.0 : 1e7;
    const Vec2 o{off, -off};
    const Vec2 a = o + Vec2{uniform(rng, -5, 5), uniform(rng, -5, 5)};
    const Vec2 b = o + Vec2{uniform(rng, -5, 5), uniform(rng, -5, 5)};
    const Vec2 p = o + Vec2{uniform(rng, -5, 5), uniform(rng, -5, 5)};
    EXPECT_NEAR(distance_to_segment(a, b, p), testing::point_segment_distance(p, a, b),
                1e-12 * (1.0 + off));
    const Vec2 c = closest_point_on_segment(a, b, p);
    EXPECT_NEAR(distance_to_segment(a, b, c), 0.0, 1e-14 + 1e-15 * off);  // c is on [a, b]
  }
}

TEST(Segments, Intersection) {
  const auto x = segment_intersection({0, 0}, {2, 2}, {0, 2}, {2, 0});
  ASSERT_TRUE(x.has_value());
  expect_near(*x, {1, 1}, 1e-15);
  // Touching at an end point, and a T junction, count as a crossing point.
  const auto end = segment_intersection({0, 0}, {2, 0}, {2, 0}, {3, 5});
  ASSERT_TRUE(end.has_value());
  expect_near(*end, {2, 0}, 0.0);
  const auto tee = segment_intersection({0, 0}, {4, 0}, {1, 0}, {1, 3});
  ASSERT_TRUE(tee.has_value());
  expect_near(*tee, {1, 0}, 0.0);
  // Parallel, collinear overlapping and collinear disjoint: no single crossing point.
  EXPECT_FALSE(segment_intersection({0, 0}, {2, 0}, {0, 1}, {2, 1}).has_value());
  EXPECT_FALSE(segment_intersection({0, 0}, {2, 0}, {1, 0}, {3, 0}).has_value());
  EXPECT_FALSE(segment_intersection({0, 0}, {1, 0}, {2, 0}, {3, 0}).has_value());
  // The lines cross, the segments do not.
  EXPECT_FALSE(segment_intersection({0, 0}, {1, 0}, {2, -1}, {2, 1}).has_value());
  EXPECT_FALSE(segment_intersection({0, 0}, {1, 1}, {0, 3}, {3, 0}).has_value());
}

TEST(Segments, IntersectionOnRandomSegmentsLiesOnBoth) {
  Rng rng(13);
  int crossings = 0;
  for (int t = 0; t < 5000; ++t) {
    const double off = t % 3 == 0 ? 1e7 : 0.0;
    const Vec2 o{off, off};
    Vec2 s[4];
    for (Vec2& p : s) p = o + Vec2{uniform(rng, -1, 1), uniform(rng, -1, 1)};
    const auto x = segment_intersection(s[0], s[1], s[2], s[3]);
    EXPECT_EQ(x.has_value(), testing::properly_cross(s[0], s[1], s[2], s[3])) << t;
    if (!x) continue;
    ++crossings;
    const double tol = 1e-12 + 1e-15 * off;
    EXPECT_LT(testing::point_segment_distance(*x, s[0], s[1]), tol);
    EXPECT_LT(testing::point_segment_distance(*x, s[2], s[3]), tol);
  }
  EXPECT_GT(crossings, 500);
}

TEST(PointInPolygon, ContainsAndEdgeDistance) {
  const auto sq = ConvexPolygon::from_points(std::vector<Vec2>{{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  ASSERT_TRUE(sq.has_value());
  EXPECT_TRUE(contains(*sq, {1, 1}));
  EXPECT_TRUE(contains(*sq, {2, 1}));  // on an edge: closed
  EXPECT_TRUE(contains(*sq, {0, 0}));  // a vertex
  EXPECT_FALSE(contains(*sq, {2.001, 1}));
  EXPECT_TRUE(contains(*sq, {2.001, 1}, 0.01));  // within the tolerance
  EXPECT_FALSE(contains(*sq, {-1, -1}));
  EXPECT_DOUBLE_EQ(max_edge_distance(sq->vertices(), sq->normals(), {1, 1}), -1.0);
  EXPECT_DOUBLE_EQ(max_edge_distance(sq->vertices(), sq->normals(), {1.5, 1}), -0.5);
  EXPECT_DOUBLE_EQ(max_edge_distance(sq->vertices(), sq->normals(), {5, 1}), 3.0);
  EXPECT_DOUBLE_EQ(max_edge_distance(sq->vertices(), sq->normals(), {2, 2}), 0.0);
}

TEST(PointInPolygon, AgreesWithOrientationTestOnRandomPolygons) {
  Rng rng(17);
  for (int t = 0; t < 300; ++t) {
    const ConvexPolygon p = testing::random_convex(rng, {0, 0}, uniform(rng, 0.5, 3.0));
    const std::vector<Vec2> v = testing::to_vector(p.vertices());
    for (int k = 0; k < 50; ++k) {
      const Vec2 q{uniform(rng, -3, 3), uniform(rng, -3, 3)};
      EXPECT_EQ(contains(p, q), testing::strictly_inside(v, q));
    }
  }
}

TEST(ConvexHull, DropsInteriorCollinearAndDuplicatePoints) {
  const std::vector<Vec2> hull = convex_hull(
      {{1, 1}, {0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {2, 2}, {0, 1}, {1, 1.5}, {0.5, 0.5}});
  EXPECT_EQ(hull, (std::vector<Vec2>{{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
  EXPECT_EQ(convex_hull({{0, 0}, {1, 1}, {2, 2}}), (std::vector<Vec2>{{0, 0}, {2, 2}}));
  EXPECT_EQ(convex_hull({{3, 3}, {3, 3}}), (std::vector<Vec2>{{3, 3}}));
  EXPECT_TRUE(convex_hull({}).empty());
}

// Sums of far-off polygons (coordinates up to 50) and tiny regular polygons (radius 1e-12 to
// 1e-6): the hull's runs of nearly straight vertices are where ConvexPolygon's clean-up drops
// vertices, each within its straightness tolerance of the kept edge, some outside it.
// sum_with_points holds every vertex sum (by the independent orientation test, to its
// rounding); the cleaned hull alone does not, in a good share of the cases.
TEST(SumWithPoints, HoldsEveryVertexSum) {
  Rng rng(11);
  int cut = 0;
  int cases = 0;
  for (int t = 0; t < 3000; ++t) {
    const Vec2 centre{uniform(rng, -50, 50), uniform(rng, -50, 50)};
    const ConvexPolygon h = testing::random_convex(rng, centre, uniform(rng, 0.05, 4.0));
    const double radius = std::pow(10.0, uniform(rng, -12.0, -6.0));
    std::vector<Vec2> small;
    for (int k = 0; k < 24; ++k) small.push_back(rotate(Vec2{radius, 0.0}, 2.0 * kPi * k / 24));
    std::vector<Vec2> sums;
    for (const Vec2 v : h.vertices()) {
      for (const Vec2 g : small) sums.push_back(v + g);
    }
    const auto sum = sum_with_points(h, small);
    ASSERT_TRUE(sum.has_value()) << "case " << t;
    ++cases;
    for (const Vec2 p : sums) ASSERT_LE(testing::outside_by(*sum, p), 1e-14) << "case " << t;
    const auto plain = ConvexPolygon::from_points(convex_hull(sums));
    ASSERT_TRUE(plain.has_value());
    double worst = 0.0;
    for (const Vec2 p : sums) worst = std::max(worst, testing::outside_by(*plain, p));
    cut += worst > 1e-14 ? 1 : 0;
  }
  EXPECT_GT(cut, cases / 4) << "the cases exercise the clean-up's drops (about half do)";
}

TEST(EdgeNormals, UnitOutwardPerpendicular) {
  const std::vector<Vec2> tri{{0, 0}, {3, 0}, {0, 4}};
  std::vector<Vec2> n(3);
  edge_normals(tri, n);
  expect_near(n[0], {0, -1}, 0.0);
  expect_near(n[1], {0.8, 0.6}, 1e-16);
  expect_near(n[2], {-1, 0}, 0.0);
  EXPECT_DOUBLE_EQ(signed_area2(tri), 12.0);
  const std::vector<Vec2> cw{{0, 0}, {0, 4}, {3, 0}};
  EXPECT_DOUBLE_EQ(signed_area2(cw), -12.0);
  EXPECT_DOUBLE_EQ(support(tri, {1, 1}), 4.0);
}

TEST(SignedArea, AccurateFarFromOrigin) {
  // A unit square at 1e8 + 0.1: absolute-coordinate cross products are ~1e16 and their
  // rounding alone exceeds the area.
  const double o = 1e8 + 0.1;
  const std::vector<Vec2> sq{{o, o}, {o + 1, o}, {o + 1, o + 1}, {o, o + 1}};
  EXPECT_NEAR(signed_area2(sq), 2.0, 1e-6);
}

TEST(Box2, ExpandContainsIntersects) {
  Box2 b;
  EXPECT_FALSE(b.intersects(b));  // empty
  b.expand({1, 2});
  b.expand({-1, 0});
  EXPECT_EQ(b.min, (Vec2{-1, 0}));
  EXPECT_EQ(b.max, (Vec2{1, 2}));
  EXPECT_TRUE(b.contains({1, 2}));
  EXPECT_FALSE(b.contains({1.1, 2}));
  EXPECT_TRUE(b.contains({1.1, 2}, 0.2));
  EXPECT_TRUE(b.intersects({{1, 2}, {3, 3}}));  // touching corner
  EXPECT_FALSE(b.intersects({{1.01, 0}, {3, 3}}));
  EXPECT_EQ(b.inflated(1.0).min, (Vec2{-2, -1}));
}

}  // namespace
}  // namespace landsite
