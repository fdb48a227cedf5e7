// Allocation-free geometry kernels on CCW convex vertex spans: the separating-axis theorem,
// signed distance, Minkowski sums and segment helpers.

#include <algorithm>
#include <cmath>

#include "geometry/assert.hpp"
#include "geometry/flat_vertices.hpp"
#include "landsite/geometry.hpp"

namespace landsite {

double support(std::span<const Vec2> verts, Vec2 dir) noexcept {
  double best = -kInf;
  for (Vec2 v : verts) best = std::max(best, dot(dir, v));
  return best;
}

double signed_area2(std::span<const Vec2> verts) noexcept {
  // A fan from the first vertex: the same sum as the shoelace formula, but the products are of
  // the polygon's own size instead of its coordinates'. Far from the origin the shoelace terms
  // are huge (~1e16 for a unit square at 1e8) and their rounding alone exceeds the area, which
  // flipped the orientation of small polygons given in far-away map coordinates.
  const std::size_t n = verts.size();
  if (n < 3) return 0.0;
  const Vec2 o = verts[0];
  double a = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) a += cross(verts[i] - o, verts[i + 1] - o);
  return a;
}

void edge_normals(std::span<const Vec2> verts, std::span<Vec2> out) noexcept {
  const std::size_t n = verts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = verts[(i + 1) % n] - verts[i];
    out[i] = Vec2{e.y, -e.x} / norm(e);  // outward for CCW: the edge turned clockwise
  }
}

double max_separation_along(std::span<const Vec2> a_verts, std::span<const Vec2> a_normals,
                            std::span<const Vec2> b_verts) noexcept {
  // Along a's normal n_i, a's extent ends at its own edge i (convexity), so the gap is
  // min_b n.b - n.a_i.
  double best = -kInf;
  for (std::size_t i = 0; i < a_normals.size(); ++i) {
    const Vec2 n = a_normals[i];
    double lo = kInf;
    for (Vec2 b : b_verts) lo = std::min(lo, dot(n, b));
    best = std::max(best, lo - dot(n, a_verts[i]));
  }
  return best;
}

namespace {
double sat_separation(const ConvexPolygon& a, const ConvexPolygon& b) noexcept {
  return std::max(max_separation_along(a.vertices(), a.normals(), b.vertices()),
                  max_separation_along(b.vertices(), b.normals(), a.vertices()));
}

// Smallest squared distance from a vertex of `from` to an edge of `to`; squared so that the
// square root is taken once per pair of polygons, not once per vertex and edge.
double vertex_edge_distance2(std::span<const Vec2> from, std::span<const Vec2> to) noexcept {
  double best = kInf;
  const std::size_t n = to.size();
  for (Vec2 p : from) {
    for (std::size_t i = 0; i < n; ++i) {
      best = std::min(best, norm2(p - closest_point_on_segment(to[i], to[(i + 1) % n], p)));
    }
  }
  return best;
}
}  // namespace

bool overlaps(const ConvexPolygon& a, const ConvexPolygon& b, double tol) noexcept {
  // SAT in 2D: convex polygons are disjoint iff one of the two polygons' edge normals separates
  // them. An overlap shallower than tol along some axis counts as touching.
  if (!a.bbox().inflated(-tol).intersects(b.bbox())) return false;
  return sat_separation(a, b) < -tol;
}

double signed_distance(const ConvexPolygon& a, const ConvexPolygon& b) noexcept {
  const double sep = sat_separation(a, b);
  // Overlapping: the minimum translation distance is attained along one of the edge normals
  // (they are the normals of the Minkowski difference), so -sep is the penetration depth.
  if (sep <= 0.0) return sep;
  // Apart: the closest pair of disjoint convex polygons always involves a vertex of one.
  return std::sqrt(std::min(vertex_edge_distance2(a.vertices(), b.vertices()),
                            vertex_edge_distance2(b.vertices(), a.vertices())));
}

namespace {

std::size_t lowest_vertex(std::span<const Vec2> p) noexcept {
  std::size_t k = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (p[i].y < p[k].y || (p[i].y == p[k].y && p[i].x < p[k].x)) k = i;
  }
  return k;
}

// The merge of minkowski_sum; with normals (both spans non-empty) it also writes each edge's
// normal, that of the input edge the step takes. The current edges are kept from one step to
// the next and only the polygon that advances reads its next vertex: this merge runs for every
// obstacle of a solve.
std::size_t merge_sum(std::span<const Vec2> a, std::span<const Vec2> a_normals,
                      std::span<const Vec2> b, std::span<const Vec2> b_normals, std::span<Vec2> out,
                      std::span<Vec2> out_normals) noexcept {
  LANDSITE_ASSERT(out.size() >= a.size() + b.size());
  const bool normals = !out_normals.empty();
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  const auto after = [](std::size_t k, std::size_t size) { return k + 1 == size ? 0 : k + 1; };
  std::size_t ia = lowest_vertex(a);  // the current vertices, kept without a division
  std::size_t ib = lowest_vertex(b);
  std::size_t ia1 = after(ia, n);
  std::size_t ib1 = after(ib, m);
  Vec2 ea = a[ia1] - a[ia];  // the current edges, a[ia] -> a[ia1] and b[ib] -> b[ib1]
  Vec2 eb = b[ib1] - b[ib];
  std::size_t i = 0;  // edges of a taken
  std::size_t j = 0;
  std::size_t count = 0;
  // Both edge sequences start at the lowest vertex, so their angles increase from 0 to 2 pi:
  // merging them by angle walks the sum's boundary (de Berg et al., Ch. 13).
  while (i < n && j < m) {
    const double c = cross(ea, eb);
    if (normals) {
      // The edge from this vertex is a's when a advances alone or with b (parallel), else b's.
      out_normals[count] = c < 0.0 ? b_normals[ib] : a_normals[ia];
    }
    out[count++] = a[ia] + b[ib];
    // Parallel edges (c == 0) merge into one: no collinear vertex in the output. Written as
    // "not less" and "not greater" so that a NaN advances both, as a tie does, and ends.
    if (!(c < 0.0)) {
      ++i;
      ia = ia1;
      ia1 = after(ia, n);
      ea = a[ia1] - a[ia];
    }
    if (!(c > 0.0)) {
      ++j;
      ib = ib1;
      ib1 = after(ib, m);
      eb = b[ib1] - b[ib];
    }
  }
  // One polygon's edges are all taken: the other's remaining edges follow in order.
  for (; i < n; ++i, ia = after(ia, n)) {
    if (normals) out_normals[count] = a_normals[ia];
    out[count++] = a[ia] + b[ib];
  }
  for (; j < m; ++j, ib = after(ib, m)) {
    if (normals) out_normals[count] = b_normals[ib];
    out[count++] = a[ia] + b[ib];
  }
  return count;
}

}  // namespace

std::size_t minkowski_sum(std::span<const Vec2> a, std::span<const Vec2> b,
                          std::span<Vec2> out) noexcept {
  return merge_sum(a, {}, b, {}, out, {});
}

std::size_t minkowski_sum(std::span<const Vec2> a, std::span<const Vec2> a_normals,
                          std::span<const Vec2> b, std::span<const Vec2> b_normals,
                          std::span<Vec2> out, std::span<Vec2> out_normals) noexcept {
  LANDSITE_ASSERT(a_normals.size() == a.size() && b_normals.size() == b.size());
  LANDSITE_ASSERT(out_normals.size() >= a.size() + b.size());
  return merge_sum(a, a_normals, b, b_normals, out, out_normals);
}

double max_edge_distance(std::span<const Vec2> verts, std::span<const Vec2> normals,
                         Vec2 p) noexcept {
  double best = -kInf;
  for (std::size_t i = 0; i < normals.size(); ++i) {
    best = std::max(best, dot(normals[i], p - verts[i]));
  }
  return best;
}

bool contains(const ConvexPolygon& poly, Vec2 p, double tol) noexcept {
  return max_edge_distance(poly.vertices(), poly.normals(), p) <= tol;
}

Vec2 closest_point_on_segment(Vec2 a, Vec2 b, Vec2 p) noexcept {
  const Vec2 e = b - a;
  const double len2 = norm2(e);
  if (len2 == 0.0) return a;
  const double t = std::clamp(dot(p - a, e) / len2, 0.0, 1.0);
  return a + e * t;
}

double distance_to_segment(Vec2 a, Vec2 b, Vec2 p) noexcept {
  return norm(p - closest_point_on_segment(a, b, p));
}

std::optional<Vec2> segment_intersection(Vec2 a, Vec2 b, Vec2 c, Vec2 d) noexcept {
  const Vec2 r = b - a;
  const Vec2 s = d - c;
  const double denom = cross(r, s);
  if (denom == 0.0) return std::nullopt;
  const double t = cross(c - a, s) / denom;
  const double u = cross(c - a, r) / denom;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return a + r * t;
}

std::vector<Vec2> convex_hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> hull(2 * pts.size());
  std::size_t k = 0;
  // Andrew's monotone chain; `<= 0` drops collinear points.
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

namespace {

// Every point at least `depth` inside the polygon (contains with a tolerance of -depth).
bool holds_points(const ConvexPolygon& polygon, std::span<const Vec2> pts, double depth) noexcept {
  return std::all_of(pts.begin(), pts.end(),
                     [&](const Vec2 p) { return contains(polygon, p, -depth); });
}

}  // namespace

bool holds_with_room(const ConvexPolygon& outer, const ConvexPolygon& inner,
                     double depth) noexcept {
  return holds_points(outer, inner.vertices(), depth);
}

std::optional<ConvexPolygon> mitered_offset(const ConvexPolygon& polygon, double d) {
  const auto v = polygon.vertices();
  const auto nrm = polygon.normals();
  const std::size_t n = v.size();
  std::vector<Vec2> pts(n);
  for (std::size_t i = 0; i < n; ++i) {
    // The crossing of the two moved edge lines: n_in . x = n_in . v + d, likewise n_out.
    const Vec2 n_in = nrm[(i + n - 1) % n];
    const Vec2 n_out = nrm[i];
    pts[i] = v[i] + (n_in + n_out) * (d / (1.0 + dot(n_in, n_out)));
  }
  auto p = ConvexPolygon::from_points(pts);
  if (!p) return std::nullopt;
  return std::move(*p);
}

namespace {

// The points of `hull` (CCW) that are not vertices of `polygon`, built from it by
// ConvexPolygon::from_points: its vertices are a subsequence of the hull's, in the same cyclic
// order, so one walk finds the dropped ones.
std::vector<Vec2> dropped_points(std::span<const Vec2> hull, const ConvexPolygon& polygon) {
  const auto kept = polygon.vertices();
  std::size_t at = 0;
  while (at < hull.size() && !(hull[at] == kept[0])) ++at;
  std::vector<Vec2> dropped;
  std::size_t k = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2 p = hull[(at + i) % hull.size()];
    if (k < kept.size() && p == kept[k]) {
      ++k;
    } else {
      dropped.push_back(p);
    }
  }
  return dropped;
}

// Every turn strictly to the left: minkowski_sum's edge merge takes such a list (a segment or a
// single point it does not).
bool strictly_convex_ccw(std::span<const Vec2> pts) noexcept {
  const std::size_t n = pts.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = pts[i];
    const Vec2 b = pts[(i + 1) % n];
    const Vec2 c = pts[(i + 2) % n];
    if (!(cross(b - a, c - b) > 0.0)) return false;
  }
  return signed_area2(pts) > 0.0;
}

}  // namespace

std::optional<ConvexPolygon> hull_containing(std::vector<Vec2> pts) {
  const std::vector<Vec2> hull = convex_hull(std::move(pts));
  auto p = detail::polygon_of_hull(hull);
  if (!p) return std::nullopt;
  // The kept vertices are hull points themselves; only the dropped ones can lie outside, by at
  // most the straightness tolerance t. If one does, every edge moved out by 2t holds it again.
  const std::vector<Vec2> dropped = dropped_points(hull, *p);
  if (holds_points(*p, dropped, 0.0)) return std::move(*p);
  auto wide = mitered_offset(*p, 2.0 * straightness_tolerance(hull));
  if (!wide || !holds_points(*wide, hull, 0.0)) return std::nullopt;
  return wide;
}

std::optional<ConvexPolygon> sum_with_points(const ConvexPolygon& polygon,
                                             std::span<const Vec2> points) {
  std::vector<Vec2> sums;
  if (strictly_convex_ccw(points)) {
    // The sum's vertices are vertex sums found by the edge merge, in O(n + m): the hull of all
    // n m sums would give the same polygon, at the cost of sorting them.
    sums.resize(polygon.size() + points.size());
    sums.resize(minkowski_sum(polygon.vertices(), points, sums));
  } else {
    sums.reserve(polygon.size() * points.size());
    for (const Vec2 v : polygon.vertices()) {
      for (const Vec2 p : points) sums.push_back(v + p);
    }
  }
  return hull_containing(std::move(sums));
}

}  // namespace landsite
