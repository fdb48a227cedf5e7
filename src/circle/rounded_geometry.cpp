#include "circle/rounded_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace landsite::circle {
namespace {

// Safeguarded Newton iteration (Newton steps kept inside a shrinking bracket, bisection when a
// step leaves it or converges too slowly). Preconditions: the root is bracketed by [lo, hi],
// with f < 0 just right of lo and f > 0 just left of hi when `increasing` (the reverse
// otherwise); the signs come from the analysis in the header, so f is never evaluated at the
// ends. Returns the root to ~1e-15 rad or the double-precision limit of the bracket.
template <class F>
double bracketed_root(F f, double lo, double hi, bool increasing) noexcept {
  double x = 0.5 * (lo + hi);
  double step_before = hi - lo;
  double step = step_before;
  for (int it = 0; it < 200; ++it) {
    const auto [v, dv] = f(x);
    if (v == 0.0) return x;
    if ((v < 0.0) == increasing) {
      lo = x;
    } else {
      hi = x;
    }
    double next = x - v / dv;
    // Newton only when it stays strictly inside the bracket and at least halves the step of
    // two iterations ago (Numerical Recipes' rtsafe criterion); otherwise bisect.
    if (!(next > lo && next < hi) || std::abs(2.0 * v) > std::abs(step_before * dv)) {
      next = 0.5 * (lo + hi);
    }
    step_before = step;
    step = next - x;
    if (next == x || std::abs(step) <= 1e-15 || !(next > lo && next < hi)) return next;
    x = next;
  }
  return x;
}

// The ellipse problem of the header, in the frame where the target is reflected into the first
// quadrant: g(phi) = (A cos phi - X0)^2 + (B sin phi - Y0)^2.
struct Ellipse {
  double a;   // A
  double b;   // B
  double x0;  // X0 >= 0
  double y0;  // Y0 >= 0

  // h = g' / 2 and its derivative.
  [[nodiscard]] std::pair<double, double> h(double phi) const noexcept {
    const double c = std::cos(phi);
    const double s = std::sin(phi);
    const double d = b * b - a * a;
    return {d * s * c + a * x0 * s - b * y0 * c, d * (c * c - s * s) + a * x0 * c + b * y0 * s};
  }
};

}  // namespace

std::size_t arc_local_minima(const Arc& arc, double r, Vec2 weights, Vec2 target,
                             std::span<Vec2, kMaxArcMinima> out) noexcept {
  // A candidate slightly outside the arc is harmless (it lies within r (1 - cos 1e-9) of the
  // rounded boundary and is tested like any other); one slightly inside must never be lost.
  constexpr double kSlack = 1e-9;
  std::size_t count = 0;
  const Vec2 rel = target - arc.centre;
  const auto emit_direction = [&](Vec2 u) {
    if (count < kMaxArcMinima && in_arc(arc.n0, arc.n1, u, kSlack)) {
      out[count++] = arc.centre + u * r;
    }
  };
  if (weights.x == weights.y) {
    // Euclidean up to a factor: the nearest point of the circle is on the ray through the
    // target; a target at the centre is equally far from every point (the ends suffice).
    const double len = norm(rel);
    if (len > 0.0) emit_direction(rel / len);
    return count;
  }
  const double sx = std::sqrt(weights.x);
  const double sy = std::sqrt(weights.y);
  const double fx = rel.x < 0.0 ? -1.0 : 1.0;  // reflection into the first quadrant
  const double fy = rel.y < 0.0 ? -1.0 : 1.0;
  const Ellipse e{r * sx, r * sy, std::abs(sx * rel.x), std::abs(sy * rel.y)};
  const auto emit_angle = [&](double phi) {
    emit_direction({fx * std::cos(phi), fy * std::sin(phi)});
  };
  if (e.x0 == 0.0 || e.y0 == 0.0) {
    // h factors: Y0 = 0 gives sin phi ((B^2 - A^2) cos phi + A X0), X0 = 0 gives
    // cos phi ((B^2 - A^2) sin phi - B Y0). Every critical point, minima and maxima alike.
    const double d = e.b * e.b - e.a * e.a;
    if (e.y0 == 0.0) {
      emit_angle(0.0);
      emit_angle(kPi);
      const double cphi = -e.a * e.x0 / d;
      if (std::abs(cphi) <= 1.0) {
        emit_angle(std::acos(cphi));
        emit_angle(-std::acos(cphi));
      }
    } else {
      emit_angle(0.5 * kPi);
      emit_angle(-0.5 * kPi);
      const double sphi = e.b * e.y0 / d;
      if (std::abs(sphi) <= 1.0) {
        emit_angle(std::asin(sphi));
        emit_angle(kPi - std::asin(sphi));
      }
    }
    return count;
  }

  // The arc in the reflected frame (a reflection in one axis reverses the orientation), so that
  // quadrants the arc does not reach are skipped.
  Vec2 m0{fx * arc.n0.x, fy * arc.n0.y};
  Vec2 m1{fx * arc.n1.x, fy * arc.n1.y};
  if (fx * fy < 0.0) std::swap(m0, m1);
  const auto reaches = [&](Vec2 q0, Vec2 q1) {
    // Two arcs meet exactly when one contains the other's start.
    return in_arc(q0, q1, m0, kSlack) || in_arc(m0, m1, q0, kSlack);
  };
  const auto h = [&](double phi) { return e.h(phi); };
  // Quadrant 1: h(0) = -B Y0 < 0 < A X0 = h(pi/2) and k increasing: one root, the global
  // minimum of g on the whole ellipse.
  if (reaches({1.0, 0.0}, {0.0, 1.0})) emit_angle(bracketed_root(h, 0.0, 0.5 * kPi, true));
  // Quadrants 2 and 4: k' = A X0 sin/cos^2 + B Y0 cos/sin^2 has the sign of
  // A X0 sin^3 + B Y0 cos^3, so the extremum of k solves tan^3 phi = -B Y0 / (A X0) in closed
  // form. Quadrant 2 (k concave): if k(phi_e) > 0, i.e. h(phi_e) < 0, the root in
  // (phi_e, pi) is the local minimum (h goes - to +). Quadrant 4 (k convex): if
  // h(phi_e) > 0, the root in (-pi/2, phi_e) is it. phi_e itself is a candidate too, for the
  // near-double root (header, "Error bound").
  const double ta = std::cbrt(e.a * e.x0);
  const double tb = std::cbrt(e.b * e.y0);
  if (reaches({0.0, 1.0}, {-1.0, 0.0})) {
    const double pe = std::atan2(tb, -ta);  // in (pi/2, pi)
    emit_angle(pe);
    if (e.h(pe).first < 0.0) emit_angle(bracketed_root(h, pe, kPi, true));
  }
  if (reaches({0.0, -1.0}, {1.0, 0.0})) {
    const double pe = std::atan2(-tb, ta);  // in (-pi/2, 0)
    emit_angle(pe);
    if (e.h(pe).first > 0.0) emit_angle(bracketed_root(h, -0.5 * kPi, pe, true));
  }
  // Quadrant 3 holds only the global maximum: never a minimum, never a candidate.
  return count;
}

std::size_t segment_arc_crossings(Vec2 a, Vec2 b, const Arc& arc, double r, double slack,
                                  std::span<Vec2, 2> out) noexcept {
  const Vec2 e = b - a;
  const double len2 = norm2(e);
  if (len2 == 0.0) return 0;
  const double t0 = dot(arc.centre - a, e) / len2;  // foot of the centre on the line
  const Vec2 foot = a + e * t0;
  const double dist = norm(foot - arc.centre);
  if (dist > r * (1.0 + slack)) return 0;
  std::size_t count = 0;
  const auto emit = [&](double t) {
    if (t < -slack || t > 1.0 + slack) return;
    const Vec2 p = a + e * std::clamp(t, 0.0, 1.0);
    const Vec2 d = p - arc.centre;
    const double len = norm(d);
    if (len > 0.0 && in_arc(arc.n0, arc.n1, d / len, slack)) out[count++] = p;
  };
  if (dist >= r) {
    emit(t0);  // tangent within the slack
    return count;
  }
  // (r - dist)(r + dist) rather than r^2 - dist^2: no cancellation near tangency.
  const double half = std::sqrt((r - dist) * (r + dist) / len2);
  emit(t0 - half);
  emit(t0 + half);
  return count;
}

std::size_t arc_arc_crossings(const Arc& p, const Arc& q, double r, double slack,
                              std::span<Vec2, 2> out) noexcept {
  const Vec2 d = q.centre - p.centre;
  const double len = norm(d);
  if (len == 0.0 || len > 2.0 * r * (1.0 + slack)) return 0;
  const Vec2 mid = p.centre + d * 0.5;
  const double half = 0.5 * len;
  std::size_t count = 0;
  const auto emit = [&](Vec2 x) {
    const Vec2 up = x - p.centre;
    const Vec2 uq = x - q.centre;
    const double lp = norm(up);
    const double lq = norm(uq);
    if (lp > 0.0 && lq > 0.0 && in_arc(p.n0, p.n1, up / lp, slack) &&
        in_arc(q.n0, q.n1, uq / lq, slack)) {
      out[count++] = x;
    }
  };
  if (half >= r) {
    emit(mid);  // tangent within the slack
    return count;
  }
  const Vec2 off = perp(d / len) * std::sqrt((r - half) * (r + half));
  emit(mid + off);
  emit(mid - off);
  return count;
}

bool segment_crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double slack, Vec2& out) noexcept {
  const Vec2 r = b - a;
  const Vec2 s = d - c;
  const double denom = cross(r, s);
  if (denom == 0.0) return false;
  const double t = cross(c - a, s) / denom;
  const double u = cross(c - a, r) / denom;
  if (t < -slack || t > 1.0 + slack || u < -slack || u > 1.0 + slack) return false;
  out = a + r * std::clamp(t, 0.0, 1.0);
  return true;
}

Box2 arc_box(const Arc& arc, double r) noexcept {
  Box2 box;
  box.expand(arc.centre + arc.n0 * r);
  box.expand(arc.centre + arc.n1 * r);
  for (Vec2 axis : {Vec2{1.0, 0.0}, Vec2{0.0, 1.0}, Vec2{-1.0, 0.0}, Vec2{0.0, -1.0}}) {
    if (in_arc(arc.n0, arc.n1, axis)) box.expand(arc.centre + axis * r);
  }
  return box;
}

double signed_distance_to_polygon(std::span<const Vec2> verts, std::span<const Vec2> normals,
                                  Vec2 p) noexcept {
  const double s = max_edge_distance(verts, normals, p);
  if (s <= 0.0) return s;  // inside: the nearest edge line is the nearest boundary point
  // Outside a convex polygon the nearest point lies on an edge that faces p.
  double best = kInf;
  const std::size_t n = verts.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (dot(normals[i], p - verts[i]) <= 0.0) continue;
    best = std::min(best, distance_to_segment(verts[i], verts[(i + 1) % n], p));
  }
  return best;
}

}  // namespace landsite::circle
