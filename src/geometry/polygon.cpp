// ConvexPolygon: validation and normalisation of user vertex lists, and the derived data
// (normals, bounding box) that every kernel relies on.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "geometry/assert.hpp"
#include "geometry/flat_vertices.hpp"
#include "landsite/geometry.hpp"

namespace landsite {
namespace {

Unexpected invalid(std::string detail) {
  return make_error(ErrorCode::kInvalid, "", std::move(detail));
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Length scale of a point set: the larger bounding-box side. Comparisons inside from_points are
// relative to it (1e-12 of the polygon's size is ~10^4 ulps: rounding of the user's decimal
// coordinates stays below it, a real feature of the polygon does not).
double scale_of(std::span<const Vec2> pts) {
  Box2 box;
  for (Vec2 p : pts) box.expand(p);
  return std::max(box.max.x - box.min.x, box.max.y - box.min.y);
}

// Said of a polygon whose coordinates are so large that a double stores them coarsely (a unit
// step is lost beyond 2^53 ~ 9e15); empty otherwise.
std::string precision_note(double magnitude) {
  if (!(magnitude >= 0x1p53)) return {};
  return "; coordinates as large as " + short_number(magnitude) +
         " are astronomically large for a map: a double holds them only to the nearest " +
         short_number(std::ldexp(magnitude, -52)) + " (use a local origin)";
}

// Largest coordinate magnitude of a point set. A coordinate carries a rounding error relative to
// its own magnitude (1.1e-16 of it), not to the polygon's size: a small polygon far from the
// origin has much coarser vertices than the same polygon near it.
double magnitude_of(std::span<const Vec2> pts) {
  double m = 0.0;
  for (Vec2 p : pts) m = std::max({m, std::abs(p.x), std::abs(p.y)});
  return m;
}

// Why vertices that the user gave apart came out as one point, for the messages below: the
// merge distance is relative to the polygon's extent, so one far-away vertex swallows the
// others; and a coordinate of huge magnitude is stored only to the nearest double, so vertices
// that differ by less than its spacing are the same number.
std::string merge_note(double eps_len, double scale, double magnitude) {
  std::string note = " (vertices closer than " + short_number(eps_len) + ", 1e-12 of the " +
                     "polygon's extent " + short_number(scale) + ", count as one point";
  return note + precision_note(magnitude) + ")";
}

bool proper_crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double eps_area) {
  const double d1 = cross(b - a, c - a);
  const double d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c);
  const double d4 = cross(d - c, b - c);
  const auto opposite = [eps_area](double u, double v) {
    return (u > eps_area && v < -eps_area) || (u < -eps_area && v > eps_area);
  };
  return opposite(d1, d2) && opposite(d3, d4);
}

// A pair of indices (i < j) found by the passes below; they keep the first in (i, j) order, the
// pair a loop over every pair would name.
using IndexPair = std::optional<std::pair<std::size_t, std::size_t>>;

void keep_first(IndexPair& first, std::size_t a, std::size_t b) {
  const std::pair<std::size_t, std::size_t> p{std::min(a, b), std::max(a, b)};
  if (!first || p < *first) first = p;
}

// The first pair of vertices of v within eps_len of each other. Only pairs whose x differ by at
// most twice that can be (the factor covers the rounding of the norm), so a pass in x order
// tests a few neighbours per vertex instead of every pair: linear after the sort for any polygon
// that is not stacked in x.
IndexPair first_pair_within(std::span<const Vec2> v, double eps_len) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return v[a].x < v[b].x; });
  IndexPair first;
  for (std::size_t a = 0; a < order.size(); ++a) {
    for (std::size_t b = a + 1; b < order.size(); ++b) {
      if (v[order[b]].x - v[order[a]].x > 2.0 * eps_len) break;
      if (norm(v[order[a]] - v[order[b]]) <= eps_len) keep_first(first, order[a], order[b]);
    }
  }
  return first;
}

// The first pair of edges of the ring v (edge i from vertex i) that do not share a vertex and
// cross properly (proper_crossing). Such edges meet, so their boxes do (padded by `pad` against
// rounding): a sweep in x compares each edge only with the edges whose x range holds its left
// end, at most a few for a convex ring, where a loop over every pair took seconds for 20,000
// vertices.
IndexPair first_proper_crossing(std::span<const Vec2> v, double eps_area, double pad) {
  const std::size_t n = v.size();
  const auto left = [&](std::size_t i) { return std::min(v[i].x, v[(i + 1) % n].x) - pad; };
  const auto right = [&](std::size_t i) { return std::max(v[i].x, v[(i + 1) % n].x) + pad; };
  const auto low = [&](std::size_t i) { return std::min(v[i].y, v[(i + 1) % n].y) - pad; };
  const auto high = [&](std::size_t i) { return std::max(v[i].y, v[(i + 1) % n].y) + pad; };
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return left(a) < left(b); });
  std::vector<std::size_t> active;
  IndexPair first;
  for (const std::size_t e : order) {
    std::erase_if(active, [&](std::size_t f) { return right(f) < left(e); });
    for (const std::size_t f : active) {
      const std::size_t i = std::min(e, f);
      const std::size_t j = std::max(e, f);
      if (j < i + 2 || (i == 0 && j == n - 1)) continue;  // edges that share a vertex
      if (high(f) < low(e) || high(e) < low(f)) continue;
      if (proper_crossing(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n], eps_area)) {
        keep_first(first, i, j);
      }
    }
    active.push_back(e);
  }
  return first;
}

// The vertices of the validated ring v (CCW, no reflex vertex beyond the tolerance) that are
// not on the straight line of their kept neighbours: each dropped vertex lies within
// `tolerance` of the kept edge that replaces it (flat_vertices.hpp), so the stored polygon is
// the given one to within the tolerance, never a corner cut off. A kept vertex whose turn is not
// a strict left turn (rounding of a nearly straight run) is then dropped as well; that only
// adds the sliver between it and its neighbours' edge.
std::vector<Vec2> without_straight_vertices(std::span<const Vec2> v, double tolerance) {
  std::vector<Vec2> kept;
  for (std::size_t i : detail::vertices_off_the_line(v, tolerance)) kept.push_back(v[i]);
  for (bool changed = true; changed && kept.size() >= 3;) {  // until every turn is to the left
    changed = false;
    for (std::size_t i = 0; kept.size() >= 3 && i < kept.size(); ++i) {
      const Vec2 prev = kept[(i + kept.size() - 1) % kept.size()];
      const Vec2 next = kept[(i + 1) % kept.size()];
      if (cross(kept[i] - prev, next - kept[i]) > 0.0) continue;
      kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(i));
      changed = true;
    }
  }
  return kept;
}

}  // namespace

Expected<ConvexPolygon> ConvexPolygon::from_points(std::span<const Vec2> pts) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y)) {
      return invalid("vertex " + std::to_string(i) + " is not finite");
    }
  }
  if (pts.size() < 3) {
    return invalid("has " + std::to_string(pts.size()) + " vertices, needs at least 3");
  }
  const double scale = scale_of(pts);
  const double eps_len = 1e-12 * scale;
  // Cross products of two edges (crossings, area) are compared with eps_area, distances to an
  // edge (turns) with `off`. Rounded inputs move a point off its line by a few ulp(magnitude),
  // so besides the relative term of the polygon's size a term of 1e-14 magnitude (~45 ulps) is
  // needed far from the origin: with the size term alone a collinear vertex given at 1e8 + 0.3
  // came out reflex.
  const double off = straightness_tolerance(pts);
  const double eps_area = scale * off;

  // Drop consecutive duplicates (and so a repeated closing vertex), keeping input indices for
  // messages.
  std::vector<Vec2> v;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!v.empty() && norm(pts[i] - v.back()) <= eps_len) continue;
    v.push_back(pts[i]);
    index.push_back(i);
  }
  while (v.size() > 1 && norm(v.front() - v.back()) <= eps_len) {
    v.pop_back();
    index.pop_back();
  }
  if (v.size() < 3) {
    return invalid("has " + std::to_string(v.size()) + " distinct vertices, needs at least 3" +
                   merge_note(eps_len, scale, magnitude_of(pts)));
  }
  if (const IndexPair same = first_pair_within(v, eps_len)) {
    return invalid("vertices " + std::to_string(index[same->first]) + " and " +
                   std::to_string(index[same->second]) + " are the same point" +
                   merge_note(eps_len, scale, magnitude_of(pts)));
  }
  const std::size_t n = v.size();
  if (const IndexPair crossing = first_proper_crossing(v, eps_area, eps_len)) {
    return invalid("is self-intersecting (its edges from vertex " +
                   std::to_string(index[crossing->first]) + " and from vertex " +
                   std::to_string(index[crossing->second]) + " cross)");
  }
  const double area2 = signed_area2(v);
  if (std::abs(area2) <= eps_area) {
    return invalid("has zero area (its vertices are collinear" + precision_note(magnitude_of(pts)) +
                   ")");
  }
  if (area2 < 0.0) {
    std::reverse(v.begin(), v.end());
    std::reverse(index.begin(), index.end());
  }
  // Reject reflex vertices: a turn to the right beyond eps_area, or one that doubles back. A
  // slight right turn is rounding of a straight run (densely sampled noisy outlines have many)
  // and is accepted; the clean-up below drops it, which only adds a sliver. Doubling back is a
  // right turn of more than 90 degrees, or a left turn so slight that the end of the shorter
  // edge lies within `off` of the longer one's line (a zero-width spike): judged by distance,
  // since a cross product alone would call a sharp corner between short edges a spike.
  double total_turn = 0.0;  // sum of the exterior angles, radians
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 in = v[i] - v[(i + n - 1) % n];
    const Vec2 out = v[(i + 1) % n] - v[i];
    const double turn = cross(in, out);
    const double slack = off * std::max(norm(in), norm(out));
    if (turn < -eps_area || (dot(in, out) < 0.0 && turn <= slack)) {
      return invalid("is not convex (reflex vertex " + std::to_string(index[i]) + ")");
    }
    total_turn += std::atan2(turn, dot(in, out));
  }
  // With every turn to the left the exterior angles add up to 2 pi k, where k is how many times
  // the boundary winds around. k > 1 is a self-intersecting polygon whose edges only touch
  // (every crossing at a vertex, e.g. (0,2) (3,3) (3,0) (1,2) (3,1) (2,1)), which the
  // proper-crossing test above cannot see. Only k = 1 is convex; 3 pi separates the cases
  // whatever the rounding of the angles.
  if (total_turn > 3.0 * kPi) {
    return invalid("is self-intersecting (its boundary winds around more than once)");
  }
  std::vector<Vec2> kept = without_straight_vertices(v, off);
  if (kept.size() < 3) {
    return invalid("has zero area (its vertices are collinear" + precision_note(magnitude_of(pts)) +
                   ")");
  }
  ConvexPolygon poly;
  poly.vertices_ = std::move(kept);
  poly.finish();
  return poly;
}

double straightness_tolerance(std::span<const Vec2> pts) noexcept {
  return std::max(1e-12 * scale_of(pts), 1e-14 * magnitude_of(pts));
}

std::optional<ConvexPolygon> detail::polygon_of_hull(std::span<const Vec2> hull) {
  if (hull.size() < 3) return std::nullopt;
  const double off = straightness_tolerance(hull);
  const std::vector<Vec2> kept = without_straight_vertices(hull, off);
  // As from_points' zero-area test: a cross product of two edges below scale x off is zero.
  if (kept.size() < 3 || !(signed_area2(kept) > scale_of(hull) * off)) return std::nullopt;
  return ConvexPolygon::from_ccw_unchecked(kept);
}

ConvexPolygon ConvexPolygon::from_ccw_unchecked(std::span<const Vec2> ccw) {
  LANDSITE_ASSERT(ccw.size() >= 3);
  LANDSITE_ASSERT(signed_area2(ccw) > 0.0);
  ConvexPolygon poly;
  poly.vertices_.assign(ccw.begin(), ccw.end());
  poly.finish();
  return poly;
}

void ConvexPolygon::finish() {
  normals_.resize(vertices_.size());
  edge_normals(vertices_, normals_);
  bbox_ = Box2{};
  for (Vec2 p : vertices_) bbox_.expand(p);
}

double ConvexPolygon::area() const noexcept { return 0.5 * signed_area2(vertices_); }

Vec2 ConvexPolygon::vertex_centroid() const noexcept {
  Vec2 c;
  for (Vec2 p : vertices_) c += p;
  return c / static_cast<double>(vertices_.size());
}

double ConvexPolygon::radius_about(Vec2 center) const noexcept {
  double r = 0.0;
  for (Vec2 p : vertices_) r = std::max(r, norm(p - center));
  return r;
}

double ConvexPolygon::support(Vec2 dir) const noexcept { return landsite::support(vertices_, dir); }

ConvexPolygon ConvexPolygon::transformed(const Pose2& pose) const {
  ConvexPolygon out;
  transform_into(pose, out);
  return out;
}

void ConvexPolygon::transform_into(const Pose2& pose, ConvexPolygon& out) const {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  out.vertices_.clear();
  out.normals_.clear();
  out.bbox_ = Box2{};
  for (Vec2 p : vertices_) out.vertices_.push_back(rotate(p, c, s) + pose.t);
  for (Vec2 nrm : normals_) out.normals_.push_back(rotate(nrm, c, s));
  for (Vec2 p : out.vertices_) out.bbox_.expand(p);
}

ConvexPolygon circumscribed_polygon(Vec2 center, double radius, int sides) {
  const int n = std::max(3, sides);
  const double pad = 1e-11 * std::max({radius, std::abs(center.x), std::abs(center.y)});
  const double reach = (radius + pad) / std::cos(kPi / n);
  std::vector<Vec2> pts(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) pts[j] = center + rotate(Vec2{reach, 0.0}, 2.0 * kPi * (j + 0.5) / n);
  return ConvexPolygon::from_ccw_unchecked(pts);
}

}  // namespace landsite
