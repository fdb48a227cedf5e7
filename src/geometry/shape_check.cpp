// Validation of user shapes (shape.hpp, docs/shapes.md "Validation"): rings cleaned of repeated
// and collinear vertices, then every pair of edges that could meet tested for contact, then
// the holes' positions. Tolerances follow ConvexPolygon::from_points, so a convex outline is
// judged alike on both paths.

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "geometry/flat_vertices.hpp"
#include "landsite/shape.hpp"

namespace landsite {
namespace {

struct Tolerances {
  double len = 0.0;   // lengths: two points closer than this are the same point
  double area = 0.0;  // cross products of two edges: a turn or an orientation below it is zero
  double off = 0.0;   // a vertex this close to the edge of its kept neighbours is on it
};

// As in ConvexPolygon::from_points: relative to the shape's size, with a term of its
// coordinates' magnitude for rounding far from the origin.
Tolerances tolerances_of(std::span<const Vec2> outer) {
  Box2 box;
  for (Vec2 p : outer) box.expand(p);
  const double scale = std::max(box.max.x - box.min.x, box.max.y - box.min.y);
  const double off = straightness_tolerance(outer);
  return {1e-12 * scale, scale * off, off};
}

std::string ring_name(std::size_t ring) {
  return ring == 0 ? std::string("outer") : fmt::format("holes[{}]", ring - 1);
}

std::string at(Vec2 p) { return fmt::format("({:.6g}, {:.6g})", p.x, p.y); }

Unexpected ring_error(std::size_t ring, std::string detail) {
  return make_error(ErrorCode::kInvalid, ring_name(ring), std::move(detail));
}

// A ring without repeated consecutive vertices and without vertices on the straight line of
// their neighbours (within tolerance), with the input index of every vertex kept for messages.
struct Ring {
  std::vector<Vec2> v;
  std::vector<std::size_t> index;
};

Expected<Ring> clean_ring(std::span<const Vec2> pts, std::size_t ring, const Tolerances& tol) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y)) {
      return ring_error(ring, fmt::format("vertex {} is not finite", i));
    }
  }
  Ring r;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!r.v.empty() && norm(pts[i] - r.v.back()) <= tol.len) continue;
    r.v.push_back(pts[i]);
    r.index.push_back(i);
  }
  while (r.v.size() > 1 && norm(r.v.front() - r.v.back()) <= tol.len) {
    r.v.pop_back();
    r.index.pop_back();
  }
  if (r.v.size() < 3) {
    return ring_error(ring, fmt::format("has {} distinct vertices, needs at least 3", r.v.size()));
  }
  // Drop the vertices on the edge between their kept neighbours (flat_vertices.hpp: each
  // within tol.off of that edge, so a finely sampled corner stays); a vertex where the boundary
  // doubles back on itself is a zero-width spike, not a polygon.
  const auto spike = [&tol](Vec2 a, Vec2 b, Vec2 c) {  // by distance, as in from_points
    const double slack = tol.off * std::max(norm(b - a), norm(c - b));
    return std::abs(cross(b - a, c - b)) <= slack && dot(b - a, c - b) <= 0.0;
  };
  Ring kept;
  for (std::size_t i : detail::vertices_off_the_line(r.v, tol.off)) {
    kept.v.push_back(r.v[i]);
    kept.index.push_back(r.index[i]);
  }
  const std::size_t n = kept.v.size();
  if (n < 3) return ring_error(ring, "has zero area (its vertices are collinear)");
  for (std::size_t i = 0; i < n; ++i) {
    if (spike(kept.v[(i + n - 1) % n], kept.v[i], kept.v[(i + 1) % n])) {
      return ring_error(ring, fmt::format("doubles back on itself at vertex {} {} (a zero-width "
                                          "spike)",
                                          kept.index[i], at(kept.v[i])));
    }
  }
  return kept;
}

struct Edge {
  std::size_t ring = 0;
  std::size_t i = 0;  // edge from vertex i to i+1 of its ring
  Vec2 a;
  Vec2 b;
  double min_x = 0.0;
  double max_x = 0.0;
};

int sign_of(double v, double eps) { return v > eps ? 1 : (v < -eps ? -1 : 0); }

// kTouchAtPoint: the segments share one point only (an endpoint of one on the other);
// kTouchAlong: a collinear overlap longer than a point.
enum class Contact { kNone, kTouchAtPoint, kTouchAlong, kCross };

// Whether two closed segments share a point, within the tolerances (eps on cross products,
// len on lengths).
Contact contact(const Edge& e, const Edge& f, double eps, double len) {
  const int s1 = sign_of(cross(e.b - e.a, f.a - e.a), eps);
  const int s2 = sign_of(cross(e.b - e.a, f.b - e.a), eps);
  const int s3 = sign_of(cross(f.b - f.a, e.a - f.a), eps);
  const int s4 = sign_of(cross(f.b - f.a, e.b - f.a), eps);
  if (s1 * s2 > 0 || s3 * s4 > 0) return Contact::kNone;
  if (s1 != 0 && s2 != 0 && s3 != 0 && s4 != 0) return Contact::kCross;
  if (s1 == 0 && s2 == 0) {
    // Collinear: the segments meet when their projections on e's direction overlap.
    const Vec2 d = e.b - e.a;
    const double len2 = norm2(d);
    const double t0 = dot(f.a - e.a, d);
    const double t1 = dot(f.b - e.a, d);
    const double slack = eps;  // an area-sized slack on a product of lengths
    if (std::max(t0, t1) < -slack || std::min(t0, t1) > len2 + slack) return Contact::kNone;
    const double overlap =
        (std::min(std::max(t0, t1), len2) - std::max(std::min(t0, t1), 0.0)) / std::sqrt(len2);
    return overlap <= len ? Contact::kTouchAtPoint : Contact::kTouchAlong;
  }
  return Contact::kTouchAtPoint;
}

// The point where two segments that touch at a point meet: the endpoint of one nearest the other.
Vec2 touching_point(const Edge& e, const Edge& f) {
  const std::array<std::pair<double, Vec2>, 4> ends{{{distance_to_segment(f.a, f.b, e.a), e.a},
                                                     {distance_to_segment(f.a, f.b, e.b), e.b},
                                                     {distance_to_segment(e.a, e.b, f.a), f.a},
                                                     {distance_to_segment(e.a, e.b, f.b), f.b}}};
  return std::min_element(ends.begin(), ends.end(),
                          [](const auto& x, const auto& y) { return x.first < y.first; })
      ->second;
}

// Edges that are neighbours along their ring share a vertex by construction.
bool adjacent(const Edge& e, const Edge& f, std::size_t ring_size) {
  if (e.ring != f.ring) return false;
  const std::size_t d = e.i > f.i ? e.i - f.i : f.i - e.i;
  return d == 1 || d == ring_size - 1;
}

std::string contact_reason(const Edge& e, const Edge& f, Contact c, const Ring& er,
                           const Ring& fr) {
  const std::optional<Vec2> x = segment_intersection(e.a, e.b, f.a, f.b);
  const Vec2 where =
      x ? *x
        : (distance_to_segment(e.a, e.b, f.a) < distance_to_segment(e.a, e.b, f.b) ? f.a : f.b);
  const char* verb = c == Contact::kCross ? "crosses" : "touches";
  if (e.ring == f.ring) {
    return fmt::format(
        "is self-intersecting: {} itself near {} (its edges from vertex {} and "
        "from vertex {})",
        verb, at(where), er.index[e.i], fr.index[f.i]);
  }
  return fmt::format("{} {} near {}", verb, f.ring == 0 ? "the outer ring" : ring_name(f.ring),
                     at(where));
}

// The first contact found between two edges, with the edge of the later ring (a hole, rather
// than the outer ring it touches) first.
struct Found {
  Edge later;
  Edge earlier;
  Contact contact = Contact::kNone;
};

// Every pair of edges whose x-ranges overlap, by a sweep over x.
std::optional<Found> first_contact(const std::vector<Ring>& rings, const Tolerances& tol) {
  std::vector<Edge> edges;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const std::vector<Vec2>& v = rings[r].v;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec2 a = v[i];
      const Vec2 b = v[(i + 1) % v.size()];
      edges.push_back({r, i, a, b, std::min(a.x, b.x), std::max(a.x, b.x)});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& e, const Edge& f) { return e.min_x < f.min_x; });
  const double slack = 1e-12 * (edges.empty() ? 0.0 : edges.back().max_x - edges.front().min_x);
  std::vector<const Edge*> active;
  for (const Edge& e : edges) {
    std::erase_if(active, [&e, slack](const Edge* f) { return f->max_x < e.min_x - slack; });
    const double e_lo = std::min(e.a.y, e.b.y) - slack;
    const double e_hi = std::max(e.a.y, e.b.y) + slack;
    for (const Edge* f : active) {
      if (std::max(f->a.y, f->b.y) < e_lo || std::min(f->a.y, f->b.y) > e_hi) continue;
      if (adjacent(e, *f, rings[e.ring].v.size())) continue;
      const Contact c = contact(e, *f, tol.area, tol.len);
      if (c == Contact::kNone) continue;
      return e.ring >= f->ring ? Found{e, *f, c} : Found{*f, e, c};
    }
    active.push_back(&e);
  }
  return std::nullopt;
}

Error contact_error(const Found& found, const std::vector<Ring>& rings) {
  return Error{ErrorCode::kInvalid, ring_name(found.later.ring),
               contact_reason(found.later, found.earlier, found.contact, rings[found.later.ring],
                              rings[found.earlier.ring])};
}

// A hole that touches another ring at a point P, moved off it (docs/shapes.md "Validation",
// step 2): the hole's vertex at P (inserted when P lies inside one of its edges) moves into the
// hole by 1e-4 of its shorter edge, along the bisector of the hole's angle there. The hole
// loses the thin quadrilateral between its old and new edges and gains nothing, so the shape
// (outer minus holes) only grows: conservative for a hazard and for a lander alike.
void move_hole_off(Ring& hole, std::size_t edge, Vec2 p, const Tolerances& tol) {
  std::vector<Vec2>& v = hole.v;
  const std::size_t n = v.size();
  std::size_t k = edge;
  if (norm(v[edge] - p) <= tol.len) {
    k = edge;
  } else if (norm(v[(edge + 1) % n] - p) <= tol.len) {
    k = (edge + 1) % n;
  } else {
    k = edge + 1;
    v.insert(v.begin() + static_cast<std::ptrdiff_t>(k), p);
    hole.index.insert(hole.index.begin() + static_cast<std::ptrdiff_t>(k), hole.index[edge]);
  }
  const std::size_t m = v.size();
  const Vec2 prev = v[(k + m - 1) % m];
  const Vec2 next = v[(k + 1) % m];
  // The hole's inside is on the left of a counter-clockwise ring, on the right otherwise.
  const double side = signed_area2(v) > 0.0 ? 1.0 : -1.0;
  const auto inward = [side](Vec2 a, Vec2 b) {
    const Vec2 d = (b - a) * (1.0 / norm(b - a));
    return Vec2{-d.y, d.x} * side;
  };
  const Vec2 sum = inward(prev, v[k]) + inward(v[k], next);
  const double step = 1e-4 * std::min(norm(v[k] - prev), norm(next - v[k]));
  v[k] = v[k] + sum * (step / norm(sum));
}

// Crossing-number test; only called for points known not to lie on the ring.
bool inside_ring(const std::vector<Vec2>& ring, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 a = ring[i];
    const Vec2 b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      in = !in;
    }
  }
  return in;
}

Box2 box_of(const std::vector<Vec2>& ring) {
  Box2 box;
  for (Vec2 p : ring) box.expand(p);
  return box;
}

}  // namespace

Expected<CleanShape> clean_shape(const Shape& shape) {
  const Tolerances tol = tolerances_of(shape.outer);
  std::vector<Ring> rings;
  rings.reserve(1 + shape.holes.size());
  for (std::size_t r = 0; r <= shape.holes.size(); ++r) {
    Expected<Ring> ring = clean_ring(r == 0 ? shape.outer : shape.holes[r - 1], r, tol);
    if (!ring) return Unexpected{ring.error()};
    rings.push_back(std::move(*ring));
  }
  // A hole touching another ring at a single point is moved off it; every other contact is an
  // error. Each move removes one contact, so the rounds are bounded by the vertex count.
  std::size_t vertices = 0;
  for (const Ring& r : rings) vertices += r.v.size();
  for (std::size_t round = 0;; ++round) {
    const std::optional<Found> found = first_contact(rings, tol);
    if (!found) break;
    const bool movable = found->contact == Contact::kTouchAtPoint && found->later.ring > 0 &&
                         found->later.ring != found->earlier.ring && round <= 2 * vertices;
    if (!movable) return Unexpected{contact_error(*found, rings)};
    move_hole_off(rings[found->later.ring], found->later.i,
                  touching_point(found->later, found->earlier), tol);
  }
  // After the contact test: a self-crossing ring may have zero signed area (a bow tie), and
  // its crossing is the better message.
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (std::abs(signed_area2(rings[r].v)) <= tol.area) {
      return ring_error(r, "has zero area (its vertices are collinear)");
    }
  }
  // No two rings meet, so each ring lies wholly inside or outside another: one vertex decides.
  for (std::size_t r = 1; r < rings.size(); ++r) {
    if (!inside_ring(rings[0].v, rings[r].v[0])) {
      return ring_error(r, "lies outside the outer ring");
    }
  }
  std::vector<Box2> boxes;
  for (std::size_t r = 1; r < rings.size(); ++r) boxes.push_back(box_of(rings[r].v));
  for (std::size_t r = 1; r < rings.size(); ++r) {
    for (std::size_t q = 1; q < rings.size(); ++q) {
      if (q == r || !boxes[q - 1].intersects(boxes[r - 1])) continue;
      if (inside_ring(rings[q].v, rings[r].v[0])) {
        return ring_error(r, fmt::format("lies inside {} (holes may not be nested)", ring_name(q)));
      }
    }
  }
  CleanShape out;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    std::vector<Vec2>& v = rings[r].v;
    // The region on the left of every ring: outer CCW, holes CW.
    if ((signed_area2(v) > 0.0) != (r == 0)) std::reverse(v.begin(), v.end());
    if (r == 0) {
      out.outer = std::move(v);
    } else {
      out.holes.push_back(std::move(v));
    }
  }
  return out;
}

}  // namespace landsite
