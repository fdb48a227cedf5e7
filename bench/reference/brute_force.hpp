#pragma once
// Independent reference implementations for the geometry benchmarks, the geometry tests and the
// verify tests: random convex polygons from fixed seeds, and brute-force answers that share no code
// with the kernels under test (no normals, no support functions, no SAT).

#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>
#include <vector>

#include "landsite/geometry.hpp"

namespace landsite {
/// GoogleTest prints points as (x, y).
inline void PrintTo(const Vec2& v, std::ostream* os) { *os << "(" << v.x << ", " << v.y << ")"; }
}  // namespace landsite

namespace landsite::testing {

using Rng = std::mt19937_64;

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// n points on an ellipse (semi-axes r and r * aspect, turned by phi) around `center`, in CCW
/// order: strictly convex by construction. Angles are spread with a minimum gap so that no two
/// vertices nearly coincide.
inline std::vector<Vec2> random_convex_points(Rng& rng, Vec2 center, double r, int n) {
  const double aspect = uniform(rng, 0.25, 1.0);
  const double phi = uniform(rng, -kPi, kPi);
  std::vector<double> angles(static_cast<std::size_t>(n));
  // Jittered stratified angles: a gap of at least half a stratum between neighbours.
  const double stratum = 2.0 * kPi / n;
  const double start = uniform(rng, 0.0, 2.0 * kPi);
  for (int i = 0; i < n; ++i) {
    angles[static_cast<std::size_t>(i)] = start + stratum * (i + uniform(rng, 0.0, 0.5));
  }
  std::vector<Vec2> pts;
  for (double a : angles) {
    pts.push_back(center + rotate(Vec2{r * std::cos(a), r * aspect * std::sin(a)}, phi));
  }
  return pts;
}

inline ConvexPolygon random_convex(Rng& rng, Vec2 center, double r, int n) {
  auto p = ConvexPolygon::from_points(random_convex_points(rng, center, r, n));
  return std::move(p).value();
}

inline ConvexPolygon random_convex(Rng& rng, Vec2 center, double r) {
  return random_convex(rng, center, r, std::uniform_int_distribution<int>(3, 10)(rng));
}

/// The polygon moved by `offset` (built from points, not through the kernels).
inline ConvexPolygon shifted(const ConvexPolygon& p, Vec2 offset) {
  std::vector<Vec2> pts;
  for (Vec2 v : p.vertices()) pts.push_back(v + offset);
  return std::move(ConvexPolygon::from_points(pts)).value();
}

inline std::vector<Vec2> to_vector(std::span<const Vec2> s) { return {s.begin(), s.end()}; }

/// Orientation of c relative to the directed line a -> b (> 0: left).
inline double orient(Vec2 a, Vec2 b, Vec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/// How far p lies outside the convex polygon, judged by each edge's line (the largest distance
/// to the right of an edge; negative inside), from the vertices alone.
inline double outside_by(const ConvexPolygon& poly, Vec2 p) {
  const auto v = poly.vertices();
  double worst = -1e300;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i];
    const Vec2 b = v[(i + 1) % v.size()];
    worst = std::max(worst, -orient(a, b, p) / std::hypot(b.x - a.x, b.y - a.y));
  }
  return worst;
}

/// Segments [a, b] and [c, d] cross at a single interior point of both.
inline bool properly_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = orient(a, b, c);
  const double d2 = orient(a, b, d);
  const double d3 = orient(c, d, a);
  const double d4 = orient(c, d, b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

/// p lies strictly inside the convex polygon with CCW vertices `poly`.
inline bool strictly_inside(const std::vector<Vec2>& poly, Vec2 p) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    if (orient(poly[i], poly[(i + 1) % poly.size()], p) <= 0.0) return false;
  }
  return true;
}

/// Brute-force interior overlap of two convex polygons in general position: some pair of edges
/// crosses, or a vertex of one lies strictly inside the other (nested polygons).
inline bool brute_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (properly_cross(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
    }
  }
  for (Vec2 p : a) {
    if (strictly_inside(b, p)) return true;
  }
  for (Vec2 p : b) {
    if (strictly_inside(a, p)) return true;
  }
  return false;
}

inline bool brute_overlap(const ConvexPolygon& a, const ConvexPolygon& b) {
  return brute_overlap(to_vector(a.vertices()), to_vector(b.vertices()));
}

/// Distance from p to segment [a, b], written out without the library's helpers.
inline double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const double ex = b.x - a.x;
  const double ey = b.y - a.y;
  const double len2 = ex * ex + ey * ey;
  double t = len2 > 0.0 ? ((p.x - a.x) * ex + (p.y - a.y) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * ex), p.y - (a.y + t * ey));
}

/// Distance between two segments: 0 when they cross, else the smallest endpoint-to-segment
/// distance.
inline double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (properly_cross(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

/// Euclidean distance between two convex polygons that do not overlap: the smallest distance
/// over every pair of edges.
inline double brute_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double best = kInf;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      best = std::min(
          best, segment_segment_distance(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()]));
    }
  }
  return best;
}

inline double brute_distance(const ConvexPolygon& a, const ConvexPolygon& b) {
  return brute_distance(to_vector(a.vertices()), to_vector(b.vertices()));
}

inline std::vector<Vec2> moved(const std::vector<Vec2>& pts, Vec2 d) {
  std::vector<Vec2> out;
  for (Vec2 p : pts) out.push_back(p + d);
  return out;
}

/// The shortest translation of b that separates it from a (the penetration depth), by brute
/// force: for each of `directions` evenly spread unit directions u, bisect the smallest s with
/// b + s u not overlapping a (brute_overlap), and keep the smallest. The sampled minimum
/// exceeds the true depth by a factor of at most 1 / cos(pi / directions).
inline double brute_penetration_depth(const ConvexPolygon& a, const ConvexPolygon& b,
                                      int directions = 720) {
  const std::vector<Vec2> av = to_vector(a.vertices());
  const std::vector<Vec2> bv = to_vector(b.vertices());
  // Far enough to separate along any direction: the sum of the two diameters.
  const Vec2 ab = a.bbox().size();
  const Vec2 bb = b.bbox().size();
  const double far = 2.0 * (norm(ab) + norm(bb) + norm(a.bbox().min - b.bbox().min));
  double best = kInf;
  for (int k = 0; k < directions; ++k) {
    const double phi = 2.0 * kPi * k / directions;
    const Vec2 u{std::cos(phi), std::sin(phi)};
    double lo = 0.0;
    double hi = std::min(far, best);
    if (brute_overlap(av, moved(bv, u * hi))) continue;  // cannot beat the best so far
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (brute_overlap(av, moved(bv, u * mid)) ? lo : hi) = mid;
    }
    best = std::min(best, hi);
  }
  return best;
}

/// A random rigid motion.
inline Pose2 random_pose(Rng& rng, double reach) {
  return {{uniform(rng, -reach, reach), uniform(rng, -reach, reach)}, uniform(rng, -kPi, kPi)};
}

}  // namespace landsite::testing
