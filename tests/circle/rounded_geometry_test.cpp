// The rounded-boundary kernels against brute force: the W-nearest point of an arc over every
// sub-arc (the property the circle solver's proof needs), crossings of segments and arcs
// against sign changes along densely sampled arcs, and the point-to-polygon distance.

#include "circle/rounded_geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace landsite::circle {
namespace {

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

double wdist(Vec2 w, Vec2 a, Vec2 b) {
  const Vec2 d = a - b;
  return std::sqrt(w.x * d.x * d.x + w.y * d.y * d.y);
}

struct TestArc {
  Arc arc;
  double r;
  double start;  // angle of n0
  double span;   // in (0, pi)
  [[nodiscard]] Vec2 at(double t) const { return arc.centre + unit(start + t) * r; }
  // The angle of p along the arc, measured from n0 in (-pi, pi].
  [[nodiscard]] double param(Vec2 p) const {
    const Vec2 u = p - arc.centre;
    return std::atan2(cross(arc.n0, u), dot(arc.n0, u));
  }
};

TestArc make_arc(Vec2 centre, double r, double start, double span) {
  return {Arc{centre, unit(start), unit(start + span)}, r, start, span};
}

// Brute force: the least W-distance over the sub-arc [lo, hi] (angles from n0), from 2001
// samples each refined by golden-section search on its neighbourhood when it is a sample-local
// minimum.
double brute_min(const TestArc& a, Vec2 w, Vec2 target, double lo, double hi) {
  constexpr int kSamples = 2000;
  std::vector<double> g(kSamples + 1);
  for (int i = 0; i <= kSamples; ++i) g[i] = wdist(w, a.at(lo + (hi - lo) * i / kSamples), target);
  double best = std::min(g.front(), g.back());
  const double step = (hi - lo) / kSamples;
  for (int i = 0; i <= kSamples; ++i) {
    if ((i > 0 && g[i] > g[i - 1]) || (i < kSamples && g[i] > g[i + 1])) continue;
    double x0 = lo + std::max(0, i - 1) * step;
    double x1 = lo + std::min(kSamples, i + 1) * step;
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 80; ++it) {
      const double m0 = x1 - phi * (x1 - x0);
      const double m1 = x0 + phi * (x1 - x0);
      if (wdist(w, a.at(m0), target) < wdist(w, a.at(m1), target)) {
        x1 = m1;
      } else {
        x0 = m0;
      }
    }
    best = std::min(best, wdist(w, a.at(0.5 * (x0 + x1)), target));
  }
  return best;
}

// The circle solver's claim about a piece: over any sub-arc, the least W-distance is attained
// at an end of the sub-arc or at one of the candidates that lie in it.
void check_arc(const TestArc& a, Vec2 w, Vec2 target, std::mt19937& rng) {
  std::array<Vec2, kMaxArcMinima> out;
  const std::size_t n = arc_local_minima(a.arc, a.r, w, target, out);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(norm(out[i] - a.arc.centre), a.r, 1e-12 * (1.0 + a.r));
    const double t = a.param(out[i]);
    EXPECT_GE(t, -1e-8);
    EXPECT_LE(t, a.span + 1e-8);
  }
  std::uniform_real_distribution<double> frac(0.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    double lo = 0.0;
    double hi = a.span;
    if (trial > 0) {  // trial 0: the whole arc
      lo = a.span * frac(rng);
      hi = a.span * frac(rng);
      if (lo > hi) std::swap(lo, hi);
    }
    double kernel = std::min(wdist(w, a.at(lo), target), wdist(w, a.at(hi), target));
    for (std::size_t i = 0; i < n; ++i) {
      const double t = a.param(out[i]);
      if (t >= lo - 1e-9 && t <= hi + 1e-9) kernel = std::min(kernel, wdist(w, out[i], target));
    }
    const double brute = brute_min(a, w, target, lo, hi);
    const double tol = 1e-9 * (1.0 + brute);
    EXPECT_LE(kernel, brute + tol) << "lo " << lo << " hi " << hi;
    EXPECT_GE(kernel, brute - tol) << "lo " << lo << " hi " << hi;
  }
}

TEST(CircleArcMinima, MatchBruteForceOnEverySubArc) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> span(0.05, kPi - 0.05);
  std::uniform_real_distribution<double> radius(0.1, 3.0);
  std::uniform_real_distribution<double> log_w(std::log(0.1), std::log(10.0));
  const double scales[] = {0.0, 0.05, 0.3, 0.9, 1.5, 4.0, 20.0};
  for (int c = 0; c < 400; ++c) {
    const double r = radius(rng);
    const TestArc a = make_arc({angle(rng), angle(rng)}, r, angle(rng), span(rng));
    Vec2 w{1.0, 1.0};
    if (c % 4 == 1) w = {1.0, 4.0};
    if (c % 4 == 2) w = {9.0, 1.0};
    if (c % 4 == 3) w = {std::exp(log_w(rng)), std::exp(log_w(rng))};
    const double s = scales[c % 7] * r;
    Vec2 off = unit(angle(rng)) * s;
    if (c % 11 == 5) off.x = 0.0;  // on an axis of the ellipse: the closed-form branches
    if (c % 13 == 7) off.y = 0.0;
    check_arc(a, w, a.arc.centre + off, rng);
  }
}

TEST(CircleArcMinima, TargetsInsideTheEvolute) {
  // With unequal weights and the target near the centre, the W-distance has two local minima
  // on the circle (quadrants 2 and 4 of the header's analysis); sweep arcs all around.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> small(-0.2, 0.2);
  for (int c = 0; c < 200; ++c) {
    const TestArc a = make_arc({1.0, -2.0}, 1.0, 2.0 * kPi * c / 200.0, 2.5);
    const Vec2 w = c % 2 ? Vec2{1.0, 6.0} : Vec2{5.0, 0.5};
    check_arc(a, w, a.arc.centre + Vec2{small(rng), small(rng)}, rng);
  }
}

TEST(CircleArcMinima, EqualWeightsGiveTheRayThroughTheTarget) {
  const TestArc a = make_arc({0.0, 0.0}, 2.0, 0.0, 0.5 * kPi);
  std::array<Vec2, kMaxArcMinima> out;
  ASSERT_EQ(arc_local_minima(a.arc, 2.0, {3.0, 3.0}, {3.0, 3.0}, out), 1u);
  EXPECT_NEAR(out[0].x, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(out[0].y, std::sqrt(2.0), 1e-15);
  // Ray outside the arc: no interior minimum (the ends decide).
  EXPECT_EQ(arc_local_minima(a.arc, 2.0, {1.0, 1.0}, {-3.0, 1.0}, out), 0u);
  // Target at the centre: every point is equally far.
  EXPECT_EQ(arc_local_minima(a.arc, 2.0, {1.0, 1.0}, {0.0, 0.0}, out), 0u);
}

// Sign changes of f along the arc sampled densely, away from the arc's ends; returns the
// crossing points (refined by bisection) where `keep` holds.
template <class F, class Keep>
std::vector<Vec2> brute_crossings(const TestArc& a, F f, Keep keep) {
  constexpr int kSamples = 5000;
  std::vector<Vec2> found;
  for (int i = 0; i < kSamples; ++i) {
    double t0 = a.span * i / kSamples;
    double t1 = a.span * (i + 1) / kSamples;
    if ((f(a.at(t0)) < 0.0) == (f(a.at(t1)) < 0.0)) continue;
    const bool neg0 = f(a.at(t0)) < 0.0;
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (t0 + t1);
      if ((f(a.at(m)) < 0.0) == neg0) {
        t0 = m;
      } else {
        t1 = m;
      }
    }
    const double t = 0.5 * (t0 + t1);
    if (t > 1e-3 && t < a.span - 1e-3 && keep(a.at(t))) found.push_back(a.at(t));
  }
  return found;
}

double dist_to_segment(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 e = b - a;
  const double t = std::clamp(dot(p - a, e) / dot(e, e), 0.0, 1.0);
  return norm(a + e * t - p);
}

TEST(CircleCrossings, SegmentArcAgainstSampling) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-2.0, 2.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> span(0.1, kPi - 0.1);
  int total = 0;
  for (int c = 0; c < 300; ++c) {
    const double r = 1.0;
    const TestArc a = make_arc({0.0, 0.0}, r, angle(rng), span(rng));
    const Vec2 p{coord(rng), coord(rng)};
    const Vec2 q{coord(rng), coord(rng)};
    std::array<Vec2, 2> out;
    const std::size_t n = segment_arc_crossings(p, q, a.arc, r, 1e-9, out);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(norm(out[i] - a.arc.centre), r, 1e-9);
      EXPECT_LT(dist_to_segment(p, q, out[i]), 1e-9);
      EXPECT_GE(a.param(out[i]), -1e-8);
      EXPECT_LE(a.param(out[i]), a.span + 1e-8);
    }
    const Vec2 e = q - p;
    const auto side = [&](Vec2 x) { return cross(e, x - p); };
    const auto within = [&](Vec2 x) {
      const double t = dot(x - p, e) / dot(e, e);
      return t > 1e-3 && t < 1.0 - 1e-3;
    };
    for (Vec2 x : brute_crossings(a, side, within)) {
      ++total;
      double best = kInf;
      for (std::size_t i = 0; i < n; ++i) best = std::min(best, norm(out[i] - x));
      EXPECT_LT(best, 1e-7) << "case " << c;
    }
  }
  EXPECT_GT(total, 50);  // the random cases do exercise crossings
}

TEST(CircleCrossings, ArcArcAgainstSampling) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> coord(-1.8, 1.8);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> span(0.1, kPi - 0.1);
  int total = 0;
  for (int c = 0; c < 1000; ++c) {
    const double r = 1.0;
    const TestArc a = make_arc({0.0, 0.0}, r, angle(rng), span(rng));
    const TestArc b = make_arc({coord(rng), coord(rng)}, r, angle(rng), span(rng));
    std::array<Vec2, 2> out;
    const std::size_t n = arc_arc_crossings(a.arc, b.arc, r, 1e-9, out);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(norm(out[i] - a.arc.centre), r, 1e-9);
      EXPECT_NEAR(norm(out[i] - b.arc.centre), r, 1e-9);
      EXPECT_GE(b.param(out[i]), -1e-8);
      EXPECT_LE(b.param(out[i]), b.span + 1e-8);
    }
    const auto f = [&](Vec2 x) { return norm(x - b.arc.centre) - r; };
    const auto on_b = [&](Vec2 x) {
      const double t = b.param(x);
      return t > 1e-3 && t < b.span - 1e-3;
    };
    for (Vec2 x : brute_crossings(a, f, on_b)) {
      ++total;
      double best = kInf;
      for (std::size_t i = 0; i < n; ++i) best = std::min(best, norm(out[i] - x));
      EXPECT_LT(best, 1e-7) << "case " << c;
    }
  }
  EXPECT_GT(total, 60);
}

TEST(CircleCrossings, TangentContactsAreKept) {
  // A segment tangent to the arc at its middle, and two arcs touching at one point.
  const TestArc a = make_arc({0.0, 0.0}, 1.0, 0.25 * kPi, 0.5 * kPi);  // around +y
  std::array<Vec2, 2> out;
  ASSERT_EQ(segment_arc_crossings({-1.0, 1.0}, {1.0, 1.0}, a.arc, 1.0, 1e-9, out), 1u);
  EXPECT_NEAR(out[0].x, 0.0, 1e-12);
  EXPECT_NEAR(out[0].y, 1.0, 1e-12);
  const TestArc b = make_arc({0.0, 2.0}, 1.0, 1.25 * kPi, 0.5 * kPi);  // around -y
  ASSERT_EQ(arc_arc_crossings(a.arc, b.arc, 1.0, 1e-9, out), 1u);
  EXPECT_NEAR(out[0].x, 0.0, 1e-12);
  EXPECT_NEAR(out[0].y, 1.0, 1e-12);
  // The same circles with the arcs turned away from each other do not meet.
  const TestArc c = make_arc({0.0, 2.0}, 1.0, 0.25 * kPi, 0.5 * kPi);
  EXPECT_EQ(arc_arc_crossings(a.arc, c.arc, 1.0, 1e-9, out), 0u);
}

TEST(CircleCrossings, SegmentsCrossingAtAnEndSurviveRounding) {
  Vec2 x;
  // Two segments meeting at an end that rounding moves apart by 5e-17 (0.1 + 0.2 != 0.3).
  ASSERT_TRUE(segment_crossing({0.0, 0.0}, {0.1 + 0.2, 0.3}, {0.3, 0.3}, {0.6, 0.0}, 1e-9, x));
  EXPECT_NEAR(x.x, 0.3, 1e-15);
  EXPECT_NEAR(x.y, 0.3, 1e-15);
  EXPECT_FALSE(segment_crossing({0.0, 0.0}, {1.0, 1.0}, {2.0, 2.0}, {3.0, 3.0}, 1e-9, x));
  EXPECT_FALSE(segment_crossing({0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, 1e-9, x));
}

TEST(CircleArcBox, HoldsEverySampleAndTouchesTheExtremes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> span(0.05, kPi - 0.05);
  for (int c = 0; c < 100; ++c) {
    const TestArc a = make_arc({1.0, 2.0}, 0.7, angle(rng), span(rng));
    const Box2 box = arc_box(a.arc, a.r);
    Box2 sampled;
    for (int i = 0; i <= 2000; ++i) {
      const Vec2 p = a.at(a.span * i / 2000);
      EXPECT_TRUE(box.contains(p, 1e-12));
      sampled.expand(p);
    }
    // Tight: no side farther than the sampling error from the samples.
    EXPECT_NEAR(box.min.x, sampled.min.x, 1e-6);
    EXPECT_NEAR(box.max.x, sampled.max.x, 1e-6);
    EXPECT_NEAR(box.min.y, sampled.min.y, 1e-6);
    EXPECT_NEAR(box.max.y, sampled.max.y, 1e-6);
  }
}

TEST(CirclePolygonDistance, MatchesIndependentFormula) {
  const auto poly = ConvexPolygon::from_points(std::vector<Vec2>{{0, 0}, {4, 0}, {5, 3}, {1, 2}});
  ASSERT_TRUE(poly.has_value());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(-3.0, 8.0);
  const auto v = poly->vertices();
  for (int c = 0; c < 2000; ++c) {
    const Vec2 p{coord(rng), coord(rng)};
    bool inside = true;
    double edge = kInf;  // distance to the boundary
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec2 a = v[i];
      const Vec2 b = v[(i + 1) % v.size()];
      if (cross(b - a, p - a) < 0.0) inside = false;
      edge = std::min(edge, dist_to_segment(a, b, p));
    }
    const double expected = inside ? -edge : edge;
    EXPECT_NEAR(signed_distance_to_polygon(v, poly->normals(), p), expected, 1e-12);
  }
}

}  // namespace
}  // namespace landsite::circle
