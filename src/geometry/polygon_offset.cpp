#include "geometry/polygon_offset.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace landsite {
namespace {

// Clips the CCW convex polygon `in` by the half-plane n . x <= c (Sutherland-Hodgman on one
// edge line). Writes at most in.size() + 1 vertices to `out`; returns how many.
std::size_t clip(std::span<const Vec2> in, Vec2 n, double c, std::span<Vec2> out) noexcept {
  const std::size_t k = in.size();
  std::size_t count = 0;
  for (std::size_t j = 0; j < k; ++j) {
    const Vec2 p = in[j];
    const Vec2 q = in[(j + 1) % k];
    const double sp = dot(n, p) - c;
    const double sq = dot(n, q) - c;
    if (sp <= 0.0) out[count++] = p;
    // A crossing strictly between p and q; an end on the line is output as a vertex itself.
    if ((sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0)) {
      out[count++] = p + (q - p) * (sp / (sp - sq));
    }
  }
  return count;
}

// A small outward pad for grown polygons: the rounding of their computed vertices (a few ulps
// of the largest coordinate) must not let them cut into the exact Minkowski sum.
double rounding_pad(const ConvexPolygon& polygon, double margin) {
  double m = margin;
  for (Vec2 v : polygon.vertices()) m = std::max({m, std::abs(v.x), std::abs(v.y)});
  return 1e-11 * m;
}

ConvexPolygon box_polygon(const Box2& b) {
  const Vec2 pts[4] = {b.min, {b.max.x, b.min.y}, b.max, {b.min.x, b.max.y}};
  return ConvexPolygon::from_ccw_unchecked(pts);
}

}  // namespace

namespace {

// The erosion by clipping, for when some edge vanishes: the polygon intersected with its n
// shifted edge half-planes. Each intermediate polygon has at most n + (clips so far) vertices:
// 2n bounds them all.
template <class Shift>
std::size_t erode_by_clipping(std::span<const Vec2> verts, std::span<const Vec2> normals,
                              Shift shift, double merge_tol, std::span<Vec2> out,
                              std::span<Vec2> scratch, WorkBudget* budget = nullptr) noexcept {
  const std::size_t n = verts.size();
  std::span<Vec2> cur = scratch;
  std::span<Vec2> next = out;
  std::copy(verts.begin(), verts.end(), cur.begin());
  std::size_t k = n;
  for (std::size_t i = 0; i < n && k >= 3; ++i) {
    // One pass over the k vertices (work_budget.hpp): n passes make the clipping quadratic.
    if (budget != nullptr && budget->charge(static_cast<std::int64_t>(k))) return 0;
    k = clip(cur.first(k), normals[i], dot(normals[i], verts[i]) - shift(i), next);
    std::swap(cur, next);
  }
  if (k < 3) return 0;
  // Merge near-duplicate vertices (clipping leaves them where an edge vanishes); dropping a
  // vertex of a convex polygon only shrinks it, so the result stays inside the erosion.
  std::size_t m = 0;
  for (std::size_t j = 0; j < k; ++j) {
    if (m > 0 && norm(cur[j] - out[m - 1]) <= merge_tol) continue;
    out[m++] = cur[j];  // cur and out may alias only when cur == out, and then m <= j
  }
  while (m > 1 && norm(out[m - 1] - out[0]) <= merge_tol) --m;
  if (m < 3) return 0;
  if (signed_area2(out.first(m)) <= merge_tol * merge_tol) return 0;
  return m;
}

// True when every shifted edge keeps its direction and is longer than merge_tol: then the
// crossings of consecutive shifted lines, in `out`, are exactly the erosion's vertices (the
// shifted lines keep their order around the polygon).
bool edges_intact(std::span<const Vec2> verts, std::span<const Vec2> out,
                  double merge_tol) noexcept {
  const std::size_t n = verts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + 1 == n ? 0 : i + 1;
    const Vec2 edge = verts[j] - verts[i];
    if (!(dot(edge, out[j] - out[i]) > merge_tol * std::sqrt(dot(edge, edge)))) return false;
  }
  return true;
}

}  // namespace

std::size_t erode_convex(std::span<const Vec2> verts, std::span<const Vec2> normals, double d,
                         double merge_tol, std::span<Vec2> out, std::span<Vec2> scratch,
                         WorkBudget* budget) noexcept {
  const std::size_t n = verts.size();
  // Fast path, O(n): move every vertex to the crossing of its two edge lines shifted by d,
  // v_i - d (n_{i-1} + n_i) / (1 + n_{i-1} . n_i) (it satisfies n_{i-1} . x = c_{i-1} - d and
  // n_i . x = c_i - d).
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = normals[i == 0 ? n - 1 : i - 1];
    const Vec2 b = normals[i];
    const double c = 1.0 + dot(a, b);  // > 0: the exterior angle of a convex vertex is < pi
    out[i] = verts[i] - (a + b) * (d / c);
  }
  if (edges_intact(verts, out.first(n), merge_tol)) return n;
  return erode_by_clipping(
      verts, normals, [d](std::size_t) { return d; }, merge_tol, out, scratch, budget);
}

std::size_t erode_convex_by(std::span<const Vec2> verts, std::span<const Vec2> normals,
                            std::span<const double> shifts, double merge_tol, std::span<Vec2> out,
                            std::span<Vec2> scratch) noexcept {
  const std::size_t n = verts.size();
  // Fast path: vertex i moves to the crossing of shifted lines i-1 and i, the d with
  // n_{i-1} . d = -s_{i-1} and n_i . d = -s_i (Cramer's rule). Nearly parallel neighbours
  // (a tiny exterior angle) make that crossing ill-conditioned: clip instead.
  bool fast = true;
  for (std::size_t i = 0; i < n && fast; ++i) {
    const std::size_t p = i == 0 ? n - 1 : i - 1;
    const Vec2 a = normals[p];
    const Vec2 b = normals[i];
    const double det = cross(a, b);
    fast = det > 1e-6;
    const double sa = shifts[p];
    const double sb = shifts[i];
    out[i] = verts[i] + Vec2{sb * a.y - sa * b.y, sa * b.x - sb * a.x} / det;
  }
  if (fast && edges_intact(verts, out.first(n), merge_tol)) return n;
  return erode_by_clipping(
      verts, normals, [shifts](std::size_t i) { return shifts[i]; }, merge_tol, out, scratch);
}

std::size_t convex_hull_into(std::span<Vec2> pts, std::span<Vec2> out) noexcept {
  std::sort(pts.begin(), pts.end(),
            [](Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); });
  const std::size_t n = pts.size();
  if (n < 3) {
    std::copy(pts.begin(), pts.end(), out.begin());
    return n;
  }
  // Andrew's monotone chain; `<= 0` drops collinear points. The chain holds at most n + 1
  // points (the first one again at the end).
  std::size_t k = 0;
  const auto push = [&](Vec2 p, std::size_t lower) {
    while (k >= lower + 2 && cross(out[k - 1] - out[k - 2], p - out[k - 2]) <= 0.0) --k;
    out[k++] = p;
  };
  for (std::size_t i = 0; i < n; ++i) push(pts[i], 0);
  const std::size_t lower = k - 1;
  for (std::size_t i = n - 1; i-- > 0;) push(pts[i], lower);
  return k > 0 ? k - 1 : 0;  // the last point repeats the first
}

std::vector<Vec2> margin_polygon(double margin, double pad) {
  // The regular polygon whose edges are tangent to the circle of radius margin + pad: its
  // vertices lie at (margin + pad) / cos(step / 2), each edge covers kMarginArcStep of the arc.
  const int n = static_cast<int>(std::lround(2.0 * kPi / kMarginArcStep));
  const double reach = (margin + pad) / std::cos(0.5 * kMarginArcStep);
  std::vector<Vec2> g(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) g[k] = rotate(Vec2{reach, 0.0}, 2.0 * kPi * (k + 0.5) / n);
  return g;
}

double margin_pad(std::span<const ConvexPolygon> polygons, double margin) {
  double pad = 0.0;
  for (const ConvexPolygon& h : polygons) pad = std::max(pad, rounding_pad(h, margin));
  return pad;
}

ConvexPolygon grow_polygon_by(const ConvexPolygon& polygon, std::span<const Vec2> growth) {
  // sum_with_points holds every vertex sum: no corner of the sum is cut off by the polygon
  // clean-up, however small the growth (a margin of 1e-9 once lost a corner, and an unsafe pose
  // came back; docs/certificate.md section 7).
  if (auto p = sum_with_points(polygon, growth)) return std::move(*p);
  // Not reachable for valid input; the box around everything is still conservative.
  double reach = 0.0;
  for (const Vec2 g : growth) reach = std::max({reach, std::abs(g.x), std::abs(g.y)});
  return box_polygon(polygon.bbox().inflated(reach));
}

ConvexPolygon grow_polygon(const ConvexPolygon& polygon, double margin) {
  if (!(margin > 0.0)) return polygon;
  return grow_polygon_by(polygon, margin_polygon(margin, rounding_pad(polygon, margin)));
}

}  // namespace landsite
