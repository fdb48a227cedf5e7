// The conservative model of landing errors (docs/certificate.md "Robust poses"): hazards grown
// by a polygon containing the dispersion ellipse, lander pieces replaced by polygons containing
// the union of their rotations over the heading error.

#include <algorithm>
#include <cmath>

#include "landsite/robust.hpp"

namespace landsite {
namespace {

// Rounding of the trigonometry below is ~1e-16 of a coordinate; this relative pad keeps every
// constructed polygon a superset despite it (far below the verify tolerance of 1e-9 D_sr).
constexpr double kRoundingPad = 1.0 + 1e-12;

ConvexPolygon hull_polygon(std::vector<Vec2> pts, const ConvexPolygon& fallback) {
  if (auto p = hull_containing(std::move(pts))) return std::move(*p);
  // Not reachable: the points contain a polygon of positive area.
  return fallback;
}

// Distance from p to the closed convex polygon (0 inside).
double distance_to_polygon(const ConvexPolygon& poly, Vec2 p) {
  if (contains(poly, p)) return 0.0;
  const auto v = poly.vertices();
  double best = kInf;
  for (std::size_t i = 0; i < v.size(); ++i) {
    best = std::min(best, distance_to_segment(v[i], v[(i + 1) % v.size()], p));
  }
  return best;
}

}  // namespace

std::vector<Vec2> ellipse_polygon(const Dispersion& dispersion) {
  // The regular polygon whose edges are tangent to the unit circle has its vertices at radius
  // 1 / cos(pi / n); the map u -> R(angle) diag(a, b) u takes the disc onto the ellipse and the
  // polygon onto a polygon containing it.
  const int n = kEllipseSides;
  const double reach = kRoundingPad / std::cos(kPi / n);
  const double c = std::cos(dispersion.angle_rad);
  const double s = std::sin(dispersion.angle_rad);
  std::vector<Vec2> pts(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double phi = 2.0 * kPi * (k + 0.5) / n;
    const Vec2 u{dispersion.a * reach * std::cos(phi), dispersion.b * reach * std::sin(phi)};
    pts[k] = rotate(u, c, s);
  }
  return pts;
}

ConvexPolygon rotation_hull(const ConvexPolygon& piece, double half_range) {
  if (!(half_range > 0.0)) return piece;
  const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * half_range / kRotationStepRad)));
  const double step = 2.0 * half_range / steps;
  std::vector<Vec2> pts;
  pts.reserve(piece.size() * (steps + 1));
  for (const Vec2 v : piece.vertices()) {
    for (int j = 0; j <= steps; ++j) pts.push_back(rotate(v, -half_range + j * step));
  }
  const ConvexPolygon copies = hull_polygon(pts, piece);
  // The arc of v between headings d_j and d_j + step lies within its sagitta
  // |v| (1 - cos(step / 2)) = 2 |v| sin^2(step / 4) of the chord between its ends, which the
  // hull of the rotated copies holds; so the hull with its edges moved out by the largest
  // sagitta holds every arc. 2 t more covers the polygon clean-up of the offset (which moves
  // the boundary by less than its straightness tolerance t, as in hull_containing), and a
  // relative 1e-12 the rounding of the rotations, some 1e-16 of a coordinate.
  const double r = piece.radius_about({0.0, 0.0});
  const double quarter = std::sin(0.25 * step);
  const double sagitta = 2.0 * r * quarter * quarter * kRoundingPad + 1e-12 * r;
  const double clean_up = 2.0 * straightness_tolerance(copies.vertices());
  // Not reachable otherwise: an offset of a valid polygon is valid.
  return mitered_offset(copies, sagitta + clean_up).value_or(copies);
}

Scenario robust_scenario(const Scenario& scenario, const ErrorBounds& bounds) {
  Scenario out = scenario;
  const Dispersion& d = bounds.dispersion;
  if (d.a > 0.0 || d.b > 0.0) {
    const std::vector<Vec2> ellipse = ellipse_polygon(d);
    double reach = 0.0;  // of the ellipse polygon: it lies in disc(reach)
    for (const Vec2 e : ellipse) reach = std::max(reach, norm(e) * kRoundingPad);
    for (ConvexPolygon& h : out.hazards) {
      // The Minkowski sum of two convex polygons is the hull of their vertex sums (the
      // ellipse polygon may be a segment, which minkowski_sum's edge merge does not take).
      // Not empty: the sum contains a polygon of positive area.
      ConvexPolygon grown = sum_with_points(h, ellipse).value_or(h);
      // A guard: the sum (hull_containing holds every vertex sum) holds every hazard vertex at
      // least min(A, B) inside, less the rounding of the sums, which the straightness
      // tolerance of the clean-up bounds generously. Should it not, the hazard mitered by the
      // polygon's reach contains hazard (+) disc(reach), so the sum as well
      // (docs/certificate.md 8.1).
      const double clean_up = 2.0 * straightness_tolerance(grown.vertices());
      if (!holds_with_room(grown, h, std::min(d.a, d.b) - clean_up)) {
        if (auto wide = mitered_offset(h, reach)) grown = std::move(*wide);
      }
      h = std::move(grown);
    }
  }
  if (bounds.heading_error_rad > 0.0) {
    for (ConvexPolygon& piece : out.lander) piece = rotation_hull(piece, bounds.heading_error_rad);
  }
  return out;
}

ModelSlack model_slack(const Scenario& scenario, const ErrorBounds& bounds) {
  ModelSlack slack;
  const Dispersion& d = bounds.dispersion;
  // A point of the circumscribed polygon is q + u with |q| <= 1 and |u| <= 1 / cos(pi / n) - 1;
  // the ellipse's map stretches u by at most max(a, b).
  slack.hazard_slack = std::max(d.a, d.b) * (kRoundingPad / std::cos(kPi / kEllipseSides) - 1.0);
  if (bounds.heading_error_rad > 0.0) {
    // The distance to a convex set is convex, so its largest value over the hull is at a
    // vertex; the piece itself (d = 0) lies in the union of its rotations, so the distance to
    // the piece bounds the distance to the union.
    for (const ConvexPolygon& piece : scenario.lander) {
      const ConvexPolygon hull = rotation_hull(piece, bounds.heading_error_rad);
      for (const Vec2 w : hull.vertices()) {
        slack.lander_slack = std::max(slack.lander_slack, distance_to_polygon(piece, w));
      }
    }
  }
  return slack;
}

VerifyReport verify_robust(const Scenario& robust, const Pose2& pose) {
  return verify(robust, pose);
}

}  // namespace landsite
