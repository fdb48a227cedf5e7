// Collinear-vertex clean-up shared by ConvexPolygon::from_points and the shape validation.

#include "geometry/flat_vertices.hpp"

#include <algorithm>
#include <cmath>

namespace landsite::detail {
namespace {

std::size_t lowest_vertex(std::span<const Vec2> ring) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < ring.size(); ++i) {
    const Vec2 p = ring[i];
    const Vec2 q = ring[best];
    if (p.x < q.x || (p.x == q.x && p.y < q.y)) best = i;
  }
  return best;
}

// Distance of p from the segment a b (|b - a| > 0). Not from its line: a vertex beyond an end
// (where the ring doubles back) is not on the edge that would replace it.
double off_segment(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 d = b - a;
  const double t = std::clamp(dot(p - a, d) / norm2(d), 0.0, 1.0);
  return norm(p - (a + d * t));
}

}  // namespace

std::vector<std::size_t> vertices_off_the_line(std::span<const Vec2> ring, double tolerance) {
  const std::size_t n = ring.size();
  const std::size_t start = lowest_vertex(ring);
  const auto index = [&](std::size_t k) { return (start + k) % n; };
  const auto at = [&](std::size_t k) { return ring[index(k)]; };
  // Greedy walk from the kept vertex `a`: the candidate edge a -> b + 1 replaces every vertex
  // strictly between; it is taken when each of them stays within the tolerance of it. The test
  // is by distance, not by a cross product, so short edges get no larger allowance than long
  // ones. Vertices are counted from `start`, so k = n is `start` again.
  std::vector<std::size_t> kept{start};
  std::size_t a = 0;
  std::size_t b = 1;
  while (b < n) {
    const Vec2 from = at(a);
    const Vec2 to = at(b + 1);
    bool covers = norm(to - from) > tolerance;
    for (std::size_t k = a + 1; k <= b && covers; ++k)
      covers = off_segment(from, to, at(k)) <= tolerance;
    if (covers) {
      ++b;
      continue;
    }
    kept.push_back(index(b));
    a = b;
    b = a + 1;
  }
  return kept;
}

}  // namespace landsite::detail
