// Property tests with fixed seeds on random convex polygons, each against an independent
// brute-force reference (bench/reference/brute_force.hpp):
//   - SAT (`overlaps`) agrees with edge crossings plus containment, including touching, nested
//     and far-from-origin pairs; it is symmetric and unchanged by a common rigid motion;
//   - the Minkowski sum equals the convex hull of all pairwise vertex sums, with at most n + m
//     vertices, and its support function is the sum of the two;
//   - the signed distance is symmetric, unchanged by a common rigid motion, equal to the
//     smallest edge-to-edge distance when apart, and minus the smallest separating translation
//     (searched over directions) when overlapping.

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

struct Pair {
  ConvexPolygon a;
  ConvexPolygon b;
};

// Two random convex polygons whose centres are close enough that about half the pairs overlap.
Pair random_pair(Rng& rng) {
  const double ra = uniform(rng, 0.2, 3.0);
  const double rb = uniform(rng, 0.2, 3.0);
  const ConvexPolygon a =
      testing::random_convex(rng, {uniform(rng, -2, 2), uniform(rng, -2, 2)}, ra);
  const double d = uniform(rng, 0.0, 1.1 * (ra + rb));
  const Vec2 c = a.vertex_centroid() + rotate(Vec2{d, 0.0}, uniform(rng, -kPi, kPi));
  return {a, testing::random_convex(rng, c, rb)};
}

ConvexPolygon transformed_by_points(const ConvexPolygon& p, const Pose2& pose) {
  std::vector<Vec2> pts;
  for (Vec2 v : p.vertices()) pts.push_back(pose.apply(v));
  return std::move(ConvexPolygon::from_points(pts)).value();
}

// p scaled by f about `center` (0 < f).
ConvexPolygon scaled(const ConvexPolygon& p, Vec2 center, double f) {
  std::vector<Vec2> pts;
  for (Vec2 v : p.vertices()) pts.push_back(center + (v - center) * f);
  return std::move(ConvexPolygon::from_points(pts)).value();
}

double scale_of(const ConvexPolygon& a, const ConvexPolygon& b) {
  Box2 box = a.bbox();
  box.expand(b.bbox().min);
  box.expand(b.bbox().max);
  return std::max(box.size().x, box.size().y);
}

// ---- SAT ---------------------------------------------------------------------------------

TEST(Sat, AgreesWithBruteForceOnRandomPairs) {
  Rng rng(42);
  int overlapping = 0;
  int apart = 0;
  for (int t = 0; t < 4000; ++t) {
    const Pair p = random_pair(rng);
    const bool expect = testing::brute_overlap(p.a, p.b);
    ASSERT_EQ(overlaps(p.a, p.b), expect) << "pair " << t;
    ASSERT_EQ(overlaps(p.b, p.a), expect) << "pair " << t << " (swapped)";
    (expect ? overlapping : apart) += 1;
  }
  EXPECT_GT(overlapping, 1000);
  EXPECT_GT(apart, 1000);
}

TEST(Sat, AgreesWithBruteForceFarFromOrigin) {
  // The reference is evaluated on the pair near the origin (exact enough); the kernels on the
  // same pair moved far away, where coordinates carry ~1e-9 of rounding. Pairs closer to
  // touching than 1e-6 are skipped: there the answer is decided by the rounding, which is what
  // the tolerances are for (see the touching tests below).
  Rng rng(43);
  int compared = 0;
  for (Vec2 off : {Vec2{1e7, -1e7}, Vec2{-3e7, 5e6}, Vec2{1e6, 1e6}}) {
    for (int t = 0; t < 1500; ++t) {
      const Pair p = random_pair(rng);
      if (std::abs(signed_distance(p.a, p.b)) < 1e-6) continue;
      const ConvexPolygon fa = testing::shifted(p.a, off);
      const ConvexPolygon fb = testing::shifted(p.b, off);
      const bool expect = testing::brute_overlap(p.a, p.b);
      ASSERT_EQ(overlaps(fa, fb), expect) << "pair " << t;
      ASSERT_EQ(overlaps(fb, fa), expect) << "pair " << t;
      ++compared;
    }
  }
  EXPECT_GT(compared, 4000);
}

TEST(Sat, NestedPolygonsOverlap) {
  Rng rng(44);
  for (int t = 0; t < 500; ++t) {
    const ConvexPolygon a = testing::random_convex(rng, {0, 0}, uniform(rng, 0.5, 5.0));
    // Strictly inside (no edge crossings at all: only the containment test sees it).
    const ConvexPolygon inner = scaled(a, a.vertex_centroid(), uniform(rng, 0.01, 0.95));
    ASSERT_TRUE(testing::brute_overlap(a, inner));
    EXPECT_TRUE(overlaps(a, inner));
    EXPECT_TRUE(overlaps(inner, a));
    EXPECT_LT(signed_distance(a, inner), 0.0);
    // Nested and sharing a vertex and two partial edges.
    const Vec2 corner = a.vertices()[0];
    const ConvexPolygon shrunk = scaled(a, corner, uniform(rng, 0.05, 0.9));
    EXPECT_TRUE(overlaps(a, shrunk));
    EXPECT_TRUE(overlaps(shrunk, a));
    // Far from the origin.
    const Vec2 off{1e7, 2e7};
    EXPECT_TRUE(overlaps(testing::shifted(a, off), testing::shifted(inner, off)));
  }
}

TEST(Sat, TouchingAxisAlignedBoxesAreNotOverlaps) {
  // Exact arithmetic: integer boxes sharing an edge, a part of an edge or a corner.
  Rng rng(45);
  std::uniform_int_distribution<int> len(1, 6);
  std::uniform_int_distribution<int> slide(-6, 6);
  const auto box = [](double x0, double y0, double w, double h) {
    return std::move(ConvexPolygon::from_points(
                         std::vector<Vec2>{{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}}))
        .value();
  };
  for (int t = 0; t < 500; ++t) {
    const double w = len(rng);
    const double h = len(rng);
    const ConvexPolygon a = box(0, 0, w, h);
    const double bw = len(rng);
    const double bh = len(rng);
    // b to the right of a, touching along x; its y range slides (corner or edge contact).
    const double y0 = std::clamp<double>(slide(rng), -bh, h);
    const ConvexPolygon b = box(w, y0, bw, bh);
    ASSERT_FALSE(testing::brute_overlap(a, b));
    EXPECT_FALSE(overlaps(a, b));
    EXPECT_FALSE(overlaps(b, a));
    EXPECT_EQ(signed_distance(a, b), 0.0);
    // Pushed in by a hair: an overlap, unless it is shallower than the tolerance. A corner
    // contact (y0 == -bh or y0 == h) stays touching along y.
    const bool corner = y0 == -bh || y0 == h;
    const ConvexPolygon pushed = box(w - 1e-9, y0, bw, bh);
    EXPECT_EQ(overlaps(a, pushed), !corner);
    EXPECT_FALSE(overlaps(a, pushed, 1e-6));
  }
}

// b is a mirror image of a that touches it: across the line of edge i (shared edge), or
// through vertex i (shared vertex).
ConvexPolygon mirrored_across_edge(const ConvexPolygon& a, std::size_t i) {
  const Vec2 p = a.vertices()[i];
  const Vec2 n = a.normals()[i];
  std::vector<Vec2> pts;
  for (Vec2 v : a.vertices()) pts.push_back(v - n * (2.0 * dot(v - p, n)));
  return std::move(ConvexPolygon::from_points(pts)).value();
}
ConvexPolygon mirrored_through_vertex(const ConvexPolygon& a, std::size_t i) {
  const Vec2 c = a.vertices()[i];
  std::vector<Vec2> pts;
  for (Vec2 v : a.vertices()) pts.push_back(c * 2.0 - v);
  return std::move(ConvexPolygon::from_points(pts)).value();
}

TEST(Sat, TouchingRandomPolygonsWithinTolerance) {
  // Touching by construction, in floating point: the tolerance (a tiny fraction of the scale)
  // absorbs the rounding; a push of 1e-6 of the scale is always detected.
  Rng rng(46);
  for (Vec2 off : {Vec2{0, 0}, Vec2{1e7, -1e7}}) {
    for (int t = 0; t < 1000; ++t) {
      const ConvexPolygon a0 = testing::random_convex(rng, {0, 0}, uniform(rng, 0.5, 10.0));
      const ConvexPolygon a = testing::shifted(a0, off);
      const std::size_t i = std::uniform_int_distribution<std::size_t>(0, a.size() - 1)(rng);
      const bool by_edge = t % 2 == 0;
      const ConvexPolygon b = by_edge ? mirrored_across_edge(a, i) : mirrored_through_vertex(a, i);
      const double scale = scale_of(a, b);
      // 1e-9 of the scale, as Scenario::tolerance(); at 1e7 the coordinates' own rounding is
      // ~2e-9, so the tolerance must be relative to the map, not absolute.
      const double tol = 1e-9 * scale + 1e-15 * norm(off);
      EXPECT_FALSE(overlaps(a, b, tol)) << t;
      EXPECT_FALSE(overlaps(b, a, tol)) << t;
      EXPECT_NEAR(signed_distance(a, b), 0.0, tol) << t;
      // Push b into a by delta: along the edge's inward normal (the depth is then delta), or
      // along the inward bisector at the vertex (the depth is delta times the cosine c of half
      // the exterior angle, or more).
      const double delta = 1e-6 * scale;
      const Vec2 n = a.normals()[i];
      const Vec2 n_prev = a.normals()[(i + a.size() - 1) % a.size()];
      const Vec2 u = by_edge ? -n : -(n + n_prev) / norm(n + n_prev);
      const double c = by_edge ? 1.0 : -dot(u, n);
      const ConvexPolygon pushed = testing::shifted(b, u * delta);
      EXPECT_TRUE(overlaps(a, pushed, tol)) << t;
      EXPECT_TRUE(overlaps(pushed, a, tol)) << t;
      if (by_edge) {
        EXPECT_NEAR(signed_distance(a, pushed), -delta, 1e-3 * delta + tol) << t;
      } else {
        EXPECT_LT(signed_distance(a, pushed), -0.5 * c * delta) << t;
      }
    }
  }
}

TEST(Sat, SymmetricAndInvariantUnderCommonRigidMotion) {
  Rng rng(47);
  int compared = 0;
  for (int t = 0; t < 3000; ++t) {
    const Pair p = random_pair(rng);
    const double d = signed_distance(p.a, p.b);
    if (std::abs(d) < 1e-9) continue;
    const Pose2 motion = testing::random_pose(rng, 100.0);
    const ConvexPolygon ma = p.a.transformed(motion);
    const ConvexPolygon mb = transformed_by_points(p.b, motion);
    EXPECT_EQ(overlaps(ma, mb), overlaps(p.a, p.b)) << t;
    EXPECT_EQ(overlaps(mb, ma), overlaps(p.a, p.b)) << t;
    ++compared;
  }
  EXPECT_GT(compared, 2900);
}

TEST(Sat, ToleranceIsTheDepthThreshold) {
  // overlaps(a, b, tol) is true exactly when the penetration depth exceeds tol; the depth is
  // taken from the brute-force translation search.
  Rng rng(48);
  int checked = 0;
  while (checked < 40) {
    const Pair p = random_pair(rng);
    if (!testing::brute_overlap(p.a, p.b)) continue;
    const double depth = testing::brute_penetration_depth(p.a, p.b, 360);
    if (depth < 1e-3) continue;
    // The sampled depth is above the true one by a factor of at most 1 / cos(pi / 360).
    EXPECT_TRUE(overlaps(p.a, p.b, 0.99 * depth));
    EXPECT_FALSE(overlaps(p.a, p.b, 1.001 * depth));
    EXPECT_FALSE(overlaps(p.b, p.a, 1.001 * depth));
    ++checked;
  }
}

// ---- Minkowski sum -----------------------------------------------------------------------

std::vector<Vec2> minkowski(const ConvexPolygon& a, const ConvexPolygon& b) {
  std::vector<Vec2> out(a.size() + b.size());
  out.resize(minkowski_sum(a.vertices(), b.vertices(), out));
  return out;
}

// Same cyclic sequence of points (bitwise: both are sums of the same two doubles).
::testing::AssertionResult same_cycle(const std::vector<Vec2>& got, const std::vector<Vec2>& want) {
  if (got.size() != want.size()) {
    return ::testing::AssertionFailure() << got.size() << " vertices, expected " << want.size();
  }
  const auto it = std::find(want.begin(), want.end(), got.front());
  if (it == want.end()) return ::testing::AssertionFailure() << "first vertex not on the hull";
  const std::size_t k = static_cast<std::size_t>(it - want.begin());
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (!(got[i] == want[(k + i) % want.size()])) {
      return ::testing::AssertionFailure() << "vertex " << i << " differs";
    }
  }
  return ::testing::AssertionSuccess();
}

std::vector<Vec2> hull_of_sums(const ConvexPolygon& a, const ConvexPolygon& b) {
  std::vector<Vec2> sums;
  for (Vec2 p : a.vertices()) {
    for (Vec2 q : b.vertices()) sums.push_back(p + q);
  }
  return convex_hull(sums);
}

TEST(Minkowski, EqualsHullOfPairwiseSums) {
  Rng rng(50);
  for (int t = 0; t < 3000; ++t) {
    // Near the origin, and a hazard far away plus a lander at the origin (as the solver does).
    const Vec2 where = t % 3 == 0 ? Vec2{1e7, -2e7} : Vec2{uniform(rng, -5, 5), 0.0};
    const ConvexPolygon a = testing::random_convex(rng, where, uniform(rng, 0.1, 5.0));
    const ConvexPolygon b = testing::random_convex(rng, {0, 0}, uniform(rng, 0.1, 5.0));
    const std::vector<Vec2> sum = minkowski(a, b);
    EXPECT_LE(sum.size(), a.size() + b.size());
    EXPECT_TRUE(same_cycle(sum, hull_of_sums(a, b))) << "pair " << t;
    // The support function of a sum is the sum of the supports.
    for (int k = 0; k < 8; ++k) {
      const Vec2 d = rotate(Vec2{1, 0}, uniform(rng, -kPi, kPi));
      EXPECT_NEAR(support(sum, d), a.support(d) + b.support(d), 1e-12 * (1 + norm(where)));
    }
  }
}

TEST(Minkowski, ParallelEdgesMerge) {
  const auto poly = [](std::vector<Vec2> pts) {
    return std::move(ConvexPolygon::from_points(pts)).value();
  };
  // Two boxes: 4 + 4 edges, pairwise parallel, give a box.
  const ConvexPolygon a = poly({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const ConvexPolygon b = poly({{5, 5}, {7, 5}, {7, 8}, {5, 8}});
  EXPECT_EQ(minkowski(a, b), (std::vector<Vec2>{{5, 5}, {8, 5}, {8, 9}, {5, 9}}));
  // a (+) a = 2a: every edge has a parallel partner.
  Rng rng(51);
  for (int t = 0; t < 200; ++t) {
    const ConvexPolygon p = testing::random_convex(rng, {1, 2}, 3.0);
    std::vector<Vec2> twice;
    for (Vec2 v : p.vertices()) twice.push_back(v * 2.0);
    EXPECT_TRUE(same_cycle(minkowski(p, p), twice));
    // a (+) (-a) is centrally symmetric about the origin.
    std::vector<Vec2> neg;
    for (Vec2 v : p.vertices()) neg.push_back(-v);
    const std::vector<Vec2> sym = minkowski(p, poly(neg));
    EXPECT_TRUE(same_cycle(sym, hull_of_sums(p, poly(neg))));
    for (Vec2 v : sym) {
      EXPECT_NE(std::find(sym.begin(), sym.end(), -v), sym.end());
    }
  }
  // A triangle with a horizontal bottom edge plus one with a unique lowest vertex.
  const ConvexPolygon tri = poly({{0, 0}, {2, 0}, {1, 1}});
  const ConvexPolygon down = poly({{0, -1}, {1, 1}, {-1, 1}});
  EXPECT_TRUE(same_cycle(minkowski(tri, down), hull_of_sums(tri, down)));
  EXPECT_TRUE(same_cycle(minkowski(down, tri), hull_of_sums(tri, down)));
}

TEST(Minkowski, NormalsFromTheInputsAreTheSumsOwn) {
  // The overload with normals writes the same vertices, and normals equal (to rounding) to the
  // unit normals of the sum's own edges; parallel edges (a square plus itself) included.
  Rng rng(53);
  const auto check = [](const ConvexPolygon& a, const ConvexPolygon& b, int t) {
    std::vector<Vec2> plain(a.size() + b.size());
    plain.resize(minkowski_sum(a.vertices(), b.vertices(), plain));
    std::vector<Vec2> out(a.size() + b.size());
    std::vector<Vec2> normals(out.size());
    out.resize(minkowski_sum(a.vertices(), a.normals(), b.vertices(), b.normals(), out, normals));
    ASSERT_EQ(out, plain) << "pair " << t;
    std::vector<Vec2> own(out.size());
    edge_normals(out, own);
    for (std::size_t i = 0; i < out.size(); ++i) {
      EXPECT_NEAR(normals[i].x, own[i].x, 1e-9) << "pair " << t << " edge " << i;
      EXPECT_NEAR(normals[i].y, own[i].y, 1e-9) << "pair " << t << " edge " << i;
    }
  };
  for (int t = 0; t < 1000; ++t) {
    const ConvexPolygon a = testing::random_convex(rng, {uniform(rng, -5, 5), 0.0}, 2.0);
    const ConvexPolygon b = testing::random_convex(rng, {0, 0}, uniform(rng, 0.1, 3.0));
    check(a, b, t);
  }
  const ConvexPolygon square =
      std::move(ConvexPolygon::from_points(std::vector<Vec2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}))
          .value();
  check(square, square, -1);
}

TEST(Minkowski, OutputIsStrictlyConvexForRotatedLanderPieces) {
  // C_hk = hazard (+) (-R(theta) piece) at many headings, as the exact solver builds it.
  Rng rng(52);
  const ConvexPolygon piece =
      std::move(ConvexPolygon::from_points(std::vector<Vec2>{
                    {0.3, 0.4}, {0.4, 0.3}, {0.875, 0.725}, {0.875, 0.875}, {0.725, 0.875}}))
          .value();
  for (int t = 0; t < 360; ++t) {
    const double theta = 2.0 * kPi * t / 360;
    std::vector<Vec2> rotated;
    for (Vec2 v : piece.vertices()) rotated.push_back(-rotate(v, theta));
    const ConvexPolygon hazard = testing::random_convex(rng, {6, 8}, 2.0);
    std::vector<Vec2> out(hazard.size() + rotated.size());
    out.resize(minkowski_sum(hazard.vertices(), rotated, out));
    EXPECT_GT(signed_area2(out), 0.0);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Vec2 e0 = out[(i + 1) % out.size()] - out[i];
      const Vec2 e1 = out[(i + 2) % out.size()] - out[(i + 1) % out.size()];
      EXPECT_GT(cross(e0, e1), 0.0) << "heading " << t << " vertex " << i + 1;
    }
  }
}

// ---- signed distance ---------------------------------------------------------------------

TEST(SignedDistance, SymmetricAndInvariantUnderCommonRigidMotion) {
  Rng rng(60);
  for (int t = 0; t < 3000; ++t) {
    const Pair p = random_pair(rng);
    const double d = signed_distance(p.a, p.b);
    EXPECT_EQ(signed_distance(p.b, p.a), d);
    const Pose2 motion = testing::random_pose(rng, 100.0);
    const ConvexPolygon ma = p.a.transformed(motion);
    const ConvexPolygon mb = transformed_by_points(p.b, motion);
    EXPECT_NEAR(signed_distance(ma, mb), d, 1e-12 * 200.0) << t;
  }
}

TEST(SignedDistance, EqualsEdgeToEdgeDistanceWhenApart) {
  Rng rng(61);
  int apart = 0;
  for (int t = 0; t < 3000; ++t) {
    const Pair p = random_pair(rng);
    if (testing::brute_overlap(p.a, p.b)) continue;
    ++apart;
    EXPECT_NEAR(signed_distance(p.a, p.b), testing::brute_distance(p.a, p.b), 1e-12) << t;
    EXPECT_GE(signed_distance(p.a, p.b), 0.0);
  }
  EXPECT_GT(apart, 1000);
  // Far from the origin the gap is the same as near it, to the coordinates' rounding.
  int far_apart = 0;
  for (int t = 0; t < 500; ++t) {
    const Pair p = random_pair(rng);
    if (testing::brute_overlap(p.a, p.b)) continue;
    ++far_apart;
    const Vec2 off{1e7, 1e7};
    EXPECT_NEAR(signed_distance(testing::shifted(p.a, off), testing::shifted(p.b, off)),
                testing::brute_distance(p.a, p.b), 1e-8);
  }
  EXPECT_GT(far_apart, 150);
}

TEST(SignedDistance, PenetrationDepthIsTheSmallestSeparatingTranslation) {
  Rng rng(62);
  int checked = 0;
  const double slack = 1.0 / std::cos(kPi / 360);  // of the 360-direction search
  while (checked < 60) {
    Pair p = random_pair(rng);
    if (checked % 4 == 3) {  // some nested pairs too
      p.b = scaled(p.a, p.a.vertex_centroid(), uniform(rng, 0.1, 0.9));
    }
    if (!testing::brute_overlap(p.a, p.b)) continue;
    const double depth = -signed_distance(p.a, p.b);
    const double brute = testing::brute_penetration_depth(p.a, p.b, 360);
    EXPECT_GT(depth, 0.0);
    // The search over directions can only overestimate, by its angular resolution.
    EXPECT_LE(depth, brute + 1e-9) << checked;
    EXPECT_GE(depth * slack + 1e-9, brute) << checked;
    ++checked;
  }
}

TEST(SignedDistance, TouchingIsZero) {
  const auto poly = [](std::vector<Vec2> pts) {
    return std::move(ConvexPolygon::from_points(pts)).value();
  };
  const ConvexPolygon a = poly({{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  EXPECT_EQ(signed_distance(a, poly({{4, 1}, {6, 0}, {6, 3}})), 0.0);  // vertex on edge
  EXPECT_EQ(signed_distance(a, poly({{4, 2}, {5, 2}, {5, 3}})), 0.0);  // corner to corner
  EXPECT_EQ(signed_distance(a, poly({{1, 2}, {3, 2}, {2, 5}})), 0.0);  // edge on edge
  EXPECT_DOUBLE_EQ(signed_distance(a, poly({{7, 0}, {8, 0}, {8, 2}})), 3.0);
  EXPECT_DOUBLE_EQ(signed_distance(a, poly({{7, 6}, {8, 6}, {8, 7}})), 5.0);  // corner gap
  EXPECT_DOUBLE_EQ(signed_distance(a, poly({{3, -1}, {5, -1}, {5, 3}, {3, 3}})), -1.0);
}

}  // namespace
}  // namespace landsite
