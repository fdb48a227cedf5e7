// Collinear-vertex clean-up shared by ConvexPolygon::from_points and the shape validation.

#include "geometry/flat_vertices.hpp"

#include <algorithm>
#include <cmath>

namespace landsite::detail {
namespace {

// A run of dropped vertices is judged against every new edge, so a run of m vertices costs m^2
// distances; a densely sampled straight edge (a GIS outline's 10^5 vertices on one side) would
// take seconds. A run stops after this many drops, and a later pass joins the kept vertices.
constexpr std::size_t kLongestRun = 64;

// Distance from p to the segment a b (|b - a| > 0). Not from its line: a vertex beyond an end
// (where the ring doubles back) is not on the edge that would replace it.
double off_segment(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 d = b - a;
  const double t = std::clamp(dot(p - a, d) / norm2(d), 0.0, 1.0);
  return norm(p - (a + d * t));
}

// One greedy pass over the ring ring[ids[0]], ring[ids[1]], ...: from the kept vertex `a`, the
// candidate edge a -> b + 1 replaces every vertex strictly between, and is taken when each of
// them stays within `tolerance` of it. Returns the kept ids in ring order from the lowest
// vertex (a corner of the hull, always kept); `capped` tells whether a run stopped at
// kLongestRun.
std::vector<std::size_t> greedy_pass(std::span<const Vec2> ring, std::span<const std::size_t> ids,
                                     double tolerance, bool& capped) {
  const std::size_t n = ids.size();
  std::size_t start = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const Vec2 p = ring[ids[i]];
    const Vec2 q = ring[ids[start]];
    if (p.x < q.x || (p.x == q.x && p.y < q.y)) start = i;
  }
  const auto id = [&](std::size_t k) { return ids[(start + k) % n]; };
  const auto at = [&](std::size_t k) { return ring[id(k)]; };
  std::vector<std::size_t> kept{id(0)};
  capped = false;
  std::size_t a = 0;
  std::size_t b = 1;  // counted from start, so k = n is start again
  while (b < n) {
    const Vec2 from = at(a);
    const Vec2 to = at(b + 1);
    bool covers = norm(to - from) > tolerance;
    if (covers && b - a >= kLongestRun) {
      covers = false;
      capped = true;
    }
    for (std::size_t k = a + 1; k <= b && covers; ++k) {
      covers = off_segment(from, to, at(k)) <= tolerance;
    }
    if (covers) {
      ++b;
      continue;
    }
    kept.push_back(id(b));
    a = b;
    b = a + 1;
  }
  return kept;
}

}  // namespace

std::vector<std::size_t> vertices_off_the_line(std::span<const Vec2> ring, double tolerance) {
  // Each pass moves the boundary by at most its own tolerance; halving it from pass to pass
  // keeps the sum below `tolerance`. Almost every ring needs one pass (no run of 64).
  std::vector<std::size_t> ids(ring.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
  bool capped = true;
  for (double t = 0.5 * tolerance; capped && ids.size() >= 3; t *= 0.5) {
    ids = greedy_pass(ring, ids, t, capped);
  }
  return ids;
}

}  // namespace landsite::detail
