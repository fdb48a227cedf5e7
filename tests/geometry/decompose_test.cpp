// The convex decomposition (shape.hpp) against independent code: Boost.Geometry checks that the
// pieces lie in the shape, do not overlap and add up to its area (so their union is the shape);
// CGAL's optimal convex partition gives the optimum piece count on shapes without holes.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/partition_2.h>
#include <gtest/gtest.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <list>
#include <random>

#include "landsite/shape.hpp"
#include "reference/shapes.hpp"

namespace landsite {
namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;  // clockwise outer, closed
using BgMulti = bg::model::multi_polygon<BgPolygon>;

std::vector<BgPoint> bg_ring(std::vector<Vec2> ring, bool outer) {
  // Boost's default polygon: outer ring clockwise, holes counter-clockwise, closed.
  if ((signed_area2(ring) > 0.0) == outer) std::reverse(ring.begin(), ring.end());
  std::vector<BgPoint> out;
  for (Vec2 p : ring) out.emplace_back(p.x, p.y);
  out.push_back(out.front());
  return out;
}

BgPolygon to_bg(const Shape& s) {
  BgPolygon p;
  for (const BgPoint& q : bg_ring(s.outer, true)) p.outer().push_back(q);
  for (const std::vector<Vec2>& hole : s.holes) {
    p.inners().emplace_back();
    for (const BgPoint& q : bg_ring(hole, false)) p.inners().back().push_back(q);
  }
  return p;
}

BgPolygon to_bg(const ConvexPolygon& c) {
  return to_bg(Shape{{c.vertices().begin(), c.vertices().end()}, {}});
}

// The union of the pieces (by Boost.Geometry) is the shape, and their areas add up to the
// shape's: so they cover it exactly and overlap in a set of zero area at most.
BgMulti union_of(const std::vector<BgPolygon>& polys, std::size_t lo, std::size_t hi) {
  if (hi - lo == 1) return BgMulti{polys[lo]};
  const std::size_t mid = lo + (hi - lo) / 2;
  BgMulti out;
  bg::union_(union_of(polys, lo, mid), union_of(polys, mid, hi), out);
  return out;
}

void expect_exact_cover(const Shape& shape, const std::vector<ConvexPolygon>& pieces) {
  const BgPolygon whole = to_bg(shape);
  std::string why;
  ASSERT_TRUE(bg::is_valid(whole, why)) << why;
  ASSERT_FALSE(pieces.empty());
  const double area = bg::area(whole);
  const double eps = 1e-9 * area;
  double sum = 0.0;
  std::vector<BgPolygon> bg_pieces;
  for (const ConvexPolygon& c : pieces) {
    ASSERT_GT(c.area(), 0.0);
    bg_pieces.push_back(to_bg(c));
    sum += c.area();
  }
  EXPECT_NEAR(sum, area, eps) << "the pieces' areas do not add up to the shape's";
  const BgMulti cover = union_of(bg_pieces, 0, bg_pieces.size());
  BgMulti difference;
  bg::sym_difference(cover, whole, difference);
  EXPECT_LE(bg::area(difference), eps) << "the union of the pieces is not the shape";
}

std::vector<ConvexPolygon> pieces_of(const Shape& s) {
  Expected<std::vector<ConvexPolygon>> p = decompose(s);
  EXPECT_TRUE(p) << p.error().message();
  return p ? std::move(*p) : std::vector<ConvexPolygon>{};
}

std::size_t reflex_count(std::vector<Vec2> ring, bool outer) {
  if ((signed_area2(ring) > 0.0) != outer) std::reverse(ring.begin(), ring.end());
  std::size_t r = 0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (cross(ring[i] - ring[(i + n - 1) % n], ring[(i + 1) % n] - ring[i]) < 0.0) ++r;
  }
  return r;
}

// The Hertel-Mehlhorn bound: at most 2r - h + 1 pieces.
void expect_piece_bound(const Shape& s, std::size_t pieces) {
  std::size_t r = reflex_count(s.outer, true);
  for (const std::vector<Vec2>& hole : s.holes) r += reflex_count(hole, false);
  EXPECT_LE(pieces + s.holes.size(), 2 * r + 1);
}

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Traits = CGAL::Partition_traits_2<K>;

std::size_t optimal_piece_count(std::vector<Vec2> ring) {
  if (signed_area2(ring) < 0.0) std::reverse(ring.begin(), ring.end());
  std::vector<Traits::Point_2> pts;
  for (Vec2 p : ring) pts.emplace_back(p.x, p.y);
  std::list<Traits::Polygon_2> parts;
  CGAL::optimal_convex_partition_2(pts.begin(), pts.end(), std::back_inserter(parts));
  return parts.size();
}

// A hole that touches another ring at one point is moved off it (docs/shapes.md "Validation"):
// the pieces cover the shape as given (Boost.Geometry, which accepts such touching holes), do
// not overlap, and add at most a sliver of area.
void expect_conservative_cover(const Shape& shape) {
  const BgPolygon given = to_bg(shape);
  std::string why;
  ASSERT_TRUE(bg::is_valid(given, why)) << why;
  const std::vector<ConvexPolygon> pieces = pieces_of(shape);
  ASSERT_FALSE(pieces.empty());
  std::vector<BgPolygon> bg_pieces;
  double sum = 0.0;
  for (const ConvexPolygon& c : pieces) {
    bg_pieces.push_back(to_bg(c));
    sum += c.area();
  }
  const BgMulti cover = union_of(bg_pieces, 0, bg_pieces.size());
  const double area = bg::area(given);
  EXPECT_NEAR(sum, bg::area(cover), 1e-9 * area) << "pieces overlap";
  BgMulti uncovered;
  bg::difference(given, cover, uncovered);
  EXPECT_LE(bg::area(uncovered), 1e-9 * area) << "a part of the shape is not covered";
  // Each move adds a dart 1e-4 of the hole's shorter edge wide at the moved vertex, tapering
  // to nothing at its neighbours: under 1e-4 of the hole's squared edge length.
  EXPECT_LE(bg::area(cover) - area, 1e-5 * area) << "more than a sliver was added";
}

TEST(Decompose, HolesTouchingAtAPointAreMovedOffConservatively) {
  const std::vector<Vec2> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  // A hole's vertex on the outer ring's edge.
  expect_conservative_cover({square, {{{5, 0}, {6, 2}, {4, 2}}}});
  // The outer ring's (reflex) vertex (5, 6) inside a hole's edge.
  expect_conservative_cover({{{0, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 6}, {4, 10}, {0, 10}},
                             {{{3, 4}, {7, 4}, {7, 6}, {3, 6}}}});
  // Two holes sharing a corner, and a hole sharing a corner with the outer ring.
  expect_conservative_cover(
      {square, {{{2, 2}, {4, 2}, {4, 4}, {2, 4}}, {{4, 4}, {6, 4}, {6, 6}, {4, 6}}}});
  expect_conservative_cover({square, {{{0, 0}, {1, 2}, {2, 1}}}});
  // A diagonal chain of square holes, each sharing a corner with the next, as the terrain
  // tracer makes where safe cells touch diagonally inside a hazard (docs/terrain.md).
  Shape chain{{{0, 0}, {6, 0}, {6, 6}, {0, 6}}, {}};
  for (int i = 1; i < 5; ++i) {
    const double x = i;
    chain.holes.push_back({{x, x}, {x + 1, x}, {x + 1, x + 1}, {x, x + 1}});
  }
  expect_conservative_cover(chain);
}

// A hazard traced from a generated terrain (docs/terrain.md) whose two holes share their
// smallest x: GEOS 3.11's triangulator fails on it as given, and the decomposition then
// triangulates it sheared.
TEST(Decompose, HolesSharingTheirLeftmostCoordinate) {
  const Shape s{{{40, 28},       {39, 29},       {39.5, 29.5},   {39.5, 30},     {35.25, 30},
                 {35, 29.75},    {34.75, 28.25}, {34.75, 25.75}, {35, 24.25},    {35.75, 22.5},
                 {34.75, 22.5},  {33, 22.25},    {31.25, 21.5},  {30.5, 20.75},  {29.5, 19.25},
                 {29.25, 19.75}, {28.75, 20.25}, {28, 20.25},    {28, 21.25},    {29, 21.25},
                 {29.25, 21.5},  {29.25, 23.25}, {29, 23.5},     {27.25, 23.5},  {27, 23.25},
                 {27, 22.75},    {24.75, 22.75}, {24.75, 23.75}, {24.5, 24},     {24, 24.25},
                 {23, 24.25},    {22.5, 23.75},  {22.5, 25.25},  {21.75, 26},    {20.75, 30},
                 {18, 30},       {18, 29.5},     {18.25, 28.5},  {18.5, 28.25},  {19, 28.25},
                 {18.75, 26.25}, {18, 25.5},     {17.5, 24.75},  {14, 24.25},    {13, 23.75},
                 {12.75, 23.5},  {12.75, 21.5},  {13, 20.75},    {13.25, 20.25}, {13.75, 19.75},
                 {14.5, 19.25},  {14.5, 17.75},  {14.75, 17.5},  {15.75, 17.25}, {16.5, 17.25},
                 {17.25, 17.5},  {17.25, 16.75}, {17.75, 16.25}, {19.5, 15.25},  {20.25, 15.25},
                 {21.25, 16.25}, {21.25, 15.5},  {21.5, 15.25},  {22.5, 15.25},  {23.5, 16},
                 {23.75, 16.25}, {23.75, 17},    {25.75, 17},    {26.75, 18},    {27.75, 18},
                 {27.75, 17},    {28.5, 15.5},   {29, 14.75},    {29.75, 14},    {32.75, 14},
                 {33, 14.25},    {33, 15},       {34.5, 15},     {33.5, 14.5},   {32.75, 13.75},
                 {32.5, 13.25},  {32.5, 12.25},  {32.75, 12},    {34.25, 11.5},  {36.25, 11.5},
                 {36.5, 11.75},  {36.5, 12.75},  {37.5, 11},     {38.5, 10},     {40, 10}},
                {{{39, 14}, {39, 14.25}, {39.25, 14.25}, {39.25, 14}},
                 {{39, 26.75}, {39.25, 26.75}, {39.25, 26.5}, {39, 26.5}}}};
  expect_exact_cover(s, pieces_of(s));
}

TEST(Decompose, ConvexShapeIsItsOwnSinglePiece) {
  const Shape s{{{0, 0}, {0, 2}, {3, 2}, {3, 0}}, {}};  // clockwise
  const std::vector<ConvexPolygon> p = pieces_of(s);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].size(), 4u);
  EXPECT_DOUBLE_EQ(p[0].area(), 6.0);
}

TEST(Decompose, LShapeIsTwoPieces) {
  const Shape s{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, {}};
  const std::vector<ConvexPolygon> p = pieces_of(s);
  expect_exact_cover(s, p);
  EXPECT_EQ(p.size(), 2u);
}

TEST(Decompose, SquareWithAHoleLeavesTheHoleOpen) {
  const Shape s{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}}};
  const std::vector<ConvexPolygon> p = pieces_of(s);
  expect_exact_cover(s, p);
  for (const ConvexPolygon& c : p) EXPECT_FALSE(contains(c, {2, 2}, 0.0));
  expect_piece_bound(s, p.size());
}

TEST(Decompose, RandomSimplePolygonsAreCoveredExactlyWithinTheBound) {
  std::mt19937 rng(20261215);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = 5 + trial % 40;
    const Shape s{testing::random_star(rng, n, {0, 0}, 1.0, 10.0), {}};
    const std::vector<ConvexPolygon> p = pieces_of(s);
    expect_exact_cover(s, p);
    expect_piece_bound(s, p.size());
  }
}

TEST(Decompose, PieceCountIsWithinFourTimesTheOptimumOfCgal) {
  std::mt19937 rng(7);
  std::size_t ours = 0;
  std::size_t optimum = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const Shape s{testing::random_star(rng, 8 + trial % 8, {0, 0}, 1.0, 5.0), {}};
    const std::size_t opt = optimal_piece_count(s.outer);
    const std::size_t got = pieces_of(s).size();
    EXPECT_LE(got, 4 * opt);
    EXPECT_GE(got, opt);
    ours += got;
    optimum += opt;
  }
  RecordProperty("pieces_over_optimum", std::to_string(double(ours) / double(optimum)));
}

TEST(Decompose, RectilinearShapesAgainstTheOptimum) {
  // Staircases and combs: the optimum (CGAL) and ours; Hertel-Mehlhorn on these is at most
  // twice it, and on the staircase and the comb it reaches it.
  for (int steps = 2; steps <= 6; ++steps) {
    const Shape s{testing::staircase(steps), {}};
    const std::vector<ConvexPolygon> p = pieces_of(s);
    expect_exact_cover(s, p);
    const std::size_t opt = optimal_piece_count(s.outer);
    EXPECT_LE(p.size(), 2 * opt) << steps << " steps";
  }
  const Shape c{testing::comb(4, 1.0, 1.0, 3.0), {}};
  const std::vector<ConvexPolygon> p = pieces_of(c);
  expect_exact_cover(c, p);
  const std::size_t opt = optimal_piece_count(c.outer);
  EXPECT_LE(p.size(), 2 * opt);
}

TEST(Decompose, SpiralsAndCombs) {
  for (int turns : {4, 9, 17}) {
    const Shape s{testing::spiral(turns, 1.0), {}};
    ASSERT_TRUE(clean_shape(s)) << clean_shape(s).error().message();
    const std::vector<ConvexPolygon> p = pieces_of(s);
    expect_exact_cover(s, p);
    expect_piece_bound(s, p.size());
  }
  const Shape c{testing::comb(30, 0.5, 0.25, 4.0), {}};
  const std::vector<ConvexPolygon> p = pieces_of(c);
  expect_exact_cover(c, p);
  EXPECT_LE(p.size(), 2u * 30u);
}

TEST(Decompose, ManyHoles) {
  const Shape s = testing::holes_grid(7, 14.0, 1.0);
  const std::vector<ConvexPolygon> p = pieces_of(s);
  expect_exact_cover(s, p);
  expect_piece_bound(s, p.size());
  std::mt19937 rng(11);
  Shape stars{testing::random_star(rng, 30, {0, 0}, 40.0, 50.0), {}};
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      stars.holes.push_back(testing::random_star(rng, 9, {12.0 * i, 12.0 * j}, 2.0, 5.0));
    }
  }
  const std::vector<ConvexPolygon> q = pieces_of(stars);
  expect_exact_cover(stars, q);
}

TEST(Decompose, CollinearRunsAreKeptExact) {
  // A square whose edges carry many collinear vertices, with a notch.
  Shape s;
  for (int i = 0; i < 10; ++i) s.outer.push_back({double(i), 0});
  for (int i = 0; i < 10; ++i) s.outer.push_back({10, double(i)});
  s.outer.push_back({10, 10});
  s.outer.push_back({6, 10});
  s.outer.push_back({5, 5});
  s.outer.push_back({4, 10});
  for (int i = 3; i >= 1; --i) s.outer.push_back({double(i), 10});
  for (int i = 10; i >= 1; --i) s.outer.push_back({0, double(i)});
  const std::vector<ConvexPolygon> p = pieces_of(s);
  expect_exact_cover(s, p);
  // One reflex vertex: the Hertel-Mehlhorn bound 2r + 1, whatever the collinear vertices.
  EXPECT_LE(p.size(), 3u);
}

TEST(Decompose, NearTouchingHolesStaySeparate) {
  const double gap = 1e-6;
  const Shape s{{{0, 0}, {10, 0}, {10, 10}, {0, 10}},
                {{{1, 1}, {5, 1}, {5, 9}, {1, 9}}, {{5 + gap, 1}, {9, 1}, {9, 9}, {5 + gap, 9}}}};
  const std::vector<ConvexPolygon> p = pieces_of(s);
  expect_exact_cover(s, p);
  // The sliver between the holes is covered: a point inside it lies in some piece.
  bool covered = false;
  for (const ConvexPolygon& c : p) covered = covered || contains(c, {5 + 0.5 * gap, 5}, 0.0);
  EXPECT_TRUE(covered);
}

TEST(Decompose, TenThousandVertexOutline) {
  std::mt19937 rng(3);
  const Shape s{testing::random_star(rng, 10000, {0, 0}, 90.0, 100.0), {}};
  const std::vector<ConvexPolygon> p = pieces_of(s);
  expect_piece_bound(s, p.size());
  expect_exact_cover(s, p);
}

}  // namespace
}  // namespace landsite
