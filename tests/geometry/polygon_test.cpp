// ConvexPolygon::from_points on the degenerate inputs of docs/FORMATS.md "Polygons" (touching,
// collinear and duplicate vertices, a repeated closing vertex, clockwise input, zero area, far from
// the origin, non-convex, self-intersecting), and a fuzz test on a small integer grid (exact
// arithmetic) against an independent characterisation of "a convex polygon".

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "landsite/geometry.hpp"
#include "reference/brute_force.hpp"

namespace landsite {
namespace {

using testing::Rng;
using testing::uniform;

Expected<ConvexPolygon> make(std::vector<Vec2> pts) { return ConvexPolygon::from_points(pts); }

// The stored polygon is CCW, strictly convex, with unit outward normals on its edges.
void expect_invariants(const ConvexPolygon& p) {
  const auto v = p.vertices();
  const auto nrm = p.normals();
  ASSERT_GE(v.size(), 3U);
  ASSERT_EQ(nrm.size(), v.size());
  double scale = std::max(p.bbox().size().x, p.bbox().size().y);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i];
    const Vec2 b = v[(i + 1) % v.size()];
    const Vec2 c = v[(i + 2) % v.size()];
    EXPECT_GT(cross(b - a, c - b), 0.0) << "vertex " << i + 1 << " is not a strict left turn";
    EXPECT_NEAR(norm(nrm[i]), 1.0, 1e-12);
    EXPECT_NEAR(dot(nrm[i], b - a), 0.0, 1e-12 * scale);
    EXPECT_LT(cross(b - a, nrm[i]), 0.0) << "normal " << i << " points inward";  // right of edge
    EXPECT_TRUE(p.bbox().contains(a));
  }
  EXPECT_GT(p.area(), 0.0);
}

// The stored vertices, as a cyclic sequence starting at `first`.
std::vector<Vec2> from_vertex(const ConvexPolygon& p, Vec2 first) {
  const auto v = p.vertices();
  const auto it = std::find(v.begin(), v.end(), first);
  EXPECT_NE(it, v.end());
  std::vector<Vec2> out(it, v.end());
  out.insert(out.end(), v.begin(), it);
  return out;
}

void expect_error(const Expected<ConvexPolygon>& p, const std::string& words) {
  ASSERT_FALSE(p.has_value()) << "accepted, expected: " << words;
  EXPECT_EQ(p.error().code, ErrorCode::kInvalid);
  EXPECT_NE(p.error().detail.find(words), std::string::npos) << p.error().detail;
}

const std::vector<Vec2> kSquare{{0, 0}, {2, 0}, {2, 2}, {0, 2}};

TEST(FromPoints, CcwSquareIsStoredAsGiven) {
  const auto p = make(kSquare);
  ASSERT_TRUE(p.has_value());
  expect_invariants(*p);
  EXPECT_EQ(testing::to_vector(p->vertices()), kSquare);
  EXPECT_DOUBLE_EQ(p->area(), 4.0);
  EXPECT_EQ(p->normals()[0], (Vec2{0, -1}));
  EXPECT_EQ(p->normals()[1], (Vec2{1, 0}));
}

TEST(FromPoints, ClockwiseInputIsStoredCounterClockwise) {
  std::vector<Vec2> cw(kSquare.rbegin(), kSquare.rend());
  const auto p = make(cw);
  ASSERT_TRUE(p.has_value());
  expect_invariants(*p);
  EXPECT_EQ(from_vertex(*p, {0, 0}), kSquare);
}

TEST(FromPoints, RepeatedClosingVertexIsDropped) {
  auto closed = kSquare;
  closed.push_back(kSquare.front());
  const auto p = make(closed);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(testing::to_vector(p->vertices()), kSquare);
  closed.push_back(kSquare.front());  // twice
  ASSERT_TRUE(make(closed).has_value());
  EXPECT_EQ(make(closed)->size(), 4U);
}

TEST(FromPoints, ConsecutiveDuplicatesAreDropped) {
  const auto p = make({{0, 0}, {0, 0}, {2, 0}, {2, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 2}});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(testing::to_vector(p->vertices()), kSquare);
}

TEST(FromPoints, CollinearVerticesAreDropped) {
  const auto p = make({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}});
  ASSERT_TRUE(p.has_value());
  expect_invariants(*p);
  EXPECT_EQ(from_vertex(*p, {0, 0}), kSquare);
  // Several in a row, and a collinear vertex at the start of the list.
  const auto q = make({{1, 0}, {1.5, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}, {0.5, 0}});
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(from_vertex(*q, {0, 0}), kSquare);
}

// A corner sampled at fine spacing: each vertex near it turns by little against its original
// neighbours (a cross product of two 1e-7 edges), yet together they turn by 90 degrees. Judged
// all at once they were all dropped and the square lost its corner (a triangle came out, 2.8
// units short at (4, 4)).
TEST(FromPoints, FinelySampledCornerIsKept) {
  const auto p =
      make({{0, 0}, {4, 0}, {4, 4 - 2e-7}, {4, 4 - 1e-7}, {4, 4}, {4 - 1e-7, 4}, {0, 4}});
  ASSERT_TRUE(p.has_value()) << p.error().detail;
  expect_invariants(*p);
  EXPECT_EQ(from_vertex(*p, {0, 0}), (std::vector<Vec2>{{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
  // The corner rounded by an arc of radius 1e-6 in 30 steps: no input vertex ends up farther
  // than the tolerance outside the stored polygon.
  std::vector<Vec2> rounded{{0, 0}, {4, 0}};
  for (int k = 0; k <= 30; ++k) {
    const double a = 0.5 * kPi * k / 30;
    rounded.push_back(Vec2{4 - 1e-6, 4 - 1e-6} + 1e-6 * Vec2{std::cos(a), std::sin(a)});
  }
  rounded.push_back({0, 4});
  const auto q = make(rounded);
  ASSERT_TRUE(q.has_value()) << q.error().detail;
  expect_invariants(*q);
  for (Vec2 v : rounded) EXPECT_LE(testing::outside_by(*q, v), 4e-12) << v.x << " " << v.y;
}

// A corner of about 174 degrees of turn whose edges are 1e-7 long: a cross product of the two
// edges is far below the tolerance of a 10-unit polygon, but the corner is no spike: its
// neighbours lie 1e-8 and more off each other's lines, far above the tolerance.
TEST(FromPoints, SharpCornerWithShortEdgesIsNotASpike) {
  const auto p = make({{0, 0}, {10 - 1e-7, 0}, {10, 0}, {10 - 1e-7, 2e-8}, {0, 1}});
  ASSERT_TRUE(p.has_value()) << p.error().detail;
  expect_invariants(*p);
  EXPECT_EQ(p->size(), 4U);
  expect_error(make({{0, 0}, {10, 0}, {10, 1}, {10, 1 + 1e-7}, {10, 1 - 1e-7}, {0, 1}}), "reflex");
}

// Densely sampled sides: 5000 points on a straight side (runs longer than the clean-up's 64 are
// joined by later passes: 4 vertices come out), and 5000 points on arcs of radius 1e7, whose
// coordinates are rounded to 2e-9 (the square root's). The arc that bulges out by 2e-7 is kept
// to within the tolerance (the clean-up used to drop all of it: a 4-gon 2e-7 short); the one
// that bulges in, a run of slight right turns by rounding, is accepted and replaced by its chord.
TEST(FromPoints, DenselySampledSidesKeepTheirShape) {
  const auto sampled = [](double sag_sign) {
    std::vector<Vec2> pts;
    const double r = 1e7;
    for (int i = 0; i <= 5000; ++i) {
      const double x = 4.0 * i / 5000;
      pts.push_back({x, sag_sign * (r - std::sqrt(r * r - (x - 2) * (x - 2)))});
    }
    pts.push_back({4, 4});
    pts.push_back({0, 4});
    return pts;
  };
  const auto straight = make(sampled(0.0));
  ASSERT_TRUE(straight.has_value()) << straight.error().detail;
  EXPECT_EQ(straight->size(), 4U);
  for (const double sign : {1.0, -1.0}) {
    const std::vector<Vec2> pts = sampled(sign);
    const auto p = make(pts);
    ASSERT_TRUE(p.has_value()) << p.error().detail;
    expect_invariants(*p);
    for (Vec2 v : pts) ASSERT_LE(testing::outside_by(*p, v), 4e-12) << sign << " " << v.x;
    if (sign > 0.0) {
      EXPECT_GT(p->size(), 20U);  // the outward bulge keeps vertices
    } else {
      EXPECT_EQ(p->size(), 4U);  // the inward one is its chord
    }
  }
}

// Random convex polygons with extra vertices: on the edges (rounded, so a little off the line
// either way), and in runs of closely spaced points along an edge up to each corner. Every input
// vertex lies at most the tolerance (1e-12 of the extent, or 1e-14 of the coordinates' magnitude
// for rounding) outside the stored polygon: nothing is cut off beyond it, however it is sampled.
TEST(FromPoints, NoInputVertexIsCutOffBeyondTheTolerance) {
  Rng rng(20261218);
  int accepted = 0;
  for (int t = 0; t < 2000; ++t) {
    const double size = std::pow(10.0, uniform(rng, -3.0, 3.0));
    const auto corners = testing::random_convex_points(rng, {uniform(rng, -50, 50), 0.0}, size, 6);
    const double spacing = size * std::pow(10.0, uniform(rng, -12.0, -2.0));
    std::vector<Vec2> pts;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Vec2 a = corners[i];
      const Vec2 b = corners[(i + 1) % corners.size()];
      const Vec2 d = (b - a) / norm(b - a);
      pts.push_back(a);
      for (int k = 1; k <= 8; ++k) pts.push_back(a + d * (spacing * k));  // a run after a
      pts.push_back(a + (b - a) * uniform(rng, 0.2, 0.8));                // a point mid-edge
      for (int k = 8; k >= 1; --k) pts.push_back(b - d * (spacing * k));  // a run up to b
    }
    const auto p = make(pts);
    if (!p) continue;  // a run can come out reflex after rounding: refused, never cut
    ++accepted;
    expect_invariants(*p);
    double magnitude = 0.0;
    for (Vec2 v : pts) magnitude = std::max({magnitude, std::abs(v.x), std::abs(v.y)});
    const double extent = std::max(p->bbox().size().x, p->bbox().size().y);
    const double tolerance = std::max(1e-12 * extent, 1e-14 * magnitude);
    for (Vec2 v : pts) ASSERT_LE(testing::outside_by(*p, v), 1.01 * tolerance) << "case " << t;
  }
  EXPECT_GT(accepted, 1800);
}

TEST(FromPoints, TooFewDistinctVertices) {
  expect_error(make({}), "needs at least 3");
  expect_error(make({{0, 0}, {1, 0}}), "needs at least 3");
  expect_error(make({{0, 0}, {1, 0}, {0, 0}}), "distinct vertices");
  expect_error(make({{1, 1}, {1, 1}, {1, 1}, {1, 1}}), "distinct vertices");
}

TEST(FromPoints, NonFiniteCoordinates) {
  expect_error(make({{0, 0}, {kInf, 0}, {0, 1}}), "vertex 1 is not finite");
  expect_error(make({{0, 0}, {1, 0}, {0, std::nan("")}}), "vertex 2 is not finite");
}

TEST(FromPoints, ZeroArea) {
  expect_error(make({{0, 0}, {1, 1}, {2, 2}}), "zero area");
  expect_error(make({{0, 0}, {1, 1}, {3, 3}, {2, 2}}), "");  // collinear, out of order
  expect_error(make({{0, 0}, {2, 0}, {1, 0}}), "");          // a spike along a line
  // Below the relative threshold (1e-12 of the size): a sliver thinner than rounding.
  expect_error(make({{0, 0}, {1, 1e-14}, {2, 0}}), "zero area");
  // A thin but real triangle is accepted.
  ASSERT_TRUE(make({{0, 0}, {2, 0}, {1, 1e-6}}).has_value());
}

TEST(FromPoints, RepeatedVertexThatIsNotConsecutive) {
  // A figure that passes through (1, 1) twice.
  expect_error(make({{0, 0}, {1, 1}, {2, 0}, {2, 2}, {1, 1}, {0, 2}}), "same point");
}

// from_points finds two vertices at one point, and two edges that cross, by passes in x order,
// and names the first such pair in index order. Against loops over every pair written here: random
// convex rings, some with two vertices swapped (edges that cross), some with a vertex copied to
// within 1e-15 of the ring's size of another one. Cases whose crossings are not clear-cut (a cross
// product within 1e-9 of zero) are left out.
TEST(FromPoints, PairChecksFindEveryRepeatedPointAndCrossing) {
  Rng rng(77);
  int repeated = 0;
  int crossing = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 4 + trial % 37;
    std::vector<double> angles(n);
    for (double& a : angles) a = uniform(rng, 0.0, 2.0 * kPi);
    std::sort(angles.begin(), angles.end());
    std::vector<Vec2> ring;
    for (const double a : angles)
      ring.push_back({5.0 + 3.0 * std::cos(a), 5.0 + 2.0 * std::sin(a)});
    const auto pick = [&] { return static_cast<std::size_t>(uniform(rng, 0.0, n - 1e-9)); };
    if (trial % 3 == 1) std::swap(ring[pick()], ring[pick()]);
    if (trial % 3 == 2) {
      const std::size_t i = pick();
      const std::size_t j = (i + 2 + pick() % (n - 3)) % n;  // not a neighbour of i
      ring[j] = ring[i] + Vec2{3e-15, -2e-15};
    }
    // The first pair in (i, j) order of each kind, as the message names it.
    std::string same_point;
    std::string crosses;
    bool clear_cut = true;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (same_point.empty() && norm(ring[i] - ring[j]) < 1e-13) {
          same_point = "vertices " + std::to_string(i) + " and " + std::to_string(j) + " are";
        }
        if (j < i + 2 || (i == 0 && j == n - 1)) continue;
        const Vec2 a = ring[i], b = ring[(i + 1) % n], c = ring[j], d = ring[(j + 1) % n];
        const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
        const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
        for (const double x : {d1, d2, d3, d4}) clear_cut = clear_cut && std::abs(x) > 1e-9;
        if (crosses.empty() && d1 * d2 < 0.0 && d3 * d4 < 0.0) {
          crosses = "from vertex " + std::to_string(i) + " and from vertex " + std::to_string(j);
        }
      }
    }
    if (!clear_cut && same_point.empty()) continue;
    const auto got = make(ring);
    if (!same_point.empty()) {
      ++repeated;
      expect_error(got, same_point);
    } else if (!crosses.empty()) {
      ++crossing;
      expect_error(got, crosses);
    } else {
      EXPECT_TRUE(got.has_value()) << "trial " << trial << ": " << got.error().detail;
    }
  }
  EXPECT_GT(repeated, 500);
  EXPECT_GT(crossing, 300);
}

TEST(FromPoints, NonConvex) {
  expect_error(make({{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}}), "not convex");
  // An arrow with a reflex vertex given clockwise.
  expect_error(make({{0, 0}, {0, 2}, {2, 2}, {1, 1.2}, {2, 0}}), "not convex");
  // A vertex that touches another edge (a polygon touching itself).
  expect_error(make({{0, 0}, {2, 0}, {2, 2}, {1, 0}}), "");
  // Backtracking along an edge (a collinear spike).
  expect_error(make({{0, 0}, {2, 0}, {3, 0}, {2.5, 0}, {2, 2}}), "not convex");
}

TEST(FromPoints, SelfIntersectingBowTie) {
  expect_error(make({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), "self-intersecting");
  // A pentagram: every turn has the same sign, but the edges cross.
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * kPi * (2 * k % 5) / 5.0;
    star.push_back({std::cos(a), std::sin(a)});
  }
  expect_error(make(star), "self-intersecting");
  // Winding twice with every turn to the left and every self-contact at a vertex lying on
  // another edge (no proper crossing at all); found by the fuzz test below.
  expect_error(make({{0, 2}, {3, 3}, {3, 0}, {1, 2}, {3, 1}, {2, 1}}), "winds around");
}

TEST(FromPoints, TouchingPolygonsAreEachValid) {
  // Two squares sharing an edge and one sharing only a corner: each polygon is valid on its own.
  ASSERT_TRUE(make({{2, 0}, {4, 0}, {4, 2}, {2, 2}}).has_value());
  ASSERT_TRUE(make({{2, 2}, {4, 2}, {4, 4}, {2, 4}}).has_value());
}

TEST(FromPoints, FarFromOrigin) {
  // 1e7 offsets with coordinates that are not representable exactly: orientation, area,
  // collinear vertices and repeated closing vertex must all survive the rounding.
  for (double off : {1e7, -3e7, 1e8}) {
    std::vector<Vec2> pts;
    for (Vec2 p : std::vector<Vec2>{{0.1, 0.1}, {0.3, 0.1}, {0.5, 0.1}, {0.5, 0.7}, {0.1, 0.7}}) {
      pts.push_back({off + p.x, off + p.y});
    }
    const auto p = make(pts);
    ASSERT_TRUE(p.has_value()) << off << ": " << p.error().detail;
    expect_invariants(*p);
    EXPECT_EQ(p->size(), 4U) << off;  // (0.3, 0.1) is collinear
    EXPECT_NEAR(p->area(), 0.24, 1e-6) << off;
    std::vector<Vec2> cw(pts.rbegin(), pts.rend());
    cw.push_back(cw.front());
    const auto q = make(cw);
    ASSERT_TRUE(q.has_value()) << off << ": " << q.error().detail;
    EXPECT_EQ(q->size(), 4U);
    EXPECT_NEAR(q->area(), 0.24, 1e-6);
    // A bow-tie far away is still rejected.
    expect_error(make({{off, off}, {off + 1, off + 1}, {off + 1, off}, {off, off + 1}}),
                 "self-intersecting");
  }
}

TEST(FromPoints, SmallPolygonsFarFromOrigin) {
  // Random small convex polygons (size down to 1e-3) at offsets up to 1e8: the orientation is
  // decided by the polygon's own shape, not by the rounding of its absolute coordinates.
  Rng rng(20240611);
  for (double off : {1e6, 1e7, 1e8}) {
    for (double size : {1.0, 1e-2, 1e-3}) {
      for (int t = 0; t < 200; ++t) {
        const auto local = testing::random_convex_points(rng, {0.3, 0.7}, size, 5);
        std::vector<Vec2> pts;
        for (Vec2 p : local) pts.push_back({off + p.x, -off + p.y});
        if (t % 2 == 1) std::reverse(pts.begin(), pts.end());
        const auto p = make(pts);
        ASSERT_TRUE(p.has_value()) << off << " " << size << ": " << p.error().detail;
        const double expected = std::abs(0.5 * signed_area2(local));
        EXPECT_NEAR(p->area(), expected, 1e-3 * expected) << off << " " << size;
      }
    }
  }
}

// ---- fuzz on a 4 x 4 integer grid --------------------------------------------------------

// Independent characterisation: after dropping consecutive duplicates (and so a repeated closing
// vertex), the list is a convex polygon exactly when no point repeats, the convex hull of the
// points has positive area, every point lies on the hull's boundary, and walking the list moves
// monotonically once around that boundary.
bool is_convex_polygon_reference(std::vector<Vec2> pts) {
  std::vector<Vec2> v;
  for (Vec2 p : pts) {
    if (v.empty() || !(p == v.back())) v.push_back(p);
  }
  while (v.size() > 1 && v.front() == v.back()) v.pop_back();
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (std::size_t j = i + 1; j < v.size(); ++j) {
      if (v[i] == v[j]) return false;
    }
  }
  if (v.size() < 3) return false;
  const std::vector<Vec2> hull = convex_hull(v);  // CCW, collinear points dropped
  if (hull.size() < 3) return false;
  // Position of each point along the hull boundary: edge index + fraction.
  std::vector<double> pos;
  for (Vec2 p : v) {
    double where = -1.0;
    for (std::size_t e = 0; e < hull.size() && where < 0.0; ++e) {
      const Vec2 a = hull[e];
      const Vec2 b = hull[(e + 1) % hull.size()];
      if (testing::orient(a, b, p) != 0.0) continue;  // exact: small integers
      const double t = dot(p - a, b - a) / norm2(b - a);
      if (t >= 0.0 && t < 1.0) where = static_cast<double>(e) + t;
    }
    if (where < 0.0) return false;  // strictly inside the hull: a reflex vertex
    pos.push_back(where);
  }
  // Monotone once around in either direction: exactly one descent going forwards (CCW input)
  // or exactly one ascent (CW input).
  int up = 0;
  int down = 0;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    (pos[(i + 1) % pos.size()] > pos[i] ? up : down) += 1;
  }
  return down == 1 || up == 1;
}

TEST(FromPoints, FuzzOnIntegerGridAgreesWithReference) {
  Rng rng(7);
  std::uniform_int_distribution<int> coord(0, 3);
  std::uniform_int_distribution<int> count(3, 7);
  int accepted = 0;
  for (int t = 0; t < 30000; ++t) {
    std::vector<Vec2> pts(static_cast<std::size_t>(count(rng)));
    for (Vec2& p : pts) p = {static_cast<double>(coord(rng)), static_cast<double>(coord(rng))};
    const bool expect = is_convex_polygon_reference(pts);
    const auto p = ConvexPolygon::from_points(pts);
    ASSERT_EQ(p.has_value(), expect) << "case " << t << " " << ::testing::PrintToString(pts) << ": "
                                     << (p.has_value() ? "accepted" : p.error().detail);
    if (!p) continue;
    ++accepted;
    expect_invariants(*p);
    // Same figure: the stored vertices are the hull of the input.
    EXPECT_EQ(from_vertex(*p, convex_hull(pts).front()), convex_hull(pts));
  }
  EXPECT_GT(accepted, 1000);  // the fuzz exercises both answers
}

TEST(ConvexPolygonAccessors, SupportCentroidRadiusTransformed) {
  const auto p = make({{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->support({1, 0}), 4.0);
  EXPECT_DOUBLE_EQ(p->support({-1, 0}), 0.0);
  EXPECT_DOUBLE_EQ(p->support({1, 1}), 6.0);
  EXPECT_EQ(p->vertex_centroid(), (Vec2{2, 1}));
  EXPECT_DOUBLE_EQ(p->radius_about({2, 1}), std::sqrt(5.0));
  const Pose2 pose{{10, -5}, kPi / 2};
  const ConvexPolygon q = p->transformed(pose);
  expect_invariants(q);
  for (std::size_t i = 0; i < p->size(); ++i) {
    const Vec2 expect = pose.apply(p->vertices()[i]);
    EXPECT_NEAR(q.vertices()[i].x, expect.x, 1e-12);
    EXPECT_NEAR(q.vertices()[i].y, expect.y, 1e-12);
  }
  EXPECT_NEAR(q.area(), 8.0, 1e-12);
  EXPECT_NEAR(q.bbox().min.x, 8.0, 1e-12);
  EXPECT_NEAR(q.bbox().max.y, -1.0, 1e-12);
}

}  // namespace
}  // namespace landsite
